#include "turboflutter/cascade/detail/special.hpp"

#include <cmath>

namespace turboflutter::cascade::detail {

namespace {
constexpr double kPi = 3.14159265358979323846;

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

double hurwitz_zeta(int s, double a) {
    // Euler-Maclaurin with N direct terms and J Bernoulli corrections.
    const int N = 12;
    const auto& b = bernoulli_numbers();
    double sum = 0.0;
    for (int k = N - 1; k >= 0; --k) sum += std::pow(a + k, -s);
    const double x = a + N;
    sum += std::pow(x, 1.0 - s) / (s - 1.0) + 0.5 * std::pow(x, -s);
    // + sum_j B_2j/(2j)! * s (s+1) ... (s+2j-2) x^(-s-2j+1)
    double poch = static_cast<double>(s);  // (s)_(2j-1)
    double fact = 2.0;                      // (2j)!
    double xp = std::pow(x, -s - 1.0);
    for (int j = 1; j <= 14; ++j) {
        const double term = b[2 * j] / fact * poch * xp;
        sum += term;
        if (std::abs(term) < 1e-18 * std::abs(sum)) break;
        poch *= (s + 2 * j - 1.0) * (s + 2 * j);
        fact *= (2.0 * j + 1.0) * (2.0 * j + 2.0);
        xp /= x * x;
    }
    return sum;
}

void hurwitz_zeta_range(int s_max, double a, double* out) {
    const int N = 12;
    const auto& b = bernoulli_numbers();
    for (int s = 2; s <= s_max; ++s) out[s - 2] = 0.0;
    for (int k = 0; k < N; ++k) {
        const double inv = 1.0 / (a + k);
        double p = inv * inv;
        for (int s = 2; s <= s_max; ++s, p *= inv) out[s - 2] += p;
    }
    const double x = a + N, ix = 1.0 / x, ix2 = ix * ix;
    double xs = ix;  // x^(-s+1) for s = 2
    for (int s = 2; s <= s_max; ++s, xs *= ix) {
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
        out[s - 2] += sum;
    }
}

void bernoulli_polynomials(int n, double x, double* out) {
    const auto& b = bernoulli_numbers();
    // Pascal's triangle once
    static const std::vector<double> pascal = [] {
        std::vector<double> t(96 * 96, 0.0);
        for (int i = 0; i < 96; ++i) {
            t[static_cast<std::size_t>(i) * 96] = 1.0;
            for (int j = 1; j <= i; ++j)
                t[static_cast<std::size_t>(i) * 96 + j] =
                    t[static_cast<std::size_t>(i - 1) * 96 + j - 1] + (j < i ? t[static_cast<std::size_t>(i - 1) * 96 + j] : 0.0);
        }
        return t;
    }();
    double xp[96];
    xp[0] = 1.0;
    for (int j = 1; j <= n; ++j) xp[j] = xp[j - 1] * x;
    for (int m = 0; m <= n; ++m) {
        const double* row = &pascal[static_cast<std::size_t>(m) * 96];
        double acc = 0.0;
        for (int j = 0; j <= m; ++j) acc += row[j] * b[m - j] * xp[j];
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

}  // namespace turboflutter::cascade::detail
