// Smith kernel: construction (scalars, lattices), the wave term of one harmonic, the shed wake,
// single-point values and brute-force partial sums.  Map of the parts: smith_kernel.hpp.
#include "cascade/smith_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "cascade/dispatch.hpp"
#include "cascade/special.hpp"
#include "turboflutter/core/error.hpp"
#include "core/constants.hpp"
#include "cascade/smith_common.hpp"

namespace turboflutter::cascade::detail {

using namespace smith_common;

SmithKernel::SmithKernel(double gap_chord, double stagger, double mach, double reduced_frequency,
                         double sigma, double series_tol)
    : SmithKernel(gap_chord, stagger, mach, reduced_frequency, sigma, true, series_tol) {}

SmithKernel::SmithKernel(double gap_chord, double stagger, double mach, double reduced_frequency,
                         double sigma, const SweepTable* table, double series_tol)
    : SmithKernel(gap_chord, stagger, mach, reduced_frequency, sigma, table == nullptr, series_tol) {
    if (table == nullptr) return;
    if (!table->matches_geometry(s_, theta_, mach_, lambda_))
        throw std::logic_error("SmithKernel: sweep table of another geometry or reduced frequency");
    table_ = table;
    lattice_offsets(lat_[0], +1);  // the tails come from the table (or, on demand, ensure_tails)
    lattice_offsets(lat_[1], -1);
}

SmithKernel::SmithKernel(double gap_chord, double stagger, double mach, double reduced_frequency,
                         double sigma, bool with_lattices, double series_tol)
    : s_(gap_chord), theta_(stagger), mach_(mach), lambda_(reduced_frequency), sigma_(sigma) {
    if (!(series_tol >= kDefaultSeriesTol && series_tol <= kMaxSeriesTol))
        throw InvalidArgument("series_tol must be in [" + ::turboflutter::detail::to_string_prec(kDefaultSeriesTol) + ", " +
                              ::turboflutter::detail::to_string_prec(kMaxSeriesTol) + "], got " +
                              ::turboflutter::detail::to_string_prec(series_tol));
    series_slack_ = std::log(series_tol / kDefaultSeriesTol);
    window_radii_ = series_tol >= 1e-11 ? kLooseWindowRadii : kWindowRadii;
    sin_ = std::sin(theta_);
    cos_ = std::cos(theta_);
    B_ = std::sqrt(1.0 - mach_ * mach_);
    mx2_ = mach_ * mach_ * cos_ * cos_;
    const double b2 = 1.0 - mach_ * mach_;
    beta_c_ = mach_ * mach_ * lambda_ * sin_ / b2;
    delta_ = mach_ * lambda_ * std::sqrt(1.0 - mx2_) / b2;
    r_sing_ = std::max(delta_, std::hypot(beta_c_ + lambda_ * sin_, lambda_ * cos_));
    kappa0_ = kI * (mx2_ * lambda_ + beta_c_ * sin_) / (1.0 - mx2_);
    if (mach_ == 0.0 && std::fmod(std::abs(sigma_), kTwoPi) == 0.0)
        throw InvalidArgument(
            "kernel: Smith's series is singular at mach = 0 with ibpa = 0; use kernel 'whitehead' "
            "or 'auto'");
    // shed vorticity wave (closed form): (lambda/2) sinh b / (cosh b - cos a) exp(-i lambda z)
    const double b = lambda_ * s_ * cos_;
    const double a = sigma_ + lambda_ * s_ * sin_;
    if (lambda_ > 0.0) {
        const double e1 = std::exp(-b), e2 = e1 * e1;
        const double den = 1.0 + e2 - 2.0 * e1 * std::cos(a);
        if (den >= 1e-4) {
            wake_factor_ = 0.5 * lambda_ * (1.0 - e2) / den;
        } else {
            // near b = a = 0 (small lambda at IBPA 0) without the cancellation of the form above
            // (its relative error is about 1e-16 / den): den = (1 - e1)^2 + 4 e1 sin^2(a / 2)
            const double em = std::expm1(-b), sh = std::sin(0.5 * a);
            wake_factor_ = 0.5 * lambda_ * (-std::expm1(-2.0 * b)) / (em * em + 4.0 * e1 * sh * sh);
        }
    } else {
        wake_factor_ = 0.0;
    }
    if (!with_lattices) return;  // the scalars only (the lambda = 1 series, sweep tables)
    lattice_offsets(lat_[0], +1);
    lattice_offsets(lat_[1], -1);
    ensure_tails();
}

double SmithKernel::beta_r(long r) const { return (sigma_ - kTwoPi * static_cast<double>(r)) / s_; }

double SmithKernel::cauchy_coefficient() const { return B_ / kTwoPi; }

cdouble SmithKernel::q_physical(double beta) const {
    const double N = lambda_ * lambda_ + 2.0 * lambda_ * beta * sin_ + beta * beta;
    const double W = lambda_ + beta * sin_;
    const double E = beta * beta - mach_ * mach_ * N;
    const double scale = beta * beta + mach_ * mach_ * std::abs(N);
    if (std::abs(E) <= 1e-14 * scale || scale == 0.0)
        throw InvalidArgument(
            "ibpa: exactly at an acoustic resonance (a circumferential harmonic has a vanishing "
            "axial wavenumber discriminant); move the ibpa away from the resonance IBPAs");
    if (E > 0.0) return kI * std::sqrt(E);
    return cdouble(W > 0.0 ? -std::sqrt(-E) : std::sqrt(-E), 0.0);
}

SmithKernel::Term SmithKernel::term(cdouble beta, cdouble q, int wave) const {
    const double sw = wave == 1 ? -1.0 : 1.0;
    const cdouble N = lambda_ * lambda_ + 2.0 * lambda_ * beta * sin_ + beta * beta;
    const cdouble W = lambda_ + beta * sin_;
    const cdouble alpha = (mach_ * mach_ * cos_ * W + sw * q) / (1.0 - mx2_);
    const cdouble c = (sw * (beta + lambda_ * sin_) - beta * lambda_ * cos_ / q) / (2.0 * N);
    Term t;
    t.amp = c * (beta * cos_ - alpha * sin_) / s_;
    t.kappa = kI * (alpha * cos_ + beta * sin_);
    return t;
}

cdouble SmithKernel::tail_amplitude(double beta, int wave) const {
    // term(beta, q, wave).amp in real arithmetic for a cut-off harmonic (E > 0, q = i sqrt(E))
    const double N = lambda_ * lambda_ + 2.0 * lambda_ * beta * sin_ + beta * beta;
    const double W = lambda_ + beta * sin_;
    const double E = beta * beta - mach_ * mach_ * N;
    if (!(E > 1e-14 * (beta * beta + mach_ * mach_ * std::abs(N)))) return term(beta, q_physical(beta), wave).amp;
    const double sw = wave == 1 ? -1.0 : 1.0;
    const double r = std::sqrt(E), inv = 1.0 / (1.0 - mx2_), inv2n = 0.5 / N;
    const double are = mach_ * mach_ * cos_ * W * inv, aim = sw * r * inv;           // alpha
    const double cre = sw * (beta + lambda_ * sin_) * inv2n, cim = beta * lambda_ * cos_ / r * inv2n;  // c
    const double fre = beta * cos_ - are * sin_, fim = -aim * sin_;
    return cdouble(cre * fre - cim * fim, cre * fim + cim * fre) / s_;
}

void SmithKernel::lattice_offsets(Lattice& L, int g) const {
    L.g = g;
    const double a0 = (sigma_ - beta_c_ * s_) / kTwoPi;
    const double fl = std::floor(a0);
    const double f = a0 - fl;
    if (g > 0) {
        L.a = f;  // rho_j = (2pi/s)(f + j), r = fl - j
        L.r0 = static_cast<long>(fl);
    } else {
        L.a = 1.0 - f;  // rho_j = -(2pi/s)(1 - f + j), r = fl + 1 + j
        L.r0 = static_cast<long>(fl) + 1;
    }
    // exact harmonics out to 16 (10 from series_tol 1e-11 on) times the acoustic radius: a short
    // asymptotic expansion (the exact terms are cheap at the interpolation nodes)
    const double rho_w = window_radii_ * r_sing_;
    int window = 1;
    while ((kTwoPi / s_) * (L.a + window) < rho_w) ++window;
    L.window = window;
    L.a_tail = L.a + window;
}

double SmithKernel::tail_start() const {
    // a' = a + window lies in [a_lo, a_lo + 1] (lattice_offsets: the window reaches window_radii_
    // acoustic radii and holds at least one harmonic)
    return std::max(1.0, window_radii_ * r_sing_ * s_ / kTwoPi);
}

cdouble SmithKernel::wake(double z) const {
    if (z <= 0.0 || wake_factor_ == 0.0) return 0.0;
    return wake_factor_ * std::exp(-kI * lambda_ * z);
}

cdouble SmithKernel::value(double z) const {
    Eigen::VectorXd xp(1), x(1);
    xp[0] = z;
    x[0] = 0.0;
    Eigen::MatrixXcd K, D;
    KernelStats st;
    fill(xp, x, K, D, st);
    return K(0, 0);
}

cdouble SmithKernel::partial_sum(double z, long n_half) const {
    const int wave = z > 0 ? 2 : 1;
    const long rc = lat_[0].r0;
    cdouble acc = 0.0;
    for (long r = rc - n_half; r <= rc + n_half; ++r) {
        const double beta = beta_r(r);
        const Term t = term(beta, q_physical(beta), wave);
        acc += t.amp * std::exp(t.kappa * z);
    }
    return acc + wake(z);
}

}  // namespace turboflutter::cascade::detail
