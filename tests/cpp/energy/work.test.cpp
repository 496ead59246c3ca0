// Tests of the energy formulas on given coefficient matrices (no cascade solver involved).
//
// Independent sources used for expected values:
// - Theodorsen's lift and moment on an isolated flat plate (h down, alpha nose up, b = c/2,
//   a = 2 x - 1 semichords aft of midchord):
//     L = pi rho b^2 (h'' + U alpha' - b a alpha'') + 2 pi rho U b C(k) (h' + U alpha + b (1/2 - a) alpha')
//     M = pi rho b^2 (b a h'' - U b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'')
//         + 2 pi rho U b^2 (a + 1/2) C(k) (h' + U alpha + b (1/2 - a) alpha')
//   integrated over a cycle by hand give, with C = F + i G, lambda = 2 k,
//     Xi_plunge = 2 pi lambda F,
//     Xi_pitch(a) = -(pi/2) [ -k (1/2 - a) + 2 (a + 1/2) (G + F k (1/2 - a)) ];
//   C(k) from std::cyl_bessel_j / std::cyl_neumann (Hankel functions of the second kind).
// - The LINSUB-normalised isolated-plate matrix about the leading edge (tests/data/README.md)
//   is used as a synthetic "given" coefficient matrix.
// - Eq. 4.5 and 4.10-4.13 of the theory text coded literally below (matrix about the leading
//   edge, real signals sampled on a fine grid, trapezoidal rule) as a third route to C_w.

#include <catch2/catch.hpp>

#include "../closed_forms.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/energy.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <random>

namespace te = turboflutter::energy;
using cd = std::complex<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;
const cd I(0.0, 1.0);

using turboflutter_test::theodorsen;

// Isolated flat plate, LINSUB normalisation, about the leading edge (README closed forms).
Eigen::Matrix2cd isolated_plate_le(double lambda) {
    const cd C = theodorsen(lambda / 2.0);
    Eigen::Matrix2cd m;
    m(0, 0) = -kPi * C - I * kPi * lambda / 4.0;
    m(0, 1) = -kPi * C * (1.0 + 3.0 * I * lambda / 4.0) - I * kPi * lambda / 4.0 + kPi * lambda * lambda / 8.0;
    m(1, 0) = -kPi * C / 4.0 - I * kPi * lambda / 8.0;
    m(1, 1) = -(kPi / 4.0) * (C * (1.0 + 3.0 * I * lambda / 4.0) + 3.0 * I * lambda / 4.0 - 9.0 * lambda * lambda / 32.0);
    return m;
}

using turboflutter_test::theodorsen_pitch_damping;
using turboflutter_test::theodorsen_plunge_damping;

// Eq. 4.5, 4.7, 4.10-4.13 literally: coefficients about the leading edge, C_L = 2 f/(rho U^2 c) etc.
double work_eq45(const Eigen::Matrix2cd& c_le, double lambda, cd ybar, cd thbar, double x, int n) {
    const cd CLh = 2.0 * c_le(0, 0), CLa = 2.0 * c_le(0, 1), CMh = 2.0 * c_le(1, 0), CMa = 2.0 * c_le(1, 1);
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double t = 2.0 * kPi * i / n;
        const cd ey = ybar * std::exp(I * t);  // ybar carries exp(i phi_y)
        const cd et = thbar * std::exp(I * t);
        const cd CL = CLh * I * lambda * (ey + x * et) - CLa * et;
        const cd CM = CMh * I * lambda * (ey + x * et) - CMa * et;
        const cd Ch = I * ey + I * x * et;
        const cd Cad = -I * et;
        const double g = CL.real() * Ch.real() + CM.real() * Cad.real();
        sum += (i == 0 || i == n) ? 0.5 * g : g;
    }
    return sum * 2.0 * kPi / n;
}

// Transfer a LINSUB matrix from axis x0 to axis x1 (loads and displacements moved by rigid-body
// kinematics; written independently of the library's work_matrix).
Eigen::Matrix2cd transfer(const Eigen::Matrix2cd& c, double lambda, double x0, double x1) {
    const double e = x0 - x1;
    const cd il = I * lambda;
    Eigen::Matrix2cd r;
    r(0, 0) = c(0, 0);
    r(0, 1) = c(0, 1) + il * e * c(0, 0);
    r(1, 0) = c(1, 0) + e * c(0, 0);
    r(1, 1) = c(1, 1) + il * e * c(1, 0) + e * c(0, 1) + il * e * e * c(0, 0);
    return r;
}

Eigen::Matrix2cd random_matrix(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    Eigen::Matrix2cd m;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) m(i, j) = cd(u(rng), u(rng));
    return m;
}

te::Motion make_motion(cd y, cd th, double axis) {
    te::Motion m;
    m.plunge = y;
    m.pitch = th;
    m.pitch_axis = axis;
    return m;
}

}  // namespace

TEST_CASE("isolated plate: plunge damping equals Theodorsen's closed form", "[energy][work]") {
    for (double lambda : {0.05, 0.1, 0.244, 0.5, 1.0, 2.0, 4.0}) {
        const Eigen::Matrix2cd c = isolated_plate_le(lambda);
        const double expected = theodorsen_plunge_damping(lambda);
        CHECK(te::aerodynamic_damping(c, lambda, te::Mode::Plunge, 0.5, 0.0) == Approx(expected).epsilon(1e-12));
        // the time-domain route
        const double w = te::work_per_cycle_integrated(c, lambda, make_motion(0.01, 0.0, 0.5), 0.0);
        CHECK(te::damping_from_work(w, 0.01) == Approx(expected).epsilon(1e-12));
        CHECK(expected > 0.0);  // plunge of an isolated plate is always damped
    }
}

TEST_CASE("isolated plate: pitch damping about any axis equals Theodorsen's closed form", "[energy][work]") {
    for (double lambda : {0.05, 0.244, 0.5, 1.0, 3.0}) {
        const Eigen::Matrix2cd c = isolated_plate_le(lambda);
        for (double x : {-0.5, 0.0, 0.25, 0.4, 0.5, 0.75, 1.0, 1.5}) {
            const double expected = theodorsen_pitch_damping(lambda, x);
            INFO("lambda = " << lambda << ", x = " << x);
            CHECK(te::aerodynamic_damping(c, lambda, te::Mode::Pitch, x, 0.0) ==
                  Approx(expected).epsilon(1e-11).margin(1e-13));
            const double w = te::work_per_cycle_integrated(c, lambda, make_motion(0.0, 0.02, x), 0.0, 16);
            CHECK(te::damping_from_work(w, 0.02) == Approx(expected).epsilon(1e-11).margin(1e-13));
        }
    }
    // midchord torsion of an isolated plate is stable; about the quarter chord the circulatory
    // part has no moment and only the non-circulatory damping remains (Xi = pi k / 2 = pi lambda / 4)
    CHECK(theodorsen_pitch_damping(0.3, 0.5) > 0.0);
    CHECK(te::aerodynamic_damping(isolated_plate_le(0.3), 0.3, te::Mode::Pitch, 0.25, 0.0) ==
          Approx(kPi * 0.3 / 4.0).epsilon(1e-12));
}

TEST_CASE("closed form equals eq. 4.5 and the library's time integration", "[energy][work]") {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::Matrix2cd c_le = random_matrix(rng);
        const double lambda = 2.0 * std::abs(u(rng)) + 0.01;
        const double x = 0.5 + u(rng);
        const cd y(u(rng), u(rng));
        const cd th(u(rng), u(rng));
        const te::Motion m = make_motion(y, th, x);
        const double ref = work_eq45(c_le, lambda, y, th, x, 2000);
        const double closed = te::work_per_cycle(c_le, lambda, m, 0.0);
        const double integ = te::work_per_cycle_integrated(c_le, lambda, m, 0.0, 64);
        const double scale = std::abs(ref) + 1e-3;
        CHECK(closed == Approx(ref).margin(1e-10 * scale * 100));
        CHECK(integ == Approx(closed).margin(1e-12 * scale * 100));
        // the same motion with the matrix moved to another reference axis
        const double x1 = u(rng);
        const Eigen::Matrix2cd c1 = transfer(c_le, lambda, 0.0, x1);
        CHECK(te::work_per_cycle(c1, lambda, m, x1) == Approx(closed).margin(1e-11 * scale * 100));
        CHECK(te::work_per_cycle_integrated(c1, lambda, m, x1, 7) == Approx(closed).margin(1e-11 * scale * 100));
        // and with the matrix referred to the pitch axis itself
        const Eigen::Matrix2cd cx = transfer(c_le, lambda, 0.0, x);
        CHECK(te::work_per_cycle(cx, lambda, m) == Approx(closed).margin(1e-11 * scale * 100));
        // pure-mode closed forms (axis-specific formula -2 Im C11 when referred to the pitch axis)
        CHECK(te::aerodynamic_damping(cx, lambda, te::Mode::Pitch, x) == Approx(-2.0 * cx(1, 1).imag()));
        CHECK(te::aerodynamic_damping(c_le, lambda, te::Mode::Pitch, x, 0.0) ==
              Approx(-2.0 * cx(1, 1).imag()).margin(1e-12));
        CHECK(te::aerodynamic_damping(c1, lambda, te::Mode::Plunge, x, x1) ==
              Approx(-2.0 * lambda * c_le(0, 0).real()));
    }
}

TEST_CASE("a 5x5 matrix uses its motion block only", "[energy][work]") {
    std::mt19937 rng(7);
    Eigen::Matrix<cd, 5, 5> big;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) big(i, j) = cd(u(rng), u(rng));
    const Eigen::Matrix2cd small = big.topLeftCorner<2, 2>();
    const te::Motion m = make_motion(cd(0.1, 0.02), cd(0.0, 0.03), 0.4);
    CHECK(te::work_per_cycle(big, 0.7, m, 0.1) == Approx(te::work_per_cycle(small, 0.7, m, 0.1)));
    CHECK(te::work_per_cycle_integrated(big, 0.7, m, 0.1) == Approx(te::work_per_cycle(small, 0.7, m, 0.1)));
    CHECK(te::aerodynamic_damping(big, 0.7, te::Mode::Pitch, 0.4, 0.1) ==
          Approx(te::aerodynamic_damping(small, 0.7, te::Mode::Pitch, 0.4, 0.1)));
}

TEST_CASE("damping is independent of the amplitude (linear theory)", "[energy][work]") {
    const Eigen::Matrix2cd c = isolated_plate_le(0.6);
    const te::Motion base = make_motion(cd(0.3, 0.1), cd(0.02, -0.05), 0.35);
    const double xi_p = te::aerodynamic_damping(c, 0.6, base, 0.0, te::Mode::Pitch);
    const double xi_h = te::aerodynamic_damping(c, 0.6, base, 0.0, te::Mode::Plunge);
    for (cd s : {cd(1e-4, 0.0), cd(0.0, 3.0), cd(-20.0, 7.0), cd(1e3, -1e3)}) {
        te::Motion m = base;
        m.plunge *= s;
        m.pitch *= s;
        CHECK(te::aerodynamic_damping(c, 0.6, m, 0.0, te::Mode::Pitch) == Approx(xi_p).epsilon(1e-12));
        CHECK(te::aerodynamic_damping(c, 0.6, m, 0.0, te::Mode::Plunge) == Approx(xi_h).epsilon(1e-12));
        // the work itself scales with |s|^2
        CHECK(te::work_per_cycle(c, 0.6, m, 0.0) ==
              Approx(std::norm(s) * te::work_per_cycle(c, 0.6, base, 0.0)).epsilon(1e-12));
    }
}

TEST_CASE("combined mode: quadratic form and phase sweep", "[energy][work]") {
    std::mt19937 rng(99);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Matrix2cd c = random_matrix(rng);
        const double lambda = 0.37 + 0.2 * trial;
        const double x = 0.1 * trial - 0.2;
        const double ybar = 0.04, thbar = 0.015;
        auto W = [&](cd y, cd th) { return te::work_per_cycle_integrated(c, lambda, make_motion(y, th, x), 0.2); };
        const double wy = W(ybar, 0.0), wt = W(0.0, thbar);
        // pure modes from the damping functions
        CHECK(-wy / (kPi * ybar * ybar) ==
              Approx(te::aerodynamic_damping(c, lambda, te::Mode::Plunge, x, 0.2)).margin(1e-12));
        CHECK(-wt / (kPi * thbar * thbar) ==
              Approx(te::aerodynamic_damping(c, lambda, te::Mode::Pitch, x, 0.2)).margin(1e-12));
        // cross terms from four phases (polarisation); then any phase phi follows
        const double b = 0.5 * (W(ybar, thbar) - W(ybar, -thbar));
        const double s = 0.5 * (W(ybar, I * thbar) - W(ybar, -I * thbar));
        CHECK(W(ybar, thbar) + W(ybar, -thbar) == Approx(2.0 * (wy + wt)).margin(1e-14));
        for (int k = 0; k < 24; ++k) {
            const double phi = 2.0 * kPi * k / 24.0 + 0.1;
            const cd th = thbar * std::exp(I * phi);
            const double expected = wy + wt + b * std::cos(phi) + s * std::sin(phi);
            CHECK(te::work_per_cycle(c, lambda, make_motion(ybar, th, x), 0.2) == Approx(expected).margin(1e-13));
        }
        // the Hermitian work matrix reproduces everything: pure terms and cross terms
        const Eigen::Matrix2cd A = te::work_matrix(c, lambda, x, 0.2);
        CHECK(std::abs(A(0, 0).imag()) == 0.0);
        CHECK(std::abs(A(1, 1).imag()) == 0.0);
        CHECK(std::abs(A(1, 0) - std::conj(A(0, 1))) == 0.0);
        CHECK(kPi * A(0, 0).real() * ybar * ybar == Approx(wy).margin(1e-14));
        CHECK(kPi * A(1, 1).real() * thbar * thbar == Approx(wt).margin(1e-14));
        CHECK(2.0 * kPi * ybar * thbar * A(0, 1).real() == Approx(b).margin(1e-14));
        CHECK(-2.0 * kPi * ybar * thbar * A(0, 1).imag() == Approx(s).margin(1e-14));
    }
}

TEST_CASE("work_matrix: the least damped combined mode", "[energy][work]") {
    // For a Hermitian A, max over unit q of q^H A q is its largest eigenvalue.
    std::mt19937 rng(3);
    const Eigen::Matrix2cd c = random_matrix(rng);
    const Eigen::Matrix2cd A = te::work_matrix(c, 0.8, 0.5, 0.0);
    const double tr = A.trace().real();
    const double det = (A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0)).real();
    const double lmax = 0.5 * tr + std::sqrt(0.25 * tr * tr - det);
    double best = -1e300;
    for (int i = 0; i <= 400; ++i) {
        for (int j = 0; j < 64; ++j) {
            const double a = 0.5 * kPi * i / 400.0, p = 2.0 * kPi * j / 64.0;
            const double w = te::work_per_cycle(c, 0.8, make_motion(std::cos(a), std::sin(a) * std::exp(I * p), 0.5), 0.0);
            best = std::max(best, w / kPi);
        }
    }
    CHECK(best <= lmax * (1.0 + 1e-12) + 1e-12);
    CHECK(best == Approx(lmax).epsilon(1e-3));
}

TEST_CASE("invalid input throws InvalidArgument naming the parameter", "[energy][work]") {
    using turboflutter::InvalidArgument;
    const Eigen::Matrix2cd c = isolated_plate_le(0.5);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(te::parse_mode("torsional"), InvalidArgument);
    CHECK_THROWS_WITH(te::parse_mode("flap"), Catch::Contains("mode") && Catch::Contains("plunge"));
    CHECK(te::parse_mode("pitch") == te::Mode::Pitch);
    CHECK(te::parse_mode("plunge") == te::Mode::Plunge);
    CHECK(te::parse_mode("bending") == te::Mode::Plunge);
    CHECK(te::mode_name(te::Mode::Pitch) == "pitch");

    CHECK_THROWS_WITH(te::work_per_cycle(c, 0.5, make_motion(cd(nan, 0.0), 0.0, 0.5)), Catch::Contains("plunge"));
    CHECK_THROWS_WITH(te::work_per_cycle(c, 0.5, make_motion(0.0, cd(0.0, inf), 0.5)), Catch::Contains("pitch"));
    CHECK_THROWS_WITH(te::work_per_cycle(c, 0.5, make_motion(0.1, 0.0, nan)), Catch::Contains("pitch_axis"));
    CHECK_THROWS_WITH(te::work_per_cycle(c, -0.5, make_motion(0.1, 0.0, 0.5)), Catch::Contains("reduced_frequency"));
    CHECK_THROWS_WITH(te::work_per_cycle(c, nan, make_motion(0.1, 0.0, 0.5)), Catch::Contains("reduced_frequency"));
    CHECK_THROWS_WITH(te::work_per_cycle(c, 0.5, make_motion(0.1, 0.0, 0.5), inf), Catch::Contains("coefficient_axis"));
    CHECK_THROWS_WITH(te::work_per_cycle_integrated(c, 0.5, make_motion(0.1, 0.0, 0.5), 0.0, 2),
                      Catch::Contains("n_steps"));
    const Eigen::MatrixXcd wrong = Eigen::MatrixXcd::Zero(3, 3);
    CHECK_THROWS_WITH(te::work_per_cycle(wrong, 0.5, make_motion(0.1, 0.0, 0.5)), Catch::Contains("2x2 or 5x5"));
    Eigen::Matrix2cd bad = c;
    bad(1, 1) = cd(nan, 0.0);
    CHECK_THROWS_WITH(te::aerodynamic_damping(bad, 0.5, te::Mode::Pitch), Catch::Contains("coefficients(1,1)"));
    // zero amplitude of the reference motion
    CHECK_THROWS_WITH(te::aerodynamic_damping(c, 0.5, make_motion(0.1, 0.0, 0.5), 0.0, te::Mode::Pitch),
                      Catch::Contains("pitch amplitude must be non-zero"));
    CHECK_THROWS_WITH(te::aerodynamic_damping(c, 0.5, make_motion(0.0, 0.1, 0.5), 0.0, te::Mode::Plunge),
                      Catch::Contains("plunge amplitude must be non-zero"));
    CHECK_THROWS_WITH(te::damping_from_work(1.0, 0.0), Catch::Contains("amplitude"));
    CHECK_THROWS_WITH(te::damping_from_work(nan, 1.0), Catch::Contains("work"));
    // zero motion has zero work (not an error)
    CHECK(te::work_per_cycle(c, 0.5, make_motion(0.0, 0.0, 0.5)) == 0.0);
}
