#include "turboflutter/cascade/linsub.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <atomic>
#include <exception>
#include <memory>
#include <thread>

#include "cascade/axis.hpp"
#include "cascade/collocation.hpp"
#include "cascade/dispatch.hpp"
#include "cascade/smith_kernel.hpp"
#include "cascade/solve_cost.hpp"
#include "cascade/special.hpp"
#include "cascade/whitehead_kernel.hpp"
#include "core/parallel.hpp"
#include "turboflutter/core/error.hpp"
#include "turboflutter/core/interrupt.hpp"
#include "core/constants.hpp"

namespace turboflutter::cascade {

namespace {
using ::turboflutter::detail::kPi;
constexpr cdouble kI(0.0, 1.0);
using turboflutter::detail::require;
using turboflutter::detail::require_finite;
using turboflutter::detail::to_string_prec;

// largest collocation point count the default (n_points = 0) selects
constexpr int kMaxDefaultPoints = 1024;

using turboflutter::detail::parallel_for;
using detail::v4d;

Kernel resolved_kernel(const CascadeParams& p) {
    return p.kernel == Kernel::Auto ? (p.mach == 0.0 ? Kernel::Whitehead : Kernel::Smith) : p.kernel;
}

}  // namespace

Kernel parse_kernel(const std::string& name) {
    if (name == "auto") return Kernel::Auto;
    if (name == "smith") return Kernel::Smith;
    if (name == "whitehead") return Kernel::Whitehead;
    throw InvalidArgument("kernel must be one of 'auto', 'smith', 'whitehead', got '" + name + "'");
}

std::string kernel_name(Kernel k) {
    switch (k) {
        case Kernel::Auto: return "auto";
        case Kernel::Smith: return "smith";
        case Kernel::Whitehead: return "whitehead";
    }
    return "auto";
}

namespace {
// 9 + 1.25 lambda / (1 - M^2) rounded up, at least 8, unclamped (default_n_points)
double acoustic_points(double reduced_frequency, double mach) {
    return std::max(8.0, std::ceil(9.0 + 1.25 * reduced_frequency / (1.0 - mach * mach)));
}
}  // namespace

int default_n_points(double reduced_frequency, double mach) {
    // The solution varies along the chord on the scale of the acoustic wavenumbers, about
    // lambda / (1 - M^2), and the collocation error falls super-geometrically once n_points
    // resolves it.  Calibrated on open cascades (s/c 3 and 10, stagger 0-60 deg, M 0-0.95,
    // lambda 0.5-5): n = 9 + 1.25 lambda / (1 - M^2) gives <= 1e-11 relative error, one to
    // three points above the smallest n that does.
    require_finite(reduced_frequency, "reduced_frequency");
    require(reduced_frequency >= 0.0, "reduced_frequency", ">= 0", reduced_frequency);
    require_finite(mach, "mach");
    require(mach >= 0.0 && mach < 1.0, "mach", "in [0, 1)", mach);
    return static_cast<int>(std::min(static_cast<double>(kMaxDefaultPoints), acoustic_points(reduced_frequency, mach)));
}

namespace detail {
// distance d of the nearest neighbouring-blade singularity z = s sin(th) +- i B s cos(th) from
// the chord [0, 1]
double neighbour_distance(const CascadeParams& p) {
    const double B = std::sqrt(1.0 - p.mach * p.mach);
    const double re = std::abs(p.gap_chord * std::sin(p.stagger));
    const double im = B * p.gap_chord * std::abs(std::cos(p.stagger));
    return re <= 1.0 ? im : std::hypot(re - 1.0, im);
}
// the calibrated range of the default collocation (default_n_points*): outside it solve()
// verifies the default by a second solve with 1.25 times the points
bool default_calibrated(const CascadeParams& p) {
    return p.mach <= 0.95 && neighbour_distance(p) >= 0.034 && p.reduced_frequency <= 25.0 &&
           p.reduced_frequency * p.mach <= 15.0;
}
}  // namespace detail
using detail::default_calibrated;
using detail::neighbour_distance;

int default_n_points_for(const CascadeParams& p) {
    const int base = default_n_points(p.reduced_frequency, p.mach);  // (validates lambda, M)
    const double need_k = acoustic_points(p.reduced_frequency, p.mach);  // (base unclamped)
    if (!(need_k <= kMaxDefaultPoints))
        throw InvalidArgument("n_points: the default collocation would need " + to_string_prec(need_k) + " > " +
                              std::to_string(kMaxDefaultPoints) +
                              " points to resolve the chordwise acoustic wavenumber scale reduced_frequency / "
                              "(1 - mach^2) = " +
                              to_string_prec(p.reduced_frequency / (1.0 - p.mach * p.mach)) +
                              ": give n_points explicitly and check the convergence");
    // the error falls like exp(-4.3 d n); n = 2.5 + 6.5 / d gives <= 1e-11 (calibrated on 30
    // geometries with d from 0.034 to 0.68, M 0.3-0.9)
    const double d = neighbour_distance(p);
    const double need = std::ceil(2.5 + 6.5 / d);
    if (!(need <= kMaxDefaultPoints))
        throw InvalidArgument(
            "n_points: the default collocation of this cascade would need " +
            (std::isfinite(need) && need < 1e15 ? to_string_prec(need) : std::string("more than 1e15")) + " > " +
            std::to_string(kMaxDefaultPoints) +
            " points (the neighbouring blades' vortex images, at z = s sin(stagger) +- i sqrt(1 - M^2) s cos(stagger), "
            "are " + to_string_prec(d) + " chords from the chord line; gap_chord, stagger and mach give it): "
            "give n_points explicitly and check the convergence");
    return static_cast<int>(std::max(static_cast<double>(base), need));
}

double wrap_ibpa(double sigma) {
    double w = std::remainder(sigma, 2.0 * kPi);  // [-pi, pi]
    if (w <= -kPi) w += 2.0 * kPi;
    return w;
}

std::pair<double, double> resonance_ibpa(double gap_chord, double stagger, double mach,
                                         double reduced_frequency) {
    // (the ranges of CascadeParams::validate, so that the result is finite)
    require(std::isfinite(gap_chord) && gap_chord >= 1e-3 && gap_chord <= 1e4, "gap_chord", "in [1e-3, 1e4]",
            gap_chord);
    turboflutter::detail::require_angle(std::isfinite(stagger) && std::abs(stagger) < 0.5 * kPi, "stagger",
                                        "finite and in (-90, 90) deg", stagger);
    require(std::isfinite(mach) && mach >= 0.0 && mach < 1.0, "mach", "in [0, 1)", mach);
    require(std::isfinite(reduced_frequency) && reduced_frequency >= 0.0 && reduced_frequency <= 100.0,
            "reduced_frequency", "in [0, 100]", reduced_frequency);
    const double me = mach * std::sin(stagger);
    const double mx = mach * std::cos(stagger);
    const double f = mach * reduced_frequency * gap_chord / (1.0 - mach * mach);
    const double root = std::sqrt(1.0 - mx * mx);
    return {(me - root) * f, (me + root) * f};
}

void CascadeParams::validate() const {
    require_finite(gap_chord, "gap_chord");
    require(gap_chord > 0.0, "gap_chord", "> 0", gap_chord);
    require(gap_chord >= 1e-3, "gap_chord", ">= 1e-3 (blades closer than a thousandth of a chord)", gap_chord);
    require(gap_chord <= 1e4, "gap_chord", "<= 1e4", gap_chord);
    turboflutter::detail::require_angle(std::isfinite(stagger) && std::abs(stagger) < 0.5 * kPi, "stagger",
                                        "finite and in (-90, 90) deg", stagger);
    require_finite(mach, "mach");
    require(mach >= 0.0 && mach < 1.0, "mach", "in [0, 1)", mach);
    require(mach == 0.0 || mach >= 2.2250738585072014e-308, "mach",
            "0 or normal (>= 2.2e-308; a subnormal Mach number: give 0 for incompressible flow)", mach);
    require_finite(reduced_frequency, "reduced_frequency");
    require(reduced_frequency >= 0.0, "reduced_frequency", ">= 0", reduced_frequency);
    require(reduced_frequency <= 100.0, "reduced_frequency", "<= 100", reduced_frequency);
    turboflutter::detail::require_angle(std::isfinite(ibpa), "ibpa", "finite", ibpa);
    turboflutter::detail::require_axis(pitch_axis, "pitch_axis");
    if (n_points != 0) require(n_points >= 2 && n_points <= 1024, "n_points", "in [2, 1024] (or 0 for the default)", n_points);
    require(series_tol >= kDefaultSeriesTol && series_tol <= kMaxSeriesTol, "series_tol",
            "in [1e-13, 1e-6]", series_tol);
    const double sw = wrap_ibpa(ibpa);
    if (reduced_frequency == 0.0 && sw == 0.0)
        throw InvalidArgument(
            "reduced_frequency and ibpa: lambda = 0 with sigma = 0 is the actuator-disc limit, "
            "outside the flat-plate cascade theory; use reduced_frequency > 0 or ibpa != 0");
    if (kernel == Kernel::Whitehead && mach != 0.0)
        throw InvalidArgument("kernel: 'whitehead' is the incompressible kernel and needs mach = 0, got mach = " +
                              turboflutter::detail::to_string_prec(mach));
    if (kernel == Kernel::Smith && mach == 0.0 && sw == 0.0)
        throw InvalidArgument(
            "kernel: Smith's series is singular at mach = 0 with ibpa = 0; use kernel 'auto' or 'whitehead'");
    // exact resonance of the r = 0 harmonic (other harmonics are checked by the kernel)
    if (mach > 0.0 && reduced_frequency > 0.0) {
        const double beta = sw / gap_chord;
        const double N = reduced_frequency * reduced_frequency + 2.0 * reduced_frequency * beta * std::sin(stagger) + beta * beta;
        const double E = beta * beta - mach * mach * N;
        if (std::abs(E) <= 1e-14 * (beta * beta + mach * mach * std::abs(N))) {
            const auto res = resonance_ibpa(gap_chord, stagger, mach, reduced_frequency);
            throw InvalidArgument("ibpa: exactly at an acoustic resonance (resonance IBPAs " +
                                  turboflutter::detail::to_string_prec(res.first * 180.0 / kPi) + " and " +
                                  turboflutter::detail::to_string_prec(res.second * 180.0 / kPi) +
                                  " deg); the coefficients are finite on either side");
        }
    }
    if (!allow_slow) detail::require_bounded_cost(*this);
}

namespace {

// Gaussian elimination with partial pivoting on the augmented system [A | 0 | U] (n rows, w
// columns): A in columns 0..n-1, zero padding up to c0 = n rounded up to a multiple of 4, U from
// c0 on (whole four-column blocks of each row), padded with zero columns to w (a multiple of 4).
// Row-major split real/imaginary arrays; on return columns c0.. hold the solution of A G = U.
// Returns false for a singular matrix.  The row operations run over whole four-column blocks.
// (vectors by reference: a by-value v4d changes the ABI between the generic and the AVX builds)
TF_KERNEL_INLINE void load4(v4d& v, const double* p) { std::memcpy(&v, p, sizeof v); }
TF_KERNEL_INLINE void store4(double* p, const v4d& v) { std::memcpy(p, &v, sizeof v); }
// row (rr, ri) -= l (pr, pim) on the block at column j (complex multiplier l = lr + i li)
TF_KERNEL_INLINE void row_update4(double* __restrict rr, double* __restrict ri, double lr, double li, const v4d& pr,
                                  const v4d& pim, int j) {
    v4d a_re, a_im;
    load4(a_re, rr + j);
    load4(a_im, ri + j);
    store4(rr + j, a_re - (lr * pr - li * pim));
    store4(ri + j, a_im - (lr * pim + li * pr));
}

TF_KERNEL_INLINE bool lu_solve_split_body(int n, int c0, int w, double* __restrict ar, double* __restrict ai) {
    for (int k = 0; k < n; ++k) {
        if ((k & 31) == 31) check_interrupt();  // (Ctrl-C: core/interrupt.hpp; n^3 work)
        int p = k;
        double best = ar[k * w + k] * ar[k * w + k] + ai[k * w + k] * ai[k * w + k];
        for (int i = k + 1; i < n; ++i) {
            const double v = ar[i * w + k] * ar[i * w + k] + ai[i * w + k] * ai[i * w + k];
            if (v > best) {
                best = v;
                p = i;
            }
        }
        if (!(best > 0.0)) return false;
        if (p != k)
            for (int j = k; j < w; ++j) {
                std::swap(ar[k * w + j], ar[p * w + j]);
                std::swap(ai[k * w + j], ai[p * w + j]);
            }
        const double dr = ar[k * w + k] / best, di = -ai[k * w + k] / best;  // 1 / A(k, k)
        const double* __restrict rkr = ar + k * w;
        const double* __restrict rki = ai + k * w;
        // columns j <= k of the rows below are never read again (the multipliers are not kept), so
        // the update starts at the multiple of 4 below k + 1: whole blocks (w is a multiple of 4)
        const int j0 = (k + 1) & ~3;
        int i = k + 1;
        for (; i + 1 < n; i += 2) {  // two rows per pass: the pivot row is loaded once for both
            double* __restrict r0r = ar + i * w;
            double* __restrict r0i = ai + i * w;
            double* __restrict r1r = r0r + w;
            double* __restrict r1i = r0i + w;
            const double l0r = r0r[k] * dr - r0i[k] * di, l0i = r0r[k] * di + r0i[k] * dr;  // multipliers
            const double l1r = r1r[k] * dr - r1i[k] * di, l1i = r1r[k] * di + r1i[k] * dr;
            for (int j = j0; j < w; j += 4) {
                v4d pr, pim;
                load4(pr, rkr + j);
                load4(pim, rki + j);
                row_update4(r0r, r0i, l0r, l0i, pr, pim, j);
                row_update4(r1r, r1i, l1r, l1i, pr, pim, j);
            }
        }
        for (; i < n; ++i) {
            double* __restrict rir = ar + i * w;
            double* __restrict rii = ai + i * w;
            const double lr = rir[k] * dr - rii[k] * di, li = rir[k] * di + rii[k] * dr;  // multiplier
            for (int j = j0; j < w; j += 4) {
                v4d pr, pim;
                load4(pr, rkr + j);
                load4(pim, rki + j);
                row_update4(rir, rii, lr, li, pr, pim, j);
            }
        }
    }
    // back substitution over the right-hand-side blocks
    for (int k = n; k-- > 0;) {
        const double pr = ar[k * w + k], pi = ai[k * w + k], q = pr * pr + pi * pi;
        const double ir = pr / q, ii = -pi / q;  // 1 / U(k, k)
        for (int c = c0; c < w; c += 4) {
            v4d br, bi;
            load4(br, ar + k * w + c);
            load4(bi, ai + k * w + c);
            store4(ar + k * w + c, br * ir - bi * ii);
            store4(ai + k * w + c, br * ii + bi * ir);
        }
        for (int i = 0; i < k; ++i) {
            const double mr = ar[i * w + k], mi = ai[i * w + k];
            for (int c = c0; c < w; c += 4) {
                v4d xr, xi;
                load4(xr, ar + k * w + c);
                load4(xi, ai + k * w + c);
                row_update4(ar + i * w, ai + i * w, mr, mi, xr, xi, c);
            }
        }
    }
    return true;
}
TF_KERNEL_INLINE void lu_solve_split_call_body(int n, int c0, int w, double* ar, double* ai, bool* ok) {
    *ok = lu_solve_split_body(n, c0, w, ar, ai);
}
TF_DISPATCH(lu_solve_split_call, (int n, int c0, int w, double* ar, double* ai, bool* ok), (n, c0, w, ar, ai, ok))

// Solves A G = U (A n x n, U n x nc) for the small dense collocation systems, with A given as
// K + D .* L (the kernel matrices and the log correction of the collocation).
Eigen::MatrixXcd lu_solve(const Eigen::MatrixXcd& K, const Eigen::MatrixXcd& D, const Eigen::MatrixXd& L,
                          const Eigen::MatrixXcd& U) {
    const int n = static_cast<int>(K.rows()), nc = static_cast<int>(U.cols());
    const int c0 = (n + 3) / 4 * 4, w = c0 + (nc + 3) / 4 * 4;
    thread_local std::vector<double> buf;  // per-thread scratch
    buf.resize(2 * static_cast<std::size_t>(n) * w);
    double* ar = buf.data();
    double* ai = ar + static_cast<std::size_t>(n) * w;
    for (int i = 0; i < n; ++i) {
        double* rr = ar + static_cast<std::size_t>(i) * w;
        double* ri = ai + static_cast<std::size_t>(i) * w;
        for (int j = n; j < c0; ++j) rr[j] = ri[j] = 0.0;
        for (int c = c0 + nc; c < w; ++c) rr[c] = ri[c] = 0.0;
        for (int c = 0; c < nc; ++c) {
            rr[c0 + c] = U(i, c).real();
            ri[c0 + c] = U(i, c).imag();
        }
    }
    const cdouble* kd = K.data();  // column-major
    const cdouble* dd = D.data();
    const double* ld = L.data();
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::size_t e = static_cast<std::size_t>(j) * n + i;
            const cdouble a = kd[e] + dd[e] * ld[e];
            ar[static_cast<std::size_t>(i) * w + j] = a.real();
            ai[static_cast<std::size_t>(i) * w + j] = a.imag();
        }
    bool ok = false;
    lu_solve_split_call(n, c0, w, ar, ai, &ok);
    if (!ok) throw std::runtime_error("linsub: singular collocation matrix (internal error); please report the inputs");
    Eigen::MatrixXcd G(n, nc);
    for (int c = 0; c < nc; ++c)
        for (int i = 0; i < n; ++i) G(i, c) = cdouble(ar[i * w + c0 + c], ai[i * w + c0 + c]);
    return G;
}

struct KernelMatrices {
    Eigen::MatrixXcd K, D;
    long terms = 0;
    Kernel used = Kernel::Smith;
};

KernelMatrices kernel_matrices(const CascadeParams& p, double sigma, const detail::Collocation& col,
                               const detail::SweepTable* table) {
    KernelMatrices km;
    const Kernel k = resolved_kernel(p);
    km.used = k;
    const int n = col.n_points;
    if (k == Kernel::Smith) {
        // a sweep table's solves sum at the default target (the table's node set is the default's)
        detail::SmithKernel sk(p.gap_chord, p.stagger, p.mach, p.reduced_frequency, sigma, table,
                               table != nullptr ? kDefaultSeriesTol : p.series_tol);
        detail::KernelStats st;
        if (!sk.fill_interpolated(col.xp, col.x, km.K, km.D, st)) sk.fill_direct(col.xp, col.x, km.K, km.D, st);
        km.terms = st.terms;
    } else {
        detail::WhiteheadInputs in{p.gap_chord, p.stagger, p.reduced_frequency, sigma};
        std::vector<double> z(static_cast<std::size_t>(n) * n);
        for (int l = 0; l < n; ++l)
            for (int m = 0; m < n; ++m) z[static_cast<std::size_t>(l) * n + m] = col.xp[m] - col.x[l];
        std::vector<cdouble> out(z.size());
        detail::whitehead_kernel(z.data(), static_cast<int>(z.size()), in, out.data());
        km.K.resize(n, n);
        km.D.resize(n, n);
        for (int l = 0; l < n; ++l)
            for (int m = 0; m < n; ++m) {
                const std::size_t i = static_cast<std::size_t>(l) * n + m;
                km.K(m, l) = out[i];
                km.D(m, l) = detail::whitehead_log_coefficient(z[i], in);
            }
        km.terms = 0;
    }
    return km;
}

// `validated`: the caller has validated params (the sweeps check every point before any work)
CascadeResult solve(const CascadeParams& params, const detail::SweepTable* table, bool validated = false);

// The sweep table of a geometry and reduced frequency (Smith kernel only), or null.
std::unique_ptr<detail::SweepTable> make_sweep_table(const CascadeParams& p) {
    if (resolved_kernel(p) != Kernel::Smith) return nullptr;
    const int n = p.n_points == 0 ? default_n_points_for(p) : p.n_points;
    const auto colp = detail::collocation(n);
    return std::make_unique<detail::SweepTable>(
        detail::SmithKernel::build_sweep_table(p.gap_chord, p.stagger, p.mach, p.reduced_frequency, colp->xp, colp->x));
}

}  // namespace

CascadeResult linsub(const CascadeParams& params) { return solve(params, nullptr); }

namespace {
CascadeResult solve_at(const CascadeParams& params, const detail::SweepTable* table);

CascadeResult solve(const CascadeParams& params, const detail::SweepTable* table, bool validated) {
    if (!validated) params.validate();
    if (params.n_points != 0 || default_calibrated(params)) return solve_at(params, table);
    // outside the calibrated range of the default: verify it by a second solve with 1.25 times
    // the points (returning the finer one), or with 0.8 times when that would exceed the largest
    // default, and refuse when the two differ by more than 1e-8
    CascadeResult first = solve_at(params, table);
    const int n1 = first.n_points;
    const bool finer = std::ceil(1.25 * n1) <= kMaxDefaultPoints;
    CascadeParams q = params;
    q.n_points = finer ? static_cast<int>(std::ceil(1.25 * n1)) : static_cast<int>(std::ceil(0.8 * n1));
    CascadeResult second = solve_at(q, nullptr);
    const CascadeResult& fine = finer ? second : first;
    const CascadeResult& coarse = finer ? first : second;
    const double scale = fine.coefficients.cwiseAbs().maxCoeff();
    const double change = (fine.coefficients - coarse.coefficients).cwiseAbs().maxCoeff() / std::max(scale, 1e-300);
    if (!(change <= 1e-8))
        throw InvalidArgument(
            "n_points: the default collocation (" + std::to_string(n1) + " points) is outside its calibrated range "
            "(mach <= 0.95, reduced_frequency <= 25 with reduced_frequency * mach <= 15, neighbouring blades >= 0.034 "
            "chords from the chord line) and does not verify: the coefficients change by " + to_string_prec(change) +
            " (relative) between " + std::to_string(coarse.n_points) + " and " + std::to_string(fine.n_points) +
            " points; give n_points explicitly and check the convergence");
    return finer ? second : first;
}

CascadeResult solve_at(const CascadeParams& params, const detail::SweepTable* table) {
    CascadeParams p = params;
    const double sigma = wrap_ibpa(p.ibpa);
    const int n = p.n_points == 0 ? default_n_points_for(p) : p.n_points;
    const auto colp = detail::collocation(n);
    const detail::Collocation& col = *colp;
    const double lam = p.reduced_frequency;
    const double th = p.stagger, s = p.gap_chord, M = p.mach;

    KernelMatrices km = kernel_matrices(p, sigma, col, table);

    CascadeResult res;
    res.n_points = n;
    res.kernel_used = km.used;
    res.series_terms = km.terms;
    const auto r = resonance_ibpa(s, th, M, lam);
    res.resonance_ibpa_lower = r.first;
    res.resonance_ibpa_upper = r.second;

    // r = 0 acoustic waves
    const double beta0 = sigma / s;
    const double N0 = lam * lam + 2.0 * lam * beta0 * std::sin(th) + beta0 * beta0;
    const double E0 = beta0 * beta0 - M * M * N0;
    res.waves_propagate = M > 0.0 && E0 < 0.0;
    cdouble alpha[2], cfac[2], kx[2], omega[2];
    if (res.waves_propagate) {
        const double W = lam + beta0 * std::sin(th);
        const cdouble q = cdouble(W > 0.0 ? -std::sqrt(-E0) : std::sqrt(-E0), 0.0);
        const double mx2 = M * M * std::cos(th) * std::cos(th);
        for (int j = 0; j < 2; ++j) {
            const double sw = j == 0 ? -1.0 : 1.0;  // 0: upstream wave, 1: downstream wave
            alpha[j] = (M * M * std::cos(th) * W + sw * q) / (1.0 - mx2);
            cfac[j] = (sw * (beta0 + lam * std::sin(th)) - beta0 * lam * std::cos(th) / q) / (2.0 * N0);
            kx[j] = alpha[j] * std::cos(th) + beta0 * std::sin(th);
            omega[j] = lam + kx[j];
        }
    }
    const int ncol = res.waves_propagate ? 5 : 3;
    // the exponentials of the right-hand sides and of the row weights in one vectorised call:
    // exp(-i lam x'), exp(i lam x), and for propagating waves exp(i kx_j x'), exp(-i kx_j x)
    const int nexp = res.waves_propagate ? 6 : 2;
    std::vector<double> ere(static_cast<std::size_t>(nexp) * n), eim(ere.size()), vre(ere.size()), vim(ere.size());
    for (int m = 0; m < n; ++m) {
        const double xm = col.xp[m], xl = col.x[m];
        const cdouble e[6] = {-kI * lam * xm, kI * lam * xl,
                              res.waves_propagate ? kI * kx[0] * xm : 0.0, res.waves_propagate ? kI * kx[1] * xm : 0.0,
                              res.waves_propagate ? -kI * kx[0] * xl : 0.0, res.waves_propagate ? -kI * kx[1] * xl : 0.0};
        for (int q = 0; q < nexp; ++q) {
            ere[static_cast<std::size_t>(q) * n + m] = e[q].real();
            eim[static_cast<std::size_t>(q) * n + m] = e[q].imag();
        }
    }
    detail::cexp_many(ere.data(), eim.data(), ere.size(), vre.data(), vim.data());
    auto ex = [&](int q, int m) { return cdouble(vre[static_cast<std::size_t>(q) * n + m], vim[static_cast<std::size_t>(q) * n + m]); };
    Eigen::MatrixXcd U = Eigen::MatrixXcd::Zero(n, ncol);
    for (int m = 0; m < n; ++m) {
        const double xm = col.xp[m];
        U(m, 0) = 1.0;
        U(m, 1) = 1.0 + kI * lam * xm;
        U(m, 2) = -ex(0, m);
        if (res.waves_propagate)
            for (int j = 0; j < 2; ++j)
                U(m, 3 + j) = (beta0 * std::cos(th) - alpha[j] * std::sin(th)) / omega[j] * ex(2 + j, m);
    }
    const Eigen::MatrixXcd G = lu_solve(km.K, km.D, col.log_correction, U);  // A = K + D .* log_correction
    Coeff5 C = Coeff5::Zero();
    // row weights of the vortex strengths (independent of the column)
    Eigen::VectorXcd w_shed(n), w_up(n), w_down(n);
    for (int l = 0; l < n; ++l) {
        w_shed[l] = -kI * lam * ex(1, l);
        if (res.waves_propagate) {
            w_up[l] = ex(4, l);
            w_down[l] = ex(5, l);
        }
    }
    for (int c = 0; c < ncol; ++c) {
        cdouble lift = 0.0, mom = 0.0, shed = 0.0, up = 0.0, down = 0.0;
        for (int l = 0; l < n; ++l) {
            const cdouble g = G(l, c);
            const double xl = col.x[l];
            lift -= g;
            mom -= xl * g;
            shed += w_shed[l] * g;
            if (res.waves_propagate) {
                up += w_up[l] * g;
                down += w_down[l] * g;
            }
        }
        C(0, c) = lift;
        C(1, c) = mom;
        C(2, c) = shed;
        if (res.waves_propagate) {
            C(3, c) = -omega[0] * cfac[0] / s * up;
            C(4, c) = -omega[1] * cfac[1] / s * down;
        }
    }
    // pitch and moment about pitch_axis: alpha about x_p means h_LE = -x_p alpha
    const double xa = p.pitch_axis;
    if (xa != 0.0) {
        C.col(1) -= kI * lam * xa * C.col(0);
        C.row(1) -= xa * C.row(0);
    }
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            if (!std::isfinite(C(i, j).real()) || !std::isfinite(C(i, j).imag()))
                throw std::runtime_error("linsub: non-finite coefficient (internal error); please report the inputs");
    res.coefficients = C;
    return res;
}
}  // namespace

Eigen::Matrix2cd aero_matrix(const CascadeParams& params) {
    params.validate();  // (the pitch axis is not used by the solve below)
    CascadeParams p = params;
    p.pitch_axis = 0.0;
    const CascadeResult r = linsub(p);
    const double x = params.pitch_axis;
    Eigen::Matrix2cd T1, D, T2;
    T1 << 1.0, 0.0, x, -1.0;
    D << kI * p.reduced_frequency, 0.0, 0.0, 1.0;
    T2 << 1.0, x, 0.0, -1.0;
    return 2.0 * T1 * r.coefficients.topLeftCorner<2, 2>() * D * T2;
}

std::vector<CascadeResult> linsub_ibpa_sweep(const CascadeParams& base, const std::vector<double>& ibpa,
                                             int threads) {
    require(threads >= 1 && threads <= 256, "threads", "in [1, 256]", threads);
    for (std::size_t i = 0; i < ibpa.size(); ++i) {
        CascadeParams p = base;
        p.ibpa = ibpa[i];
        p.validate();
    }
    std::unique_ptr<detail::SweepTable> table;
    if (ibpa.size() >= kSweepTableMin) table = make_sweep_table(base);
    std::vector<CascadeResult> out(ibpa.size());
    parallel_for(ibpa.size(), threads, [&](std::size_t i) {
        CascadeParams p = base;
        p.ibpa = ibpa[i];
        out[i] = solve(p, table.get(), true);
    });
    return out;
}

std::vector<Coeff5> linsub_grid(const CascadeParams& base, const std::vector<double>& ibpa,
                                const std::vector<double>& reduced_frequency, int threads) {
    require(threads >= 1 && threads <= 256, "threads", "in [1, 256]", threads);
    const std::size_t ni = ibpa.size(), nl = reduced_frequency.size();
    // validate everything first so that errors are raised before any work
    for (std::size_t i = 0; i < ni; ++i)
        for (std::size_t j = 0; j < nl; ++j) {
            CascadeParams p = base;
            p.ibpa = ibpa[i];
            p.reduced_frequency = reduced_frequency[j];
            p.validate();
        }
    std::vector<Coeff5> out(ni * nl);
    const bool tables = ni >= kSweepTableMin;
    auto solve_row = [&](std::size_t j, const detail::SweepTable* table, std::size_t i0, std::size_t step) {
        for (std::size_t i = i0; i < ni; i += step) {
            CascadeParams p = base;
            p.ibpa = ibpa[i];
            p.reduced_frequency = reduced_frequency[j];
            out[i * nl + j] = solve(p, table, true).coefficients;
        }
    };
    if (!tables) {
        // every (IBPA, lambda) pair a task, frequency-major (the lambda caches are reused)
        parallel_for(ni * nl, threads, [&](std::size_t k) { solve_row(k / ni, nullptr, k % ni, ni); });
    } else if (nl >= static_cast<std::size_t>(threads)) {
        // one reduced frequency per task: its table built and used by one thread
        parallel_for(nl, threads, [&](std::size_t j) {
            CascadeParams p = base;
            p.reduced_frequency = reduced_frequency[j];
            const std::unique_ptr<detail::SweepTable> table = make_sweep_table(p);
            solve_row(j, table.get(), 0, 1);
        });
    } else {
        // fewer reduced frequencies than threads: each table built once, its IBPAs shared out
        for (std::size_t j = 0; j < nl; ++j) {
            CascadeParams p = base;
            p.reduced_frequency = reduced_frequency[j];
            const std::unique_ptr<detail::SweepTable> table = make_sweep_table(p);
            parallel_for(static_cast<std::size_t>(threads), threads,
                      [&](std::size_t t) { solve_row(j, table.get(), t, static_cast<std::size_t>(threads)); });
        }
    }
    return out;
}

}  // namespace turboflutter::cascade
