// Up-front estimate of a cascade solve's wall time and the refusal outside the bounded domain
// (the model, its calibration and the measurements: docs/robustness-cascade.md).
#include "cascade/solve_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/constants.hpp"
#include "turboflutter/core/error.hpp"

namespace turboflutter::cascade {

namespace {
using ::turboflutter::detail::kTwoPi;

// calibrated coefficients [s]: 1.5 times the tightest linear envelope of the measured CPU times
// of 520 random solves on one core of the reference machine (docs/robustness-cascade.md)
constexpr double kLuCost = 1.5e-9;      // per n^3 (collocation LU)
constexpr double kEntryCost = 3e-6;     // per n^2 (kernel entries, interpolation, Hurwitz tails)
constexpr double kWindowCost = 1.2e-8;  // per n^2 window harmonic (exact acoustic harmonics)
constexpr double kTailCost = 1.5e-8;    // per n direct-tail term (slowly decaying cut-off harmonics)
constexpr double kWhiteheadEntryCost = 1e-6;  // per n^2 (Whitehead's closed form)
constexpr double kFixedCost = 2e-3;     // set-up

// the acoustic radius (SmithKernel: the window reaches window_radii of it around the singularities)
double acoustic_radius(const CascadeParams& p) {
    const double sn = std::sin(p.stagger), cs = std::cos(p.stagger);
    const double b2 = 1.0 - p.mach * p.mach, mx2 = p.mach * p.mach * cs * cs;
    const double lam = p.reduced_frequency;
    const double beta_c = p.mach * p.mach * lam * sn / b2;
    const double delta = p.mach * lam * std::sqrt(1.0 - mx2) / b2;
    return std::max(delta, std::hypot(beta_c + lam * sn, lam * cs));
}
// three significant digits (the estimate is an envelope, not a measurement)
std::string g3(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}
double window_radii(const CascadeParams& p) { return p.series_tol >= 1e-11 ? 10.0 : 16.0; }
}  // namespace

namespace detail {
double window_harmonics(const CascadeParams& p) {
    // both lattices' windows: 2 pi / s spacing out to window_radii acoustic radii
    return 2.0 * (1.0 + std::ceil(window_radii(p) * acoustic_radius(p) * p.gap_chord / kTwoPi));
}

double direct_tail_terms(const CascadeParams& p) {
    // SmithKernel::add_lattice_tail: beyond the window, points with |z| >= z_h = t_h / tau sum the
    // cut-off harmonics term by term until exp(-decay j |z|) < e^-35, decay = (2 pi / s) B cos(theta)
    // / (1 - Mx^2): the point nearest z_h needs the most terms; t_h = min(2.5, 4 / a') with a' the
    // tail's first offset (at most one above tail_start); two lattices times two waves
    const double cs = std::abs(std::cos(p.stagger));
    const double mx2 = p.mach * p.mach * cs * cs, B = std::sqrt(1.0 - p.mach * p.mach);
    const double a_tail = std::max(1.0, window_radii(p) * acoustic_radius(p) * p.gap_chord / kTwoPi) + 1.0;
    const double t_h = std::min(2.5, 4.0 / a_tail);
    const double zh = t_h * p.gap_chord * std::sqrt(1.0 - mx2) / kTwoPi;
    if (!(zh < 1.0)) return 0.0;  // every point summed by the Hurwitz series
    const double decay = (kTwoPi / p.gap_chord) * B * cs / (1.0 - mx2);
    const double per_point = std::max(0.0, 35.0 - decay * a_tail * zh) / (decay * zh);
    return 4.0 * std::min(2e6, per_point);
}
}  // namespace detail

double linsub_cost_estimate(const CascadeParams& p) {
    double n = p.n_points;
    double solves = 1.0;  // the default's verification solve: (1.25 n)^2 or (0.8 n)^2 relative work
    if (p.n_points == 0) {
        n = default_n_points_for(p);
        if (!detail::default_calibrated(p)) solves += std::ceil(1.25 * n) <= 1024.0 ? 1.5625 : 0.64;
    }
    const bool smith = p.kernel == Kernel::Smith || (p.kernel == Kernel::Auto && p.mach != 0.0);
    const double lu = kLuCost * n * n * n;
    if (!smith) return solves * (lu + kWhiteheadEntryCost * n * n + kFixedCost);
    return solves * (lu + kEntryCost * n * n + kWindowCost * n * n * detail::window_harmonics(p) +
                     kTailCost * n * detail::direct_tail_terms(p) + kFixedCost);
}

namespace detail {
void require_bounded_cost(const CascadeParams& p) {
    const double t = linsub_cost_estimate(p);
    if (t <= kSolveTimeBound) return;
    const int n = p.n_points != 0 ? p.n_points : default_n_points_for(p);
    throw InvalidArgument(
        "allow_slow: this cascade solve is estimated to take " + g3(t) + " s (bound " + g3(kSolveTimeBound) +
        " s on one core of the reference machine; " + std::to_string(n) + " collocation points, " +
        g3(window_harmonics(p)) + " exact acoustic harmonics per point, " + g3(direct_tail_terms(p)) +
        " term-by-term tail terms). The cost grows like n_points^2 (n_points ~ reduced_frequency / (1 - mach^2)) "
        "times mach * reduced_frequency * gap_chord / (1 - mach^2), and like 1 / sqrt(1 - mach^2) near mach = 1: "
        "lower mach, reduced_frequency, gap_chord or n_points, loosen series_tol, or pass allow_slow=True to "
        "solve anyway");
}
}  // namespace detail

}  // namespace turboflutter::cascade
