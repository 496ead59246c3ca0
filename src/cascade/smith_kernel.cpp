#include "cascade/smith_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "cascade/dispatch.hpp"
#include "cascade/special.hpp"
#include "turboflutter/core/error.hpp"
#include "core/constants.hpp"

namespace turboflutter::cascade::detail {

namespace {
using ::turboflutter::detail::kPi;
using ::turboflutter::detail::kTwoPi;
constexpr cdouble kI(0.0, 1.0);
// The window of exact harmonics reaches kWindowRadii acoustic radii (10 and 8 were measured: no
// faster); the asymptotic order the tail then needs, ceil(38 / log(kWindowRadii)) = 14, is below
// the order kept by the lambda = 1 cache.  From series_tol 1e-11 on the shorter asymptotic series
// make a window of kLooseWindowRadii cheaper (Table 6.1 p-k sweep at 1e-7: 2.4 % fewer
// instructions).
constexpr double kWindowRadii = 16.0;
constexpr double kLooseWindowRadii = 10.0;
constexpr int kMaxAsymOrder = 14;

// Truncated power series in u of length L.
using Series = std::vector<cdouble>;

// exp(z) - 1 without cancellation for small |z|
cdouble cexpm1(cdouble z) {
    const double x = z.real(), y = z.imag();
    const double sh = std::sin(0.5 * y);
    return {std::expm1(x) * std::cos(y) - 2.0 * sh * sh, std::exp(x) * std::sin(y)};
}

// cos(pi k (j + 1/2) / N) at [k N + j] = T_k at the Chebyshev nodes of the first kind (per thread)
const std::vector<double>& chebyshev_cos(int N) {
    thread_local std::vector<std::vector<double>> cache;
    if (static_cast<int>(cache.size()) <= N) cache.resize(static_cast<std::size_t>(N) + 1);
    auto& c = cache[static_cast<std::size_t>(N)];
    if (c.empty()) {
        c.resize(static_cast<std::size_t>(N) * N);
        for (int k = 0; k < N; ++k)
            for (int j = 0; j < N; ++j) c[static_cast<std::size_t>(k) * N + j] = std::cos(kPi * k * (j + 0.5) / N);
    }
    return c;
}

// Look-up in a small per-thread round-robin cache: the first entry with match(e), else the next
// slot refilled by fill(e) (the entries are functions of their keys: results do not depend on the
// cache state).
template <class Entry, int N, class Match, class Fill>
const Entry& cache_lookup(Entry (&cache)[N], int& next, Match match, Fill fill) {
    for (const Entry& e : cache)
        if (match(e)) return e;
    Entry& e = cache[next];
    next = (next + 1) % N;
    fill(e);
    return e;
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
        wake_factor_ = 0.5 * lambda_ * (1.0 - e2) / (1.0 + e2 - 2.0 * e1 * std::cos(a));
    } else {
        wake_factor_ = 0.0;
    }
    if (!with_lattices) return;  // the scalars only (the lambda = 1 series, sweep tables)
    lattice_offsets(lat_[0], +1);
    lattice_offsets(lat_[1], -1);
    ensure_tails();
}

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

bool SweepTable::matches_points(const double* zz, int n) const {
    return n == static_cast<int>(z.size()) && std::equal(z.begin(), z.end(), zz);
}

std::vector<double> SmithKernel::sweep_points(double gap_chord, double stagger, double mach, double reduced_frequency,
                                              const Eigen::Ref<const Eigen::VectorXd>& xp,
                                              const Eigen::Ref<const Eigen::VectorXd>& x) {
    const SmithKernel k(gap_chord, stagger, mach, reduced_frequency, 1.0, false);
    double zlen[2];
    long count[2];
    int nc[2];
    std::vector<double> zn;
    if (k.plan_nodes(xp, x, 0, zlen, count, nc, zn)) return zn;
    // fill_direct: every entry, column-major
    const Eigen::Index nm = xp.size(), nl = x.size();
    zn.resize(static_cast<std::size_t>(nm * nl));
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) zn[static_cast<std::size_t>(l * nm + m)] = xp[m] - x[l];
    return zn;
}

SweepTable SmithKernel::build_sweep_table(double gap_chord, double stagger, double mach, double reduced_frequency,
                                          const Eigen::Ref<const Eigen::VectorXd>& xp,
                                          const Eigen::Ref<const Eigen::VectorXd>& x) {
    SweepTable t = build_sweep_tails(gap_chord, stagger, mach, reduced_frequency,
                                     sweep_points(gap_chord, stagger, mach, reduced_frequency, xp, x));
    if (t.z.empty()) return t;
    // the log coefficient (independent of sigma) at the points and, for nodes, at the entries,
    // from the representation the fills use (converged for |z| <= the largest entry)
    const SmithKernel k(gap_chord, stagger, mach, reduced_frequency, 1.0, false);
    const Eigen::Index nm = xp.size(), nl = x.size();
    std::vector<double> ze(static_cast<std::size_t>(nm * nl));
    double zext = 0.0;
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            ze[static_cast<std::size_t>(l * nm + m)] = xp[m] - x[l];
            zext = std::max(zext, std::abs(xp[m] - x[l]));
        }
    const LogRep rep = k.log_rep(zext);
    t.err = std::max(t.err, rep.err);
    t.dr.resize(t.z.size());
    t.di.resize(t.z.size());
    k.log_values(rep, t.z.data(), t.z.size(), t.dr.data(), t.di.data());
    t.logabs.resize(t.z.size());
    for (std::size_t i = 0; i < t.z.size(); ++i) t.logabs[i] = std::log(std::abs(t.z[i]));
    if (t.z != ze) {
        t.der.resize(ze.size());
        t.dei.resize(ze.size());
        k.log_values(rep, ze.data(), ze.size(), t.der.data(), t.dei.data());
        t.kbase.resize(ze.size());
        const double C = k.cauchy_coefficient();
        for (std::size_t i = 0; i < ze.size(); ++i)
            t.kbase[i] = C / ze[i] + cdouble(t.der[i], t.dei[i]) * std::log(std::abs(ze[i]));
    }
    return t;
}

SweepTable SmithKernel::build_sweep_tails(double gap_chord, double stagger, double mach, double reduced_frequency,
                                          const std::vector<double>& z) {
    const SmithKernel k(gap_chord, stagger, mach, reduced_frequency, 1.0, false);  // scalars; sigma unused
    SweepTable t;
    t.s = gap_chord;
    t.theta = stagger;
    t.mach = mach;
    t.lambda = reduced_frequency;
    t.z = z;
    t.a_lo = k.tail_start();
    const std::size_t n = z.size();
    const double C = k.cauchy_coefficient();
    for (int li = 0; li < 2; ++li) {
        const int g = li == 0 ? 1 : -1;
        t.er[li].resize(n);
        t.ei[li].resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (z[i] == 0.0) throw InvalidArgument("kernel: collocation point coincides with a vortex");
            const double sw = z[i] > 0 ? 1.0 : -1.0;  // wave 2 at z > 0, wave 1 at z < 0
            const cdouble kl = (kI * (g * k.sin_) - sw * k.B_ * k.cos_) / (1.0 - k.mx2_);
            const cdouble e = kl * (kTwoPi / k.s_) * z[i];  // T_g ~ exp(e a') (Re e < 0)
            t.er[li][i] = e.real();
            t.ei[li][i] = e.imag();
        }
    }
    // F_g(z_i; a') at the Chebyshev nodes of [a_lo, a_lo + 1]; its nearest singularities are
    // those of the asymptotic series at a' = 0, so the degree starts from that Bernstein ellipse
    // (1e-14) and grows by half until the coefficient tail is below 1e-13 of C/|z| (the entries
    // are summed to 1e-12)
    const double w0 = 2.0 * t.a_lo + 1.0;  // a' = 0 mapped to [-1, 1] (at -w0)
    const int N0 = static_cast<int>(std::ceil(32.2 / std::log(w0 + std::sqrt(w0 * w0 - 1.0)))) + 2;
    std::vector<cdouble> F, T(n);
    for (int N = std::max(8, N0);; N += N / 2) {
        double err = 0.0, series = 0.0;
        for (int li = 0; li < 2; ++li) {
            const auto& ct = chebyshev_cos(N);
            F.assign(static_cast<std::size_t>(N) * n, 0.0);
            for (int kk = 0; kk < N; ++kk) {
                Lattice L;
                L.g = li == 0 ? 1 : -1;
                L.a = t.a_lo + 0.5 * (1.0 + ct[static_cast<std::size_t>(N + kk)]);
                L.window = 0;
                L.a_tail = L.a;
                k.setup_tail(L);
                series = std::max(series, std::max(L.asym_error, L.hurwitz_error));
                std::fill(T.begin(), T.end(), cdouble(0.0));
                long terms = 0;
                k.add_lattice_tail(L, z.data(), static_cast<int>(n), T.data(), terms, 0.0);
                for (std::size_t i = 0; i < n; ++i)
                    F[static_cast<std::size_t>(kk) * n + i] = std::exp(-cdouble(t.er[li][i], t.ei[li][i]) * L.a) * T[i];
            }
            t.cr[li].assign(static_cast<std::size_t>(N) * n, 0.0);
            t.ci[li].assign(static_cast<std::size_t>(N) * n, 0.0);
            for (int m = 0; m < N; ++m) {
                const double* row = &ct[static_cast<std::size_t>(m) * N];
                const double f = (m == 0 ? 1.0 : 2.0) / N;
                for (std::size_t i = 0; i < n; ++i) {
                    cdouble acc = 0.0;
                    for (int kk = 0; kk < N; ++kk) acc += F[static_cast<std::size_t>(kk) * n + i] * row[kk];
                    t.cr[li][static_cast<std::size_t>(m) * n + i] = (f * acc).real();
                    t.ci[li][static_cast<std::size_t>(m) * n + i] = (f * acc).imag();
                }
            }
            // error of T_g = exp(e a') F_g from the last two coefficients, relative to C/|z|
            for (std::size_t i = 0; i < n; ++i) {
                double tail = 0.0;
                for (int m = N - 2; m < N; ++m)
                    tail += std::hypot(t.cr[li][static_cast<std::size_t>(m) * n + i], t.ci[li][static_cast<std::size_t>(m) * n + i]);
                const double e_i = tail * std::exp(t.er[li][i] * t.a_lo) * std::abs(z[i]) / C;
                if (!(e_i <= err)) err = e_i;  // (a NaN propagates)
            }
        }
        t.n_cheb = N;
        t.err = std::max(series, err);
        if (!std::isfinite(err)) break;  // exp(-e a') overflowed (lambda ~ 40 and more): no table
        if (err <= 1e-13 || N >= 96) break;
    }
    bool finite = std::isfinite(t.err);
    for (int li = 0; li < 2 && finite; ++li)
        for (std::size_t k = 0; k < t.cr[li].size() && finite; ++k) finite = std::isfinite(t.cr[li][k]) && std::isfinite(t.ci[li][k]);
    if (!finite || t.err > 1e-11) {  // unusable: matches no point list, the solves sum the tails
        t.z.clear();
        t.err = 0.0;
    }
    return t;
}

namespace {
// ar[i] += sum_m tk[m] cr[m n + i], ai likewise (split arrays, vectorised over i)
TF_KERNEL_INLINE void cheb_sum_body(int N, std::size_t n, const double* __restrict tk, const double* __restrict cr,
                                    const double* __restrict ci, double* __restrict ar, double* __restrict ai) {
    for (int m = 0; m < N; ++m) {
        const double w = tk[m];
        const double* __restrict rr = cr + static_cast<std::size_t>(m) * n;
        const double* __restrict ri = ci + static_cast<std::size_t>(m) * n;
        for (std::size_t i = 0; i < n; ++i) {
            ar[i] += w * rr[i];
            ai[i] += w * ri[i];
        }
    }
}
TF_DISPATCH(cheb_sum, (int N, std::size_t n, const double* tk, const double* cr, const double* ci, double* ar, double* ai),
            (N, n, tk, cr, ci, ar, ai))
}  // namespace

void SmithKernel::table_tails(const double* z, int n, cdouble* out) const {
    (void)z;  // the table's own points (matches_points)
    const std::size_t nn = static_cast<std::size_t>(n);
    const int N = table_->n_cheb;
    thread_local std::vector<double> tk, xr, xi, pr, pi, ar, ai;  // per-thread scratch
    tk.resize(static_cast<std::size_t>(N));
    for (auto* v : {&xr, &xi, &pr, &pi, &ar, &ai}) v->resize(nn);
    for (int li = 0; li < 2; ++li) {
        const double ap = lat_[li].a_tail;
        const double x = std::min(1.0, std::max(-1.0, 2.0 * (ap - table_->a_lo) - 1.0));
        tk[0] = 1.0;
        if (N > 1) tk[1] = x;
        for (int m = 2; m < N; ++m) tk[static_cast<std::size_t>(m)] = 2.0 * x * tk[static_cast<std::size_t>(m - 1)] - tk[static_cast<std::size_t>(m - 2)];
        const double* cr = table_->cr[li].data();
        const double* ci = table_->ci[li].data();
        for (std::size_t i = 0; i < nn; ++i) {
            ar[i] = 0.0;
            ai[i] = 0.0;
            xr[i] = table_->er[li][i] * ap;
            xi[i] = table_->ei[li][i] * ap;
        }
        cheb_sum(N, nn, tk.data(), cr, ci, ar.data(), ai.data());
        cexp_many(xr.data(), xi.data(), nn, pr.data(), pi.data());
        for (std::size_t i = 0; i < nn; ++i) out[i] += cdouble(pr[i], pi[i]) * cdouble(ar[i], ai[i]);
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
    ensure_tails();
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
    {
        std::vector<double> zs;
        std::vector<Eigen::Index> at;
        for (Eigen::Index l = 0; l < nl; ++l)
            for (Eigen::Index m = 0; m < nm; ++m) {
                const double z = xp[m] - x[l];
                if (std::abs(z) < zh_min_) {
                    zs.push_back(z);
                    at.push_back(l * nm + m);
                }
            }
        std::vector<cdouble> near(zs.size(), 0.0);
        near_tail(zs.data(), static_cast<int>(zs.size()), near.data());
        for (std::size_t i = 0; i < zs.size(); ++i) K.data()[at[i]] += near[i];
    }
    err = series_error();
    for (int li = 0; li < 2; ++li) {
        const Lattice& L = lat_[li];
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
            // Exact terms j >= window for the entries with |z| >= zh, until exp(-Re kappa |z|) < e^-35.
            // Exponentials by recurrence: kappa_j = kappa_lin |rho_j| + kappa_0 + kappa_c(u_j) with
            // |rho_j| = (2 pi/s)(j + a); the step is kappa_lin 2pi/s plus a small correction.
            const double re_first = decay_rate * L.a_tail * zmin;
            const long n_extra = std::min<long>(2000000, static_cast<long>(std::ceil(std::max(0.0, 35.0 - series_slack_ - re_first) / (decay_rate * zmin))) + 1);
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

SmithKernel::LogRep SmithKernel::log_rep(double zext) const {
    // independent of sigma, and D(z; lambda) = lambda Dhat(lambda z): the lambda = 1
    // representation for |z| <= zc, zc = lambda zext rounded up to a power of 2^(1/4) (so that the
    // result does not depend on the cache state), is cached per thread and geometry, then scaled
    LogRep rep;
    if (lambda_ == 0.0) return rep;
    const double zhat = lambda_ * std::max(zext, 1e-3);  // (a single point at z = 0: any interval)
    const double zc = std::exp2(std::ceil(4.0 * std::log2(zhat)) / 4.0);
    struct Entry {
        double s = 0, th = 0, M = -1, zc = -1;
        LogRep rep;
    };
    thread_local Entry cache[32];
    thread_local int next = 0;
    const Entry* hit = &cache_lookup(
        cache, next, [&](const Entry& e) { return e.zc == zc && e.s == s_ && e.th == theta_ && e.M == mach_; },
        [&](Entry& e) {
            const SmithKernel unit(s_, theta_, mach_, 1.0, 1.0, false);
            e.zc = zc;
            e.rep = unit.log_rep_uncached(std::max(zc, zhat));
            e.s = s_;
            e.th = theta_;
            e.M = mach_;
        });
    const LogRep& u = hit->rep;
    rep.err = u.err;
    rep.w.resize(u.w.size());
    rep.k.resize(u.k.size());
    for (std::size_t i = 0; i < u.w.size(); ++i) {
        rep.w[i] = lambda_ * u.w[i];
        rep.k[i] = lambda_ * u.k[i];
    }
    rep.cheb.resize(u.cheb.size());
    for (std::size_t k = 0; k < u.cheb.size(); ++k) rep.cheb[k] = lambda_ * u.cheb[k];
    rep.cheb_half = u.cheb_half / lambda_;
    return rep;
}

SmithKernel::LogRep SmithKernel::log_rep_uncached(double zext) const {
    LogRep rep;
    if (lambda_ == 0.0) return rep;
    // D(z) = (1/(i pi)) (s/2pi) int_cut [T(q=-Bw) - T(q=+Bw)] dbeta - (s/2pi) sum_poles Res[T(S+) - T(-S+)]
    const double pref = s_ / kTwoPi;
    auto add_cut = [&](int nphi, LogRep& out) {
        out.w.clear();
        out.k.clear();
        if (delta_ > 0.0) {
            for (int i = 0; i < nphi; ++i) {
                const double phi = (i + 0.5) * kPi / nphi;
                const double beta = beta_c_ + delta_ * std::cos(phi);
                const double w = delta_ * std::sin(phi);
                // (1/(i pi)) pref * (midpoint weight pi/nphi) * (dbeta/dphi = delta sin phi)
                const cdouble wt = cdouble(0.0, -1.0) * (pref * delta_ * std::sin(phi) / nphi);
                const Term a = term(beta, cdouble(-B_ * w, 0.0), 2);
                const Term b = term(beta, cdouble(B_ * w, 0.0), 2);
                out.w.push_back(a.amp * wt);
                out.k.push_back(a.kappa);
                out.w.push_back(-b.amp * wt);
                out.k.push_back(b.kappa);
            }
        }
        // poles of 1/N at beta_p = -lambda sin +- i lambda cos; of the four (pole, branch) pairs
        // two have residues that vanish analytically: their rounding-level weights (~1e-17) are
        // dropped, since their exponents can grow like exp(2.2 lambda |z|) (at stagger 30 deg,
        // M = 0.9) and would swamp D(z) at large lambda |z|
        const std::size_t first_pole = out.w.size();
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
                out.w.push_back(-pref * double(br) * amp);
                out.k.push_back(kI * (alpha * cos_ + bp * sin_));
            }
        }
        double wmax = 0.0;
        for (std::size_t i = first_pole; i < out.w.size(); ++i) wmax = std::max(wmax, std::abs(out.w[i]));
        std::size_t kept = first_pole;
        for (std::size_t i = first_pole; i < out.w.size(); ++i)
            if (std::abs(out.w[i]) > 1e-12 * wmax) {
                out.w[kept] = out.w[i];
                out.k[kept] = out.k[i];
                ++kept;
            }
        out.w.resize(kept);
        out.k.resize(kept);
    };
    std::vector<double> xr, xi, er, ei;
    auto eval = [&](const LogRep& ex, double z) {
        const std::size_t m = ex.w.size();
        xr.resize(m);
        xi.resize(m);
        er.resize(m);
        ei.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            xr[i] = ex.k[i].real() * z;
            xi[i] = ex.k[i].imag() * z;
        }
        cexp_many(xr.data(), xi.data(), m, er.data(), ei.data());
        cdouble acc = 0.0;
        for (std::size_t i = 0; i < m; ++i) acc += ex.w[i] * cdouble(er[i], ei[i]);
        return acc;
    };
    // choose the cut resolution by doubling (from 16 nodes) until the extreme |z| agree
    int nphi = 16;
    LogRep ex2;
    add_cut(nphi, rep);
    double diff = 0.0;
    const double zs[4] = {zext, -zext, 0.5 * zext, -0.5 * zext};
    cdouble v1[4], v2[4];
    for (int i = 0; i < 4; ++i) v1[i] = eval(rep, zs[i]);
    for (int it = 0; it < 12; ++it) {
        add_cut(2 * nphi, ex2);
        diff = 0.0;
        double mag = 1e-300;
        for (int i = 0; i < 4; ++i) {
            v2[i] = eval(ex2, zs[i]);
            diff = std::max(diff, std::abs(v1[i] - v2[i]));
            mag = std::max(mag, std::abs(v2[i]));
            v1[i] = v2[i];
        }
        nphi *= 2;
        std::swap(rep.w, ex2.w);
        std::swap(rep.k, ex2.k);
        // the midpoint rule on the smooth periodic integrand converges geometrically (observed:
        // differences 1e-5, 1e-9, 4e-15, 1e-17 at 4/8, 8/16, 16/32, 32/64 points), so when the
        // coarser rule agrees to 1e-9 the finer one is accurate to about the square of that
        if (diff <= 1e-9 * mag || delta_ == 0.0) {
            diff = std::max(1e-16, 1e3 * (diff / mag) * (diff / mag));
            break;
        }
    }
    rep.err = diff;
    // D is entire (a finite sum of exponentials): its Chebyshev series on [-zext, zext] is the
    // cheapest evaluation at many points; degree doubled until the coefficients reach the rounding
    // level of the exponential sums (about 1e-14 of the largest), the trailing ones below 1e-15
    // dropped (and counted in the error)
    double kmax = 0.0;
    for (const auto& k : rep.k) kmax = std::max(kmax, std::abs(k));
    int N = std::max(16, static_cast<int>(std::ceil(1.5 * kmax * zext)) + 16);
    for (int attempt = 0; attempt < 5; ++attempt, N *= 2) {
        const auto& ct = chebyshev_cos(N);
        std::vector<cdouble> f(static_cast<std::size_t>(N));
        for (int j = 0; j < N; ++j) f[static_cast<std::size_t>(j)] = eval(rep, zext * ct[static_cast<std::size_t>(N + j)]);
        std::vector<cdouble> c(static_cast<std::size_t>(N), 0.0);
        double cmax = 0.0;
        for (int k = 0; k < N; ++k) {
            cdouble acc = 0.0;
            for (int j = 0; j < N; ++j) acc += f[static_cast<std::size_t>(j)] * ct[static_cast<std::size_t>(k * N + j)];
            c[static_cast<std::size_t>(k)] = acc * ((k == 0 ? 1.0 : 2.0) / N);
            cmax = std::max(cmax, std::abs(c[static_cast<std::size_t>(k)]));
        }
        const double tail = std::max(std::abs(c[static_cast<std::size_t>(N - 1)]), std::abs(c[static_cast<std::size_t>(N - 2)]));
        if (tail <= 1e-13 * cmax || attempt == 4) {
            std::size_t keep = c.size();
            double dropped = 0.0;
            while (keep > 1 && std::abs(c[keep - 1]) <= 1e-15 * cmax) dropped += std::abs(c[--keep]);
            c.resize(keep);
            rep.cheb = std::move(c);
            rep.cheb_half = zext;
            rep.err = std::max(rep.err, (dropped + (keep == static_cast<std::size_t>(N) ? tail : 0.0)) / cmax);
            break;
        }
    }
    return rep;
}

namespace {
// re + i im = sum_k c[k] T_k(z[i] / half) (Clenshaw), vectorisable over i; |z[i]| <= half
void clenshaw_many(const std::vector<cdouble>& c, double half, const double* z, std::size_t n, double* re, double* im) {
    thread_local std::vector<double> x, b2r, b2i;  // per-thread scratch
    x.resize(n);
    b2r.assign(n, 0.0);
    b2i.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = z[i] / half;
        re[i] = 0.0;  // b1
        im[i] = 0.0;
    }
    for (std::size_t k = c.size(); k-- > 1;) {
        const double cr = c[k].real(), ci = c[k].imag();
        for (std::size_t i = 0; i < n; ++i) {
            const double br = 2.0 * x[i] * re[i] - b2r[i] + cr, bi = 2.0 * x[i] * im[i] - b2i[i] + ci;
            b2r[i] = re[i];
            b2i[i] = im[i];
            re[i] = br;
            im[i] = bi;
        }
    }
    const double cr = c[0].real(), ci = c[0].imag();
    for (std::size_t i = 0; i < n; ++i) {
        re[i] = x[i] * re[i] - b2r[i] + cr;
        im[i] = x[i] * im[i] - b2i[i] + ci;
    }
}
}  // namespace

void SmithKernel::log_values(const LogRep& rep, const double* z, std::size_t n, double* re, double* im) const {
    for (std::size_t i = 0; i < n; ++i) re[i] = im[i] = 0.0;
    if (lambda_ == 0.0) return;
    // (log_rep gives every lambda > 0 its Chebyshev series)
    if (!rep.cheb.empty()) clenshaw_many(rep.cheb, rep.cheb_half, z, n, re, im);
}

void SmithKernel::fill_log(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::MatrixXcd& D, double& err) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    D.setZero(nm, nl);
    if (lambda_ == 0.0) return;
    double zext = 0.0;
    for (Eigen::Index m = 0; m < nm; ++m)
        for (Eigen::Index l = 0; l < nl; ++l) zext = std::max(zext, std::abs(xp[m] - x[l]));
    const LogRep rep = log_rep(zext);
    err = std::max(err, rep.err);
    const std::size_t ne = static_cast<std::size_t>(nm * nl);
    std::vector<double> z(ne), re(ne), im(ne);
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) z[static_cast<std::size_t>(l * nm + m)] = xp[m] - x[l];
    log_values(rep, z.data(), ne, re.data(), im.data());
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            const std::size_t i = static_cast<std::size_t>(l * nm + m);
            D(m, l) = cdouble(re[i], im[i]);
        }
}

namespace {
// e *= es exp(dk z) with the Taylor series of exp(dk z) to order O (a constant: the Horner loop
// unrolls and the loop over the points vectorises)
template <int O>
TF_KERNEL_INLINE void taylor_step(std::size_t n, double dkr, double dki, const double* __restrict z, double* __restrict er,
                                  double* __restrict ei, const double* __restrict esr, const double* __restrict esi) {
    for (std::size_t k = 0; k < n; ++k) {
        const double wr = dkr * z[k], wi = dki * z[k];
        // p = 1 + w (1 + w/2 (1 + ... (1 + w/O)))
        double pr = 1.0 + wr * (1.0 / O), pi = wi * (1.0 / O);
        for (int m = O - 1; m >= 1; --m) {
            const double inv = 1.0 / m;
            const double tr = (wr * pr - wi * pi) * inv, ti = (wr * pi + wi * pr) * inv;
            pr = 1.0 + tr;
            pi = ti;
        }
        const double fr = esr[k] * pr - esi[k] * pi, fi = esr[k] * pi + esi[k] * pr;
        const double nr = er[k] * fr - ei[k] * fi, ni = er[k] * fi + ei[k] * fr;
        er[k] = nr;
        ei[k] = ni;
    }
}
// One term of the direct tail sum for n points: e *= es (mode 1) or e *= es exp(dk z) (mode 2:
// the Taylor series of exp(dk z) to `order` (1..6) terms, chosen by the caller so that the
// remainder |dk z|^(order+1) / (order+1)! is below 2e-18 times series_tol / 1e-13; |dk z| < 1e-2
// needs at most the sixth order), then acc += amp e.  Split real/imaginary arrays, vectorised.
TF_KERNEL_INLINE void direct_step_body(std::size_t n, int mode, int order, double dkr, double dki, double ampr, double ampi, const double* __restrict z,
                 double* __restrict er, double* __restrict ei, const double* __restrict esr, const double* __restrict esi,
                 double* __restrict ar, double* __restrict ai) {
    if (mode == 2) {
        switch (order) {
            case 1: taylor_step<1>(n, dkr, dki, z, er, ei, esr, esi); break;
            case 2: taylor_step<2>(n, dkr, dki, z, er, ei, esr, esi); break;
            case 3: taylor_step<3>(n, dkr, dki, z, er, ei, esr, esi); break;
            case 4: taylor_step<4>(n, dkr, dki, z, er, ei, esr, esi); break;
            case 5: taylor_step<5>(n, dkr, dki, z, er, ei, esr, esi); break;
            default: taylor_step<6>(n, dkr, dki, z, er, ei, esr, esi); break;
        }
    } else if (mode == 1) {
        for (std::size_t k = 0; k < n; ++k) {
            const double nr = er[k] * esr[k] - ei[k] * esi[k], ni = er[k] * esi[k] + ei[k] * esr[k];
            er[k] = nr;
            ei[k] = ni;
        }
    }
    for (std::size_t k = 0; k < n; ++k) {
        ar[k] += ampr * er[k] - ampi * ei[k];
        ai[k] += ampr * ei[k] + ampi * er[k];
    }
}
TF_DISPATCH(direct_step, (std::size_t n, int mode, int order, double dkr, double dki, double ampr, double ampi, const double* z, double* er, double* ei, const double* esr, const double* esi, double* ar, double* ai), (n, mode, order, dkr, dki, ampr, ampi, z, er, ei, esr, esi, ar, ai))
}  // namespace

void SmithKernel::values(const double* z, int n, cdouble* out, long& terms) const {
    const std::size_t nn = static_cast<std::size_t>(n);
    thread_local std::vector<double> wr, wi_, vr, vi;  // exponents and exponentials, split (scratch)
    wr.resize(nn);
    wi_.resize(nn);
    vr.resize(nn);
    vi.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) {
        if (z[i] == 0.0) throw InvalidArgument("kernel: collocation point coincides with a vortex");
        // shed vorticity wave (z > 0): wake_factor exp(-i lambda z)
        wr[i] = 0.0;
        wi_[i] = z[i] > 0.0 ? -lambda_ * z[i] : 0.0;
    }
    cexp_many(wr.data(), wi_.data(), nn, vr.data(), vi.data());
    for (std::size_t i = 0; i < nn; ++i)
        out[i] = z[i] > 0.0 && wake_factor_ != 0.0 ? wake_factor_ * cdouble(vr[i], vi[i]) : cdouble(0.0);
    for (const Lattice& L : lat_) {
        for (int j = 0; j < L.window; ++j) {
            const double beta = beta_r(L.r0 - L.g * j);
            const cdouble q = q_physical(beta);
            const Term t1 = term(beta, q, 1), t2 = term(beta, q, 2);
            for (std::size_t i = 0; i < nn; ++i) {
                const cdouble x = (z[i] > 0 ? t2.kappa : t1.kappa) * z[i];
                wr[i] = x.real();
                wi_[i] = x.imag();
            }
            cexp_many(wr.data(), wi_.data(), nn, vr.data(), vi.data());
            for (std::size_t i = 0; i < nn; ++i) out[i] += (z[i] > 0 ? t2.amp : t1.amp) * cdouble(vr[i], vi[i]);
            terms += 2;
        }
    }
    if (table_ != nullptr && table_->matches_points(z, n)) {
        table_used_ = true;
        table_tails(z, n, out);
        return;
    }
    ensure_tails();
    near_tail(z, n, out);
    for (const Lattice& L : lat_) add_lattice_tail(L, z, n, out, terms, zh_min_);
}

void SmithKernel::add_lattice_tail(const Lattice& L, const double* z, int n, cdouble* out, long& terms,
                                   double skip_below) const {
    const double decay_rate = (kTwoPi / s_) * B_ * cos_ / (1.0 - mx2_);
    const double tau_abs = (kTwoPi / s_) / std::sqrt(1.0 - mx2_);
    thread_local std::vector<int> direct;  // per-thread scratch
    thread_local std::vector<double> buf;
    {
        const double zh = L.t_h / tau_abs;
        for (int wave = 1; wave <= 2; ++wave) {
            const int wi = wave - 1;
            const double sw = wave == 1 ? -1.0 : 1.0;
            direct.clear();
            for (int i = 0; i < n; ++i) {
                if ((z[i] > 0) != (wave == 2)) continue;
                const double az = std::abs(z[i]);
                if (az < skip_below) continue;  // (near_tail)
                if (az < zh)
                    out[i] += tail_hurwitz(L, wave, z[i]);
                else
                    direct.push_back(i);
            }
            if (direct.empty()) continue;
            // exact terms j >= window per point until exp(-Re kappa |z|) < e^-35; points in order of
            // increasing |z| need decreasing numbers of terms
            std::sort(direct.begin(), direct.end(), [&](int a, int b) { return std::abs(z[a]) < std::abs(z[b]); });
            const std::size_t nd = direct.size();
            thread_local std::vector<long> jend;
            jend.resize(nd);
            const long j0 = L.window;
            for (std::size_t k = 0; k < nd; ++k) {
                const double az = std::abs(z[direct[k]]);
                const double re_first = decay_rate * L.a_tail * az;
                jend[k] = j0 + std::min<long>(2000000, static_cast<long>(std::ceil(std::max(0.0, 35.0 - series_slack_ - re_first) / (decay_rate * az))) + 1);
            }
            auto kappa_c = [&](double u) {  // -sw B cos (sqrt(1 - d^2 u^2) - 1)/u / (1 - Mx^2), no cancellation
                return sw * B_ * cos_ * delta_ * delta_ * u / ((1.0 + std::sqrt(1.0 - delta_ * delta_ * u * u)) * (1.0 - mx2_));
            };
            const cdouble step = L.kappa_lin[wi] * (kTwoPi / s_);
            const double rho0 = (kTwoPi / s_) * (L.a + j0);
            const cdouble k0 = L.kappa_lin[wi] * rho0 + kappa0_ + kappa_c(1.0 / rho0);
            // split real/imaginary arrays: [z | e_re | e_im | es_re | es_im | acc_re | acc_im]
            buf.resize(7 * nd);  // every array is written before it is read
            double* zd = buf.data();
            double *er = zd + nd, *ei = er + nd, *esr = ei + nd, *esi = esr + nd, *ar = esi + nd, *ai = ar + nd;
            double zmax = 0.0;
            for (std::size_t k = 0; k < nd; ++k) {
                zd[k] = z[direct[k]];
                zmax = std::max(zmax, std::abs(zd[k]));
                ar[k] = (k0 * zd[k]).real();  // exponents (ar, ai are zeroed again below)
                ai[k] = (k0 * zd[k]).imag();
            }
            cexp_many(ar, ai, nd, er, ei);
            for (std::size_t k = 0; k < nd; ++k) {
                ar[k] = step.real() * zd[k];
                ai[k] = step.imag() * zd[k];
            }
            cexp_many(ar, ai, nd, esr, esi);
            for (std::size_t k = 0; k < nd; ++k) ar[k] = ai[k] = 0.0;
            cdouble kcv_prev = kappa_c(1.0 / rho0);
            std::size_t active = nd;
            // remainder bound of the Taylor step (direct_step) for this series_tol
            const double taylor_bound = 2e-18 * std::exp(series_slack_);
            for (long j = j0; active > 0; ++j) {
                while (active > 0 && jend[active - 1] <= j) --active;
                if (active == 0) break;
                cdouble dk = 0.0;
                int mode = j > j0 ? 2 : 0;  // 0: e as is, 1: e *= es, 2: e *= es exp(dk z)
                int order = 6;
                if (j > j0) {
                    const double rho = (kTwoPi / s_) * (L.a + j);
                    const cdouble kcv = kappa_c(1.0 / rho);
                    dk = kcv - kcv_prev;
                    kcv_prev = kcv;
                    if ((std::abs(dk.real()) + std::abs(dk.imag())) * zmax > 1e-2) {  // rare: exact step
                        for (std::size_t k = 0; k < active; ++k) {
                            const cdouble v = cdouble(er[k], ei[k]) * cdouble(esr[k], esi[k]) * std::exp(dk * zd[k]);
                            er[k] = v.real();
                            ei[k] = v.imag();
                        }
                        mode = 0;
                    } else if (dk == 0.0) {
                        mode = 1;
                    } else {
                        // the active points are those of smallest |z| (sorted)
                        const double x = (std::abs(dk.real()) + std::abs(dk.imag())) * std::abs(zd[active - 1]);
                        double rem = x;  // x^(m+1) / (m+1)!
                        for (order = 1; order < 6; ++order) {
                            rem *= x / (order + 1);
                            if (rem <= taylor_bound) break;
                        }
                    }
                }
                const double beta = beta_c_ + L.g * (kTwoPi / s_) * (L.a + static_cast<double>(j));  // = beta_r(r0 - g j)
                const cdouble amp = tail_amplitude(beta, wave);
                direct_step(active, mode, order, dk.real(), dk.imag(), amp.real(), amp.imag(), zd, er, ei, esr, esi, ar, ai);
                ++terms;
            }
            for (std::size_t k = 0; k < nd; ++k) out[direct[k]] += cdouble(ar[k], ai[k]);
        }
    }
}
namespace {
// Bernstein-ellipse parameter of the point w (complex) for the interval [-1, 1]
double bernstein_rho(cdouble w) {
    const cdouble r = std::sqrt(w - 1.0) * std::sqrt(w + 1.0);
    return std::max(std::abs(w + r), std::abs(w - r));
}

// cos(pi k (j + 1/2) / N), k, j < N (row k), cached per thread
}  // namespace

namespace {
// Barycentric interpolation from the first-kind Chebyshev nodes of each side to the entries of a
// collocation matrix, with log|z| and 1/z of the entries; cached per thread (the collocation
// point sets and node counts repeat from solve to solve; see interp_plan for the bounds).
struct InterpPlan {
    Eigen::Index nm = 0, nl = 0;
    Eigen::VectorXd xp, x;  // the point sets (compared exactly on lookup)
    int nc[2] = {0, 0};
    double zlen[2] = {0.0, 0.0};
    std::uint64_t hash = 0;
    std::vector<std::uint32_t> idx[2];  // entry index l * nm + m of the entries of each side
    std::vector<double> M[2];           // M[si][j * n_side + k]: weight of node j at entry k
    std::vector<double> logabs, invz;   // per entry
};

std::uint64_t hash_points(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](double v) {
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        h = (h ^ b) * 1099511628211ull;
    };
    for (Eigen::Index i = 0; i < xp.size(); ++i) mix(xp[i]);
    for (Eigen::Index i = 0; i < x.size(); ++i) mix(x[i]);
    return h;
}

const InterpPlan& interp_plan(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                              const int nc[2], const double zlen[2]) {
    thread_local std::vector<InterpPlan> cache;  // oldest first
    const std::uint64_t h = hash_points(xp, x);
    for (const InterpPlan& p : cache)
        if (p.hash == h && p.nm == xp.size() && p.nl == x.size() && p.nc[0] == nc[0] && p.nc[1] == nc[1] &&
            p.zlen[0] == zlen[0] && p.zlen[1] == zlen[1] && p.xp == xp && p.x == x)
            return p;
    InterpPlan p;
    p.nm = xp.size();
    p.nl = x.size();
    p.xp = xp;
    p.x = x;
    p.hash = h;
    const std::size_t ne = static_cast<std::size_t>(p.nm * p.nl);
    p.logabs.resize(ne);
    p.invz.resize(ne);
    for (int si = 0; si < 2; ++si) {
        p.nc[si] = nc[si];
        p.zlen[si] = zlen[si];
    }
    for (Eigen::Index l = 0; l < p.nl; ++l)
        for (Eigen::Index m = 0; m < p.nm; ++m) {
            const std::size_t i = static_cast<std::size_t>(l * p.nm + m);
            const double z = xp[m] - x[l];
            p.logabs[i] = std::log(std::abs(z));
            p.invz[i] = 1.0 / z;
            p.idx[z > 0 ? 1 : 0].push_back(static_cast<std::uint32_t>(i));
        }
    for (int si = 0; si < 2; ++si) {
        const int N = nc[si];
        const std::size_t n = p.idx[si].size();
        if (N == 0 || n == 0) continue;
        std::vector<double> node(static_cast<std::size_t>(N)), bw(static_cast<std::size_t>(N));
        const double* cosrow = &chebyshev_cos(N)[static_cast<std::size_t>(N)];  // the nodes' own table
        for (int j = 0; j < N; ++j) {
            node[static_cast<std::size_t>(j)] = cosrow[j];
            bw[static_cast<std::size_t>(j)] = (j % 2 == 0 ? 1.0 : -1.0) * std::sin(kPi * (j + 0.5) / N);
        }
        auto& M = p.M[si];
        M.assign(static_cast<std::size_t>(N) * n, 0.0);
        std::vector<double> t(static_cast<std::size_t>(N));
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t i = p.idx[si][k];
            const double z = xp[static_cast<Eigen::Index>(i % p.nm)] - x[static_cast<Eigen::Index>(i / p.nm)];
            const double w = 2.0 * std::abs(z) / zlen[si] - 1.0;
            double sum = 0.0;
            int hit = -1;
            for (int j = 0; j < N; ++j) {
                const double d = w - node[static_cast<std::size_t>(j)];
                if (d == 0.0) {
                    hit = j;
                    break;
                }
                t[static_cast<std::size_t>(j)] = bw[static_cast<std::size_t>(j)] / d;
                sum += t[static_cast<std::size_t>(j)];
            }
            for (int j = 0; j < N; ++j)
                M[static_cast<std::size_t>(j) * n + k] = hit >= 0 ? (j == hit ? 1.0 : 0.0) : t[static_cast<std::size_t>(j)] / sum;
        }
    }
    // at most 16 plans and 512k weights (4 MB) in all are kept, the oldest dropped first (a
    // blade row's strips cycle through a dozen geometries, and so node counts); a larger plan
    // (hundreds of collocation points) lives in one slot that the next large plan overwrites
    constexpr std::size_t kMaxWeights = std::size_t(1) << 19;
    const std::size_t weights = p.M[0].size() + p.M[1].size();
    if (weights > kMaxWeights) {
        thread_local InterpPlan large;
        large = std::move(p);
        return large;
    }
    auto total = [&] {
        std::size_t t = 0;
        for (const InterpPlan& q : cache) t += q.M[0].size() + q.M[1].size();
        return t;
    };
    while (!cache.empty() && (cache.size() >= 16 || total() + weights > kMaxWeights)) cache.erase(cache.begin());
    cache.push_back(std::move(p));
    return cache.back();
}

// y_c[k] = sum_j M[j n + k] v_c[j] for four node vectors at once, vectorised over the entries
// y_c[k] = sum_j M[j n + k] v[C j + c] for the C channels c (sixteen entries at a time for two
// channels, eight for more, the sums in registers; the remaining entries one by one)
template <int C>
TF_KERNEL_INLINE void interp_channels(const double* __restrict M, int N, std::size_t n, const double* __restrict v,
                                      double* const* y) {
    std::size_t k0 = 0;
    if constexpr (C == 2) {
        // sixteen entries per block: each broadcast node value serves four vectors
        for (; k0 + 16 <= n; k0 += 16) {
            v4d a0 = {0, 0, 0, 0}, a1 = a0, a2 = a0, a3 = a0, b0 = a0, b1 = a0, b2 = a0, b3 = a0;
            for (int j = 0; j < N; ++j) {
                const double* row = M + static_cast<std::size_t>(j) * n + k0;
                v4d m0, m1, m2, m3;
                std::memcpy(&m0, row, sizeof m0);
                std::memcpy(&m1, row + 4, sizeof m1);
                std::memcpy(&m2, row + 8, sizeof m2);
                std::memcpy(&m3, row + 12, sizeof m3);
                const double wa = v[2 * j], wb = v[2 * j + 1];
                a0 += m0 * wa;
                a1 += m1 * wa;
                a2 += m2 * wa;
                a3 += m3 * wa;
                b0 += m0 * wb;
                b1 += m1 * wb;
                b2 += m2 * wb;
                b3 += m3 * wb;
            }
            std::memcpy(y[0] + k0, &a0, sizeof a0);
            std::memcpy(y[0] + k0 + 4, &a1, sizeof a1);
            std::memcpy(y[0] + k0 + 8, &a2, sizeof a2);
            std::memcpy(y[0] + k0 + 12, &a3, sizeof a3);
            std::memcpy(y[1] + k0, &b0, sizeof b0);
            std::memcpy(y[1] + k0 + 4, &b1, sizeof b1);
            std::memcpy(y[1] + k0 + 8, &b2, sizeof b2);
            std::memcpy(y[1] + k0 + 12, &b3, sizeof b3);
        }
    }
    for (; k0 + 8 <= n; k0 += 8) {
        v4d a[C], b[C];
        for (int c = 0; c < C; ++c) a[c] = b[c] = v4d{0, 0, 0, 0};
        for (int j = 0; j < N; ++j) {
            const double* row = M + static_cast<std::size_t>(j) * n + k0;
            v4d m0, m1;
            std::memcpy(&m0, row, sizeof m0);
            std::memcpy(&m1, row + 4, sizeof m1);
            for (int c = 0; c < C; ++c) {
                const double w = v[C * j + c];
                a[c] += m0 * w;
                b[c] += m1 * w;
            }
        }
        for (int c = 0; c < C; ++c) {
            std::memcpy(y[c] + k0, &a[c], sizeof a[c]);
            std::memcpy(y[c] + k0 + 4, &b[c], sizeof b[c]);
        }
    }
    for (std::size_t k = k0; k < n; ++k) {
        double acc[C] = {};
        for (int j = 0; j < N; ++j) {
            const double m = M[static_cast<std::size_t>(j) * n + k];
            for (int c = 0; c < C; ++c) acc[c] += m * v[C * j + c];
        }
        for (int c = 0; c < C; ++c) y[c][k] = acc[c];
    }
}
TF_KERNEL_INLINE void interp_apply_body(const double* M, int N, std::size_t n, const double* v, double* y0, double* y1,
                                        double* y2, double* y3) {
    double* const y[4] = {y0, y1, y2, y3};
    interp_channels<4>(M, N, n, v, y);
}
// the same for two channels (y0, y1 from v[2 j], v[2 j + 1])
TF_KERNEL_INLINE void interp_apply2_body(const double* M, int N, std::size_t n, const double* v, double* y0, double* y1) {
    double* const y[2] = {y0, y1};
    interp_channels<2>(M, N, n, v, y);
}
TF_DISPATCH(interp_apply2, (const double* M, int N, std::size_t n, const double* v, double* y0, double* y1), (M, N, n, v, y0, y1))
TF_DISPATCH(interp_apply, (const double* M, int N, std::size_t n, const double* v, double* y0, double* y1, double* y2, double* y3), (M, N, n, v, y0, y1, y2, y3))
}  // namespace

// interpolation pays when a side needs fewer nodes than about 0.9 times its entries (measured:
// a node costs as much as an entry of fill_direct, plus the node-to-entry products)
constexpr double kInterpShare = 0.9;
bool SmithKernel::plan_nodes(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                             int attempt, double zlen[2], long count[2], int nc[2], std::vector<double>& zn) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    zlen[0] = zlen[1] = 0.0;  // [0]: z < 0 side extent, [1]: z > 0
    count[0] = count[1] = 0;
    {
        // extents and counts of the two sides (kept per thread for the last point sets)
        thread_local Eigen::VectorXd last_xp, last_x;
        thread_local double last_zlen[2] = {0, 0};
        thread_local long last_count[2] = {0, 0};
        if (last_xp.size() == nm && last_x.size() == nl && last_xp == xp && last_x == x) {
            zlen[0] = last_zlen[0];
            zlen[1] = last_zlen[1];
            count[0] = last_count[0];
            count[1] = last_count[1];
        } else {
            for (Eigen::Index l = 0; l < nl; ++l)
                for (Eigen::Index m = 0; m < nm; ++m) {
                    const double z = xp[m] - x[l];
                    if (z == 0.0) throw InvalidArgument("kernel: collocation point coincides with a vortex");
                    const int si = z > 0 ? 1 : 0;
                    zlen[si] = std::max(zlen[si], std::abs(z));
                    ++count[si];
                }
            last_xp = xp;
            last_x = x;
            std::copy(zlen, zlen + 2, last_zlen);
            std::copy(count, count + 2, last_count);
        }
    }
    // Bernstein parameter per side of the nearest image singularity z = n s (sin th +- i B cos th):
    // the Chebyshev coefficients of R decay like rho^-k (farther images have larger rho)
    // (a property of the geometry: the last 16 geometries are kept per thread, e.g. a p-k's strips)
    double rho[2] = {0.0, 0.0};
    struct RhoEntry {
        double key[5] = {-1, 0, 0, 0, 0};
        double val[2] = {0, 0};
    };
    thread_local RhoEntry rho_cache[16];
    thread_local int rho_next = 0;
    const double key[5] = {s_, theta_, mach_, zlen[0], zlen[1]};
    const RhoEntry* hit = nullptr;
    for (const RhoEntry& e : rho_cache)
        if (std::equal(key, key + 5, e.key)) {
            hit = &e;
            break;
        }
    if (hit != nullptr) {
        rho[0] = hit->val[0];
        rho[1] = hit->val[1];
    } else {
        for (int si = 0; si < 2; ++si) {
            if (count[si] == 0) continue;
            const double sg = si == 1 ? 1.0 : -1.0;
            rho[si] = 1e300;
            for (int k = -2; k <= 2; ++k) {
                if (k == 0) continue;
                const cdouble zs(k * s_ * sin_, k * s_ * B_ * std::abs(cos_));
                rho[si] = std::min(rho[si], bernstein_rho(2.0 * sg * zs / zlen[si] - 1.0));
            }
        }
        RhoEntry& e = rho_cache[rho_next];
        rho_next = (rho_next + 1) % 16;
        std::copy(key, key + 5, e.key);
        e.val[0] = rho[0];
        e.val[1] = rho[1];
    }
    // attempt 0 aims at rho^-N ~ 1e-13, attempt 1 at 1e-16
    for (int si = 0; si < 2; ++si) {
        nc[si] = 0;
        if (count[si] == 0) continue;
        const double need = (attempt == 0 ? 30.0 - 0.9 * series_slack_ : 37.0) / std::log(rho[si]) + (attempt == 0 ? 3.0 : 6.0);
        if (!(need <= kInterpShare * static_cast<double>(count[si]) && need <= 160.0)) return false;
        nc[si] = std::max(8, static_cast<int>(std::ceil(need)));
    }
    zn.resize(static_cast<std::size_t>(nc[0] + nc[1]));
    for (int si = 0, o = 0; si < 2; o += nc[si], ++si) {
        if (nc[si] == 0) continue;
        const double sg = si == 1 ? 1.0 : -1.0;
        const double* node = &chebyshev_cos(nc[si])[static_cast<std::size_t>(nc[si])];  // row 1: cos(pi (j + 1/2) / N)
        for (int j = 0; j < nc[si]; ++j) zn[static_cast<std::size_t>(o + j)] = sg * 0.5 * zlen[si] * (1.0 + node[j]);
    }
    return true;
}

bool SmithKernel::fill_interpolated(const Eigen::Ref<const Eigen::VectorXd>& xp,
                                    const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::MatrixXcd& K,
                                    Eigen::MatrixXcd& D, KernelStats& stats) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    double zlen[2];
    long count[2];
    int nc[2] = {0, 0};
    const double C = cauchy_coefficient();
    std::vector<double> nodev[2];  // per node: R re, R im, D re, D im
    double interp_err = 0.0;
    // the entries are summed to 10 series_tol (1e-12 by default)
    const double interp_tol = 1e-12 * std::exp(series_slack_);
    long terms = 0;
    LogRep rep;
    bool have_rep = false, tabled = false;
    for (int attempt = 0; attempt < 2; ++attempt) {
        thread_local std::vector<double> zn;  // per-thread scratch
        if (!plan_nodes(xp, x, attempt, zlen, count, nc, zn)) return false;
        const int ntot = nc[0] + nc[1];
        tabled = table_ != nullptr && table_->matches_points(zn.data(), ntot) && !table_->der.empty();
        if (!tabled && !have_rep) {
            rep = log_rep(std::max(zlen[0], zlen[1]));
            have_rep = true;
        }
        thread_local std::vector<cdouble> Kn;
        Kn.resize(static_cast<std::size_t>(ntot));
        values(zn.data(), ntot, Kn.data(), terms);
        // log coefficient at the nodes (the sweep table's, or from the representation)
        thread_local std::vector<double> dnr, dni;
        dnr.resize(static_cast<std::size_t>(ntot));
        dni.resize(static_cast<std::size_t>(ntot));
        if (tabled) {
            std::copy(table_->dr.begin(), table_->dr.end(), dnr.begin());
            std::copy(table_->di.begin(), table_->di.end(), dni.begin());
        } else {
            log_values(rep, zn.data(), zn.size(), dnr.data(), dni.data());
        }
        interp_err = 0.0;
        for (int si = 0, o = 0; si < 2; o += nc[si], ++si) {
            const int N = nc[si];
            if (N == 0) continue;
            auto& v = nodev[si];
            v.assign(static_cast<std::size_t>(4 * N), 0.0);
            double rmax = 0.0, dmax = 0.0;
            for (int j = 0; j < N; ++j) {
                const double z = zn[static_cast<std::size_t>(o + j)];
                const cdouble d(dnr[static_cast<std::size_t>(o + j)], dni[static_cast<std::size_t>(o + j)]);
                const double lz = tabled ? table_->logabs[static_cast<std::size_t>(o + j)] : std::log(std::abs(z));
                const cdouble r = Kn[static_cast<std::size_t>(o + j)] - C / z - d * lz;
                v[static_cast<std::size_t>(4 * j)] = r.real();
                v[static_cast<std::size_t>(4 * j + 1)] = r.imag();
                v[static_cast<std::size_t>(4 * j + 2)] = d.real();
                v[static_cast<std::size_t>(4 * j + 3)] = d.imag();
                rmax = std::max(rmax, std::norm(r));
                dmax = std::max(dmax, std::norm(d));
            }
            // the last three Chebyshev coefficients of R and of D measure the interpolation error;
            // entries are of the size of C/z
            const auto& ct = chebyshev_cos(N);
            double rtail = 0.0, dtail = 0.0;
            for (int k = N - 3; k < N; ++k) {
                cdouble ar = 0.0, ad = 0.0;
                const double* row = &ct[static_cast<std::size_t>(k) * N];
                if (tabled) {  // D at the entries comes from the table (evaluated there, not interpolated)
                    for (int j = 0; j < N; ++j)
                        ar += cdouble(v[static_cast<std::size_t>(4 * j)], v[static_cast<std::size_t>(4 * j + 1)]) * row[j];
                } else {
                    for (int j = 0; j < N; ++j) {
                        ar += cdouble(v[static_cast<std::size_t>(4 * j)], v[static_cast<std::size_t>(4 * j + 1)]) * row[j];
                        ad += cdouble(v[static_cast<std::size_t>(4 * j + 2)], v[static_cast<std::size_t>(4 * j + 3)]) * row[j];
                    }
                }
                rtail += std::abs(ar) * (2.0 / N);
                dtail += std::abs(ad) * (2.0 / N);
            }
            const double scale = std::max(std::sqrt(rmax), C / zlen[si]);
            interp_err = std::max(interp_err, rtail / scale);
            if (dmax > 0.0) interp_err = std::max(interp_err, dtail / std::sqrt(dmax));
        }
        if (interp_err <= interp_tol) break;
    }
    if (interp_err > interp_tol) return false;
    // K = C/z + D log|z| + R at every entry
    const InterpPlan& plan = interp_plan(xp, x, nc, zlen);
    K.resize(nm, nl);
    D.resize(nm, nl);
    cdouble* Kd = K.data();
    cdouble* Dd = D.data();
    thread_local std::vector<double> y;
    y.resize(4 * static_cast<std::size_t>(std::max(plan.idx[0].size(), plan.idx[1].size())));
    for (int si = 0; si < 2; ++si) {
        const std::size_t n = plan.idx[si].size();
        if (n == 0) continue;
        double *y0 = y.data(), *y1 = y0 + n, *y2 = y1 + n, *y3 = y2 + n;
        if (tabled) {
            // D at the entries from the sweep table: only R is interpolated
            thread_local std::vector<double> v2;
            v2.resize(2 * static_cast<std::size_t>(nc[si]));
            for (int j = 0; j < nc[si]; ++j) {
                v2[static_cast<std::size_t>(2 * j)] = nodev[si][static_cast<std::size_t>(4 * j)];
                v2[static_cast<std::size_t>(2 * j + 1)] = nodev[si][static_cast<std::size_t>(4 * j + 1)];
            }
            interp_apply2(plan.M[si].data(), nc[si], n, v2.data(), y0, y1);
            for (std::size_t k = 0; k < n; ++k) {
                const std::uint32_t i = plan.idx[si][k];
                Dd[i] = cdouble(table_->der[i], table_->dei[i]);
                Kd[i] = table_->kbase[i] + cdouble(y0[k], y1[k]);
            }
            continue;
        }
        interp_apply(plan.M[si].data(), nc[si], n, nodev[si].data(), y0, y1, y2, y3);
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t i = plan.idx[si][k];
            const cdouble d(y2[k], y3[k]);
            Dd[i] = d;
            Kd[i] = C * plan.invz[i] + d * plan.logabs[i] + cdouble(y0[k], y1[k]);
        }
    }
    stats.terms += terms;
    stats.truncation_error = std::max(stats.truncation_error, std::max({rep.err, interp_err, series_error()}));
    return true;
}

void SmithKernel::fill_direct(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                              Eigen::MatrixXcd& K, Eigen::MatrixXcd& D, KernelStats& stats) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    const std::size_t ne = static_cast<std::size_t>(nm * nl);
    thread_local std::vector<double> zs, dr, di;  // per-thread scratch, column-major entries
    zs.resize(ne);
    dr.resize(ne);
    di.resize(ne);
    double zext = 0.0;
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            const double z = xp[m] - x[l];
            zs[static_cast<std::size_t>(l * nm + m)] = z;
            zext = std::max(zext, std::abs(z));
        }
    K.resize(nm, nl);
    D.resize(nm, nl);
    long terms = 0;
    values(zs.data(), static_cast<int>(ne), K.data(), terms);
    if (table_ != nullptr && table_->der.empty() && table_->matches_points(zs.data(), static_cast<int>(ne))) {
        for (std::size_t i = 0; i < ne; ++i) D.data()[i] = cdouble(table_->dr[i], table_->di[i]);  // (its error is in series_error)
        stats.terms += terms;
        stats.truncation_error = std::max(stats.truncation_error, series_error());
        return;
    }
    const LogRep rep = log_rep(zext);
    log_values(rep, zs.data(), ne, dr.data(), di.data());
    for (std::size_t i = 0; i < ne; ++i) D.data()[i] = cdouble(dr[i], di[i]);
    stats.terms += terms;
    stats.truncation_error = std::max(stats.truncation_error, std::max(rep.err, series_error()));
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
    // D(z) = -(s/2pi) exp(z kappa0) sum_g sum_{n>=1} P_n(z) (z kappa_lin)^(n-1) / (n-1)!, with
    // its own 40 orders of the asymptotic series (independent of the kernel's truncation)
    ensure_tails();  // (kappa_lin)
    cdouble acc = 0.0;
    const int na = 40, Ls = na + 1;
    for (const Lattice& L : lat_) {
        std::vector<cdouble> P[2];
        asymptotic_series(L.g, na, P);
        const cdouble y = z * L.kappa_lin[1];
        cdouble yp = 1.0;  // y^(n-1)/(n-1)!
        for (int n = 1; n < Ls; ++n) {
            cdouble Pn = 0.0, zp = 1.0;
            for (int p = 0; p <= n; ++p) {
                Pn += P[1][static_cast<std::size_t>(n * Ls + p)] * zp;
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
