#include "fixed_points.hpp"

#include "core/constants.hpp"
#include "flutter/common.hpp"
#include "turboflutter/flutter/tracking.hpp"

#include <exception>

namespace turboflutter::flutter::detail {

using ::turboflutter::detail::kPi;

std::vector<double> resonance_frequencies(const Strip& s, double sigma, double lo, double hi) {
    std::vector<double> out;
    const double m = s.mach;
    if (!(m > 0) || !(hi > lo)) return out;
    const double root = std::sqrt(1.0 - m * m * std::cos(s.stagger) * std::cos(s.stagger));
    const double me = m * std::sin(s.stagger);
    const double scale = s.chord / s.velocity;  // lambda = w scale
    const double sw = std::remainder(sigma, 2.0 * kPi);
    const double lam_hi = hi * scale;
    for (int r = -64; r <= 64; ++r) {
        const double sr = sw + 2.0 * kPi * r;
        for (double sgn : {-1.0, 1.0}) {
            const double lam = sr * (1.0 - m * m) / (m * s.gap_chord * (me + sgn * root));
            if (!(lam > 0) || lam > 1.01 * lam_hi) continue;
            const double w = lam / scale;
            if (w >= lo && w <= hi) out.push_back(w);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

// Im s of branch k at w (the rule of pk.hpp step 4), with its eigenpair
bool branch_at(const BladeModel& model, double ibpa, int k, const Eigen::MatrixXd& wf, const Eigen::MatrixXcd& v0w,
               const PkOptions& options, const AeroProvider& aero, double w, std::complex<double>& s) {
    Eigen::VectorXcd ev;
    Eigen::MatrixXcd vec;
    try {
        frozen_roots(model.structure, generalized_aero_force(model, w, ibpa, aero), w, ev, vec);
    } catch (const std::exception&) {
        return false;
    }
    const int p = model.n_modes();
    std::vector<int> osc;
    for (int j = 0; j < ev.size(); ++j)
        if (ev(j).imag() > 1e-12 * std::abs(ev(j))) osc.push_back(j);
    std::stable_sort(osc.begin(), osc.end(), [&](int a, int b) { return ev(a).imag() < ev(b).imag(); });
    const int n_osc = static_cast<int>(osc.size());
    int best = -1;
    if (n_osc == p && options.selection == RootSelection::Frequency) {
        best = osc[static_cast<size_t>(k)];
    } else if (n_osc > 0) {
        Eigen::MatrixXcd cand = Eigen::MatrixXcd::Zero(p, p);
        for (int j = 0; j < std::min(n_osc, p); ++j) cand.col(j) = vec.col(osc[static_cast<size_t>(j)]);
        const int col = assign_max(mac_matrix(v0w, mac_coordinates(wf, cand)))[static_cast<size_t>(k)];
        best = col < n_osc ? osc[static_cast<size_t>(col)] : -1;
    }
    if (best < 0) return false;
    s = ev(best);
    return true;
}

}  // namespace

void scan_pk_branches(const BladeModel& model, const std::vector<double>& ibpa, std::vector<PkRoot>& solved,
                      const Eigen::VectorXcd& s0, const Eigen::MatrixXcd& v0, const PkOptions& options,
                      const AeroProvider& aero) {
    if (options.scan == FixedPointScan::Off) return;
    const int p = model.n_modes();
    const Eigen::MatrixXd wf = mass_factor(model.structure.mass);
    const Eigen::MatrixXcd v0w = mac_coordinates(wf, v0);
    PkOptions plain = options;
    plain.scan = FixedPointScan::Off;
    const auto& st0 = model.strips[0];
    parallel_for(solved.size(), options.threads, [&](size_t t) {
        PkRoot& root = solved[t];
        if (!root.converged || root.reduced_frequency.size() == 0) return;
        const double ib = ibpa[t / static_cast<size_t>(p)];
        const int k = static_cast<int>(t % static_cast<size_t>(p));
        const double w = root.reduced_frequency(0) * st0.velocity / st0.chord;  // frequency of the last solve
        const double lo = w * (1.0 - options.scan_width), hi = w * (1.0 + options.scan_width);
        std::vector<double> breaks;
        for (const Strip& s : model.strips) {
            const auto r = resonance_frequencies(s, ib, lo, hi);
            breaks.insert(breaks.end(), r.begin(), r.end());
        }
        root.scanned = options.scan == FixedPointScan::Always || !breaks.empty();
        if (!root.scanned) return;
        using State = std::complex<double>;
        auto eval = [&](double wq, State& s, double& g) {
            if (!branch_at(model, ib, k, wf, v0w, options, aero, wq, s)) return false;
            g = s.imag();
            return true;
        };
        const auto fps = scan_fixed_points(eval, w, root.eigenvalue, lo, hi, breaks, options.tol);
        if (fps.size() < 2) return;
        root.multiplicity = static_cast<int>(fps.size());
        root.fixed_points.clear();
        size_t least = 0;
        double zeta_min = INFINITY;
        for (size_t j = 0; j < fps.size(); ++j) {
            const State s = fps[j].second;
            root.fixed_points.push_back(s);
            const double z = -s.real() / std::abs(s);
            if (z < zeta_min) zeta_min = z, least = j;
        }
        if (fps[least].first == w) return;  // the returned root is already the least stable one
        PkRoot alt = pk_root(model, ib, k, s0, v0, plain, aero, fps[least].first);
        if (!alt.converged) return;  // keep the iteration's root, the list says the rest
        alt.iterations += root.iterations;
        alt.start_mode = root.start_mode;
        alt.scanned = true;
        alt.multiplicity = root.multiplicity;
        alt.fixed_points = root.fixed_points;
        root = std::move(alt);
    });
}

}  // namespace turboflutter::flutter::detail
