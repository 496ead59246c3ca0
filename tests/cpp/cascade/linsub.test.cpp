// Validation of the cascade solver against independent sources: the reference LINSUB output,
// closed forms of the isolated flat plate (Theodorsen, Sears), Whitehead's incompressible
// kernel, symmetries, convergence and the resonance condition.
#include <catch2/catch.hpp>

#include "../closed_forms.hpp"

#include <cmath>
#include <complex>
#include <random>

#include "reference_data.hpp"
#include "turboflutter/cascade/linsub.hpp"
#include "turboflutter/core/error.hpp"
#include "turboflutter/core/interrupt.hpp"

using namespace turboflutter::cascade;
using cd = std::complex<double>;
static const double kPi = 3.14159265358979323846;
static const double kDeg = kPi / 180.0;
static const cd I(0.0, 1.0);

namespace {
CascadeParams sc1(double ibpa_deg, int np = 0) {
    CascadeParams p;
    p.gap_chord = 0.75;
    p.stagger = 55.0 * kDeg;
    p.mach = 0.18;
    p.reduced_frequency = 0.244;
    p.ibpa = ibpa_deg * kDeg;
    p.n_points = np;
    return p;
}
template <class A, class B>
double maxdiff(const A& a, const B& b) { return (a - b).cwiseAbs().maxCoeff(); }

using turboflutter_test::theodorsen;  // Theodorsen C(k) (closed_forms.hpp)

// a seeded random cascade: s/c in [0.4, 3], stagger in [-stagger_max, stagger_max] deg, M in
// [0, mach_max], lambda in [lam_lo, lam_lo + lam_span], IBPA in [-180, 180] deg (drawn in that order)
CascadeParams random_cascade(std::mt19937& rng, double stagger_max_deg, double mach_max, double lam_lo,
                             double lam_span) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    CascadeParams p;
    p.gap_chord = 0.4 + 2.6 * u(rng);
    p.stagger = (-stagger_max_deg + 2.0 * stagger_max_deg * u(rng)) * kDeg;
    p.mach = mach_max * u(rng);
    p.reduced_frequency = lam_lo + lam_span * u(rng);
    p.ibpa = (-180.0 + 360.0 * u(rng)) * kDeg;
    return p;
}
}  // namespace

TEST_CASE("SC1 at sigma = 0 reproduces the reference LINSUB matrix", "[cascade][reference]") {
    const std::string js = tf_test::read_reference_json();
    const auto ref = tf_test::complex_list(js, "sc1_sigma0", "resonance_ibpa_deg");
    REQUIRE(ref.size() == 25);
    const CascadeResult r = linsub(sc1(0.0));
    REQUIRE(r.waves_propagate);
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) {
            INFO("entry " << i << "," << j << " got " << r.coefficients(i, j) << " ref " << ref[5 * i + j]);
            // printed to 5 significant digits
            CHECK(std::abs(r.coefficients(i, j) - ref[5 * i + j]) <= 1e-4 * std::max(std::abs(ref[5 * i + j]), 0.05));
        }
    const auto res = tf_test::number_list(js, "resonance_ibpa_deg");
    CHECK(r.resonance_ibpa_lower / kDeg == Approx(res[0]).epsilon(5e-5));
    CHECK(r.resonance_ibpa_upper / kDeg == Approx(res[1]).epsilon(5e-5));
}

TEST_CASE("resonance IBPAs make the r = 0 axial discriminant vanish (eq. 3.36-3.37)", "[cascade]") {
    for (double M : {0.18, 0.5, 0.8})
        for (double th : {-40.0, 10.0, 55.0})
            for (double lam : {0.2, 1.0}) {
                const double s = 0.9, t = th * kDeg;
                const auto res = resonance_ibpa(s, t, M, lam);
                for (double sig : {res.first, res.second}) {
                    const double beta = sig / s;
                    const double E = beta * beta - M * M * (lam * lam + 2 * lam * beta * std::sin(t) + beta * beta);
                    CHECK(std::abs(E) < 1e-12 * (1 + beta * beta));
                }
                // waves propagate strictly between the two
                CascadeParams p;
                p.gap_chord = s; p.stagger = t; p.mach = M; p.reduced_frequency = lam; p.n_points = 8;
                p.ibpa = 0.5 * (res.first + res.second);
                CHECK(linsub(p).waves_propagate);
                p.ibpa = res.second + 0.05;
                const CascadeResult out = linsub(p);
                CHECK_FALSE(out.waves_propagate);
                CHECK(out.coefficients.block<2, 5>(3, 0).cwiseAbs().maxCoeff() == 0.0);
                CHECK(out.coefficients.block<5, 2>(0, 3).cwiseAbs().maxCoeff() == 0.0);
            }
}

TEST_CASE("isolated flat plate: Theodorsen and Sears closed forms", "[cascade][isolated]") {
    for (double lam : {0.1, 0.5, 1.0, 2.0, 4.0}) {
        CascadeParams p;
        p.gap_chord = 1000.0;
        p.stagger = 0.0;
        p.mach = 0.0;
        p.reduced_frequency = lam;
        p.ibpa = kPi;
        const Coeff5 c = linsub(p).coefficients;
        const double k = lam / 2;
        const cd C = theodorsen(k);
        const cd J0(std::cyl_bessel_j(0.0, k)), J1(std::cyl_bessel_j(1.0, k));
        const cd S = (J0 - I * J1) * C + I * J1;
        const cd c00 = -kPi * C - I * kPi * lam / 4.0;
        const cd c01 = -kPi * C * (1.0 + 3.0 * I * lam / 4.0) - I * kPi * lam / 4.0 + kPi * lam * lam / 8.0;
        const cd c10 = -kPi * C / 4.0 - I * kPi * lam / 8.0;
        const cd c11 = -(kPi / 4.0) * (C * (1.0 + 3.0 * I * lam / 4.0) + 3.0 * I * lam / 4.0 - 9.0 * lam * lam / 32.0);
        const cd c02 = kPi * S * std::exp(-I * lam / 2.0);
        INFO("lambda = " << lam);
        CHECK(std::abs(c(0, 0) - c00) < 5e-5);
        CHECK(std::abs(c(0, 1) - c01) < 5e-5);
        CHECK(std::abs(c(1, 0) - c10) < 5e-5);
        CHECK(std::abs(c(1, 1) - c11) < 5e-5);
        CHECK(std::abs(c(0, 2) - c02) < 5e-5);
        CHECK(std::abs(c(1, 2) - c02 / 4.0) < 5e-5);
        // Smith's compressible series in the incompressible limit takes the same values
        p.kernel = Kernel::Smith;
        p.mach = 1e-9;
        p.gap_chord = 50.0;
        const Coeff5 cs = linsub(p).coefficients;
        p.kernel = Kernel::Whitehead;
        p.mach = 0.0;
        const Coeff5 cw = linsub(p).coefficients;
        CHECK(maxdiff(cs.topLeftCorner<3, 3>(), cw.topLeftCorner<3, 3>()) < 1e-8);
    }
}

TEST_CASE("Smith's series equals Whitehead's closed form at M = 0", "[cascade][whitehead]") {
    for (double s : {0.5, 0.75, 1.3})
        for (double th : {-60.0, 0.0, 30.0, 55.0})
            for (double lam : {0.05, 0.5, 1.5})
                for (double sig : {-150.0, -20.0, 45.0, 180.0}) {
                    CascadeParams p;
                    p.gap_chord = s;
                    p.stagger = th * kDeg;
                    p.reduced_frequency = lam;
                    p.ibpa = sig * kDeg;
                    p.n_points = 16;
                    p.kernel = Kernel::Smith;
                    const Coeff5 a = linsub(p).coefficients;
                    p.kernel = Kernel::Whitehead;
                    const Coeff5 b = linsub(p).coefficients;
                    INFO("s=" << s << " th=" << th << " lam=" << lam << " sig=" << sig);
                    CHECK(maxdiff(a, b) < 1e-10 * std::max(1.0, b.cwiseAbs().maxCoeff()));
                }
}

TEST_CASE("auto kernel: Whitehead at M = 0 (including sigma = 0), Smith otherwise", "[cascade]") {
    CascadeParams p = sc1(0.0, 12);
    p.mach = 0.0;
    const CascadeResult r = linsub(p);
    CHECK(r.kernel_used == Kernel::Whitehead);
    CHECK(std::isfinite(std::abs(r.coefficients(0, 0))));
    // continuity at sigma -> 0 for lambda > 0
    p.ibpa = 1e-7;
    CHECK(maxdiff(linsub(p).coefficients, r.coefficients) < 1e-5);
    CHECK(linsub(sc1(10.0, 12)).kernel_used == Kernel::Smith);
}

TEST_CASE("convergence in the number of collocation points", "[cascade][convergence]") {
    for (double lam : {0.05, 0.244, 1.0, 2.0}) {
        for (double sig : {-120.0, 0.0, 72.0}) {
            CascadeParams p = sc1(sig);
            p.reduced_frequency = lam;
            p.mach = 0.5;
            const Coeff5 d = linsub(p).coefficients;  // default n_points
            p.n_points = 64;
            const Coeff5 fine = linsub(p).coefficients;
            INFO("lambda=" << lam << " sigma=" << sig);
            CHECK(maxdiff(d, fine) <= 1e-8 * fine.cwiseAbs().maxCoeff());
        }
    }
    // tight, highly staggered, high-Mach cascades: the neighbouring blades come close to the chord
    // and the default raises n_points
    struct Tight { double s, th, M, lam, sig; };
    for (const Tight& t : {Tight{0.361, -63.7, 0.782, 0.667, -65.25}, Tight{0.405, -57.0, 0.867, 1.507, -58.4},
                           Tight{0.3, 70.0, 0.5, 0.3, 100.0}}) {
        CascadeParams p;
        p.gap_chord = t.s; p.stagger = t.th * kDeg; p.mach = t.M; p.reduced_frequency = t.lam; p.ibpa = t.sig * kDeg;
        const CascadeResult d = linsub(p);
        p.n_points = 2 * d.n_points;
        const Coeff5 fine = linsub(p).coefficients;
        INFO("tight cascade s=" << t.s << " n_points=" << d.n_points);
        CHECK(d.n_points > default_n_points(t.lam, t.M));
        CHECK(maxdiff(d.coefficients, fine) <= 1e-8 * fine.cwiseAbs().maxCoeff());
    }
    for (double lam : {3.0, 5.0}) {
        CascadeParams p = sc1(40.0);
        p.reduced_frequency = lam;
        const Coeff5 d = linsub(p).coefficients;
        p.n_points = 96;
        const Coeff5 fine = linsub(p).coefficients;
        CHECK(maxdiff(d, fine) <= 1e-6 * fine.cwiseAbs().maxCoeff());
    }
    // and the error falls fast (spectral) with n_points
    double prev = 1.0;
    CascadeParams p = sc1(72.0, 64);
    const Coeff5 fine = linsub(p).coefficients;
    for (int n : {4, 8, 16}) {
        p.n_points = n;
        const double e = maxdiff(linsub(p).coefficients, fine);
        CHECK(e < 0.2 * prev);
        prev = e;
    }
}

TEST_CASE("default_n_points grows with the acoustic wavenumber scale and rejects bad input", "[cascade][convergence][errors]") {
    CHECK(default_n_points(2.0, 0.95) > default_n_points(2.0, 0.5));
    CHECK(default_n_points(2.0, 0.5) > default_n_points(0.1, 0.5));
    CHECK(default_n_points(0.0) >= 8);
    REQUIRE_THROWS_WITH(default_n_points(1.0, 1.0), Catch::Contains("mach"));
    REQUIRE_THROWS_WITH(default_n_points(-1.0), Catch::Contains("reduced_frequency"));
}

TEST_CASE("default n_points meets the accuracy targets on random cascades", "[cascade][convergence]") {
    // seeded random geometries, Mach numbers and frequencies: the default against a reference
    // with twice the points plus 16 (<= 1e-8 relative for lambda <= 2, <= 1e-6 up to lambda = 5;
    // the rule aims at 1e-11)
    std::mt19937 rng(2026);
    int checked = 0;
    while (checked < 40) {
        CascadeParams p = random_cascade(rng, 70.0, 0.95, 0.0, 5.0);
        CascadeResult d;
        try {
            d = linsub(p);
        } catch (const turboflutter::InvalidArgument&) {
            continue;  // an exact resonance (practically never)
        }
        if (d.n_points > 100) continue;  // keep the references affordable
        p.n_points = 2 * d.n_points + 16;
        const Coeff5 fine = linsub(p).coefficients;
        const double tol = p.reduced_frequency <= 2.0 ? 1e-8 : 1e-6;
        INFO("s=" << p.gap_chord << " th=" << p.stagger / kDeg << " M=" << p.mach << " lam=" << p.reduced_frequency
                  << " sig=" << p.ibpa / kDeg << " n=" << d.n_points);
        CHECK(maxdiff(d.coefficients, fine) <= 1e-2 * tol * fine.cwiseAbs().maxCoeff());
        ++checked;
    }
}

TEST_CASE("default n_points beyond its calibrated range: tight cascades converge, the rest is refused",
          "[cascade][convergence][errors]") {
    // s/c 0.04: the neighbouring blades' images 0.02 chords from the chord line need ~410
    // points (256, the former cap, gives ~1e-8); the default is verified by a second solve
    CascadeParams p;
    p.gap_chord = 0.04;
    p.stagger = 55.0 * kDeg;
    p.mach = 0.5;
    p.reduced_frequency = 0.5;
    p.ibpa = 72.0 * kDeg;
    const CascadeResult d = linsub(p);
    CHECK(d.n_points > 400);
    CascadeParams q = p;
    q.n_points = 3 * d.n_points / 2;
    q.allow_slow = true;  // (the reference: estimated above the 1 s bound)
    const Coeff5 fine = linsub(q).coefficients;
    CHECK(maxdiff(d.coefficients, fine) <= 1e-11 * fine.cwiseAbs().maxCoeff());
    // images closer than the 1024-point default can resolve: refused before any work
    p.gap_chord = 0.75;
    p.stagger = 89.5 * kDeg;
    REQUIRE_THROWS_AS(linsub(p), turboflutter::InvalidArgument);
    REQUIRE_THROWS_WITH(linsub(p), Catch::Contains("n_points") && Catch::Contains("> 1024"));
    REQUIRE_THROWS_WITH(default_n_points_for(p), Catch::Contains("n_points"));
    // M = 0.97 (outside the calibration M <= 0.95): verified by a second solve with 1.25 times
    // the points, which is returned, and converged
    p.stagger = 55.0 * kDeg;
    p.mach = 0.97;
    p.reduced_frequency = 0.5;
    const int n_default = default_n_points_for(p);
    const CascadeResult v = linsub(p);
    CHECK(v.n_points == static_cast<int>(std::ceil(1.25 * n_default)));
    q = p;
    q.n_points = 2 * v.n_points;
    const Coeff5 ref = linsub(q).coefficients;
    CHECK(maxdiff(v.coefficients, ref) <= 1e-11 * ref.cwiseAbs().maxCoeff());
    // the acoustic-scale rule beyond 1024 points (M = 0.99, lambda = 20): refused before any solve
    p.mach = 0.99;
    p.reduced_frequency = 20.0;
    p.gap_chord = 1.0;
    p.stagger = 30.0 * kDeg;
    REQUIRE_THROWS_WITH(default_n_points_for(p), Catch::Contains("n_points") && Catch::Contains("> 1024"));
    // an explicit n_points is taken as given
    p.n_points = 64;
    CHECK_NOTHROW(linsub(p));
}

TEST_CASE("default n_points in its extended calibrated range (lambda 5-25, lambda M <= 15)", "[cascade][convergence]") {
    // the range in which linsub takes the default without a verification solve: seeded random
    // cascades against a reference with 1.5 times the points plus 8
    std::mt19937 rng(2027);
    int checked = 0;
    while (checked < 12) {
        CascadeParams p = random_cascade(rng, 70.0, 0.95, 5.0, 20.0);
        if (p.reduced_frequency * p.mach > 15.0) continue;
        CascadeResult d;
        try {
            d = linsub(p);
        } catch (const turboflutter::InvalidArgument&) {
            continue;  // an exact resonance (practically never)
        }
        if (d.n_points > 120) continue;  // keep the references affordable
        p.n_points = 3 * d.n_points / 2 + 8;
        const Coeff5 fine = linsub(p).coefficients;
        INFO("s=" << p.gap_chord << " th=" << p.stagger / kDeg << " M=" << p.mach << " lam=" << p.reduced_frequency
                  << " sig=" << p.ibpa / kDeg << " n=" << d.n_points);
        CHECK(maxdiff(d.coefficients, fine) <= 1e-10 * fine.cwiseAbs().maxCoeff());
        ++checked;
    }
}

TEST_CASE("sigma -> sigma + 2 pi invariance and wrapping", "[cascade]") {
    const Coeff5 a = linsub(sc1(72.0, 12)).coefficients;
    const Coeff5 b = linsub(sc1(72.0 + 360.0, 12)).coefficients;
    const Coeff5 c = linsub(sc1(72.0 - 720.0, 12)).coefficients;
    CHECK(maxdiff(a, b) < 1e-11);
    CHECK(maxdiff(a, c) < 1e-11);
    CHECK(wrap_ibpa(kPi) == Approx(kPi));
    CHECK(wrap_ibpa(-kPi) == Approx(kPi));
    CHECK(wrap_ibpa(3 * kPi / 2) == Approx(-kPi / 2));
}

TEST_CASE("mirror symmetry: stagger and IBPA reversed", "[cascade][symmetry]") {
    // Reflecting the cascade about the chord line maps (theta, sigma) -> (-theta, -sigma) and flips
    // h, alpha, lift, moment, upwash and vorticity, but not pressure.
    for (double sig : {-100.0, 0.5, 30.0}) {
        CascadeParams p = sc1(sig, 14);
        p.mach = 0.6;
        p.reduced_frequency = 0.8;
        const CascadeResult a = linsub(p);
        p.stagger = -p.stagger;
        p.ibpa = -p.ibpa;
        const CascadeResult b = linsub(p);
        REQUIRE(a.waves_propagate == b.waves_propagate);
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 5; ++j) {
                const double sign = ((i >= 3) != (j >= 3)) ? -1.0 : 1.0;
                CHECK(std::abs(a.coefficients(i, j) - sign * b.coefficients(i, j)) < 1e-11);
            }
    }
}

TEST_CASE("steady limit lambda -> 0 is continuous", "[cascade][steady]") {
    for (double sig : {-60.0, 30.0, 150.0}) {
        CascadeParams p = sc1(sig, 16);
        p.mach = 0.4;
        p.reduced_frequency = 0.0;
        const Coeff5 a = linsub(p).coefficients;
        p.reduced_frequency = 1e-6;
        const Coeff5 b = linsub(p).coefficients;
        CHECK(maxdiff(a.topLeftCorner<3, 3>(), b.topLeftCorner<3, 3>()) < 1e-4);
        CHECK(std::isfinite(a(0, 1).real()));
    }
    // isolated steady plate: lift slope 2 pi / sqrt(1 - M^2) (per rho U^2 c alpha: -pi / B)
    CascadeParams p;
    p.gap_chord = 200.0;
    p.mach = 0.5;
    p.reduced_frequency = 0.0;
    p.ibpa = kPi;
    const Coeff5 c = linsub(p).coefficients;
    CHECK(c(0, 1).real() == Approx(-kPi / std::sqrt(1 - 0.25)).epsilon(1e-4));
    CHECK(std::abs(c(0, 1).imag()) < 1e-10);
}

TEST_CASE("near a resonance the coefficients stay finite on both sides", "[cascade][resonance]") {
    CascadeParams p = sc1(0.0, 12);
    const auto res = resonance_ibpa(p.gap_chord, p.stagger, p.mach, p.reduced_frequency);
    for (double eps : {1e-3, 1e-5, 1e-7}) {
        for (double side : {-1.0, 1.0}) {
            p.ibpa = res.second + side * eps * kDeg;
            const Coeff5 c = linsub(p).coefficients;
            CHECK(c.cwiseAbs().maxCoeff() < 100.0);
        }
    }
    // square-root behaviour very close to it: the lift changes like sqrt(distance)
    p.ibpa = res.second - 1e-10;
    const cd a = linsub(p).coefficients(0, 0);
    p.ibpa = res.second - 4e-10;
    const cd b = linsub(p).coefficients(0, 0);
    p.ibpa = res.second - 16e-10;
    const cd c = linsub(p).coefficients(0, 0);
    const double ratio = std::abs(c - b) / std::abs(b - a);
    CHECK(ratio == Approx(2.0).epsilon(0.1));
}

TEST_CASE("pitch axis moves the pitch and the moment axis; aero_matrix follows eq. 4.14", "[cascade]") {
    CascadeParams p = sc1(72.0, 14);
    const Coeff5 le = linsub(p).coefficients;
    p.pitch_axis = 0.5;
    const Coeff5 mid = linsub(p).coefficients;
    const double x = 0.5, lam = p.reduced_frequency;
    // rotation about x: h_LE = -x alpha; moment about x = moment about LE - x lift
    CHECK(std::abs(mid(0, 1) - (le(0, 1) - I * lam * x * le(0, 0))) < 1e-12);
    CHECK(std::abs(mid(1, 1) - (le(1, 1) - I * lam * x * le(1, 0) - x * (le(0, 1) - I * lam * x * le(0, 0)))) < 1e-12);
    CHECK(std::abs(mid(0, 0) - le(0, 0)) < 1e-12);
    const Eigen::Matrix2cd H = aero_matrix(p);
    CHECK(std::abs(H(1, 1) - 2.0 * mid(1, 1)) < 1e-12);  // pitch-up about x and clockwise moment: signs cancel
    CHECK(std::abs(H(0, 0) - 2.0 * I * lam * le(0, 0)) < 1e-12);
}

TEST_CASE("N = 4 influence coefficients of SC1 (Fig. 2.9)", "[cascade][reference]") {
    const std::string js = tf_test::read_reference_json();
    const auto row = tf_test::complex_list(js, "sc1_influence_n4_first_row", "");
    REQUIRE(row.size() == 4);
    const int N = 4;
    std::vector<cd> l(N);
    for (int n = 0; n < N; ++n) {
        CascadeParams p = sc1(360.0 * n / N);
        p.pitch_axis = 0.5;
        l[n] = 2.0 * linsub(p).coefficients(1, 1);
    }
    // L = E diag(l) E*, E_mn = exp(i 2 pi m n / N) / sqrt(N): first row L_0k = (1/N) sum_n l_n exp(-i 2 pi n k / N)
    for (int k = 0; k < N; ++k) {
        cd acc = 0.0;
        for (int n = 0; n < N; ++n) acc += l[n] * std::exp(-I * (2.0 * kPi * n * k / N));
        acc /= double(N);
        INFO("k = " << k << " got " << acc << " ref " << row[k]);
        CHECK(std::abs(acc - row[k]) < 2e-4 * std::max(0.1, std::abs(row[k])));
    }
}

TEST_CASE("linsub_grid equals single solves and does not depend on the thread count", "[cascade][grid]") {
    const std::vector<double> ibpa = {-2.0, -0.3, 0.7, 2.9};
    const std::vector<double> lam = {0.1, 0.8, 1.7};
    CascadeParams base = sc1(0.0, 10);
    const auto one = linsub_grid(base, ibpa, lam, 1);
    const auto two = linsub_grid(base, ibpa, lam, 2);
    const auto three = linsub_grid(base, ibpa, lam, 3);
    REQUIRE(one.size() == 12);
    for (std::size_t k = 0; k < one.size(); ++k) {
        CHECK(maxdiff(one[k], two[k]) == 0.0);
        CHECK(maxdiff(one[k], three[k]) == 0.0);
    }
    CascadeParams p = base;
    p.ibpa = ibpa[2];
    p.reduced_frequency = lam[1];
    CHECK(maxdiff(one[2 * 3 + 1], linsub(p).coefficients) == 0.0);
}

TEST_CASE("IBPA sweeps with the tabulated kernel tails agree with single solves", "[cascade][grid][sweep]") {
    // the table replaces the tails' Hurwitz/direct sums by a Chebyshev series in the lattice
    // offset: the same matrices to rounding, across geometries (interpolated and direct fills),
    // Mach numbers, reduced frequencies and IBPAs through the acoustic resonances
    struct Case {
        double s, stagger_deg, mach, lambda;
        int n_points;
    };
    const Case cases[] = {{0.75, 55.0, 0.18, 0.244, 0}, {1.0, 45.0, 0.7, 0.5, 0}, {0.3, 70.0, 0.5, 1.0, 0},
                          {3.0, 10.0, 0.9, 2.0, 0},    {0.6, -30.0, 0.8, 5.0, 0}, {0.75, 55.0, 0.18, 0.0, 20},
                          {1.5, 20.0, 0.0, 0.7, 12},   {1.0, 0.0, 0.5, 80.0, 143}};  // (lambda 80: no usable table)
    std::vector<double> ibpa;
    for (int i = 0; i < static_cast<int>(kSweepTableMin) + 12; ++i) ibpa.push_back((-179.3 + 5.9 * i) * kDeg);
    for (const Case& c : cases) {
        CascadeParams base;
        base.gap_chord = c.s;
        base.stagger = c.stagger_deg * kDeg;
        base.mach = c.mach;
        base.reduced_frequency = c.lambda;
        base.n_points = c.n_points;
        base.pitch_axis = 0.4;
        if (c.mach == 0.0) base.kernel = Kernel::Smith;  // (auto would route M = 0 to Whitehead)
        const auto one = linsub_ibpa_sweep(base, ibpa, 1);
        const auto two = linsub_ibpa_sweep(base, ibpa, 2);
        REQUIRE(one.size() == ibpa.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < ibpa.size(); ++i) {
            CHECK(maxdiff(one[i].coefficients, two[i].coefficients) == 0.0);
            CascadeParams p = base;
            p.ibpa = ibpa[i];
            const Coeff5 ref = linsub(p).coefficients;
            worst = std::max(worst, maxdiff(one[i].coefficients, ref) / ref.cwiseAbs().maxCoeff());
        }
        INFO("s/c " << c.s << " stagger " << c.stagger_deg << " M " << c.mach << " lambda " << c.lambda);
        CHECK(worst < 1e-12);
    }
    // the grid uses the same sweeps per reduced frequency, with any thread count
    const std::vector<double> lam = {0.3, 1.1};
    const CascadeParams base = sc1(0.0, 14);
    const auto g1 = linsub_grid(base, ibpa, lam, 1);
    const auto g3 = linsub_grid(base, ibpa, lam, 3);
    const auto sw = linsub_ibpa_sweep([&] { CascadeParams p = base; p.reduced_frequency = lam[1]; return p; }(), ibpa, 2);
    for (std::size_t i = 0; i < ibpa.size(); ++i) {
        CHECK(maxdiff(g1[i * 2 + 1], sw[i].coefficients) == 0.0);
        CHECK(maxdiff(g1[i * 2], g3[i * 2]) == 0.0);
        CHECK(maxdiff(g1[i * 2 + 1], g3[i * 2 + 1]) == 0.0);
    }
    CHECK_THROWS_AS(linsub_ibpa_sweep(base, ibpa, 0), turboflutter::InvalidArgument);
    CHECK_THROWS_AS(linsub_ibpa_sweep(base, {0.1, std::nan("")}, 1), turboflutter::InvalidArgument);
}

TEST_CASE("series_tol: a looser summation target stays within it and sums fewer terms", "[cascade][convergence]") {
    // seeded random cascades: the coefficients at series_tol = 1e-9 and 1e-7 against the default
    // (1e-13) are within series_tol of the largest coefficient, and the looser tails take fewer
    // series terms
    std::mt19937 rng(917);
    int checked = 0;
    long terms_default = 0, terms_loose = 0;
    while (checked < 60) {
        CascadeParams p = random_cascade(rng, 65.0, 0.9, 0.05, 6.0);
        CascadeResult ref;
        try {
            ref = linsub(p);
        } catch (const turboflutter::InvalidArgument&) {
            continue;  // an exact resonance (practically never)
        }
        const double scale = ref.coefficients.cwiseAbs().maxCoeff();
        for (double tol : {1e-9, 1e-7}) {
            CascadeParams q = p;
            q.series_tol = tol;
            const CascadeResult r = linsub(q);
            INFO("s=" << p.gap_chord << " th=" << p.stagger / kDeg << " M=" << p.mach << " lam="
                      << p.reduced_frequency << " sig=" << p.ibpa / kDeg << " series_tol=" << tol);
            CHECK(r.n_points == ref.n_points);
            CHECK(maxdiff(r.coefficients, ref.coefficients) <= tol * scale);
            if (tol == 1e-9) {
                terms_default += ref.series_terms;
                terms_loose += r.series_terms;
            }
        }
        ++checked;
    }
    CHECK(terms_loose < terms_default);
    // IBPA sweeps that share tail tables sum at the default target whatever series_tol says
    CascadeParams base = sc1(0.0);
    base.mach = 0.6;
    base.reduced_frequency = 1.3;
    base.series_tol = 1e-7;
    std::vector<double> ibpa;
    for (std::size_t i = 0; i < kSweepTableMin; ++i) ibpa.push_back(-3.0 + 6.0 * (i + 0.5) / kSweepTableMin);
    const std::vector<CascadeResult> sweep = linsub_ibpa_sweep(base, ibpa, 1);
    for (std::size_t i = 0; i < ibpa.size(); i += 7) {
        CascadeParams p = base;
        p.ibpa = ibpa[i];
        p.series_tol = 1e-13;
        const Coeff5 single = linsub(p).coefficients;
        CHECK(maxdiff(sweep[i].coefficients, single) <= 1e-12 * single.cwiseAbs().maxCoeff());
    }
}

TEST_CASE("invalid input raises InvalidArgument naming the parameter", "[cascade][errors]") {
    using turboflutter::InvalidArgument;
    auto expect = [](CascadeParams p, const std::string& word) {
        try {
            linsub(p);
            FAIL("no exception for " << word);
        } catch (const InvalidArgument& e) {
            CHECK_THAT(std::string(e.what()), Catch::Contains(word));
        }
    };
    const double nan = std::nan("");
    const double inf = std::numeric_limits<double>::infinity();
    CascadeParams p = sc1(30.0, 8);
    auto q = p; q.mach = 1.0; expect(q, "mach");
    q = p; q.mach = -0.1; expect(q, "mach");
    q = p; q.mach = nan; expect(q, "mach");
    q = p; q.gap_chord = 0.0; expect(q, "gap_chord");
    q = p; q.gap_chord = -1.0; expect(q, "gap_chord");
    q = p; q.gap_chord = inf; expect(q, "gap_chord");
    q = p; q.stagger = kPi / 2; expect(q, "stagger");
    q = p; q.stagger = nan; expect(q, "stagger");
    q = p; q.reduced_frequency = -0.1; expect(q, "reduced_frequency");
    q = p; q.reduced_frequency = inf; expect(q, "reduced_frequency");
    q = p; q.ibpa = nan; expect(q, "ibpa");
    q = p; q.ibpa = inf; expect(q, "ibpa");
    q = p; q.pitch_axis = nan; expect(q, "pitch_axis");
    q = p; q.pitch_axis = 1e200; expect(q, "pitch_axis");  // |x| <= 1e4: the axis transfer would overflow
    q = p; q.n_points = 1; expect(q, "n_points");
    q = p; q.n_points = -3; expect(q, "n_points");
    q = p; q.series_tol = 1e-14; expect(q, "series_tol");
    q = p; q.series_tol = 1e-5; expect(q, "series_tol");
    q = p; q.series_tol = nan; expect(q, "series_tol");
    q = p; q.reduced_frequency = 0.0; q.ibpa = 0.0; expect(q, "actuator-disc");
    q = p; q.reduced_frequency = 0.0; q.ibpa = 2 * kPi; expect(q, "actuator-disc");
    q = p; q.kernel = Kernel::Whitehead; expect(q, "kernel");
    q = p; q.mach = 0.0; q.ibpa = 0.0; q.kernel = Kernel::Smith; expect(q, "kernel");
    const auto res = resonance_ibpa(p.gap_chord, p.stagger, p.mach, p.reduced_frequency);
    q = p; q.ibpa = res.first; expect(q, "resonance");
    q = p; q.ibpa = res.second; expect(q, "resonance");
    CHECK_THROWS_AS(parse_kernel("fast"), InvalidArgument);
    CHECK(parse_kernel("whitehead") == Kernel::Whitehead);
    CHECK_THROWS_AS(linsub_grid(p, {0.1}, {0.1}, 0), InvalidArgument);
    CHECK_THROWS_AS(linsub_grid(p, {0.1, 0.0}, {0.0}, 1), InvalidArgument);
}

TEST_CASE("seeded fuzz: finite results or InvalidArgument only", "[cascade][fuzz]") {
    std::mt19937_64 rng(20261213);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    int solved = 0, rejected = 0;
    for (int it = 0; it < 2000; ++it) {
        CascadeParams p;
        p.gap_chord = 0.2 + 2.8 * U(rng);
        p.stagger = (U(rng) * 2 - 1) * 80.0 * kDeg;
        p.mach = U(rng) < 0.1 ? 0.0 : 0.95 * U(rng);
        p.reduced_frequency = U(rng) < 0.05 ? 0.0 : 5.0 * U(rng);
        p.ibpa = U(rng) < 0.05 ? 0.0 : (U(rng) * 2 - 1) * 4.0;
        p.n_points = 2 + static_cast<int>(U(rng) * 20);
        p.pitch_axis = U(rng);
        try {
            const CascadeResult r = linsub(p);
            bool finite = true;
            for (int i = 0; i < 5; ++i)
                for (int j = 0; j < 5; ++j)
                    finite = finite && std::isfinite(r.coefficients(i, j).real()) && std::isfinite(r.coefficients(i, j).imag());
            INFO("s=" << p.gap_chord << " th=" << p.stagger << " M=" << p.mach << " lam=" << p.reduced_frequency << " sig=" << p.ibpa);
            CHECK(finite);
            ++solved;
        } catch (const turboflutter::InvalidArgument&) {
            ++rejected;
        }
    }
    CHECK(solved > 1800);
}

TEST_CASE("solves estimated above the time bound are refused up front; allow_slow opts in",
          "[cascade][errors][cost]") {
    // issue 19's slow reproducers (35 s, > 200 s, and a refusal after 47 s before the bound)
    CascadeParams a = sc1(72.0);
    a.mach = 0.9998033444360377;
    CascadeParams b = sc1(10.0, 2);
    b.stagger = 52.39498201353496 * kDeg;
    b.mach = 0.9999999999999999;
    b.reduced_frequency = 0.1;
    CascadeParams c = sc1(72.0);
    c.gap_chord = 3.0;
    c.mach = 0.9999999999;
    c.reduced_frequency = 1e-8;
    for (const CascadeParams& p : {a, b, c}) {
        INFO("M=" << p.mach << " n_points=" << p.n_points);
        CHECK(linsub_cost_estimate(p) > kSolveTimeBound);
        // validate() (O(1), no kernel sum) refuses: the refusal comes before any work
        REQUIRE_THROWS_AS(p.validate(), turboflutter::InvalidArgument);
        REQUIRE_THROWS_WITH(p.validate(), Catch::StartsWith("allow_slow: this cascade solve is estimated to take") &&
                                              Catch::Contains("allow_slow=True"));
        try {
            p.validate();
        } catch (const turboflutter::InvalidArgument& e) {
            CHECK(e.parameter() == "allow_slow");
        }
        REQUIRE_THROWS_WITH(linsub(p), Catch::Contains("allow_slow"));
        CascadeParams q = p;
        q.allow_slow = true;  // the opt-in: valid (solving it is what the bound avoids)
        CHECK_NOTHROW(q.validate());
    }
    // a grid is refused before its first solve when any point is over the bound
    CascadeParams g = sc1(0.0);
    g.mach = 0.9998033444360377;
    REQUIRE_THROWS_WITH(linsub_grid(g, {1.0, 1.2}, {1e-3, 0.244}, 1), Catch::Contains("allow_slow"));
    // the estimate: independent of the IBPA, growing with the Mach number, the reduced frequency,
    // the gap and the collocation points; the everyday cases far inside the bound
    CascadeParams e = sc1(72.0);
    CHECK(linsub_cost_estimate(e) < 1e-2 * kSolveTimeBound);
    double prev = 0.0;
    for (double M : {0.18, 0.5, 0.9, 0.99, 0.999}) {
        e.mach = M;
        const double t = linsub_cost_estimate(e);
        CHECK(t > prev);
        prev = t;
        CascadeParams f = e;
        f.ibpa = -30.0 * kDeg;
        CHECK(linsub_cost_estimate(f) == t);
    }
    e = sc1(72.0);
    CascadeParams f = e;
    f.reduced_frequency = 20.0;
    CHECK(linsub_cost_estimate(f) > linsub_cost_estimate(e));
    f = e;
    f.gap_chord = 30.0;
    f.reduced_frequency = 20.0;
    CascadeParams h = f;
    h.gap_chord = 3.0;
    CHECK(linsub_cost_estimate(f) > linsub_cost_estimate(h));
    f = e;
    f.n_points = 200;
    CHECK(linsub_cost_estimate(f) > linsub_cost_estimate(e));
}

TEST_CASE("a cascade solve stops on an interruption request", "[cascade][interrupt]") {
    CascadeParams p = sc1(72.0, 96);  // 96 points: the LU checks every 32 rows
    turboflutter::request_interrupt();
    REQUIRE_THROWS_AS(linsub(p), turboflutter::Interrupted);
    turboflutter::clear_interrupt();
    const CascadeResult r = linsub(p);
    CHECK(r.coefficients.allFinite());
}
