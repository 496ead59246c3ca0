#include "cascade/special.hpp"

#include <algorithm>
#include <complex>
#include <cstdint>
#include <cstring>

#include "cascade/dispatch.hpp"
#include "core/constants.hpp"

#include <cmath>

namespace turboflutter::cascade::detail {

namespace {
using ::turboflutter::detail::kPi;

std::vector<double> make_bernoulli(int n) {
    std::vector<double> b(n + 1, 0.0);
    b[0] = 1.0;
    if (n >= 1) b[1] = -0.5;
    // B_2k = (-1)^(k+1) 2 (2k)! zeta(2k) / (2 pi)^(2k): each factor is exact to rounding.
    for (int k = 1; 2 * k <= n; ++k) {
        const int m = 2 * k;
        double zeta = std::pow(200.5, 1.0 - m) / (m - 1.0);  // midpoint estimate of the tail j > 200
        for (int j = 200; j >= 1; --j) zeta += std::pow(static_cast<double>(j), -m);
        double fact_over_pow = 1.0;  // (2k)! / (2 pi)^(2k), built as a product to avoid overflow
        for (int j = 1; j <= m; ++j) fact_over_pow *= j / (2.0 * kPi);
        b[m] = ((k % 2 == 1) ? 2.0 : -2.0) * fact_over_pow * zeta;
    }
    // exact values where the zeta sum above converges slowly
    if (n >= 8) {
        b[2] = 1.0 / 6.0;
        b[4] = -1.0 / 30.0;
        b[6] = 1.0 / 42.0;
        b[8] = -1.0 / 30.0;
    }
    return b;
}
}  // namespace

const std::vector<double>& bernoulli_numbers() {
    static const std::vector<double> b = make_bernoulli(96);
    return b;
}

double bernoulli_polynomial(int n, double x) {
    const auto& b = bernoulli_numbers();
    // B_n(x) = sum_j C(n, j) B_(n-j) x^j, Horner in x from j = n down (C(n, j) updated downwards)
    double binom = 1.0;  // C(n, n)
    double result = 0.0;
    for (int j = n; j >= 0; --j) {
        result = result * x + binom * b[n - j];
        binom = binom * j / (n - j + 1.0);  // C(n, j-1)
    }
    return result;
}

namespace {
// Euler-Maclaurin remainder of zeta(s, a) beyond x = a + N, given xs = x^(1-s) and ix = 1/x:
// x^(1-s)/(s-1) + x^(-s)/2 + sum_j B_2j/(2j)! s (s+1) ... (s+2j-2) x^(-s-2j+1)
double euler_maclaurin_tail(int s, double xs, double ix) {
    const auto& b = bernoulli_numbers();
    const double ix2 = ix * ix;
    double sum = xs / (s - 1.0) + 0.5 * xs * ix;
    double poch = static_cast<double>(s);  // (s)_(2j-1)
    double fact = 2.0;                      // (2j)!
    double xp = xs * ix2;                   // x^(-s-2j+1)
    for (int j = 1; j <= 14; ++j) {
        const double term = b[2 * j] / fact * poch * xp;
        sum += term;
        if (std::abs(term) < 1e-18 * std::abs(sum)) break;
        poch *= (s + 2 * j - 1.0) * (s + 2 * j);
        fact *= (2.0 * j + 1.0) * (2.0 * j + 2.0);
        xp *= ix2;
    }
    return sum;
}
}  // namespace

double hurwitz_zeta(int s, double a) {
    // Euler-Maclaurin with N direct terms and the Bernoulli corrections.
    const int N = 12;
    double sum = 0.0;
    for (int k = N - 1; k >= 0; --k) sum += std::pow(a + k, -s);
    const double x = a + N;
    return sum + euler_maclaurin_tail(s, std::pow(x, 1.0 - s), 1.0 / x);
}

void hurwitz_zeta_range(int s_max, double a, double* out) {
    const int N = 12;
    for (int s = 2; s <= s_max; ++s) out[s - 2] = 0.0;
    for (int k = 0; k < N; ++k) {
        const double inv = 1.0 / (a + k);
        double p = inv * inv;
        for (int s = 2; s <= s_max; ++s, p *= inv) out[s - 2] += p;
    }
    const double x = a + N, ix = 1.0 / x;
    double xs = ix;  // x^(1-s) for s = 2
    for (int s = 2; s <= s_max; ++s, xs *= ix) out[s - 2] += euler_maclaurin_tail(s, xs, ix);
}

void bernoulli_polynomials(int n, double x, double* out) {
    // B_m(x) = sum_j T[m][j] x^j with T[m][j] = C(m, j) B_(m-j), tabulated once
    static const std::vector<double> table = [] {
        const auto& b = bernoulli_numbers();
        std::vector<double> t(96 * 96, 0.0), pascal(96 * 96, 0.0);
        for (int i = 0; i < 96; ++i) {
            pascal[static_cast<std::size_t>(i) * 96] = 1.0;
            for (int j = 1; j <= i; ++j)
                pascal[static_cast<std::size_t>(i) * 96 + j] =
                    pascal[static_cast<std::size_t>(i - 1) * 96 + j - 1] + (j < i ? pascal[static_cast<std::size_t>(i - 1) * 96 + j] : 0.0);
            for (int j = 0; j <= i; ++j)
                t[static_cast<std::size_t>(i) * 96 + j] = pascal[static_cast<std::size_t>(i) * 96 + j] * b[static_cast<std::size_t>(i - j)];
        }
        return t;
    }();
    double xp[96];
    xp[0] = 1.0;
    for (int j = 1; j <= n; ++j) xp[j] = xp[j - 1] * x;
    for (int m = 0; m <= n; ++m) {
        const double* row = &table[static_cast<std::size_t>(m) * 96];
        double acc = 0.0;
        for (int j = 0; j <= m; ++j) acc += row[j] * xp[j];
        out[m] = acc;
    }
}

double digamma(double x) {
    double result = 0.0;
    while (x < 12.0) {
        result -= 1.0 / x;
        x += 1.0;
    }
    const double x2 = 1.0 / (x * x);
    // asymptotic: ln x - 1/(2x) - sum B_2k / (2k x^2k)
    const auto& b = bernoulli_numbers();
    double series = 0.0, xp = x2;
    for (int k = 1; k <= 8; ++k) {
        series += b[2 * k] / (2.0 * k) * xp;
        xp *= x2;
    }
    return result + std::log(x) - 0.5 / x - series;
}

namespace {
typedef std::int64_t v4i __attribute__((vector_size(32)));

// exp(x) e^{i y} for four lanes: exp by 2^k e^r (|r| <= ln2/2, Taylor to r^13), sin/cos by
// Cody-Waite reduction modulo pi/2 (three-part pi/2) and Taylor polynomials on |r| <= pi/4
TF_KERNEL_INLINE void cexp4(v4d x, v4d y, v4d& orr, v4d& oi) {
    const v4d lo = {-708.0, -708.0, -708.0, -708.0};
    const v4d hi = {709.0, 709.0, 709.0, 709.0};
    const v4i under = x < lo;  // -1 where x < -708
    x = x < lo ? lo : x;
    x = x > hi ? hi : x;
    // exp(x)
    const double log2e = 1.4426950408889634074, ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    const double magic = 6755399441055744.0;  // 1.5 * 2^52
    v4d t = x * log2e + magic;
    const v4d k = t - magic;
    const v4d r = (x - k * ln2_hi) - k * ln2_lo;
    v4d p = 1.0 / 6227020800.0 + r * 0.0;  // 1/13!
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    v4i ki;
    std::memcpy(&ki, &t, sizeof ki);
    v4i mi;
    const v4d mg = {magic, magic, magic, magic};
    std::memcpy(&mi, &mg, sizeof mi);
    ki = ki - mi;  // k as integer
    const v4i bits = (ki + 1023) << 52;
    v4d scale;
    std::memcpy(&scale, &bits, sizeof scale);
    v4d ex = p * scale;
    v4i exi;
    std::memcpy(&exi, &ex, sizeof exi);
    exi = exi & ~under;  // flush exp(x < -708) to zero
    std::memcpy(&ex, &exi, sizeof ex);
    // sin, cos of y
    const double two_over_pi = 0.63661977236758134308;
    const double c1 = 1.57079632673412561417e+00, c2 = 6.07710050650619224932e-11, c3 = 2.02226624879595063154e-21;
    v4d tq = y * two_over_pi + magic;
    const v4d q = tq - magic;
    const v4d rr = ((y - q * c1) - q * c2) - q * c3;
    const v4d r2 = rr * rr;
    // sin r = r (1 - r^2/3! + ... - r^14/15!), cos r = 1 - r^2/2! + ... + r^16/16!
    v4d s = -1.0 / 1307674368000.0 + r2 * 0.0;
    s = s * r2 + 1.0 / 6227020800.0;
    s = s * r2 - 1.0 / 39916800.0;
    s = s * r2 + 1.0 / 362880.0;
    s = s * r2 - 1.0 / 5040.0;
    s = s * r2 + 1.0 / 120.0;
    s = s * r2 - 1.0 / 6.0;
    s = s * r2 + 1.0;
    s = s * rr;
    v4d c = 1.0 / 20922789888000.0 + r2 * 0.0;
    c = c * r2 - 1.0 / 87178291200.0;
    c = c * r2 + 1.0 / 479001600.0;
    c = c * r2 - 1.0 / 3628800.0;
    c = c * r2 + 1.0 / 40320.0;
    c = c * r2 - 1.0 / 720.0;
    c = c * r2 + 1.0 / 24.0;
    c = c * r2 - 0.5;
    c = c * r2 + 1.0;
    v4i qi;
    std::memcpy(&qi, &tq, sizeof qi);
    qi = qi - mi;
    const v4i swap = (qi & 1) != 0;     // odd quadrant: sin <-> cos
    const v4i negc = (qi & 2) != 0;        // quadrants 2, 3: the sine is negative
    const v4i negs = ((qi + 1) & 2) != 0;  // quadrants 1, 2: the cosine is negative
    v4d cs = swap ? s : c;
    v4d sn = swap ? c : s;
    cs = negs ? -cs : cs;  // cos(y) = [c, -s, -c, s] for q mod 4 = 0..3
    sn = negc ? -sn : sn;  // sin(y) = [s, c, -s, -c]
    orr = ex * cs;
    oi = ex * sn;
}

// Also flags (*bad) arguments outside the vectorised range |im| <= 1e5, re <= 709 (and NaN).
TF_KERNEL_INLINE void cexp_many_dispatch_body(const double* re, const double* im, std::size_t n, double* out_re, double* out_im,
                                              bool* bad) {
    typedef long long v4l __attribute__((vector_size(32)));
    v4l flag = {0, 0, 0, 0};
    const v4d ylim = {1e5, 1e5, 1e5, 1e5}, xlim = {709.0, 709.0, 709.0, 709.0};
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        v4d x, y, a, b;
        std::memcpy(&x, re + i, sizeof x);
        std::memcpy(&y, im + i, sizeof y);
        const v4d ay = y < 0 ? -y : y;
        flag |= ~((ay <= ylim) & (x <= xlim));
        cexp4(x, y, a, b);
        std::memcpy(out_re + i, &a, sizeof a);
        std::memcpy(out_im + i, &b, sizeof b);
    }
    if (i < n) {
        double x[4] = {0, 0, 0, 0}, y[4] = {0, 0, 0, 0}, a[4], b[4];
        for (std::size_t j = i; j < n; ++j) {
            x[j - i] = re[j];
            y[j - i] = im[j];
        }
        v4d xv, yv, av, bv;
        std::memcpy(&xv, x, sizeof xv);
        std::memcpy(&yv, y, sizeof yv);
        cexp4(xv, yv, av, bv);
        std::memcpy(a, &av, sizeof a);
        std::memcpy(b, &bv, sizeof b);
        for (std::size_t j = i; j < n; ++j) {
            out_re[j] = a[j - i];
            out_im[j] = b[j - i];
            if (!(std::abs(y[j - i]) <= 1e5) || !(x[j - i] <= 709.0)) flag[0] = -1;
        }
    }
    *bad = (flag[0] | flag[1] | flag[2] | flag[3]) != 0;
}
TF_DISPATCH(cexp_many_dispatch, (const double* re, const double* im, std::size_t n, double* out_re, double* out_im, bool* bad),
            (re, im, n, out_re, out_im, bad))
}  // namespace

void cexp_many(const double* re, const double* im, std::size_t n, double* out_re, double* out_im) {
    bool bad = false;
    cexp_many_dispatch(re, im, n, out_re, out_im, &bad);
    if (bad) {  // an argument outside the vectorised range (or NaN): std::exp for all (outputs must not alias inputs)
        for (std::size_t i = 0; i < n; ++i) {
            const std::complex<double> v = std::exp(std::complex<double>(re[i], im[i]));
            out_re[i] = v.real();
            out_im[i] = v.imag();
        }
    }
}

}  // namespace turboflutter::cascade::detail
