#pragma once
// Private: the fixed-point scan of a p-k branch (docs/flutter.md, "Non-unique p-k roots") and the
// acoustic-resonance frequencies that trigger it.  Used by pk.cpp and mistuned.cpp.

#include "turboflutter/flutter/pk.hpp"
#include "turboflutter/flutter/strip.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace turboflutter::flutter::detail {

/// Angular frequencies w [rad/s] in [lo, hi] at which a circumferential harmonic r of the strip's
/// cascade is exactly at an acoustic resonance for IBPA sigma (vanishing axial wavenumber
/// discriminant of sigma + 2 pi r, cascade::resonance_ibpa solved for the reduced frequency:
/// lambda = (sigma + 2 pi r) (1 - M^2) / (M s/c (M sin(stagger) +- sqrt(1 - M^2 cos^2(stagger))))).
/// Empty for M = 0.  Sorted.
std::vector<double> resonance_frequencies(const Strip& strip, double sigma, double lo, double hi);

/// Scan of the residual r(w) = g(w) - w of one branch over [lo, hi] (lo < w_root < hi): a grid of
/// 12 points each side of w_root plus 7 points either side of every `breaks` entry (relative offsets
/// 1e-2 ... 1e-5), evaluated outwards from w_root so that `eval` may continue its state; every sign
/// change of r between neighbours is refined by the Illinois regula falsi to |r| <= tol w (at most
/// 60 evaluations).  eval(w, state) -> false when the branch has no root at w; it sets g = Im s
/// and updates `state` (the eigenpair followed).  Returns the fixed points found (w, state), by w,
/// always including w_root (with `root_state`).
template <class State, class Eval>
std::vector<std::pair<double, State>> scan_fixed_points(Eval&& eval, double w_root, const State& root_state,
                                                        double lo, double hi, const std::vector<double>& breaks,
                                                        double tol) {
    std::vector<double> grid;
    for (int j = 1; j <= 12; ++j) {
        grid.push_back(w_root + (lo - w_root) * j / 12.0);
        grid.push_back(w_root + (hi - w_root) * j / 12.0);
    }
    for (double b : breaks)
        for (double d : {1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5})
            for (double sgn : {-1.0, 1.0}) {
                const double w = b * (1.0 + sgn * d);
                if (w > lo && w < hi) grid.push_back(w);
            }
    grid.push_back(w_root);
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    const size_t c = static_cast<size_t>(std::lower_bound(grid.begin(), grid.end(), w_root) - grid.begin());
    struct Point {
        double w, r;
        bool ok;
        State state;
    };
    std::vector<Point> pts(grid.size());
    pts[c] = Point{w_root, 0.0, true, root_state};
    for (int dir : {+1, -1}) {
        State st = root_state;
        bool alive = true;
        for (long i = static_cast<long>(c) + dir; i >= 0 && i < static_cast<long>(grid.size()); i += dir) {
            Point& q = pts[static_cast<size_t>(i)];
            q.w = grid[static_cast<size_t>(i)];
            q.ok = false;
            if (!alive) continue;
            State trial = st;
            double g = 0.0;
            if (eval(q.w, trial, g)) {
                q.ok = true;
                q.r = g - q.w;
                q.state = trial;
                st = trial;
            } else {
                alive = false;  // the branch is lost beyond this point
            }
        }
    }
    std::vector<std::pair<double, State>> found{{w_root, root_state}};
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        const Point &a = pts[i], &b = pts[i + 1];
        if (!a.ok || !b.ok || i == c || i + 1 == c) continue;  // the bracket next to w_root holds w_root itself
        if ((a.r > 0) == (b.r > 0) || a.r == 0 || b.r == 0) {
            if (a.r == 0 && i != c) found.push_back({a.w, a.state});
            continue;
        }
        double w0 = a.w, r0 = a.r, w1 = b.w, r1 = b.r;
        State st = a.state;
        int side = 0;
        for (int it = 0; it < 60; ++it) {
            double w = w0 - r0 * (w1 - w0) / (r1 - r0);
            if (!(w > std::min(w0, w1) && w < std::max(w0, w1))) w = 0.5 * (w0 + w1);
            State trial = st;
            double g = 0.0;
            if (!eval(w, trial, g)) break;
            const double r = g - w;
            if (std::abs(r) <= tol * w) {
                found.push_back({w, trial});
                break;
            }
            st = trial;
            if ((r > 0) == (r0 > 0)) {
                w0 = w, r0 = r;
                if (side == -1) r1 *= 0.5;
                side = -1;
            } else {
                w1 = w, r1 = r;
                if (side == +1) r0 *= 0.5;
                side = +1;
            }
            if (std::abs(w1 - w0) <= 1e-14 * w) break;  // a jump, not a root
        }
    }
    std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::pair<double, State>> out;
    for (auto& f : found)
        if (out.empty() || f.first - out.back().first > 1e3 * tol * f.first) out.push_back(f);
        else if (f.first == w_root) out.back() = f;  // keep the root itself among near-duplicates
    return out;
}

/// pk's scan hook: for every converged root of `solved` (index i * P + k over the distinct IBPAs
/// `ibpa`), scan the branch as PkOptions::scan says; a branch with several fixed points gets
/// multiplicity, fixed_points and, as its root, the least stable fixed point.
void scan_pk_branches(const BladeModel& model, const std::vector<double>& ibpa, std::vector<PkRoot>& solved,
                      const Eigen::VectorXcd& s0, const Eigen::MatrixXcd& v0, const PkOptions& options,
                      const AeroProvider& aero);

}  // namespace turboflutter::flutter::detail
