/// \file whitehead_kernel.cpp
/// Whitehead's incompressible cascade kernel (theory text eq. 3.10-3.15); see the header for
/// conventions.  Notation used below (all lengths in chords):
///   h = s/c,  u = t e^{i theta}/h,  v = t e^{-i theta}/h,
///   A(u; p) = 2 e^{p u} / (e^{2 pi u} - 1),   (q = p - 2 pi is its downstream exponent)
///   V(t) = (1/(4h)) [ e^{i theta} A(u; pA) + e^{-i theta} A(v; pB) ],
/// with pA = sigma mod 2 pi in (0, 2 pi), pB = 2 pi - pA for sigma != 0 (this is eq. 3.13),
/// and pA = pB = 2 pi at sigma = 0 (A(u; 2 pi) = A(u; 0) + 2 and A(v; 2 pi) = A(v; 0),
/// which is eq. 3.13 minus V(-inf), eq. 3.14).
///
/// A(u; p) has simple poles at u = i n (residue e^{i n p}/pi), i.e. V has poles at
/// t = n h (sin theta +/- i cos theta), the images of the vortices of blades n and -n
/// (residue exp(i n sigma)/(4 pi) each), and A(u + i; p) = e^{i p} A(u; p).
///
/// Wake integral I(z) = PV int_{-inf}^{z} e^{i lambda t} V(t) dt, split at t0 = min(-1, z):
/// * upstream part, exact: with zeta_A = i h e^{-i theta} (u -> u + i) and c_A =
///   i lambda zeta_A, the closed contour real axis (-inf, t0] -> segment t0 -> t0 + zeta_A ->
///   shifted half-line back to -inf encloses no pole (t0 < 0), and quasi-periodicity gives
///     int_{-inf}^{t0} e^{i lambda t} A dt = zeta_A e^{i lambda t0}
///         int_0^1 e^{c_A s} A(u0 + i s) ds / expm1(c_A + i sigma);
///   likewise for the B half with zeta_B = i h e^{i theta}, multiplier e^{-i sigma}.
///   |e^{c s}| = e^{-lambda h cos(theta) s}, so the segment is cut where the integrand is
///   below 1e-17 of its size.  The poles nearest to the segment (u = 0 and u = i) are at
///   distance |t0| cos(theta)/h in s, resolved by graded Gauss-Legendre panels.  When
///   lambda h cos(theta) is large the segment is replaced by the equivalent path
///   t0 -> t0 + iY -> t0 + iY + Re(zeta) -> t0 + zeta of which only the first, vertical and
///   non-oscillating leg matters (e^{i lambda t} < e^{-41}/(1+h)^2 beyond it).
/// * sigma enters only through pA, pB and the multipliers; sigma = 0 needs no special case
///   beyond pA = pB = 2 pi (the denominators expm1(c_A), expm1(c_B) stay non-zero for
///   lambda > 0; lambda = 0 needs no integral: K = V).
/// * real-axis part t0 -> z: e^{i lambda t} V(t) - 1/(2 pi t) is smooth at t = 0 and is
///   integrated with Gauss-Legendre panels from point to point (small batches), or, for
///   large batches, interpolated on Chebyshev panels graded towards the complex poles and
///   integrated exactly (antiderivative of the interpolant, evaluated at every point);
///   PV int dt/(2 pi t) = log(|z|/|t0|)/(2 pi).

#include "cascade/whitehead_kernel.hpp"

#include "turboflutter/core/error.hpp"
#include "core/constants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace turboflutter::cascade::detail {
namespace {

using cd = std::complex<double>;

using ::turboflutter::detail::kPi;
using ::turboflutter::detail::kTwoPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------
// Elementary functions

/// exp(w) - 1 with full relative accuracy for small |w| (one sincos, one expm1).
cd cexpm1(cd w) {
    const double x = w.real(), y = w.imag();
    const double em = std::expm1(x);
    if (y == 0.0) return {em, 0.0};
    const double sh = std::sin(0.5 * y), ch = std::cos(0.5 * y);
    // cos y = 1 - 2 sh^2, sin y = 2 sh ch
    const double re = em * (1.0 - 2.0 * sh * sh) - 2.0 * sh * sh;
    const double im = (em + 1.0) * 2.0 * sh * ch;
    return {re, im};
}

/// 1/k!, k = 0..16
constexpr double kInvFact[17] = {1.0,
                                 1.0,
                                 1.0 / 2.0,
                                 1.0 / 6.0,
                                 1.0 / 24.0,
                                 1.0 / 120.0,
                                 1.0 / 720.0,
                                 1.0 / 5040.0,
                                 1.0 / 40320.0,
                                 1.0 / 362880.0,
                                 1.0 / 3628800.0,
                                 1.0 / 39916800.0,
                                 1.0 / 479001600.0,
                                 1.0 / 6227020800.0,
                                 1.0 / 87178291200.0,
                                 1.0 / 1307674368000.0,
                                 1.0 / 20922789888000.0};

/// exp(w) and (exp(w) - 1)/w together by Taylor series (Horner); |w| <= 0.6 (error < 1e-18).
void exp_series(cd w, cd& e, cd& em_over) {
    // em_over = sum_{k>=0} w^k/(k+1)!,  e = 1 + w em_over
    cd so = kInvFact[16];
    for (int k = 14; k >= 0; --k) so = so * w + kInvFact[k + 1];
    em_over = so;
    e = 1.0 + w * so;
}

/// a/b for moderate magnitudes (no scaling; |b| well inside the double range here).
inline cd cdiv(cd a, cd b) {
    const double n = b.real() * b.real() + b.imag() * b.imag();
    return cd(a.real() * b.real() + a.imag() * b.imag(), a.imag() * b.real() - a.real() * b.imag()) / n;
}

/// (exp(w) - 1)/w, = 1 at w = 0.
cd cexpm1_over(cd w) {
    if (std::norm(w) <= 0.36) {
        cd e, eo;
        exp_series(w, e, eo);
        return eo;
    }
    return cexpm1(w) / w;
}

/// 1/(2k+1)!, k = 0..10
constexpr double kInvOddFact[11] = {1.0,
                                    1.0 / 6.0,
                                    1.0 / 120.0,
                                    1.0 / 5040.0,
                                    1.0 / 362880.0,
                                    1.0 / 39916800.0,
                                    1.0 / 6227020800.0,
                                    1.0 / 1307674368000.0,
                                    1.0 / 355687428096000.0,
                                    1.0 / 121645100408832000.0,
                                    1.0 / 51090942171709440000.0};

/// The two halves of V at a real point t (u = t e^{i theta}/h, v = conj(u)):
///   a = A(u; pA), b = A(v; pB)           (reg = false)
///   a = A(u; pA) - 1/(pi u), b = A(v; pB) - 1/(pi v)   (reg = true; smooth at t = 0)
/// A(u; p) = 2 e^{p u}/(e^{2 pi u} - 1) is formed from exponentials with non-positive real
/// part only; e^{2 pi v} = conj(e^{2 pi u}) is shared.  For |pi u| <= 0.5 the regular part
/// uses A = e^{w}/sinh(x), x = pi u, w = (p - pi) u:
///   A - 1/x = e^w (1/sinh x - 1/x) + (e^w - 1)/x,  1/sinh x - 1/x = -x S/(1 + x^2 S),
///   S = sum_{k>=1} x^{2k-2}/(2k+1)!.
struct Halves {
    cd a, b;
};

Halves halves_at(cd u, double pA, double qA, double pB, double qB, bool reg) {
    const cd v = std::conj(u);
    const cd x = kPi * u;
    if (reg && std::norm(x) <= 0.25) {
        const cd x2 = x * x;
        cd S = 0.0;
        for (int k = 10; k >= 1; --k) S = S * x2 + kInvOddFact[k];
        const cd r = cdiv(-x * S, 1.0 + x2 * S);  // 1/sinh x - 1/x
        const double mA = pA - kPi, mB = pB - kPi;
        cd eA, eoA, eB, eoB;
        exp_series(mA * u, eA, eoA);
        exp_series(mB * v, eB, eoB);
        return {eA * r + eoA * (mA / kPi), eB * std::conj(r) + eoB * (mB / kPi)};
    }
    Halves out;
    if (u.real() <= 0.0) {
        const cd E = cexpm1(kTwoPi * u);
        const cd iE = std::conj(E) / std::norm(E);
        out.a = 2.0 * std::exp(pA * u) * iE;
        out.b = 2.0 * std::exp(pB * v) * std::conj(iE);
    } else {
        const cd E = cexpm1(-kTwoPi * u);
        const cd iE = std::conj(E) / std::norm(E);
        out.a = -2.0 * std::exp(qA * u) * iE;
        out.b = -2.0 * std::exp(qB * v) * std::conj(iE);
    }
    if (reg) {
        const cd ix = std::conj(x) / std::norm(x);
        out.a -= ix;
        out.b -= std::conj(ix);
    }
    return out;
}

/// A(u; p) alone (complex u), q = p - 2 pi.
cd afun(cd u, double p, double q) {
    if (u.real() <= 0.0) return 2.0 * std::exp(p * u) / cexpm1(kTwoPi * u);
    return -2.0 * std::exp(q * u) / cexpm1(-kTwoPi * u);
}

// ---------------------------------------------------------------------------------------
// Parameters

struct Params {
    double h, theta, ct, st, lambda, sigma;  // sigma wrapped to (-pi, pi]
    cd eth;                                  // e^{i theta}
    double pA, qA, pB, qB;                   // exponents of the two halves (see file comment)
};

double wrap_angle(double s) {
    double w = std::remainder(s, kTwoPi);
    if (w <= -kPi) w += kTwoPi;
    if (w > kPi) w -= kTwoPi;
    return w;
}

// The checks build their message strings only on failure (these functions are hot).
void check(bool ok, const char* name, const char* range, double value) {
    if (!ok) turboflutter::detail::require(false, name, range, value);
}

void validate_inputs(const WhiteheadInputs& in) {
    check(std::isfinite(in.gap_chord), "gap_chord", "finite", in.gap_chord);
    check(in.gap_chord > 0.0, "gap_chord", "> 0", in.gap_chord);
    check(std::isfinite(in.stagger), "stagger", "finite", in.stagger);
    check(std::abs(in.stagger) < 0.5 * kPi && std::cos(in.stagger) > 0.0, "stagger",
          "in (-pi/2, pi/2) [rad]", in.stagger);
    check(std::isfinite(in.reduced_frequency), "reduced_frequency", "finite",
          in.reduced_frequency);
    check(in.reduced_frequency >= 0.0, "reduced_frequency", ">= 0", in.reduced_frequency);
    check(std::isfinite(in.ibpa), "ibpa", "finite", in.ibpa);
}

void validate_z(double z) {
    check(std::isfinite(z), "z", "finite", z);
    check(z != 0.0, "z", "non-zero (the kernel is singular at z = 0)", z);
}

Params make_params(const WhiteheadInputs& in) {
    validate_inputs(in);
    Params P;
    P.h = in.gap_chord;
    P.theta = in.stagger;
    P.ct = std::cos(P.theta);
    P.st = std::sin(P.theta);
    P.eth = cd(P.ct, P.st);
    P.lambda = in.reduced_frequency;
    P.sigma = wrap_angle(in.ibpa);
    if (P.sigma == 0.0) {
        P.pA = kTwoPi;
        P.qA = 0.0;
        P.pB = kTwoPi;
        P.qB = 0.0;
    } else {
        double sp, sm;  // sigma mod 2pi in (0, 2pi) and sp - 2pi, the exact one kept exact
        if (P.sigma > 0.0) {
            sp = P.sigma;
            sm = P.sigma - kTwoPi;
        } else {
            sp = P.sigma + kTwoPi;
            sm = P.sigma;
        }
        P.pA = sp;
        P.qA = sm;
        P.pB = -sm;  // 2 pi - sp
        P.qB = -sp;
    }
    return P;
}

cd v_of(double t, const Params& P) {
    const Halves hv = halves_at(t * P.eth / P.h, P.pA, P.qA, P.pB, P.qB, false);
    return (P.eth * hv.a + std::conj(P.eth) * hv.b) / (4.0 * P.h);
}

/// V(t) - 1/(2 pi t), smooth at t = 0.
cd v_reg(double t, const Params& P) {
    const Halves hv = halves_at(t * P.eth / P.h, P.pA, P.qA, P.pB, P.qB, true);
    return (P.eth * hv.a + std::conj(P.eth) * hv.b) / (4.0 * P.h);
}

// ---------------------------------------------------------------------------------------
// Gauss-Legendre rules and panel selection

constexpr std::array<int, 11> kOrders = {2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 24};
constexpr int kMaxOrder = 24;

struct GLRule {
    std::vector<double> x, w;  // on [-1, 1]
};

GLRule make_gl(int n) {
    GLRule r;
    r.x.resize(n);
    r.w.resize(n);
    for (int i = 0; i < (n + 1) / 2; ++i) {
        long double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
        long double dp = 0;
        for (int it = 0; it < 100; ++it) {
            long double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            // n == 1 not used
            dp = n * (x * p1 - p0) / (x * x - 1);
            long double dx = p1 / dp;
            x -= dx;
            if (std::fabs((double)dx) < 1e-19) {
                if (it > 2) break;
            }
        }
        {
            long double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
        }
        const long double w = 2.0L / ((1 - x * x) * dp * dp);
        r.x[i] = -(double)x;
        r.x[n - 1 - i] = (double)x;
        r.w[i] = (double)w;
        r.w[n - 1 - i] = (double)w;
    }
    if (n % 2 == 1) r.x[n / 2] = 0.0;
    return r;
}

const GLRule& gl_rule(int n) {
    static const std::vector<GLRule> rules = [] {
        std::vector<GLRule> v(kMaxOrder + 1);
        for (int n : kOrders) v[n] = make_gl(n);
        return v;
    }();
    return rules[n];
}

constexpr std::array<int, 9> kChebOrders = {4, 6, 8, 12, 16, 24, 32, 48, 64};
constexpr int kChebMax = 64;
constexpr int kChebBatch = 8;  // batches at least this large use Chebyshev panels

/// Smallest tabulated order whose estimated relative error on a panel of half-length a is
/// below ~1e-17, for an integrand with a pole at distance d from the panel and exponential
/// growth rate omega off the real axis; 0 if none suffices (bisect).
/// Error model on the Bernstein ellipse rho (at most 0.8 of the ellipse through the
/// worst-placed pole at distance d): exp(omega a (rho - 1/rho)/2) rho^{-2n} for the n-point
/// Gauss-Legendre rule (interp = false), and the same with rho^{-n} 4/(rho - 1) for the
/// n-point Chebyshev interpolant and its antiderivative (interp = true).
int choose_order(double a, double d, double omega, bool interp = false) {
    const double delta = d / a;
    const double rho_p = std::isinf(delta) ? kInf : delta + std::sqrt(1.0 + delta * delta);
    const double kappa = omega * a;
    constexpr double log_tol = -39.143946580898778;  // log(1e-17)
    if (rho_p < 1.6) return 0;
    const double rho_cap = 0.8 * rho_p;
    double log_cap = 0.0;
    bool have_log_cap = false;
    const int* orders = interp ? kChebOrders.data() : kOrders.data();
    const int n_orders = interp ? int(kChebOrders.size()) : int(kOrders.size());
    for (int io = 0; io < n_orders; ++io) {
        const int n = orders[io];
        const double m = interp ? double(n) : 2.0 * n;  // exponent of rho^{-1}
        double rho = rho_cap, log_rho;
        if (kappa > 0.0) {
            if (kappa >= m) continue;
            const double r_osc = (m + std::sqrt(m * m - kappa * kappa)) / kappa;
            rho = std::min(rho, r_osc);
        }
        if (!(rho > 1.0)) continue;
        if (rho == rho_cap) {
            if (!have_log_cap) {
                log_cap = std::log(rho_cap);
                have_log_cap = true;
            }
            log_rho = log_cap;
        } else {
            log_rho = std::log(rho);
        }
        double log_err = -m * log_rho;
        if (std::isfinite(rho)) {
            if (kappa > 0.0) log_err += 0.5 * kappa * (rho - 1.0 / rho);
            if (interp) log_err += std::log(4.0 / (rho - 1.0));
        }
        if (log_err <= log_tol) return n;
    }
    return 0;
}

struct Panel {
    double a, b;
    int n;
};

/// Split [a, b] into panels accepted by choose_order; dist(a, b) is the distance from the
/// real segment [a, b] to the nearest singularity of the integrand.
template <class Dist>
void make_panels(double a, double b, double omega, const Dist& dist, std::vector<Panel>& out,
                 bool interp = false) {
    if (!(b > a)) return;
    auto order_for = [&](double lo, double hi) {
        const double half = 0.5 * (hi - lo);
        int n = choose_order(half, dist(lo, hi), omega, interp);
        if (n == 0 && half < 1e-14 * std::max(1.0, std::abs(lo)))
            n = interp ? kChebMax : kMaxOrder;  // safety
        return n;
    };
    const int n0 = order_for(a, b);
    if (n0 > 0) {  // the common case in a batch: one panel between neighbouring points
        out.push_back({a, b, n0});
        return;
    }
    std::vector<std::pair<double, double>> stack;
    const double m0 = 0.5 * (a + b);
    stack.emplace_back(m0, b);
    stack.emplace_back(a, m0);
    // left to right: the leftmost piece is on top of the stack
    while (!stack.empty()) {
        auto [lo, hi] = stack.back();
        stack.pop_back();
        const int n = order_for(lo, hi);
        if (n > 0) {
            out.push_back({lo, hi, n});
        } else {
            const double mid = 0.5 * (lo + hi);
            stack.emplace_back(mid, hi);
            stack.emplace_back(lo, mid);
        }
    }
}

#ifdef WHITEHEAD_STATS
long g_stat_evals = 0, g_stat_panels = 0;
#endif

template <class F>
cd integrate_panel(const Panel& p, const F& f) {
#ifdef WHITEHEAD_STATS
    g_stat_evals += p.n;
    ++g_stat_panels;
#endif
    const GLRule& r = gl_rule(p.n);
    const double c = 0.5 * (p.a + p.b), hw = 0.5 * (p.b - p.a);
    cd s = 0.0;
    for (int i = 0; i < p.n; ++i) s += r.w[i] * f(c + hw * r.x[i]);
    return hw * s;
}

/// Chebyshev points of the first kind and the matrix cos(pi k (j + 1/2)/n).
struct ChebRule {
    int n = 0;
    std::vector<double> x, cosm;  // cosm[k n + j]
};

const ChebRule& cheb_rule(int n) {
    static const std::vector<ChebRule> rules = [] {
        std::vector<ChebRule> v(kChebMax + 1);
        for (int m : kChebOrders) {
            ChebRule& r = v[m];
            r.n = m;
            r.x.resize(m);
            r.cosm.resize(std::size_t(m) * m);
            for (int j = 0; j < m; ++j) r.x[j] = std::cos(kPi * (j + 0.5) / m);
            for (int k = 0; k < m; ++k)
                for (int j = 0; j < m; ++j) r.cosm[std::size_t(k) * m + j] = std::cos(kPi * k * (j + 0.5) / m);
        }
        return v;
    }();
    return rules[n];
}

/// Antiderivative of the Chebyshev interpolant of f on a panel [a, b], vanishing at a:
/// F(t) = sum_{k=0}^{n} C_k T_k(x), x = (2t - a - b)/(b - a), scaled by the half-length.
struct ChebAntiderivative {
    double a = 0, b = 0;
    std::vector<cd> C;

    template <class F>
    void build(const Panel& p, const F& f) {
        const ChebRule& r = cheb_rule(p.n);
        const int n = p.n;
#ifdef WHITEHEAD_STATS
        g_stat_evals += n;
        ++g_stat_panels;
#endif
        a = p.a;
        b = p.b;
        const double c = 0.5 * (a + b), hw = 0.5 * (b - a);
        std::vector<cd> fv(n), ck(n + 2, 0.0);
        for (int j = 0; j < n; ++j) fv[j] = f(c + hw * r.x[j]);
        for (int k = 0; k < n; ++k) {
            cd s = 0.0;
            const double* row = &r.cosm[std::size_t(k) * n];
            for (int j = 0; j < n; ++j) s += row[j] * fv[j];
            ck[k] = (2.0 / n) * s;  // p = ck[0]/2 + sum_{k>=1} ck[k] T_k
        }
        C.assign(n + 1, 0.0);
        cd alt = 0.0;  // sum_{k>=1} C_k (-1)^k
        for (int k = 1; k <= n; ++k) {
            C[k] = hw * (ck[k - 1] - ck[k + 1]) / (2.0 * k);
            alt += (k % 2 ? -1.0 : 1.0) * C[k];
        }
        C[0] = -alt;
    }
    /// F at t in [a, b] (Clenshaw)
    cd operator()(double t) const {
        const double x = std::clamp((2.0 * t - a - b) / (b - a), -1.0, 1.0);
        cd b1 = 0.0, b2 = 0.0;
        for (int k = int(C.size()) - 1; k >= 1; --k) {
            const cd b0 = C[k] + 2.0 * x * b1 - b2;
            b2 = b1;
            b1 = b0;
        }
        return C[0] + x * b1 - b2;
    }
    /// F(b): the integral over the panel
    cd total() const {
        cd s = 0.0;
        for (const cd& v : C) s += v;
        return s;
    }
};

// ---------------------------------------------------------------------------------------
// Upstream part of the wake integral: int_{-inf}^{t0} e^{i lambda t} V(t) dt, t0 < 0.

/// Distance from the real segment [s1, s2] to the row of points (n - y0) + i x0, n integer.
double row_distance(double s1, double s2, double shift, double height) {
    // points at s = n + shift
    double best = kInf;
    const long n_lo = (long)std::floor(s1 - shift) - 1;
    const long n_hi = (long)std::ceil(s2 - shift) + 1;
    for (long n = n_lo; n <= n_hi; ++n) {
        const double x = double(n) + shift;
        const double dx = x < s1 ? s1 - x : (x > s2 ? x - s2 : 0.0);
        best = std::min(best, std::sqrt(dx * dx + height * height));
    }
    return best;
}

/// int_0^{s_max} e^{c s} A(u0 + i s; p) ds with the truncation described in the file comment.
cd segment_integral(cd u0, cd c, double p, double q) {
    // poles of A(u0 + i s) at s = n - Im(u0) + i Re(u0)
    const double shift = -u0.imag();
    const double height = u0.real();  // < 0
    double s_max = 1.0;
    const double decay = -c.real();  // lambda h cos(theta) >= 0
    if (decay > 0.0) {
        // max |A| on the segment <= 2/(1 - e^{2 pi Re u0})
        const double amax = 2.0 / (-std::expm1(kTwoPi * height));
        const double cut = (41.0 + std::log(std::max(1.0, amax))) / decay;
        s_max = std::min(1.0, cut);
    }
    const double omega = std::abs(c) + kTwoPi;
    std::vector<Panel> panels;
    panels.reserve(64);
    auto dist = [&](double s1, double s2) { return row_distance(s1, s2, shift, height); };
    make_panels(0.0, s_max, omega, dist, panels);
    cd total = 0.0;
    auto f = [&](double s) { return std::exp(c * s) * afun(u0 + cd(0.0, s), p, q); };
    for (const Panel& pn : panels) total += integrate_panel(pn, f);
    return total;
}

/// Same quantity as segment_integral(u0, c, p, q) when the factor e^{i lambda t} is
/// negligible (< e^{-41}/(1+h)^2) beyond the height Y = (41 + 2 log(1+h))/lambda < h cos(theta):
/// the segment t0 -> t0 + zeta is replaced by the path t0 -> t0 + iY -> t0 + iY + Re(zeta) ->
/// t0 + zeta (no pole lies between the two paths: A's poles are on the lines Im t = n h
/// cos(theta)), and only its first, non-oscillating leg is kept:
///   (1/zeta) i int_0^Y e^{-lambda y} A((t0 + i y) d/h) dy,  d = e^{+/- i theta}.
cd vertical_integral(double t0, cd d, cd zeta, double p, double q, const Params& P, double Y) {
    const double h = P.h;
    auto dist = [&](double y1, double y2) {
        // poles of A at t = n zeta
        double best = kInf;
        for (int n = -3; n <= 3; ++n) {
            const cd pn = double(n) * zeta;
            const double dx = pn.real() - t0;
            const double yi = pn.imag();
            const double dy = yi < y1 ? y1 - yi : (yi > y2 ? yi - y2 : 0.0);
            best = std::min(best, std::sqrt(dx * dx + dy * dy));
        }
        return best;
    };
    std::vector<Panel> panels;
    panels.reserve(32);
    make_panels(0.0, Y, P.lambda + kTwoPi / h, dist, panels);
    const cd dh = d / h;
    auto f = [&](double y) { return std::exp(-P.lambda * y) * afun(cd(t0, y) * dh, p, q); };
    cd total = 0.0;
    for (const Panel& pn : panels) total += integrate_panel(pn, f);
    return cd(0.0, 1.0) * total / zeta;
}

cd upstream_integral(double t0, const Params& P) {
    const cd u0 = t0 * P.eth / P.h;
    const cd v0 = std::conj(u0);
    const double lh = P.lambda * P.h;
    const cd cA = -lh * std::conj(P.eth);  // i lambda zeta_A, zeta_A = i h e^{-i theta}
    const cd cB = -lh * P.eth;             // i lambda zeta_B, zeta_B = i h e^{+i theta}
    const double Y = (41.0 + 2.0 * std::log1p(P.h)) / P.lambda;
    cd NA, NB;
    if (P.lambda * Y + 10.0 <= lh * P.ct) {
        const cd zA(P.h * P.st, P.h * P.ct), zB(-P.h * P.st, P.h * P.ct);
        NA = vertical_integral(t0, P.eth, zA, P.pA, P.qA, P, Y);
        NB = vertical_integral(t0, std::conj(P.eth), zB, P.pB, P.qB, P, Y);
    } else {
        NA = segment_integral(u0, cA, P.pA, P.qA);
        NB = segment_integral(v0, cB, P.pB, P.qB);
    }
    const cd dA = cexpm1(cA + cd(0.0, P.sigma));
    const cd dB = cexpm1(cB - cd(0.0, P.sigma));
    const cd phase = std::exp(cd(0.0, P.lambda * t0));
    return cd(0.0, 0.25) * phase * (NA / dA + NB / dB);
}

// ---------------------------------------------------------------------------------------
// Real-axis part.

/// Distance from the real segment [x1, x2] to the nearest pole n h (sin th +/- i cos th),
/// n != 0.
double pole_distance(double x1, double x2, const Params& P) {
    const double al = P.h * P.st, be = P.h * P.ct;
    auto dist_n = [&](long n) {
        const double x = double(n) * al;
        const double dx = x < x1 ? x1 - x : (x > x2 ? x - x2 : 0.0);
        const double dy = double(n) * be;
        return std::sqrt(dx * dx + dy * dy);
    };
    double best = std::min(dist_n(1), dist_n(-1));
    if (al != 0.0) {
        double r1 = x1 / al, r2 = x2 / al;
        if (r1 > r2) std::swap(r1, r2);
        // beyond this |n| the imaginary part alone exceeds the current best
        const double nmax = best / be + 1.0;
        r1 = std::max(r1, -nmax - 1.0);
        r2 = std::min(r2, nmax + 1.0);
        if (r1 <= r2) {
            const long lo = (long)std::floor(r1), hi = (long)std::ceil(r2);
            long cand[6] = {lo - 1, lo, lo + 1, hi - 1, hi, hi + 1};
            for (long n : cand)
                if (n != 0) best = std::min(best, dist_n(n));
            // the member of [lo, hi] of smallest |n| (if the range does not contain 0)
            if (lo > 0) best = std::min(best, dist_n(lo));
            if (hi < 0) best = std::min(best, dist_n(hi));
        }
    }
    return best;
}

/// e^{i lambda t} V(t) - 1/(2 pi t), smooth at t = 0.
cd g_reg(double t, const Params& P) {
    const cd il(0.0, P.lambda);
    return std::exp(il * t) * v_reg(t, P) + cexpm1_over(il * t) * (il / kTwoPi);
}

}  // namespace

#ifdef WHITEHEAD_STATS
long whitehead_stat_evals() { return g_stat_evals; }
long whitehead_stat_panels() { return g_stat_panels; }
#endif

// ---------------------------------------------------------------------------------------
// Public functions

std::complex<double> whitehead_v(double z, const WhiteheadInputs& in) {
    const Params P = make_params(in);
    validate_z(z);
    return v_of(z, P);
}

std::complex<double> whitehead_log_coefficient(double z, const WhiteheadInputs& in) {
    const Params P = make_params(in);
    check(std::isfinite(z), "z", "finite", z);
    return cd(0.0, -P.lambda / kTwoPi) * std::exp(cd(0.0, -P.lambda * z));
}

void whitehead_kernel(const double* z, int n, const WhiteheadInputs& in, std::complex<double>* out) {
    const Params P = make_params(in);
    check(n >= 0, "n", ">= 0", double(n));
    if (n == 0) return;
    if (z == nullptr || out == nullptr)
        throw InvalidArgument("z and out must be non-null pointers when n > 0");
    for (int i = 0; i < n; ++i) validate_z(z[i]);

    std::vector<cd> vals(n);
    for (int i = 0; i < n; ++i) vals[i] = v_of(z[i], P);
    // lambda = 0: no wake.  (Below 1e-300 the wake term is below rounding of V unless
    // |sigma| is of the same absurd order; skipping it avoids denormal denominators.)
    if (P.lambda < 1e-300) {
        std::copy(vals.begin(), vals.end(), out);
        return;
    }

    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return z[a] < z[b]; });
    const double t0 = std::min(-1.0, z[order[0]]);

    const cd upstream = upstream_integral(t0, P);

    const double omega = P.lambda + kTwoPi / P.h;
    auto dist = [&](double x1, double x2) { return pole_distance(x1, x2, P); };
    auto g = [&](double t) { return g_reg(t, P); };
    const cd il(0.0, P.lambda);
    auto finish = [&](int idx, const cd& real_axis) {
        const double zk = z[idx];
        const cd I = upstream + real_axis + std::log(std::abs(zk) / std::abs(t0)) / kTwoPi;
        out[idx] = vals[idx] - il * std::exp(-il * zk) * I;
    };
    std::vector<Panel> panels;
    cd cumulative = 0.0;
    // Chebyshev panels independent of the points (cost: their nodes) or Gauss-Legendre panels
    // from point to point (about half those nodes plus ~3 per point): take the cheaper.
    bool use_cheb = false;
    if (n >= kChebBatch) {
        make_panels(t0, z[order[n - 1]], omega, dist, panels, true);
        long nodes = 0;
        for (const Panel& pn : panels) nodes += pn.n;
        use_cheb = nodes <= 6L * n;
        if (!use_cheb) panels.clear();
    }
    if (!use_cheb) {
        // few points: Gauss-Legendre panels from one point to the next
        double prev = t0;
        for (int k = 0; k < n; ++k) {
            const int idx = order[k];
            const double zk = z[idx];
            if (zk > prev) {
                panels.clear();
                make_panels(prev, zk, omega, dist, panels);
                for (const Panel& pn : panels) cumulative += integrate_panel(pn, g);
                prev = zk;
            }
            finish(idx, cumulative);
        }
        return;
    }
    // many points: panels independent of the points; on each, the antiderivative of the
    // Chebyshev interpolant of the integrand is evaluated at the points it contains
    ChebAntiderivative F;
    int k = 0;
    while (k < n && z[order[k]] <= t0) finish(order[k++], 0.0);
    for (std::size_t ip = 0; ip < panels.size(); ++ip) {
        F.build(panels[ip], g);
        const bool last = ip + 1 == panels.size();
        while (k < n && (z[order[k]] <= panels[ip].b || last)) {
            finish(order[k], cumulative + F(z[order[k]]));
            ++k;
        }
        cumulative += F.total();
    }
}

std::complex<double> whitehead_kernel(double z, const WhiteheadInputs& in) {
    std::complex<double> out;
    whitehead_kernel(&z, 1, in, &out);
    return out;
}

}  // namespace turboflutter::cascade::detail
