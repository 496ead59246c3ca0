// Smith kernel: asymptotic (Hurwitz-zeta) tails beyond the window of exact harmonics - the
// asymptotic series, their per-thread lambda = 1 cache, the Hurwitz power series and the merged
// near-field tails.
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

namespace {
// H[p][k] += sum_{n = max(p, 1)}^{Ls-1} P[n][p] Z[n][k] for k < min(KZ, K + 5 - p) (real and
// imaginary parts of P separately)
TF_KERNEL_INLINE void hurwitz_products_body(const double* __restrict Pr, const double* __restrict Pi, const double* __restrict Z,
                                            int Ls, int KZp, int K, double* __restrict Hr, double* __restrict Hi) {
    // row p of H accumulated over n in registers, eight k at a time (rows padded to KZp, a
    // multiple of 8)
    for (int p = 0; p < Ls; ++p) {
        const int kend = std::min(KZp, K + 5 - p);
        const int n0 = std::max(p, 1);
        for (int k0 = 0; k0 < kend; k0 += 8) {
            v4d ar0 = {0, 0, 0, 0}, ar1 = ar0, ai0 = ar0, ai1 = ar0;
            for (int n = n0; n < Ls; ++n) {
                const double pr = Pr[static_cast<std::size_t>(n) * Ls + p], pi = Pi[static_cast<std::size_t>(n) * Ls + p];
                const double* zr = Z + static_cast<std::size_t>(n) * KZp + k0;
                v4d z0, z1;
                std::memcpy(&z0, zr, sizeof z0);
                std::memcpy(&z1, zr + 4, sizeof z1);
                ar0 += pr * z0;
                ar1 += pr * z1;
                ai0 += pi * z0;
                ai1 += pi * z1;
            }
            double* hr = Hr + static_cast<std::size_t>(p) * KZp + k0;
            double* hi = Hi + static_cast<std::size_t>(p) * KZp + k0;
            std::memcpy(hr, &ar0, sizeof ar0);
            std::memcpy(hr + 4, &ar1, sizeof ar1);
            std::memcpy(hi, &ai0, sizeof ai0);
            std::memcpy(hi + 4, &ai1, sizeof ai1);
        }
    }
}
// c[p + k] += mt[k] H[p][k] for k < min(KZ, K + 5 - p), split real/imaginary arrays
TF_KERNEL_INLINE void hurwitz_assemble_body(const double* __restrict Hr, const double* __restrict Hi, const double* __restrict mtr,
                                            const double* __restrict mti, int Ls, int KZ, int KZp, int K, double* __restrict cr,
                                            double* __restrict ci) {
    for (int p = 0; p < Ls; ++p) {
        const int kend = std::min(KZ, K + 5 - p);
        const double* hr = Hr + static_cast<std::size_t>(p) * KZp;
        const double* hi = Hi + static_cast<std::size_t>(p) * KZp;
        double* __restrict outr = cr + p;
        double* __restrict outi = ci + p;
        for (int k = 0; k < kend; ++k) {
            outr[k] += mtr[k] * hr[k] - mti[k] * hi[k];
            outi[k] += mtr[k] * hi[k] + mti[k] * hr[k];
        }
    }
}
TF_DISPATCH(hurwitz_assemble, (const double* Hr, const double* Hi, const double* mtr, const double* mti, int Ls, int KZ, int KZp, int K, double* cr, double* ci),
            (Hr, Hi, mtr, mti, Ls, KZ, KZp, K, cr, ci))

TF_DISPATCH(hurwitz_products, (const double* Pr, const double* Pi, const double* Z, int Ls, int KZp, int K, double* Hr, double* Hi), (Pr, Pi, Z, Ls, KZp, K, Hr, Hi))
}  // namespace

void SmithKernel::ensure_tails() const {
    if (tails_ready_) return;
    setup_tail(lat_[0]);
    setup_tail(lat_[1]);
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
    tails_ready_ = true;
}

void SmithKernel::near_tail(const double* z, int n, cdouble* out) const {
    // both lattices' Hurwitz tails for every point with |z| < zh_min, one side (wave) at a time,
    // vectorised over the points: exp(z kappa0) (sum_L P0 exp(-t a') / (1 - exp(-t)) + reg(z) +
    // log|z| lg(z)) with the merged regular and log power series; the exponentials by cexp_many
    // per-thread scratch (no reentrancy: this function calls nothing that uses it)
    thread_local std::vector<double> zz, xr, xi, er, ei, pr, pi, ar, ai, br, bi;
    thread_local std::vector<int> idx;
    // order of the Taylor series of 1 - exp(-t) for |t| < 1/2: remainder 2^-J / J! below 1e-20
    // times series_tol / 1e-13 (J = 17 at the default)
    int jmax = 17;
    {
        const double bound = 1e-20 * std::exp(series_slack_);
        double rem = 1.0;  // 2^-J / J! for J = jmax - 1
        for (int j = 1; j <= jmax - 1; ++j) rem *= 0.5 / j;
        while (jmax > 4 && rem <= bound) {
            rem *= 2.0 * (jmax - 1);  // -> 2^-(J-1) / (J-1)!
            --jmax;
        }
    }
    for (int wave = 1; wave <= 2; ++wave) {
        const int wi = wave - 1;
        idx.clear();
        for (int i = 0; i < n; ++i)
            if (std::abs(z[i]) < zh_min_ && (z[i] > 0) == (wave == 2)) idx.push_back(i);
        const std::size_t m = idx.size();
        if (m == 0) continue;
        zz.resize(m);
        for (std::size_t k = 0; k < m; ++k) zz[k] = z[idx[k]];
        for (auto* v : {&xr, &xi, &er, &ei, &pr, &pi, &ar, &ai, &br, &bi}) v->assign(m, 0.0);
        for (const Lattice& L : lat_) {
            const cdouble tau = -L.kappa_lin[wi] * (kTwoPi / s_);  // t = tau z
            const cdouble P0 = L.P0[wi];
            // numerator exp(-t a')
            for (std::size_t k = 0; k < m; ++k) {
                xr[k] = -tau.real() * L.a_tail * zz[k];
                xi[k] = -tau.imag() * L.a_tail * zz[k];
            }
            cexp_many(xr.data(), xi.data(), m, er.data(), ei.data());
            // 1 - exp(-t): exp(-t) where |t| >= 1/2 (no cancellation), else the Taylor series
            // t (1 - t/2 (1 - t/3 (1 - ...))) to t^jmax
            for (std::size_t k = 0; k < m; ++k) {
                xr[k] = -tau.real() * zz[k];
                xi[k] = -tau.imag() * zz[k];
            }
            cexp_many(xr.data(), xi.data(), m, br.data(), bi.data());  // br, bi: scratch here
            for (std::size_t k = 0; k < m; ++k) {
                ar[k] = 1.0;  // ar, ai: scratch here
                ai[k] = 0.0;
            }
            for (int j = jmax; j >= 2; --j) {
                const double inv = 1.0 / j;
                for (std::size_t k = 0; k < m; ++k) {  // t = -x
                    const double nr = 1.0 + inv * (xr[k] * ar[k] - xi[k] * ai[k]);
                    const double ni = inv * (xr[k] * ai[k] + xi[k] * ar[k]);
                    ar[k] = nr;
                    ai[k] = ni;
                }
            }
            for (std::size_t k = 0; k < m; ++k) {
                const double tr = -xr[k], ti = -xi[k];
                const bool small = tr * tr + ti * ti < 0.25;
                const double dr = small ? tr * ar[k] - ti * ai[k] : 1.0 - br[k];
                const double di = small ? tr * ai[k] + ti * ar[k] : -bi[k];
                const cdouble q = P0 * cdouble(er[k], ei[k]) / cdouble(dr, di);
                pr[k] += q.real();
                pi[k] += q.imag();
            }
            std::fill(ar.begin(), ar.end(), 0.0);
            std::fill(ai.begin(), ai.end(), 0.0);
            std::fill(br.begin(), br.end(), 0.0);
            std::fill(bi.begin(), bi.end(), 0.0);
        }
        // power series of both lattices' merged tails
        const auto& c = merged_c_[wi];
        const auto& d = merged_d_[wi];
        for (std::size_t j = c.size(); j-- > 0;) {
            const double cr = c[j].real(), ci = c[j].imag(), dr = d[j].real(), di = d[j].imag();
            for (std::size_t k = 0; k < m; ++k) {
                ar[k] = ar[k] * zz[k] + cr;
                ai[k] = ai[k] * zz[k] + ci;
                br[k] = br[k] * zz[k] + dr;
                bi[k] = bi[k] * zz[k] + di;
            }
        }
        for (std::size_t k = 0; k < m; ++k) {
            xr[k] = kappa0_.real() * zz[k];
            xi[k] = kappa0_.imag() * zz[k];
        }
        cexp_many(xr.data(), xi.data(), m, er.data(), ei.data());
        for (std::size_t k = 0; k < m; ++k) {
            const double lz = std::log(std::abs(zz[k]));
            const cdouble v = cdouble(pr[k] + ar[k] + lz * br[k], pi[k] + ai[k] + lz * bi[k]);
            out[idx[k]] += cdouble(er[k], ei[k]) * v;
        }
    }
}

void SmithKernel::asymptotic_series(int g, int na, std::vector<cdouble> Pout[2]) const {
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
        // P[n][p] = [u^n] (A kc^p / p!)
        std::vector<cdouble>& P = Pout[wi];
        P.assign(static_cast<std::size_t>(Ls * Ls), 0.0);
        // kc is odd in u (S is even), so A kc^p starts at u^p and the product below skips the
        // zeros of both factors
        Series Sp = A, Sn(Ls);
        for (int p = 0; p < Ls; ++p) {
            for (int n = p; n < Ls; ++n) P[n * Ls + p] = Sp[n];
            if (p + 1 == Ls) break;
            const double inv_p1 = 1.0 / (p + 1.0);
            for (int n = 0; n < Ls; ++n) Sn[n] = 0.0;
            for (int i = p; i < Ls; ++i) {
                const cdouble a = Sp[i] * inv_p1;
                for (int j = 1; i + j < Ls; j += 2) Sn[i + j] += a * kcw[j];
            }
            std::swap(Sp, Sn);
        }
    }
}

const std::vector<cdouble>* SmithKernel::unit_asymptotic_series(int g, int na, int& Lh) const {
    // the lambda = 1 series per geometry and side (to order >= 14, the largest order the window
    // of 16 acoustic radii needs), cached per thread; P[n][p](lambda) = lambda^(n+p) P[n][p](1)
    struct Entry {
        double s = 0, th = 0, M = -1;
        int g = 0, na = -1;
        std::vector<cdouble> P[2];
    };
    thread_local Entry cache[32];
    thread_local int next = 0;
    const int na_hat = std::max(na, kMaxAsymOrder);  // (a function of the request: results independent of the cache state)
    const Entry* hit = &cache_lookup(
        cache, next, [&](const Entry& e) { return e.na == na_hat && e.g == g && e.s == s_ && e.th == theta_ && e.M == mach_; },
        [&](Entry& e) {
            const SmithKernel unit(s_, theta_, mach_, 1.0, 1.0, false);
            e.na = na_hat;
            unit.asymptotic_series(g, e.na, e.P);
            e.s = s_;
            e.th = theta_;
            e.M = mach_;
            e.g = g;
        });
    Lh = hit->na + 1;
    return hit->P;
}

void SmithKernel::setup_tail(Lattice& L) const {
    const int g = L.g;
    const double rho_first = (kTwoPi / s_) * L.a_tail;
    const double ratio = r_sing_ / rho_first;  // <= 1 / window_radii_
    int na = 0;
    if (ratio > 0.0) na = std::min(40, std::max(2, static_cast<int>(std::ceil(-(38.0 - series_slack_) / std::log(ratio)))));
    L.n_asym = na;
    const int Ls = na + 1;
    // the asymptotic coefficients (independent of sigma): P[n][p] = lambda^(n+p) P1[n Lh + p]
    // from the lambda = 1 series P1 of order Lh - 1 >= na
    int Lh = 0;
    const std::vector<cdouble>* P1 = unit_asymptotic_series(g, na, Lh);
    double lp[2 * 41];  // lambda^k, k <= 2 na (na <= 40)
    lp[0] = 1.0;
    for (int k = 1; k < 2 * Ls; ++k) lp[k] = lp[k - 1] * lambda_;
    for (int wave = 1; wave <= 2; ++wave) {
        const double sw = wave == 1 ? -1.0 : 1.0;
        const int wi = wave - 1;
        L.kappa_lin[wi] = (kI * (g * sin_) - sw * B_ * cos_) / (1.0 - mx2_);
        L.P0[wi] = P1[wi][0];
    }
    {
        // estimate of the truncation of the asymptotic expansion (relative to |A0|)
        const std::vector<cdouble>& P = P1[1];
        double last = 0.0;
        for (int p = 0; p <= na; ++p) last = std::max(last, std::sqrt(std::norm(P[static_cast<std::size_t>(na * Lh + p)])) * lp[na + p]);
        const double scale = std::pow(s_ / (kTwoPi * L.a_tail), na) * ratio;
        L.asym_error = std::abs(P[0]) > 0 ? last * scale / std::abs(P[0]) : 0.0;
    }
    // Hurwitz data
    const double ap = L.a_tail;
    // Hurwitz series in t: converges like (|t|/2pi)^k; its terms grow like exp(|t| a') before they
    // cancel, so |t| is kept below 4/a' (at most a factor e^4 of cancellation)
    L.t_h = std::min(2.5, 4.0 / ap);
    // (the zeta(-m, a') grow like a'^m / m, so the terms also behave like (a' |t|)^k / k! <= 4^k / k!)
    // (the exponents 38 (na above), 37 and 33 here and 35 in the direct tails are those of the
    // default series_tol 1e-13; a looser series_tol lowers each by log(series_tol / 1e-13), the
    // member series_slack_)
    const int K = std::max(static_cast<int>(std::ceil(33.0 - series_slack_)),
                           static_cast<int>(std::ceil((37.0 - series_slack_) / std::log(kTwoPi / L.t_h))));
    // zeta(n-k, ap) for n-k in [-(K), na]
    const int zmin = -K, zmax = std::max(na, 2);
    thread_local std::vector<double> zeta;  // per-thread scratch
    zeta.resize(static_cast<std::size_t>(zmax - zmin + 1));  // every entry is written below
    zeta[static_cast<std::size_t>(1 - zmin)] = 0.0;             // m = 1 (replaced in Z)
    {
        // zeta(-k, a) = -B_{k+1}(a)/(k+1) for m = -k <= 0; m = 1 is the excluded term
        thread_local std::vector<double> bp;
        bp.resize(static_cast<std::size_t>(K) + 2);  // B_0 .. B_{K+1}, all written
        bernoulli_polynomials(K + 1, ap, bp.data());
        for (int m = zmin; m <= 0; ++m)
            zeta[static_cast<std::size_t>(m - zmin)] = -bp[static_cast<std::size_t>(1 - m)] / (1.0 - m);
        hurwitz_zeta_range(zmax, ap, &zeta[static_cast<std::size_t>(2 - zmin)]);
    }
    const double psi_a = digamma(ap);
    const double euler_gamma = 0.57721566490153286061;
    // Z[n][k] = zeta(n - k, a') (k != n - 1), psi(n) - psi(a') (k = n - 1); rows padded to KZp
    const int KZ = K + 1, KZp = (KZ + 7) / 8 * 8;
    thread_local std::vector<double> Z;
    Z.resize(static_cast<std::size_t>(Ls * KZp));  // rows n >= 1 are read (row 0 is not)
    {
        double harmonic = 0.0;  // H_{n-1}
        for (int n = 1; n < Ls; ++n) {
            if (n >= 2) harmonic += 1.0 / (n - 1);
            double* zr = &Z[static_cast<std::size_t>(n * KZp)];
            const double* zeta_n = &zeta[static_cast<std::size_t>(n - zmin)];  // zeta_n[-k] = zeta(n - k)
            for (int k = 0; k <= K; ++k) zr[k] = zeta_n[-k];
            for (int k = K + 1; k < KZp; ++k) zr[k] = 0.0;  // padding
            if (n - 1 <= K) zr[n - 1] = harmonic - euler_gamma - psi_a;
        }
    }
    for (int wave = 1; wave <= 2; ++wave) {
        const int wi = wave - 1;
        const cdouble tau = -L.kappa_lin[wi] * (kTwoPi / s_);
        const int MZ = K + 2 * Ls + 1;
        std::vector<cdouble>& c = L.c[wi];
        std::vector<cdouble>& d = L.d[wi];
        c.assign(static_cast<std::size_t>(MZ), 0.0);
        d.assign(static_cast<std::size_t>(MZ), 0.0);
        // (-tau)^k / k!
        thread_local std::vector<cdouble> mt;
        mt.resize(static_cast<std::size_t>(K + Ls + 1));
        mt[0] = 1.0;
        for (std::size_t k = 1; k < mt.size(); ++k) mt[k] = mt[k - 1] * (-tau) * (1.0 / static_cast<double>(k));
        const double zh_pow_k = std::pow(L.t_h / std::abs(tau), K);
        // c[p + k] += sum_n P[n][p] (s/2pi)^n mt[k] Z[n][k] with Z[n][k] = zeta(n - k, a') (k != n - 1)
        // or psi(n) - psi(a') (k = n - 1): H = P^T Z as two real matrix products, then
        // c[m] = sum_k mt[k] H[m - k][k]
        thread_local std::vector<double> Pr, Pi;  // [n * Ls + p], written and read for 1 <= n, p <= n only
        Pr.resize(static_cast<std::size_t>(Ls * Ls));
        Pi.resize(Pr.size());
        double sfac = 1.0;  // (s / 2pi)^n
        double herr = 0.0;
        for (int n = 1; n < Ls; ++n) {
            sfac *= s_ / kTwoPi;
            double pmax = 0.0;
            for (int p = 0; p <= n; ++p) {
                const cdouble Pnp = P1[wi][static_cast<std::size_t>(n * Lh + p)] * (lp[n + p] * sfac);
                Pr[static_cast<std::size_t>(n * Ls + p)] = Pnp.real();
                Pi[static_cast<std::size_t>(n * Ls + p)] = Pnp.imag();
                pmax = std::max(pmax, std::norm(Pnp));
                d[static_cast<std::size_t>(p + n - 1)] += -Pnp * mt[n - 1];
            }
            herr = std::max(herr, pmax * std::norm(mt[K] * zeta[static_cast<std::size_t>(n - K - zmin)]));
        }
        // H[p][k] = sum_{n >= max(p, 1)} P[n][p] Z[n][k] (P[n][p] = 0 for p > n); c[m] beyond
        // m = K + 4 is below the trimming threshold for |z| < z_h
        thread_local std::vector<double> Hr, Hi;
        Hr.resize(static_cast<std::size_t>(Ls * KZp));  // every entry that is read is written
        Hi.resize(Hr.size());
        hurwitz_products(Pr.data(), Pi.data(), Z.data(), Ls, KZp, K, Hr.data(), Hi.data());
        {
            thread_local std::vector<double> mtr, mti, cr, ci;
            mtr.resize(static_cast<std::size_t>(KZ));
            mti.resize(mtr.size());
            cr.assign(c.size(), 0.0);
            ci.assign(c.size(), 0.0);
            for (int k = 0; k < KZ; ++k) {
                mtr[static_cast<std::size_t>(k)] = mt[static_cast<std::size_t>(k)].real();
                mti[static_cast<std::size_t>(k)] = mt[static_cast<std::size_t>(k)].imag();
            }
            hurwitz_assemble(Hr.data(), Hi.data(), mtr.data(), mti.data(), Ls, KZ, KZp, K, cr.data(), ci.data());
            for (std::size_t m = 0; m < c.size(); ++m) c[m] += cdouble(cr[m], ci[m]);
        }
        if (wi == 1) L.hurwitz_error = std::sqrt(herr) * zh_pow_k;
        // drop trailing coefficients that cannot matter for |z| < z_h
        const double zh = L.t_h / std::abs(tau);
        const double zh2 = zh * zh;
        double scale = 0.0, zp = 1.0;
        for (std::size_t m = 0; m < c.size(); ++m, zp *= zh2)
            scale = std::max(scale, std::max(std::norm(c[m]), std::norm(d[m])) * zp);
        // (scanned upwards: zh^(2m) underflows to 0 for the largest m when zh is small, which
        // must drop those terms, not every term)
        std::size_t keep = 1;
        zp = 1.0;
        const double floor = 1e-38 * std::exp(2.0 * series_slack_) * scale;
        for (std::size_t m = 0; m < c.size(); ++m, zp *= zh2)
            if (std::max(std::norm(c[m]), std::norm(d[m])) * zp >= floor) keep = m + 1;
        c.resize(keep);
        d.resize(keep);
    }
}

double SmithKernel::series_error() const {
    double err = table_used_ ? table_->err : 0.0;
    if (tails_ready_)
        for (const Lattice& L : lat_) err = std::max(err, std::max(L.asym_error, L.hurwitz_error));
    return err;
}

cdouble SmithKernel::tail_hurwitz(const Lattice& L, int wave, double z) const {
    const int wi = wave - 1;
    const cdouble tau = -L.kappa_lin[wi] * (kTwoPi / s_);
    const cdouble t = tau * z;
    const cdouble A0 = L.P0[wi];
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

}  // namespace turboflutter::cascade::detail
