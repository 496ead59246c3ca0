#include "turboflutter/forced/response.hpp"

#include "turboflutter/cascade/linsub.hpp"
#include "core/parallel.hpp"
#include "turboflutter/core/error.hpp"
#include "turboflutter/flutter/aero.hpp"
#include "turboflutter/rotor/influence.hpp"

#include "sparse_solve.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace turboflutter::forced {

using turboflutter::detail::require;
using turboflutter::detail::to_string_prec;

namespace {
constexpr double kPi = 3.14159265358979323846;
const cdouble kI(0.0, 1.0);
using Coeff25 = Eigen::Matrix<cdouble, 2, 5>;

void check_wave(const std::vector<cdouble>& v, int n_strips, const char* name) {
    if (v.empty()) return;
    if (static_cast<int>(v.size()) != n_strips)
        throw InvalidArgument(std::string(name) + " must have one entry per strip (" + std::to_string(n_strips) +
                              "), got " + std::to_string(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i].real()) || !std::isfinite(v[i].imag()))
            throw InvalidArgument(std::string(name) + "[" + std::to_string(i) + "] must be finite");
}

cascade::CascadeParams strip_params(const flutter::Strip& s, double lambda, double sigma, const ForcedOptions& o) {
    cascade::CascadeParams p;
    p.gap_chord = s.gap_chord;
    p.stagger = s.stagger;
    p.mach = s.mach;
    p.reduced_frequency = lambda;
    p.ibpa = sigma;
    p.pitch_axis = s.pitch_axis;
    p.kernel = cascade::parse_kernel(o.kernel);
    p.series_tol = o.series_tol;
    p.n_points = o.n_points;
    return p;
}

// rows 0-1 of the LINSUB matrix at angular frequency w; *propagate: waves_propagate
Coeff25 strip_coefficients(const flutter::Strip& s, double omega, double sigma, const ForcedOptions& o,
                           bool* propagate) {
    const cascade::CascadeResult r = cascade::linsub(strip_params(s, omega * s.chord / s.velocity, sigma, o));
    if (propagate) *propagate = r.waves_propagate;
    return r.coefficients.topRows<2>();
}

// Chebyshev points of the second kind on [a, b] (n >= 2), barycentric weights
void cheb_nodes(double a, double b, int n, std::vector<double>& x, std::vector<double>& w) {
    x.resize(static_cast<std::size_t>(n));
    w.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
        x[static_cast<std::size_t>(j)] = 0.5 * (a + b) + 0.5 * (b - a) * std::cos(kPi * j / (n - 1));
        w[static_cast<std::size_t>(j)] = ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == n - 1) ? 0.5 : 1.0);
    }
}

Coeff25 barycentric(const std::vector<double>& x, const std::vector<double>& w, const std::vector<Coeff25>& f,
                    double t) {
    Coeff25 num = Coeff25::Zero();
    double den = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j) {
        const double d = t - x[j];
        if (d == 0.0) return f[j];
        const double c = w[j] / d;
        num += c * f[j];
        den += c;
    }
    return num / den;
}

struct BandCoefficients {
    std::vector<Coeff25> c;  // per frequency
    int samples = 0;         // largest node count of an interpolated piece; 0 = exact everywhere
    double error = 0.0;      // largest checked relative interpolation error
    long solves = 0;
    bool exact = false;      // some piece solved exactly at every frequency
};

// Angular frequency [rad/s] at which strip s's r = 0 acoustic waves cut on at IBPA sigma: the
// root lambda_c > 0 of LINSUB's E0 = beta0^2 - M^2 (lambda^2 + 2 lambda beta0 sin(theta) + beta0^2)
// (beta0 = sigma / (s/c), eq. 3.36); waves propagate for lambda > lambda_c.  +inf for M = 0, 0 for
// sigma = 0 (they propagate at every lambda > 0).
double cut_on_omega(const flutter::Strip& s, double sigma) {
    const double M = s.mach;
    if (!(M > 0.0)) return HUGE_VAL;
    const double b0 = cascade::wrap_ibpa(sigma) / s.gap_chord;
    if (b0 == 0.0) return 0.0;
    const double st = std::sin(s.stagger);
    const double lam = -b0 * st + std::abs(b0) * std::sqrt(st * st + (1.0 - M * M) / (M * M));
    return lam * s.velocity / s.chord;
}

// Chebyshev points of the first kind on [a, b] (no endpoints), barycentric weights
void cheb_nodes_first(double a, double b, int n, std::vector<double>& x, std::vector<double>& w) {
    x.resize(static_cast<std::size_t>(n));
    w.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
        const double th = kPi * (2 * j + 1) / (2.0 * n);
        x[static_cast<std::size_t>(j)] = 0.5 * (a + b) - 0.5 * (b - a) * std::cos(th);
        w[static_cast<std::size_t>(j)] = ((j % 2) ? -1.0 : 1.0) * std::sin(th);
    }
}

// One piece of a band: the sweep frequencies `idx` (indices into omega) interpolated in a variable
// t(w) on [t0, t1] from n Chebyshev nodes, checked against exact solves at three points; a piece
// that fails the check is halved (in t) and each half done the same way, down to pieces with no
// more frequencies than n + 3, which are solved exactly; so is a piece whose nodes do not all
// have the same waves_propagate.
//   split = false: t = w, second-kind nodes (no cut-on in the band);
//   split = true:  t = sqrt(|w - wc|) on one side of the cut-on wc (side -1 below, +1 above),
//                  first-kind nodes (the coefficients' square-root branch point at wc becomes
//                  smooth in t).
struct PieceMap {
    bool split = false;
    double wc = 0.0, side = 1.0;
    double t(double w) const { return split ? std::sqrt(std::abs(w - wc)) : w; }
    double w(double t) const { return split ? wc + side * t * t : t; }
};

void interpolate_piece(const flutter::Strip& s, double sigma, const std::vector<double>& omega,
                       const std::vector<int>& idx, const PieceMap& map, double t0, double t1, int n,
                       const ForcedOptions& o, BandCoefficients& out) {
    const int nf = static_cast<int>(idx.size());
    if (nf == 0) return;
    auto exact = [&]() {
        for (int i : idx) out.c[static_cast<std::size_t>(i)] = strip_coefficients(s, omega[static_cast<std::size_t>(i)], sigma, o, nullptr);
        out.solves += nf;
        out.exact = true;
    };
    if (nf <= n + 3 || !(t1 > t0)) return exact();
    std::vector<double> x, w;
    if (map.split)
        cheb_nodes_first(t0, t1, n, x, w);
    else
        cheb_nodes(t0, t1, n, x, w);
    std::vector<Coeff25> f(x.size());
    bool p0 = false, same = true;
    for (int j = 0; j < n; ++j) {
        bool p = false;
        f[static_cast<std::size_t>(j)] = strip_coefficients(s, map.w(x[static_cast<std::size_t>(j)]), sigma, o, &p);
        if (j == 0) p0 = p;
        same = same && p == p0;
    }
    out.solves += n;
    if (!same) return exact();  // an acoustic cut-on inside the piece: not smooth
    // check between the outermost nodes (largest Chebyshev error) and in the middle
    double err = 0.0;
    const double checks[3] = {0.5 * (x[0] + x[1]), 0.5 * (x[static_cast<std::size_t>(n / 2)] + x[static_cast<std::size_t>(n / 2 - 1)]),
                              0.5 * (x[static_cast<std::size_t>(n - 1)] + x[static_cast<std::size_t>(n - 2)])};
    bool flag_ok = true;
    for (double t : checks) {
        bool p = false;
        const Coeff25 e = strip_coefficients(s, map.w(t), sigma, o, &p);
        out.solves += 1;
        flag_ok = flag_ok && p == p0;
        const double scale = std::max(e.cwiseAbs().maxCoeff(), 1e-300);
        err = std::max(err, (barycentric(x, w, f, t) - e).cwiseAbs().maxCoeff() / scale);
    }
    if (!flag_ok) return exact();
    if (err <= o.interpolation_tol) {
        for (int i : idx) out.c[static_cast<std::size_t>(i)] = barycentric(x, w, f, map.t(omega[static_cast<std::size_t>(i)]));
        out.samples = std::max(out.samples, n);
        out.error = std::max(out.error, err);
        return;
    }
    const double tm = 0.5 * (t0 + t1);
    std::vector<int> lo, hi;
    for (int i : idx) (map.t(omega[static_cast<std::size_t>(i)]) <= tm ? lo : hi).push_back(i);
    interpolate_piece(s, sigma, omega, lo, map, t0, tm, n, o, out);
    interpolate_piece(s, sigma, omega, hi, map, tm, t1, n, o, out);
}

// LINSUB rows 0-1 of one strip at one IBPA over the sweep's angular frequencies `omega`, exactly
// or interpolated (ForcedOptions::aero_samples).  A band containing the r = 0 acoustic cut-on is
// split there and each side interpolated in sqrt(|w - w_c|).
BandCoefficients band_coefficients(const flutter::Strip& s, double sigma, const std::vector<double>& omega,
                                   const ForcedOptions& o) {
    BandCoefficients out;
    const int nf = static_cast<int>(omega.size());
    out.c.resize(omega.size());
    int n = o.aero_samples < 0 ? (nf <= 32 ? 0 : 16) : o.aero_samples;
    const double a = *std::min_element(omega.begin(), omega.end());
    const double b = *std::max_element(omega.begin(), omega.end());
    std::vector<int> all(static_cast<std::size_t>(nf));
    for (int i = 0; i < nf; ++i) all[static_cast<std::size_t>(i)] = i;
    if (n == 0) {
        for (int i = 0; i < nf; ++i) out.c[static_cast<std::size_t>(i)] = strip_coefficients(s, omega[static_cast<std::size_t>(i)], sigma, o, nullptr);
        out.solves = nf;
        out.exact = true;
    } else {
        n = std::max(n, 4);
        const double wc = cut_on_omega(s, sigma);
        if (!(wc > a && wc < b)) {
            interpolate_piece(s, sigma, omega, all, PieceMap{}, a, b, n, o, out);
        } else {
            std::vector<int> below, above;
            for (int i = 0; i < nf; ++i) (omega[static_cast<std::size_t>(i)] < wc ? below : above).push_back(i);
            const PieceMap lo{true, wc, -1.0}, hi{true, wc, 1.0};
            interpolate_piece(s, sigma, omega, below, lo, 0.0, lo.t(a), n, o, out);
            interpolate_piece(s, sigma, omega, above, hi, 0.0, hi.t(b), n, o, out);
        }
    }
    if (out.exact && out.samples == 0) out.error = 0.0;
    return out;
}

double wrap(double s) { return cascade::wrap_ibpa(s); }

// index n (0..N-1) of the travelling wave sigma_n = 2 pi n / N equal to sigma
int wave_index(double sigma, int n_blades) {
    const double x = sigma * n_blades / (2.0 * kPi);
    const long k = std::lround(x);
    return static_cast<int>(((k % n_blades) + n_blades) % n_blades);
}

}  // namespace

void Excitation::validate(int n_strips) const {
    if (empty())
        throw InvalidArgument(
            "excitation: no incoming wave given (vorticity, pressure_upstream or pressure_downstream, one complex "
            "amplitude per strip)");
    check_wave(vorticity, n_strips, "vorticity");
    check_wave(pressure_upstream, n_strips, "pressure_upstream");
    check_wave(pressure_downstream, n_strips, "pressure_downstream");
}

double engine_order_ibpa(int engine_order, int n_blades, int rotation) {
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    require(engine_order >= 1, "engine_order", ">= 1 (an integer)", engine_order);
    require(rotation == 1 || rotation == -1, "rotation", "+1 or -1", rotation);
    // exact wrap on the integers: EO mod N in (-N/2, N/2]
    long k = engine_order % n_blades;
    if (2 * k > n_blades) k -= n_blades;
    return wrap(rotation * 2.0 * kPi * static_cast<double>(k) / n_blades);
}

int rotation_direction(const flutter::BladeModel& blade) {
    int sign = 0;
    for (std::size_t m = 0; m < blade.strips.size(); ++m) {
        const double st = blade.strips[m].stagger;
        const int sm = st > 0 ? 1 : (st < 0 ? -1 : 0);
        if (sm == 0) continue;
        if (sign != 0 && sm != sign)
            throw InvalidArgument("rotation: the strips' staggers differ in sign (strips[" + std::to_string(m) +
                                  "]); give the direction of rotation explicitly");
        sign = sm;
    }
    return sign == 0 ? 1 : -sign;
}

Solver parse_solver(const std::string& name) {
    if (name == "auto") return Solver::Auto;
    if (name == "dense") return Solver::Dense;
    if (name == "sparse") return Solver::Sparse;
    throw InvalidArgument("solver must be 'auto', 'dense' or 'sparse', got '" + name + "'");
}

std::string solver_name(Solver s) {
    switch (s) {
        case Solver::Dense: return "dense";
        case Solver::Sparse: return "sparse";
        default: return "auto";
    }
}

bool sparse_available() { return detail::sparse_available(); }

void ForcedOptions::validate() const {
    require(coupling_neighbours >= -1, "coupling_neighbours", "-1 (all) or >= 0", coupling_neighbours);
    require(threads >= 1, "threads", ">= 1", threads);
    require(n_points == 0 || (n_points >= 2 && n_points <= 1024), "n_points", "0 (default) or in [2, 1024]",
            n_points);
    (void)cascade::parse_kernel(kernel);
    require(series_tol >= 1e-13 && series_tol <= 1e-6, "series_tol", "in [1e-13, 1e-6]", series_tol);
    require(aero_samples == -1 || aero_samples == 0 || (aero_samples >= 4 && aero_samples <= 256), "aero_samples",
            "-1 (auto), 0 (exact) or in [4, 256]", aero_samples);
    require(std::isfinite(interpolation_tol) && interpolation_tol > 0 && interpolation_tol < 1, "interpolation_tol",
            "in (0, 1)", interpolation_tol);
    if (solver == Solver::Sparse && !sparse_available())
        throw InvalidArgument(
            "solver: 'sparse' needs SuiteSparse (UMFPACK), which this build of turboflutter does not have "
            "(have_suitesparse() is false); use solver = 'dense' or 'auto' (the dense path)");
}

void ForcedProblem::validate() const {
    blade.validate();
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    turboflutter::detail::require_finite(ibpa, "ibpa");
    const double x = ibpa * n_blades / (2.0 * kPi);
    if (std::abs(x - std::round(x)) > 1e-9 * std::max(1.0, std::abs(x)))
        throw InvalidArgument("ibpa must be a multiple of 360/N = " + to_string_prec(360.0 / n_blades) +
                              " deg for a rotor of N = " + std::to_string(n_blades) + " blades, got " +
                              to_string_prec(ibpa * 180.0 / kPi) + " deg");
    excitation.validate(blade.n_strips());
    if (!blades.empty()) {
        if (static_cast<int>(blades.size()) != n_blades)
            throw InvalidArgument("blades must have N = " + std::to_string(n_blades) + " structures (one per blade), got " +
                                  std::to_string(blades.size()));
        for (std::size_t j = 0; j < blades.size(); ++j) {
            try {
                blades[j].validate();
            } catch (const InvalidArgument& e) {
                throw InvalidArgument("blades[" + std::to_string(j) + "]: " + e.what());
            }
            if (blades[j].n_modes() != blade.n_modes())
                throw InvalidArgument("blades[" + std::to_string(j) + "] must have P = " + std::to_string(blade.n_modes()) +
                                      " modes, got " + std::to_string(blades[j].n_modes()));
        }
    }
}

std::vector<flutter::StructuralModel> mistuned_blades(const flutter::StructuralModel& tuned, int n_blades,
                                                      const std::vector<double>& stiffness_eps,
                                                      const std::vector<double>& mass_eps,
                                                      const std::vector<double>& damping_eps) {
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    auto check = [&](const std::vector<double>& e, const char* name) {
        if (e.empty()) return;
        if (static_cast<int>(e.size()) != n_blades)
            throw InvalidArgument(std::string(name) + " must have N = " + std::to_string(n_blades) + " entries, got " +
                                  std::to_string(e.size()));
        for (std::size_t j = 0; j < e.size(); ++j)
            require(std::isfinite(e[j]) && e[j] > -1.0, std::string(name) + "[" + std::to_string(j) + "]",
                    "finite and > -1", e[j]);
    };
    check(stiffness_eps, "stiffness_mistuning");
    check(mass_eps, "mass_mistuning");
    check(damping_eps, "damping_mistuning");
    std::vector<flutter::StructuralModel> out(static_cast<std::size_t>(n_blades), tuned);
    for (std::size_t j = 0; j < out.size(); ++j) {
        if (!stiffness_eps.empty()) out[j].stiffness *= 1.0 + stiffness_eps[j];
        if (!mass_eps.empty()) out[j].mass *= 1.0 + mass_eps[j];
        if (!damping_eps.empty() && out[j].damping.size()) out[j].damping *= 1.0 + damping_eps[j];
    }
    return out;
}

SweepAero sweep_aero(const ForcedProblem& problem, const std::vector<double>& frequency_hz, bool all_ibpas,
                     const ForcedOptions& options) {
    problem.validate();
    options.validate();
    if (frequency_hz.empty()) throw InvalidArgument("frequency_hz must have at least one frequency");
    for (std::size_t i = 0; i < frequency_hz.size(); ++i)
        require(std::isfinite(frequency_hz[i]) && frequency_hz[i] > 0, "frequency_hz[" + std::to_string(i) + "]",
                "finite and > 0 [Hz]", frequency_hz[i]);
    const flutter::BladeModel& bm = problem.blade;
    const int N = problem.n_blades, P = bm.n_modes(), M = bm.n_strips();
    SweepAero out;
    out.frequency_hz = frequency_hz;
    const int i_force = all_ibpas ? wave_index(problem.ibpa, N) : 0;
    if (all_ibpas)
        for (int n = 0; n < N; ++n) out.ibpa.push_back(wrap(2.0 * kPi * n / N));
    else
        out.ibpa.push_back(wrap(problem.ibpa));
    const int ns = static_cast<int>(out.ibpa.size());
    std::vector<double> omega(frequency_hz.size());
    for (std::size_t i = 0; i < omega.size(); ++i) omega[i] = 2.0 * kPi * frequency_hz[i];

    // LINSUB rows 0-1 per (ibpa, strip) over the band
    std::vector<BandCoefficients> band(static_cast<std::size_t>(ns) * M);
    turboflutter::detail::parallel_for(band.size(), options.threads, [&](std::size_t t) {
        const int is = static_cast<int>(t) / M, m = static_cast<int>(t) % M;
        band[t] = band_coefficients(bm.strips[static_cast<std::size_t>(m)], out.ibpa[static_cast<std::size_t>(is)], omega,
                                    options);
    });
    for (const auto& b : band) {
        out.samples = std::max(out.samples, b.samples);
        out.interpolation_error = std::max(out.interpolation_error, b.error);
        out.cascade_solves += b.solves;
    }
    const Excitation& ex = problem.excitation;
    auto amp = [](const std::vector<cdouble>& v, int m) { return v.empty() ? cdouble(0.0) : v[static_cast<std::size_t>(m)]; };
    const std::size_t nf = omega.size();
    out.force.assign(nf, Eigen::VectorXcd::Zero(P));
    out.aero.assign(nf, std::vector<Eigen::MatrixXcd>(static_cast<std::size_t>(ns), Eigen::MatrixXcd::Zero(P, P)));
    for (std::size_t i = 0; i < nf; ++i) {
        for (int is = 0; is < ns; ++is)
            for (int m = 0; m < M; ++m) {
                const flutter::Strip& s = bm.strips[static_cast<std::size_t>(m)];
                const Coeff25& C = band[static_cast<std::size_t>(is) * M + m].c[i];
                const double lambda = omega[i] * s.chord / s.velocity;
                const Eigen::Matrix2cd q = flutter::strip_force_matrix(s, C.leftCols<2>(), lambda);
                const Eigen::MatrixXcd u = s.mode_shape.cast<cdouble>();
                out.aero[i][static_cast<std::size_t>(is)].noalias() += s.span * (u.transpose() * q * u);
                if (is == i_force) {
                    const double rv = s.density * s.velocity, c = s.chord;
                    const cdouble w = amp(ex.vorticity, m), pu = amp(ex.pressure_upstream, m),
                                  pd = amp(ex.pressure_downstream, m);
                    const cdouble f = rv * c * C(0, 2) * w + c * (C(0, 3) * pu + C(0, 4) * pd);
                    const cdouble mo = rv * c * c * C(1, 2) * w + c * c * (C(1, 3) * pu + C(1, 4) * pd);
                    out.force[i].noalias() += s.span * (u.transpose() * Eigen::Vector2cd(f, mo));
                }
            }
    }
    return out;
}

namespace {

Eigen::MatrixXcd dynamic_stiffness(const flutter::StructuralModel& s, double w) {
    Eigen::MatrixXcd z = (s.stiffness - w * w * s.mass).cast<cdouble>();
    if (s.damping.size()) z += kI * w * s.damping.cast<cdouble>();
    return z;
}

void fill_peaks(ForcedResult& r) {
    const int N = r.n_blades, P = r.n_modes;
    r.peak_amplitude = Eigen::MatrixXd::Zero(N, P);
    r.peak_frequency_hz = Eigen::MatrixXd::Zero(N, P);
    r.peak_value = Eigen::MatrixXcd::Zero(N, P);
    for (int j = 0; j < N; ++j)
        for (int p = 0; p < P; ++p)
            for (Eigen::Index i = 0; i < r.modal_amplitude.rows(); ++i) {
                const cdouble q = r.amplitude(static_cast<int>(i), j, p);
                if (std::abs(q) > r.peak_amplitude(j, p) || i == 0) {
                    r.peak_amplitude(j, p) = std::abs(q);
                    r.peak_frequency_hz(j, p) = r.frequency_hz[static_cast<std::size_t>(i)];
                    r.peak_value(j, p) = q;
                }
            }
}

void check_tuned_stability(const ForcedProblem& problem, const ForcedOptions& options, ForcedResult& r) {
    flutter::PkOptions po;
    po.threads = options.threads;
    flutter::LinsubAeroOptions ao;
    ao.n_points = options.n_points;
    ao.kernel = options.kernel;
    ao.series_tol = std::max(options.series_tol, 1e-13);
    flutter::BladeModel tuned = problem.blade;
    const flutter::PkResult pk = flutter::pk(tuned, {problem.ibpa}, po, flutter::linsub_aero(ao));
    const int P = problem.blade.n_modes();
    r.tuned_eigenvalues = Eigen::VectorXcd::Constant(P, cdouble(NAN, NAN));
    r.tuned_damping_ratio = Eigen::VectorXd::Constant(P, NAN);
    for (int k = 0; k < P; ++k) {
        const flutter::PkRoot& root = pk.root(0, k);
        if (!root.converged) {
            r.message += "stability check: p-k root " + std::to_string(k) + " did not converge (" + root.message + "); ";
            continue;
        }
        r.tuned_eigenvalues(k) = root.eigenvalue;
        r.tuned_damping_ratio(k) = root.damping_ratio;
        if (root.eigenvalue.real() > 0.0)
            throw InvalidArgument(
                "ibpa: the tuned rotor is unstable (flutters) at the forcing IBPA " +
                to_string_prec(problem.ibpa * 180.0 / kPi) + " deg (ibpa_deg / engine_order): mode " + std::to_string(k) +
                " has s = " + to_string_prec(root.eigenvalue.real()) + " + " + to_string_prec(root.eigenvalue.imag()) +
                "i 1/s, damping ratio " + to_string_prec(root.damping_ratio) +
                " < 0; the forced response of an unstable system is not defined (check_stability = false solves it anyway)");
    }
}

}  // namespace

ForcedResult response(const ForcedProblem& problem, const SweepAero& aero, const ForcedOptions& options) {
    problem.validate();
    options.validate();
    const int N = problem.n_blades, P = problem.blade.n_modes();
    const bool mistuned = !problem.blades.empty();
    const std::size_t nf = aero.frequency_hz.size();
    if (nf == 0 || aero.force.size() != nf || aero.aero.size() != nf ||
        (mistuned && static_cast<int>(aero.ibpa.size()) != N) || (!mistuned && aero.ibpa.empty()))
        throw InvalidArgument("aero must come from sweep_aero of this problem (all_ibpas for a mistuned rotor)");
    ForcedResult r;
    r.frequency_hz = aero.frequency_hz;
    r.n_blades = N;
    r.n_modes = P;
    r.n_strips = problem.blade.n_strips();
    r.ibpa = wrap(problem.ibpa);
    r.mistuned = mistuned;
    r.aero_samples = aero.samples;
    r.aero_interpolation_error = aero.interpolation_error;
    r.cascade_solves = aero.cascade_solves;
    r.modal_amplitude = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(nf), static_cast<Eigen::Index>(N) * P);
    r.force = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(nf), P);
    for (std::size_t i = 0; i < nf; ++i) r.force.row(static_cast<Eigen::Index>(i)) = aero.force[i].transpose();
    std::vector<cdouble> phase(static_cast<std::size_t>(N));
    for (int j = 0; j < N; ++j) phase[static_cast<std::size_t>(j)] = std::exp(kI * (j * r.ibpa));
    std::vector<double> residual(nf, 0.0), dropped(nf, 0.0);

    if (!mistuned) {
        r.solver_used = "tuned";
        const flutter::StructuralModel& s = problem.blade.structure;
        turboflutter::detail::parallel_for(nf, options.threads, [&](std::size_t i) {
            const double w = 2.0 * kPi * aero.frequency_hz[i];
            const Eigen::MatrixXcd z = dynamic_stiffness(s, w) - aero.aero[i][0];
            const Eigen::VectorXcd q = z.partialPivLu().solve(aero.force[i]);
            const double fn = aero.force[i].norm();
            residual[i] = fn > 0 ? (z * q - aero.force[i]).norm() / fn : 0.0;
            for (int j = 0; j < N; ++j)
                r.modal_amplitude.block(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j) * P, 1, P) =
                    (q * phase[static_cast<std::size_t>(j)]).transpose();
        });
    } else {
        const int k = options.coupling_neighbours;
        const bool truncated = k >= 0 && 2 * k + 1 < N;
        Solver solver = options.solver;
        if (solver == Solver::Auto) solver = truncated && sparse_available() ? Solver::Sparse : Solver::Dense;
        r.solver_used = solver_name(solver);
        r.coupling_neighbours = truncated ? k : -1;
        auto kept = [&](int K) { return !truncated || std::min(K, N - K) <= k; };
        // per frequency: the N influence blocks L_K (stacked), the structures' dynamic stiffness
        auto assemble = [&](std::size_t i, Eigen::MatrixXcd& blocks, std::vector<Eigen::MatrixXcd>& zb,
                            Eigen::VectorXcd& f) {
            Eigen::MatrixXcd stacked(static_cast<Eigen::Index>(N) * P, P);
            for (int n = 0; n < N; ++n) stacked.middleRows(static_cast<Eigen::Index>(n) * P, P) = aero.aero[i][static_cast<std::size_t>(n)];
            blocks = rotor::influence_blocks(stacked);
            const double w = 2.0 * kPi * aero.frequency_hz[i];
            zb.resize(static_cast<std::size_t>(N));
            for (int j = 0; j < N; ++j) zb[static_cast<std::size_t>(j)] = dynamic_stiffness(problem.blades[static_cast<std::size_t>(j)], w);
            f.resize(static_cast<Eigen::Index>(N) * P);
            for (int j = 0; j < N; ++j) f.segment(static_cast<Eigen::Index>(j) * P, P) = aero.force[i] * phase[static_cast<std::size_t>(j)];
            double all = 0.0, drop = 0.0;
            for (int K = 0; K < N; ++K) {
                const double b2 = blocks.middleRows(static_cast<Eigen::Index>(K) * P, P).squaredNorm();
                all += b2;
                if (!kept(K)) drop += b2;
            }
            dropped[i] = all > 0 ? std::sqrt(drop / all) : 0.0;
        };
        const Eigen::Index n = static_cast<Eigen::Index>(N) * P;
        if (solver == Solver::Dense) {
            turboflutter::detail::parallel_for(nf, options.threads, [&](std::size_t i) {
                Eigen::MatrixXcd blocks;
                std::vector<Eigen::MatrixXcd> zb;
                Eigen::VectorXcd f;
                assemble(i, blocks, zb, f);
                Eigen::MatrixXcd z = Eigen::MatrixXcd::Zero(n, n);
                for (int j = 0; j < N; ++j) {
                    z.block(static_cast<Eigen::Index>(j) * P, static_cast<Eigen::Index>(j) * P, P, P) = zb[static_cast<std::size_t>(j)];
                    for (int l = 0; l < N; ++l) {
                        const int K = ((j - l) % N + N) % N;
                        if (kept(K))
                            z.block(static_cast<Eigen::Index>(j) * P, static_cast<Eigen::Index>(l) * P, P, P) -=
                                blocks.middleRows(static_cast<Eigen::Index>(K) * P, P);
                    }
                }
                const Eigen::VectorXcd q = z.partialPivLu().solve(f);
                const double fn = f.norm();
                residual[i] = fn > 0 ? (z * q - f).norm() / fn : 0.0;
                r.modal_amplitude.row(static_cast<Eigen::Index>(i)) = q.transpose();
            });
        } else {
            // contiguous chunks of frequencies, one factorisation object (pattern analysed once) each
            const int nt = std::max(1, std::min<int>(options.threads, static_cast<int>(nf)));
            std::vector<int> bands;
            for (int K = 0; K < N; ++K)
                if (kept(K)) bands.push_back(K);
            turboflutter::detail::parallel_for(static_cast<std::size_t>(nt), nt, [&](std::size_t t) {
                const std::size_t i0 = nf * t / nt, i1 = nf * (t + 1) / nt;
                detail::SparseLu lu;
                for (std::size_t i = i0; i < i1; ++i) {
                    Eigen::MatrixXcd blocks;
                    std::vector<Eigen::MatrixXcd> zb;
                    Eigen::VectorXcd f;
                    assemble(i, blocks, zb, f);
                    std::vector<Eigen::Triplet<cdouble>> trip;
                    trip.reserve(static_cast<std::size_t>(N) * bands.size() * P * P);
                    for (int j = 0; j < N; ++j)
                        for (int K : bands) {
                            const int l = ((j - K) % N + N) % N;
                            for (int a = 0; a < P; ++a)
                                for (int b = 0; b < P; ++b) {
                                    cdouble v = -blocks(static_cast<Eigen::Index>(K) * P + a, b);
                                    if (K == 0) v += zb[static_cast<std::size_t>(j)](a, b);
                                    trip.emplace_back(j * P + a, l * P + b, v);
                                }
                        }
                    detail::SparseMatrix z(n, n);
                    z.setFromTriplets(trip.begin(), trip.end());
                    Eigen::VectorXcd q;
                    try {
                        q = lu.solve(z, f);
                    } catch (const std::runtime_error&) {  // singular: reported by frequency below
                        q = Eigen::VectorXcd::Constant(n, cdouble(std::numeric_limits<double>::quiet_NaN()));
                    }
                    const double fn = f.norm();
                    residual[i] = fn > 0 ? (z * q - f).norm() / fn : 0.0;
                    r.modal_amplitude.row(static_cast<Eigen::Index>(i)) = q.transpose();
                }
            });
        }
    }
    for (std::size_t i = 0; i < nf; ++i) {
        r.residual = std::max(r.residual, residual[i]);
        r.coupling_dropped = std::max(r.coupling_dropped, dropped[i]);
    }
    for (std::size_t i = 0; i < nf; ++i) {
        if (r.modal_amplitude.row(static_cast<Eigen::Index>(i)).allFinite()) continue;
        std::ostringstream at;
        at.precision(10);
        at << "frequency_hz[" << i << "] = " << aero.frequency_hz[i] << " Hz";
        const double fn = aero.force[i].allFinite() ? aero.force[i].norm() : std::numeric_limits<double>::infinity();
        if (!(fn <= 1e250))
            throw InvalidArgument("excitation: the amplitudes (vorticity, pressure_upstream, pressure_downstream) are "
                                  "too large for double precision at " + at.str() +
                                  " (the response overflows); the response is linear in them, scale them down");
        throw InvalidArgument(at.str() + ": the system is singular there (an undamped resonance; the response is "
                              "unbounded); add damping or leave that frequency out");
    }
    fill_peaks(r);
    return r;
}

ForcedResult response(const ForcedProblem& problem, const std::vector<double>& frequency_hz,
                      const ForcedOptions& options) {
    problem.validate();
    options.validate();
    ForcedResult stab;
    if (options.check_stability) check_tuned_stability(problem, options, stab);
    const SweepAero aero = sweep_aero(problem, frequency_hz, !problem.blades.empty(), options);
    ForcedResult r = response(problem, aero, options);
    r.tuned_eigenvalues = stab.tuned_eigenvalues;
    r.tuned_damping_ratio = stab.tuned_damping_ratio;
    r.message = stab.message + r.message;
    return r;
}

namespace {
void check_pair(const ForcedResult& a, const ForcedResult& t) {
    if (a.n_modes != t.n_modes || a.modal_amplitude.size() == 0 || t.modal_amplitude.size() == 0)
        throw InvalidArgument("amplification_factor: mistuned and tuned must be responses of the same blade (P modes), got P = " +
                              std::to_string(a.n_modes) + " and " + std::to_string(t.n_modes));
}
}  // namespace

double amplification_factor(const ForcedResult& mistuned, const ForcedResult& tuned) {
    check_pair(mistuned, tuned);
    const double t = tuned.peak_amplitude.maxCoeff();
    if (!(t > 0)) throw InvalidArgument("tuned: the tuned response is zero (no excitation reaches the modes)");
    return mistuned.peak_amplitude.maxCoeff() / t;
}

Eigen::VectorXd amplification_factor_per_mode(const ForcedResult& mistuned, const ForcedResult& tuned) {
    check_pair(mistuned, tuned);
    Eigen::VectorXd af(mistuned.n_modes);
    for (int p = 0; p < mistuned.n_modes; ++p) {
        const double t = tuned.peak_amplitude.col(p).maxCoeff();
        af(p) = t > 0 ? mistuned.peak_amplitude.col(p).maxCoeff() / t : NAN;
    }
    return af;
}

double whitehead_bound(int n_blades) {
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    return 0.5 * (1.0 + std::sqrt(static_cast<double>(n_blades)));
}

}  // namespace turboflutter::forced
