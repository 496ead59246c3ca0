// The converged Smith kernel against brute-force partial sums of its own series, and the
// independently computed log coefficient against the Borel sum of the asymptotic tail.
#include <catch2/catch.hpp>

#include <cmath>

#include "cascade/smith_kernel.hpp"
#include "turboflutter/core/error.hpp"

using turboflutter::cascade::detail::SmithKernel;
using cd = std::complex<double>;
static const double kPi = 3.14159265358979323846;
static const double kDeg = kPi / 180.0;

// LINSUB's interlaced point sets: vortices x_l = (1 - cos(pi l / n)) / 2, collocation points
// xp_m = (1 - cos(pi (2m + 1) / (2n))) / 2
static void point_sets(int n, Eigen::VectorXd& x, Eigen::VectorXd& xp) {
    x.resize(n);
    xp.resize(n);
    for (int l = 0; l < n; ++l) x[l] = 0.5 * (1.0 - std::cos(kPi * l / n));
    for (int m = 0; m < n; ++m) xp[m] = 0.5 * (1.0 - std::cos(kPi * (2.0 * m + 1.0) / (2.0 * n)));
}

TEST_CASE("kernel equals a brute-force sum of 1e6 harmonics", "[cascade][kernel]") {
    struct Case { double s, th, M, lam, sig; };
    for (const Case& c : {Case{0.75, 55, 0.18, 0.244, 0.0}, Case{0.75, 55, 0.18, 0.244, 72.0},
                          Case{1.0, -30, 0.7, 1.5, -120.0}, Case{0.5, 10, 0.5, 3.0, 170.0},
                          Case{2.0, 70, 0.3, 0.6, 20.0}}) {
        const SmithKernel k(c.s, c.th * kDeg, c.M, c.lam, c.sig * kDeg);
        for (double z : {-0.95, -0.4, -0.15, -0.05, -0.02, 0.02, 0.05, 0.15, 0.4, 0.95}) {
            const cd v = k.value(z);
            const cd b = k.partial_sum(z, 500000);  // 1e6 + 1 harmonics
            INFO("case s=" << c.s << " M=" << c.M << " lam=" << c.lam << " z=" << z << " v=" << v << " b=" << b);
            CHECK(std::abs(v - b) <= 1e-12 * std::abs(b));
        }
    }
}

TEST_CASE("kernel near z = 0 at high reduced frequency equals the brute-force sum", "[cascade][kernel]") {
    // a long window of exact harmonics (a' > 200) makes the Hurwitz region |z| < z_h tiny; the
    // trimming of its power series must survive z_h^(2m) underflowing to zero (it dropped every
    // term but the first, a 20-30 % error of the collocation matrix, from lambda ~ 80 at M = 0.5)
    struct Case { double s, th, M, lam, sig; };
    for (const Case& c : {Case{1.0, 0, 0.5, 79.8, 30.0}, Case{1.0, 0, 0.5, 100.0, -75.0}, Case{3.0, 0, 0.3, 100.0, 30.0},
                          Case{1.0, 20, 0.6, 60.0, 150.0}}) {
        const SmithKernel k(c.s, c.th * kDeg, c.M, c.lam, c.sig * kDeg);
        for (double z : {-0.005, -0.002, -0.001, 0.001, 0.002, 0.005}) {
            const cd v = k.value(z);
            const cd b = k.partial_sum(z, 200000);  // the terms decay like exp(-7 |j z|): converged
            INFO("case s=" << c.s << " M=" << c.M << " lam=" << c.lam << " z=" << z << " v=" << v << " b=" << b);
            CHECK(std::abs(v - b) <= 1e-12 * std::abs(b));
        }
    }
}

TEST_CASE("kernel: Cauchy coefficient sqrt(1-M^2)/(2 pi) and a log singularity without a jump", "[cascade][kernel]") {
    const SmithKernel k(0.75, 55 * kDeg, 0.5, 0.8, 0.4);
    auto H = [&](double z) { return k.value(z) - k.cauchy_coefficient() / z - k.log_coefficient(z) * std::log(std::abs(z)); };
    // H is smooth through z = 0: its one-sided limits agree and the odd part is linear
    const cd hp3 = H(1e-3), hm3 = H(-1e-3), hp5 = H(1e-5), hm5 = H(-1e-5);
    CHECK(std::abs(hp5 - hm5) < 0.015 * std::abs(hp3 - hm3));  // odd part linear: ratio 1e-2
    CHECK(std::abs(0.5 * (hp5 + hm5) - 0.5 * (hp3 + hm3)) < 1e-4);
    CHECK(k.cauchy_coefficient() == Approx(std::sqrt(1 - 0.25) / (2 * kPi)));
    // and z K(z) -> sqrt(1 - M^2) / (2 pi)
    CHECK(std::abs(1e-7 * k.value(1e-7) - k.cauchy_coefficient()) < 1e-5);
}

TEST_CASE("log coefficient: branch-cut integral equals the Borel sum of the tail", "[cascade][kernel]") {
    for (double M : {0.0, 0.18, 0.5, 0.7})
        for (double lam : {0.3, 1.0, 2.0}) {
            const SmithKernel k(0.8, 35 * kDeg, M, lam, 1.1);
            for (double z : {-0.9, -0.3, 0.0, 0.2, 0.7, 1.0}) {
                const cd a = k.log_coefficient(z), b = k.log_coefficient_series(z);
                INFO("M=" << M << " lam=" << lam << " z=" << z << " " << a << " " << b);
                CHECK(std::abs(a - b) < 1e-9 * std::max(1e-3, std::abs(b)));  // the Borel sum loses a few digits
            }
            // at z = 0: D(0) = -i lambda / (2 pi sqrt(1 - M^2))
            CHECK(std::abs(k.log_coefficient(0.0) - cd(0, -lam / (2 * kPi * std::sqrt(1 - M * M)))) < 1e-12);
        }
}

TEST_CASE("log coefficient is a property of the isolated blade (independent of s, stagger, IBPA)", "[cascade][kernel]") {
    const SmithKernel a(0.75, 0.0, 0.6, 1.2, 0.3), b(2.5, 50 * kDeg, 0.6, 1.2, -2.0), c(0.4, -70 * kDeg, 0.6, 1.2, 3.0);
    for (double z : {-0.8, 0.1, 0.9}) {
        CHECK(std::abs(a.log_coefficient(z) - b.log_coefficient(z)) < 1e-12);
        CHECK(std::abs(a.log_coefficient(z) - c.log_coefficient(z)) < 1e-12);
    }
    // the same at high lambda |z| and M = 0.9 (there the vanishing pole residues of the branch-cut
    // representation, at rounding level, multiplied exponentials growing like exp(2.2 lambda |z|))
    const SmithKernel h0(1.0, 0.0, 0.9, 30.0, 0.7), h1(1.0, 30 * kDeg, 0.9, 30.0, 0.7), h2(0.6, -40 * kDeg, 0.9, 30.0, -1.0);
    for (double z : {-0.9, -0.5, 0.5, 0.8, 0.95}) {
        const cd ref = h0.log_coefficient(z);
        INFO("z " << z << " D " << ref << " stagger 30: " << h1.log_coefficient(z) << " stagger -40: " << h2.log_coefficient(z));
        CHECK(std::abs(h1.log_coefficient(z) - ref) < 1e-10 * std::abs(ref));
        CHECK(std::abs(h2.log_coefficient(z) - ref) < 1e-10 * std::abs(ref));
    }
    // incompressible: -(i lambda / 2 pi) exp(-i lambda z) (wake of the bound vortex)
    const SmithKernel d(0.9, 20 * kDeg, 0.0, 1.7, 0.5);
    for (double z : {-0.5, 0.3}) CHECK(std::abs(d.log_coefficient(z) - cd(0, -1.7 / (2 * kPi)) * std::exp(cd(0, -1.7 * z))) < 1e-13);
}

TEST_CASE("kernel constructor rejects the singular and resonant cases", "[cascade][kernel][errors]") {
    CHECK_THROWS_AS(SmithKernel(1.0, 0.2, 0.0, 0.5, 0.0), turboflutter::InvalidArgument);
    const double s = 0.75, th = 55 * kDeg, M = 0.18, lam = 0.244;
    const double sig = (M * std::sin(th) + std::sqrt(1 - M * M * std::cos(th) * std::cos(th))) * M * lam * s / (1 - M * M);
    CHECK_THROWS_AS(SmithKernel(s, th, M, lam, sig).value(0.1), turboflutter::InvalidArgument);
}

struct KernelCase { double s, th, M, lam, sig; int n; };

// The entry-by-entry sum (`fill`) against another path to the same matrices: K within
// tol of its largest entry, D within 1e-12 of its own; `path` returns false when it declines.
template <class Path>
static void check_against_entry_sum(const KernelCase& c, double tol, Path path) {
    const SmithKernel k(c.s, c.th * kDeg, c.M, c.lam, c.sig * kDeg);
    Eigen::VectorXd x, xp;
    point_sets(c.n, x, xp);
    Eigen::MatrixXcd K1, D1, K2, D2;
    turboflutter::cascade::detail::KernelStats s1, s2;
    k.fill(xp, x, K1, D1, s1);
    INFO("case s=" << c.s << " th=" << c.th << " M=" << c.M << " lam=" << c.lam << " sig=" << c.sig << " n=" << c.n);
    REQUIRE(path(k, xp, x, K2, D2, s2));
    CHECK((K1 - K2).cwiseAbs().maxCoeff() <= tol * K1.cwiseAbs().maxCoeff());
    CHECK((D1 - D2).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1e-3, D1.cwiseAbs().maxCoeff()));
    CHECK(s2.truncation_error < 1e-11);
}

TEST_CASE("interpolated kernel matrix equals the entry-by-entry sum", "[cascade][kernel][interpolation]") {
    // The regular part of each side is interpolated from Chebyshev nodes; the entry-by-entry
    // path sums every entry's series.  Same matrices to 1e-12 of the largest entry, and the
    // interpolation declines (returns false) where it would not save work.
    for (const KernelCase& c : {KernelCase{0.75, 55, 0.18, 0.244, 72.0, 20}, KernelCase{0.75, 55, 0.18, 2.0, -100.0, 24},
                                KernelCase{1.0, -30, 0.7, 1.5, -120.0, 24}, KernelCase{0.5, 10, 0.5, 3.0, 170.0, 40},
                                KernelCase{2.0, 70, 0.3, 0.6, 20.0, 24}, KernelCase{0.9, 42, 0.67, 0.55, 15.0, 24},
                                KernelCase{1.0, 45, 0.95, 0.8, 60.0, 32}, KernelCase{0.75, 55, 0.18, 0.0, 40.0, 24},
                                KernelCase{20.0, 0, 0.4, 1.0, 180.0, 24}})
        check_against_entry_sum(c, 1e-12, [](const SmithKernel& k, const auto& xp, const auto& x, auto& K, auto& D, auto& st) {
            return k.fill_interpolated(xp, x, K, D, st);
        });
    // a tight, highly staggered cascade at high Mach: its image singularities hug the chord
    const SmithKernel tight(0.3, 75 * kDeg, 0.9, 1.0, 0.5);
    Eigen::VectorXd x, xp;
    point_sets(16, x, xp);
    Eigen::MatrixXcd K, D;
    turboflutter::cascade::detail::KernelStats st;
    CHECK_FALSE(tight.fill_interpolated(xp, x, K, D, st));
}

TEST_CASE("kernel matrix summed per point equals the entry-by-entry sum", "[cascade][kernel][direct]") {
    // fill_direct evaluates every entry with the vectorised per-point evaluator (the one the
    // Chebyshev nodes use); fill sums separable exponentials per entry: two implementations of
    // the same series, same matrices to 1e-13 of the largest entry.
    for (const KernelCase& c : {KernelCase{0.75, 55, 0.18, 0.244, 72.0, 10}, KernelCase{0.9, 42, 0.67, 1.3, -15.0, 12},
                                KernelCase{0.3, 75, 0.9, 1.0, 28.6, 16}, KernelCase{1.0, -30, 0.7, 1.5, -120.0, 8},
                                KernelCase{0.75, 55, 0.18, 0.0, 40.0, 12}, KernelCase{20.0, 0, 0.4, 1.0, 180.0, 6}})
        check_against_entry_sum(c, 1e-13, [](const SmithKernel& k, const auto& xp, const auto& x, auto& K, auto& D, auto& st) {
            k.fill_direct(xp, x, K, D, st);
            return true;
        });
}
