// The vectorised complex exponential and the batched special functions of the kernel series
// against the standard library and their one-at-a-time definitions.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "cascade/special.hpp"

using namespace turboflutter::cascade::detail;

TEST_CASE("cexp_many equals std::exp to a few ulp", "[cascade][special]") {
    std::mt19937_64 rng(7);
    for (double xr : {1.0, 30.0, 700.0})
        for (double yr : {1.0, 50.0, 3000.0, 9e4}) {
            std::uniform_real_distribution<double> dx(-xr, std::min(xr, 709.0)), dy(-yr, yr);
            const std::size_t n = 1003;  // not a multiple of the vector width
            std::vector<double> re(n), im(n), a(n), b(n);
            for (std::size_t i = 0; i < n; ++i) {
                re[i] = dx(rng);
                im[i] = dy(rng);
            }
            re[0] = 0.0;
            im[0] = 0.0;
            im[1] = 0.5 * 3.14159265358979323846;  // quadrant boundaries
            im[2] = -3.14159265358979323846;
            cexp_many(re.data(), im.data(), n, a.data(), b.data());
            double worst = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
                const std::complex<double> ref = std::exp(std::complex<double>(re[i], im[i]));
                // relative to |exp(z)|; the reduction of |y| ~ 1e5 costs a few bits
                worst = std::max(worst, std::abs(std::complex<double>(a[i], b[i]) - ref) / std::abs(ref));
            }
            INFO("|x| <= " << xr << ", |y| <= " << yr);
            CHECK(worst < (yr > 1e4 ? 1e-13 : 4e-16 * 8));
        }
}

TEST_CASE("cexp_many flushes exp(x < -708) to zero and falls back beyond |y| = 1e5", "[cascade][special]") {
    std::vector<double> re = {-800.0, -708.5, -1.0, 2.0, 0.3}, im = {1.0, 2.0, 3.0, 2e5, -1e6}, a(5), b(5);
    cexp_many(re.data(), im.data(), 5, a.data(), b.data());  // |y| > 1e5 present: std::exp for all
    for (std::size_t i = 0; i < 5; ++i) {
        const std::complex<double> ref = std::exp(std::complex<double>(re[i], im[i]));
        CHECK(std::abs(std::complex<double>(a[i], b[i]) - ref) <= 1e-15 * std::abs(ref) + 1e-300);
    }
    std::vector<double> re2 = {-800.0, -710.0, -707.0}, im2 = {1.0, 1.0, 1.0}, a2(3), b2(3);
    cexp_many(re2.data(), im2.data(), 3, a2.data(), b2.data());
    CHECK(a2[0] == 0.0);
    CHECK(b2[1] == 0.0);
    CHECK(a2[2] == Approx(std::exp(-707.0) * std::cos(1.0)).epsilon(1e-14));
}

TEST_CASE("batched Hurwitz zeta and Bernoulli polynomials equal the single evaluations", "[cascade][special]") {
    for (double a : {0.05, 0.7, 1.0, 2.3, 7.9}) {
        std::vector<double> z(39), bp(41);
        hurwitz_zeta_range(40, a, z.data());
        for (int s = 2; s <= 40; ++s) CHECK(z[static_cast<std::size_t>(s - 2)] == Approx(hurwitz_zeta(s, a)).epsilon(1e-14));
        bernoulli_polynomials(40, a, bp.data());
        for (int n = 0; n <= 20; ++n)
            CHECK(bp[static_cast<std::size_t>(n)] == Approx(bernoulli_polynomial(n, a)).epsilon(1e-10).margin(1e-12));
        // zeta(2, 1) = pi^2 / 6 from the closed form
        if (a == 1.0) CHECK(z[0] == Approx(3.14159265358979323846 * 3.14159265358979323846 / 6.0).epsilon(1e-15));
    }
    // closed forms: B_n(1) = B_n (n >= 2), B_n(1/2) = (2^(1-n) - 1) B_n
    const auto& B = bernoulli_numbers();
    std::vector<double> b1(31), bh(31);
    bernoulli_polynomials(30, 1.0, b1.data());
    bernoulli_polynomials(30, 0.5, bh.data());
    for (int n = 2; n <= 30; ++n) {
        INFO("n = " << n);
        const double terms = 1e-13 * n * std::abs(B[static_cast<std::size_t>(n - 1 - (n % 2 == 0 ? 1 : 0))]) + 1e-14;  // rounding of the sum
        CHECK(b1[static_cast<std::size_t>(n)] == Approx(B[static_cast<std::size_t>(n)]).epsilon(1e-10).margin(terms));
        CHECK(bh[static_cast<std::size_t>(n)] == Approx((std::pow(2.0, 1 - n) - 1.0) * B[static_cast<std::size_t>(n)]).epsilon(1e-10).margin(terms));
    }
}
