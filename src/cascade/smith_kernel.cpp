#include "turboflutter/cascade/detail/smith_kernel.hpp"

#include <algorithm>
#include <cmath>

#include "turboflutter/cascade/detail/special.hpp"
#include "turboflutter/core/error.hpp"

namespace turboflutter::cascade::detail {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr cdouble kI(0.0, 1.0);

// Truncated power series in u of length L.
using Series = std::vector<cdouble>;

// exp(z) - 1 without cancellation for small |z|
cdouble cexpm1(cdouble z) {
    const double x = z.real(), y = z.imag();
    const double sh = std::sin(0.5 * y);
    return {std::expm1(x) * std::cos(y) - 2.0 * sh * sh, std::exp(x) * std::sin(y)};
}

Series mul(const Series& a, const Series& b) {
    const std::size_t L = a.size();
    Series r(L, 0.0);
    for (std::size_t i = 0; i < L; ++i) {
        if (a[i] == 0.0) continue;
        for (std::size_t j = 0; i + j < L; ++j) r[i + j] += a[i] * b[j];
    }
    return r;
}

Series inv(const Series& a) {
    const std::size_t L = a.size();
    Series r(L, 0.0);
    r[0] = 1.0 / a[0];
    for (std::size_t n = 1; n < L; ++n) {
        cdouble acc = 0.0;
        for (std::size_t k = 1; k <= n; ++k) acc += a[k] * r[n - k];
        r[n] = -acc / a[0];
    }
    return r;
}
}  // namespace

SmithKernel::SmithKernel(double gap_chord, double stagger, double mach, double reduced_frequency,
                         double sigma)
    : s_(gap_chord), theta_(stagger), mach_(mach), lambda_(reduced_frequency), sigma_(sigma) {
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
        wake_factor_ = 0.5 * lambda_ * (1.0 - e2) / (1.0 + e2 - 2.0 * e1 * std::cos(a));
    } else {
        wake_factor_ = 0.0;
    }
    setup_lattice(lat_[0], +1);
    setup_lattice(lat_[1], -1);
    const double tau_abs = (kTwoPi / s_) / std::sqrt(1.0 - mx2_);
    zh_min_ = std::min(lat_[0].t_h, lat_[1].t_h) / tau_abs;
    for (int wi = 0; wi < 2; ++wi) {
        const double zsign = wi == 0 ? -1.0 : 1.0;  // wave 1 lives at z < 0, wave 2 at z > 0
        std::size_t len = std::max(lat_[0].c[wi].size(), lat_[1].c[wi].size());
        merged_c_[wi].assign(len, 0.0);
        merged_d_[wi].assign(len, 0.0);
        for (const Lattice& L : lat_) {
            // log(t) = log(sign(z) tau) + log|z|
            const cdouble log_tau = std::log(zsign * (-L.kappa_lin[wi] * (kTwoPi / s_)));
            for (std::size_t m = 0; m < L.c[wi].size(); ++m) {
                merged_c_[wi][m] += L.c[wi][m] + L.d[wi][m] * log_tau;
                merged_d_[wi][m] += L.d[wi][m];
            }
        }
    }
}

cdouble SmithKernel::tail_merged(int wave, double z) const {
    const int wi = wave - 1;
    cdouble phi = 0.0;
    for (const Lattice& L : lat_) {
        const cdouble t = -L.kappa_lin[wi] * (kTwoPi / s_) * z;
        phi += L.P[wi][0] * std::exp(-t * L.a_tail) / (-cexpm1(-t));
    }
    cdouble reg = 0.0, lg = 0.0;
    const auto& c = merged_c_[wi];
    const auto& d = merged_d_[wi];
    for (std::size_t m = c.size(); m-- > 0;) {
        reg = reg * z + c[m];
        lg = lg * z + d[m];
    }
    return std::exp(z * kappa0_) * (phi + reg + std::log(std::abs(z)) * lg);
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

void SmithKernel::setup_lattice(Lattice& L, int g) const {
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
    const double rho_w = 4.0 * r_sing_;
    int window = 1;
    while ((kTwoPi / s_) * (L.a + window) < rho_w) ++window;
    L.window = window;
    L.a_tail = L.a + window;
    const double rho_first = (kTwoPi / s_) * L.a_tail;
    const double ratio = r_sing_ / rho_first;  // <= 1/4
    int na = 0;
    if (ratio > 0.0) na = std::min(40, std::max(2, static_cast<int>(std::ceil(-38.0 / std::log(ratio)))));
    L.n_asym = na;
    const int Ls = na + 1;
    // power series of the wave terms in u = 1/|rho|, beta = beta_c + g/u
    Series S(Ls, 0.0);  // sqrt(1 - delta^2 u^2)
    {
        double coef = 1.0;  // binom(1/2, k) (-delta^2)^k
        for (int k = 0; 2 * k < Ls; ++k) {
            S[2 * k] = coef;
            coef *= (0.5 - k) / (k + 1.0) * (-delta_ * delta_);
        }
    }
    auto poly = [&](std::initializer_list<cdouble> v) {
        Series r(Ls, 0.0);
        int i = 0;
        for (auto x : v) {
            if (i < Ls) r[i] = x;
            ++i;
        }
        return r;
    };
    const Series bu = poly({double(g), beta_c_});
    const Series Wu = poly({g * sin_, lambda_ + beta_c_ * sin_});
    const Series Nu2 = poly({1.0, 2.0 * g * beta_c_ + 2.0 * g * lambda_ * sin_,
                             beta_c_ * beta_c_ + 2.0 * lambda_ * beta_c_ * sin_ + lambda_ * lambda_});
    Series qu(Ls);
    for (int i = 0; i < Ls; ++i) qu[i] = kI * B_ * S[i];
    const Series inv_qu = inv(qu);
    const Series inv_2n = [&] {
        Series t = Nu2;
        for (auto& x : t) x *= 2.0;
        return inv(t);
    }();
    const Series bu_over_qu = mul(bu, inv_qu);
    Series kc(Ls, 0.0);  // kappa_c(u) = -sw B cos (S - 1)/u / (1 - Mx^2)  (sw applied per wave)
    for (int i = 0; i + 1 < Ls; ++i) kc[i] = (i + 1 == 0 ? 0.0 : S[i + 1]);
    for (int wave = 1; wave <= 2; ++wave) {
        const double sw = wave == 1 ? -1.0 : 1.0;
        const int wi = wave - 1;
        Series au(Ls), num1(Ls, 0.0), fac2(Ls);
        for (int i = 0; i < Ls; ++i) au[i] = (mach_ * mach_ * cos_ * Wu[i] + sw * qu[i]) / (1.0 - mx2_);
        for (int i = 0; i < Ls; ++i) {
            num1[i] = sw * bu[i] + (i == 1 ? sw * lambda_ * sin_ : 0.0);
            if (i >= 1) num1[i] -= lambda_ * cos_ * bu_over_qu[i - 1];
            fac2[i] = bu[i] * cos_ - au[i] * sin_;
        }
        Series A = mul(mul(num1, fac2), inv_2n);
        for (auto& x : A) x /= s_;
        Series kcw(Ls);
        for (int i = 0; i < Ls; ++i) kcw[i] = -sw * B_ * cos_ * kc[i] / (1.0 - mx2_);
        L.kappa_lin[wi] = (kI * (g * sin_) - sw * B_ * cos_) / (1.0 - mx2_);
        // P[n][p] = [u^n] (A kc^p / p!)
        std::vector<cdouble>& P = L.P[wi];
        P.assign(static_cast<std::size_t>(Ls * Ls), 0.0);
        Series Sp = A;
        for (int p = 0; p < Ls; ++p) {
            for (int n = 0; n < Ls; ++n) P[n * Ls + p] = Sp[n];
            Sp = mul(Sp, kcw);
            for (auto& x : Sp) x /= (p + 1.0);
        }
        // estimate of the truncation of the asymptotic expansion (relative to |A0|)
        if (wi == 1) {
            double last = 0.0;
            for (int p = 0; p < Ls; ++p) last = std::max(last, std::abs(P[na * Ls + p]));
            const double scale = std::pow(s_ / (kTwoPi * L.a_tail), na) * ratio;
            L.asym_error = std::abs(A[0]) > 0 ? last * scale / std::abs(A[0]) : 0.0;
        }
    }
    // Hurwitz data
    const double ap = L.a_tail;
    // Hurwitz series in t: converges like (|t|/2pi)^k; its terms grow like exp(|t| a') before they
    // cancel, so |t| is kept below 4/a' (at most a factor e^4 of cancellation)
    L.t_h = std::min(2.5, 4.0 / ap);
    // (the zeta(-m, a') grow like a'^m / m, so the terms also behave like (a' |t|)^k / k! <= 4^k / k!)
    const int K = std::max(33, static_cast<int>(std::ceil(41.0 / std::log(kTwoPi / L.t_h))));
    // zeta(n-k, ap) for n-k in [-(K), na]
    const int zmin = -K, zmax = std::max(na, 2);
    std::vector<double> zeta(static_cast<std::size_t>(zmax - zmin + 1), 0.0);
    for (int m = zmin; m <= zmax; ++m) {
        double v;
        if (m >= 2)
            v = hurwitz_zeta(m, ap);
        else if (m == 1)
            v = 0.0;  // not used (excluded term)
        else
            v = -bernoulli_polynomial(1 - m, ap) / (1.0 - m);  // zeta(-k, a) = -B_{k+1}(a)/(k+1)
        zeta[static_cast<std::size_t>(m - zmin)] = v;
    }
    const double psi_a = digamma(ap);
    const double euler_gamma = 0.57721566490153286061;
    for (int wave = 1; wave <= 2; ++wave) {
        const int wi = wave - 1;
        const cdouble tau = -L.kappa_lin[wi] * (kTwoPi / s_);
        const int Ls = na + 1;
        const int MZ = K + 2 * Ls + 1;
        std::vector<cdouble>& c = L.c[wi];
        std::vector<cdouble>& d = L.d[wi];
        c.assign(static_cast<std::size_t>(MZ), 0.0);
        d.assign(static_cast<std::size_t>(MZ), 0.0);
        // (-tau)^k / k!
        std::vector<cdouble> mt(static_cast<std::size_t>(K + Ls + 1));
        mt[0] = 1.0;
        for (std::size_t k = 1; k < mt.size(); ++k) mt[k] = mt[k - 1] * (-tau) / static_cast<double>(k);
        const double zh_pow_k = std::pow(L.t_h / std::abs(tau), K);
        double harmonic = 0.0;  // H_{n-1}
        double sfac = 1.0;      // (s / 2pi)^n
        double herr = 0.0;
        for (int n = 1; n < Ls; ++n) {
            sfac *= s_ / kTwoPi;
            if (n >= 2) harmonic += 1.0 / (n - 1);
            const double psi_n = harmonic - euler_gamma;
            for (int p = 0; p <= n; ++p) {
                const cdouble Pnp = L.P[wi][n * Ls + p] * sfac;
                if (Pnp == 0.0) continue;
                for (int k = 0; k <= K; ++k) {
                    cdouble h;
                    if (k == n - 1)
                        h = mt[k] * (psi_n - psi_a);
                    else
                        h = mt[k] * zeta[static_cast<std::size_t>(n - k - zmin)];
                    c[static_cast<std::size_t>(p + k)] += Pnp * h;
                }
                d[static_cast<std::size_t>(p + n - 1)] += -Pnp * mt[n - 1];
                const double tail_k = std::abs(Pnp * mt[K] * zeta[static_cast<std::size_t>(n - K - zmin)]) * zh_pow_k;
                herr = std::max(herr, tail_k);
            }
        }
        if (wi == 1) L.hurwitz_error = herr;
        // drop trailing coefficients that cannot matter for |z| < z_h
        const double zh = L.t_h / std::abs(tau);
        double scale = 0.0, zp = 1.0;
        for (std::size_t m = 0; m < c.size(); ++m, zp *= zh)
            scale = std::max(scale, std::max(std::abs(c[m]), std::abs(d[m])) * zp);
        std::size_t keep = c.size();
        zp = std::pow(zh, static_cast<double>(c.size() - 1));
        while (keep > 1 && std::max(std::abs(c[keep - 1]), std::abs(d[keep - 1])) * zp < 1e-19 * scale) {
            --keep;
            zp /= zh;
        }
        c.resize(keep);
        d.resize(keep);
    }
}

cdouble SmithKernel::wake(double z) const {
    if (z <= 0.0 || wake_factor_ == 0.0) return 0.0;
    return wake_factor_ * std::exp(-kI * lambda_ * z);
}

cdouble SmithKernel::tail_hurwitz(const Lattice& L, int wave, double z) const {
    const int wi = wave - 1;
    const cdouble tau = -L.kappa_lin[wi] * (kTwoPi / s_);
    const cdouble t = tau * z;
    const cdouble A0 = L.P[wi][0];
    // n = 0: sum_j exp(-t (j + a')) = exp(-t a') / (1 - exp(-t))
    const cdouble phi0 = std::exp(-t * L.a_tail) / (-cexpm1(-t));
    cdouble reg = 0.0, lg = 0.0;
    const auto& c = L.c[wi];
    const auto& d = L.d[wi];
    for (std::size_t m = c.size(); m-- > 0;) {
        reg = reg * z + c[m];
        lg = lg * z + d[m];
    }
    return std::exp(z * kappa0_) * (A0 * phi0 + reg + std::log(t) * lg);
}

void SmithKernel::add_separable(double beta, int wave, const Eigen::Ref<const Eigen::VectorXd>& xp,
                                const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::MatrixXi& mask,
                                int mask_value, Eigen::MatrixXcd& K) const {
    const Term tm = term(beta, q_physical(beta), wave);
    const Eigen::Index nm = xp.size(), nl = x.size();
    if (std::abs(tm.kappa.real()) > 1200.0) {  // the split below would overflow: direct exponentials
        for (Eigen::Index l = 0; l < nl; ++l)
            for (Eigen::Index m = 0; m < nm; ++m)
                if (mask(m, l) == mask_value) K(m, l) += tm.amp * std::exp(tm.kappa * (xp[m] - x[l]));
        return;
    }
    // exp(kappa (xp - x)) = exp(kappa (xp - 1/2)) exp(-kappa (x - 1/2))
    Eigen::VectorXcd e(nm), f(nl);
    for (Eigen::Index m = 0; m < nm; ++m) e[m] = tm.amp * std::exp(tm.kappa * (xp[m] - 0.5));
    for (Eigen::Index l = 0; l < nl; ++l) f[l] = std::exp(-tm.kappa * (x[l] - 0.5));
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m)
            if (mask(m, l) == mask_value) K(m, l) += e[m] * f[l];
}

namespace {
// exp(e) for the small exponent corrections of the recurrences
inline cdouble exp_small(cdouble e) {
    if (std::abs(e.real()) + std::abs(e.imag()) > 1e-3) return std::exp(e);
    return 1.0 + e * (1.0 + e * (0.5 + e * (1.0 / 6.0 + e * (1.0 / 24.0 + e / 120.0))));
}
}  // namespace

void SmithKernel::fill(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::MatrixXcd& K, Eigen::MatrixXcd& D, KernelStats& stats) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    K.setZero(nm, nl);
    Eigen::MatrixXi side(nm, nl);
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            const double z = xp[m] - x[l];
            if (z == 0.0) throw InvalidArgument("kernel: collocation point coincides with a vortex");
            side(m, l) = z > 0 ? 2 : 1;
        }
    const double tau_abs = (kTwoPi / s_) / std::sqrt(1.0 - mx2_);
    const double decay_rate = (kTwoPi / s_) * B_ * cos_ / (1.0 - mx2_);  // Re kappa per unit |rho| / (2pi/s)
    long terms = 0;
    double err = 0.0;
    std::vector<std::pair<int, int>> direct;  // entries summed term by term
    // entries close to the diagonal: both lattices' tails from the merged Hurwitz series
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            const double z = xp[m] - x[l];
            if (std::abs(z) < zh_min_) K(m, l) += tail_merged(side(m, l), z);
        }
    for (int li = 0; li < 2; ++li) {
        const Lattice& L = lat_[li];
        err = std::max(err, std::max(L.asym_error, L.hurwitz_error));
        // window: exact terms, every entry on its side
        for (int j = 0; j < L.window; ++j) {
            const double beta = beta_r(L.r0 - L.g * j);
            for (int wave = 1; wave <= 2; ++wave) add_separable(beta, wave, xp, x, side, wave, K);
            terms += 2;
        }
        const double zh = L.t_h / tau_abs;
        for (int wave = 1; wave <= 2; ++wave) {
            const int wi = wave - 1;
            direct.clear();
            double zmin = 1e300;
            for (Eigen::Index l = 0; l < nl; ++l)
                for (Eigen::Index m = 0; m < nm; ++m) {
                    if (side(m, l) != wave) continue;
                    const double z = xp[m] - x[l];
                    if (std::abs(z) < zh_min_) continue;  // done above
                    if (std::abs(z) < zh) {
                        K(m, l) += tail_hurwitz(L, wave, z);
                    } else {
                        direct.emplace_back(static_cast<int>(m), static_cast<int>(l));
                        zmin = std::min(zmin, std::abs(z));
                    }
                }
            if (direct.empty()) continue;
            // Exact terms j >= window for the entries with |z| >= zh, until exp(-Re kappa |z|) < e^-39.
            // Exponentials by recurrence: kappa_j = kappa_lin |rho_j| + kappa_0 + kappa_c(u_j) with
            // |rho_j| = (2 pi/s)(j + a); the step is kappa_lin 2pi/s plus a small correction.
            const double re_first = decay_rate * L.a_tail * zmin;
            const long n_extra = std::min<long>(2000000, static_cast<long>(std::ceil(std::max(0.0, 39.0 - re_first) / (decay_rate * zmin))) + 1);
            const cdouble step = L.kappa_lin[wi] * (kTwoPi / s_);
            const double sw = wave == 1 ? -1.0 : 1.0;
            auto kappa_c = [&](double u) {  // -sw B cos (sqrt(1 - d^2 u^2) - 1)/u / (1 - Mx^2), no cancellation
                return sw * B_ * cos_ * delta_ * delta_ * u / ((1.0 + std::sqrt(1.0 - delta_ * delta_ * u * u)) * (1.0 - mx2_));
            };
            Eigen::VectorXcd e(nm), f(nl), es(nm), fs(nl);
            const long j0 = L.window;
            const double rho0 = (kTwoPi / s_) * (L.a + j0);
            const cdouble k0 = L.kappa_lin[wi] * rho0 + kappa0_ + kappa_c(1.0 / rho0);
            if (std::abs(k0.real()) + std::abs(step.real()) * n_extra > 1400.0) {
                // very long sums (extreme stagger or gap): plain per-entry exponentials
                for (long j = j0; j < j0 + n_extra; ++j) {
                    const double beta = beta_r(L.r0 - L.g * j);
                    const Term tm = term(beta, q_physical(beta), wave);
                    for (const auto& ml : direct) K(ml.first, ml.second) += tm.amp * std::exp(tm.kappa * (xp[ml.first] - x[ml.second]));
                    ++terms;
                }
                continue;
            }
            for (Eigen::Index m = 0; m < nm; ++m) {
                e[m] = std::exp(k0 * (xp[m] - 0.5));
                es[m] = std::exp(step * (xp[m] - 0.5));
            }
            for (Eigen::Index l = 0; l < nl; ++l) {
                f[l] = std::exp(-k0 * (x[l] - 0.5));
                fs[l] = std::exp(-step * (x[l] - 0.5));
            }
            cdouble kcv_prev = kappa_c(1.0 / rho0);
            for (long j = j0; j < j0 + n_extra; ++j) {
                if (j > j0) {
                    const double rho = (kTwoPi / s_) * (L.a + j);
                    const cdouble kcv = kappa_c(1.0 / rho);
                    const cdouble dk = kcv - kcv_prev;
                    kcv_prev = kcv;
                    for (Eigen::Index m = 0; m < nm; ++m) e[m] *= es[m] * exp_small(dk * (xp[m] - 0.5));
                    for (Eigen::Index l = 0; l < nl; ++l) f[l] *= fs[l] * exp_small(-dk * (x[l] - 0.5));
                }
                const double beta = beta_r(L.r0 - L.g * j);
                const cdouble amp = term(beta, q_physical(beta), wave).amp;
                for (const auto& ml : direct) K(ml.first, ml.second) += amp * e[ml.first] * f[ml.second];
                ++terms;
            }
        }
    }
    // shed vorticity wave
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) K(m, l) += wake(xp[m] - x[l]);
    double derr = 0.0;
    fill_log(xp, x, D, derr);
    stats.terms += terms;
    stats.truncation_error = std::max(stats.truncation_error, std::max(err, derr));
}

void SmithKernel::fill_log(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::MatrixXcd& D, double& err) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    D.setZero(nm, nl);
    if (lambda_ == 0.0) return;
    // D(z) = (1/(i pi)) (s/2pi) int_cut [T(q=-Bw) - T(q=+Bw)] dbeta - (s/2pi) sum_poles Res[T(S+) - T(-S+)]
    const double pref = s_ / kTwoPi;
    std::vector<std::pair<cdouble, cdouble>> expo;  // (weight * amp, kappa)
    auto add_cut = [&](int nphi, std::vector<std::pair<cdouble, cdouble>>& out) {
        out.clear();
        if (delta_ > 0.0) {
            for (int i = 0; i < nphi; ++i) {
                const double phi = (i + 0.5) * kPi / nphi;
                const double beta = beta_c_ + delta_ * std::cos(phi);
                const double w = delta_ * std::sin(phi);
                // (1/(i pi)) pref * (midpoint weight pi/nphi) * (dbeta/dphi = delta sin phi)
                const cdouble wt = cdouble(0.0, -1.0) * (pref * delta_ * std::sin(phi) / nphi);
                const Term a = term(beta, cdouble(-B_ * w, 0.0), 2);
                const Term b = term(beta, cdouble(B_ * w, 0.0), 2);
                out.push_back({a.amp * wt, a.kappa});
                out.push_back({-b.amp * wt, b.kappa});
            }
        }
        // poles of 1/N at beta_p = -lambda sin +- i lambda cos
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            const cdouble bp(-lambda_ * sin_, sgn * lambda_ * cos_);
            const cdouble rho = bp - beta_c_;
            const cdouble Sp = B_ * rho * std::sqrt(1.0 - delta_ * delta_ / (rho * rho));
            const cdouble dN = 2.0 * (bp + lambda_ * sin_);
            for (int br = -1; br <= 1; br += 2) {
                const cdouble q = kI * (double(br) * Sp);
                // residue of T at the pole: (T * N)(bp) / N'(bp); T*N = c*N*(...)/s
                const double sw = 1.0;
                const cdouble W = lambda_ + bp * sin_;
                const cdouble alpha = (mach_ * mach_ * cos_ * W + sw * q) / (1.0 - mx2_);
                const cdouble cN = (sw * (bp + lambda_ * sin_) - bp * lambda_ * cos_ / q) / 2.0;
                const cdouble amp = cN * (bp * cos_ - alpha * sin_) / s_ / dN;
                const cdouble kap = kI * (alpha * cos_ + bp * sin_);
                out.push_back({-pref * double(br) * amp, kap});
            }
        }
    };
    auto eval = [&](const std::vector<std::pair<cdouble, cdouble>>& ex, double z) {
        cdouble acc = 0.0;
        for (const auto& e : ex) acc += e.first * std::exp(e.second * z);
        return acc;
    };
    // choose the cut resolution by doubling until the extreme |z| agree
    double zext = 0.0;
    for (Eigen::Index m = 0; m < nm; ++m)
        for (Eigen::Index l = 0; l < nl; ++l) zext = std::max(zext, std::abs(xp[m] - x[l]));
    int nphi = 4;
    std::vector<std::pair<cdouble, cdouble>> ex1, ex2;
    add_cut(nphi, ex1);
    double diff = 0.0;
    for (int it = 0; it < 12; ++it) {
        add_cut(2 * nphi, ex2);
        diff = 0.0;
        double mag = 1e-300;
        for (double z : {zext, -zext, 0.5 * zext, -0.5 * zext}) {
            const cdouble v1 = eval(ex1, z), v2 = eval(ex2, z);
            diff = std::max(diff, std::abs(v1 - v2));
            mag = std::max(mag, std::abs(v2));
        }
        nphi *= 2;
        ex1.swap(ex2);
        if (diff <= 1e-14 * mag || delta_ == 0.0) {
            diff /= mag;
            break;
        }
    }
    err = std::max(err, diff);
    // D(z) = sum_i w_i exp(kappa_i z): when every |kappa_i z| is small, its Taylor series is the
    // cheapest exact evaluation; otherwise separable exponentials
    double kmax = 0.0;
    for (const auto& e : ex1) kmax = std::max(kmax, std::abs(e.second));
    const double kz = kmax * zext;
    if (kz <= 3.0) {
        int nk = 1;
        double term = 1.0;
        while (term > 1e-18 && nk < 60) {
            term *= kz / nk;
            ++nk;
        }
        std::vector<cdouble> taylor(static_cast<std::size_t>(nk), 0.0);
        for (const auto& e : ex1) {
            cdouble pk = e.first;
            for (int k = 0; k < nk; ++k) {
                taylor[static_cast<std::size_t>(k)] += pk;
                pk *= e.second / static_cast<double>(k + 1);
            }
        }
        for (Eigen::Index l = 0; l < nl; ++l)
            for (Eigen::Index m = 0; m < nm; ++m) {
                const double z = xp[m] - x[l];
                cdouble acc = 0.0;
                for (int k = nk; k-- > 0;) acc = acc * z + taylor[static_cast<std::size_t>(k)];
                D(m, l) = acc;
            }
        return;
    }
    for (const auto& e : ex1) {
        Eigen::VectorXcd ev(nm), fv(nl);
        for (Eigen::Index m = 0; m < nm; ++m) ev[m] = e.first * std::exp(e.second * (xp[m] - 0.5));
        for (Eigen::Index l = 0; l < nl; ++l) fv[l] = std::exp(-e.second * (x[l] - 0.5));
        D.noalias() += ev * fv.transpose();
    }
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

cdouble SmithKernel::log_coefficient(double z) const {
    Eigen::VectorXd xp(1), x(1);
    xp[0] = z;
    x[0] = 0.0;
    Eigen::MatrixXcd D;
    double err = 0.0;
    fill_log(xp, x, D, err);
    return D(0, 0);
}

cdouble SmithKernel::log_coefficient_series(double z) const {
    // D(z) = -(s/2pi) exp(z kappa0) sum_g sum_{n>=1} P_n(z) (z kappa_lin)^(n-1) / (n-1)!
    cdouble acc = 0.0;
    for (const Lattice& L : lat_) {
        const int Ls = L.n_asym + 1;
        const cdouble y = z * L.kappa_lin[1];
        cdouble yp = 1.0;  // y^(n-1)/(n-1)!
        for (int n = 1; n < Ls; ++n) {
            cdouble Pn = 0.0, zp = 1.0;
            for (int p = 0; p <= n; ++p) {
                Pn += L.P[1][n * Ls + p] * zp;
                zp *= z;
            }
            acc += Pn * yp;
            yp *= y / static_cast<double>(n);
        }
    }
    return -(s_ / kTwoPi) * std::exp(z * kappa0_) * acc;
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
