#include <catch2/catch.hpp>

#include "turboflutter/cascade/linsub.hpp"
#include "turboflutter/core/error.hpp"
#include "turboflutter/flutter.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>

using namespace turboflutter::flutter;
using cd = std::complex<double>;

TEST_CASE("rotor_strips: eq. 6.3-6.6 equal the velocity triangle", "[flutter][strip]") {
    RotorStripsParams p;
    p.radius = {0.09, 0.1, 0.11};
    p.span = {0.01, 0.01, 0.01};
    p.chord = {0.03};
    p.stagger = {0.7, 0.75, 0.8};
    p.n_blades = 20;
    p.inflow_mach = 0.45;
    p.flow_angle = 0.2;
    p.temperature = 290.0;
    p.density = 1.1;
    p.rpm = 15000.0;
    p.mode_shapes.assign(3, Eigen::MatrixXd::Ones(2, 1));
    const auto strips = rotor_strips(p);
    const double a = std::sqrt(1.4 * 287.0 * 290.0), vin = 0.45 * a, om = 15000.0 * M_PI / 30.0;
    for (int i = 0; i < 3; ++i) {
        // relative velocity = absolute (axial vin cos b, tangential vin sin b) - blade (0, omega r)
        const double ax = vin * std::cos(0.2), tg = vin * std::sin(0.2) - om * p.radius[i];
        const auto& s = strips[static_cast<size_t>(i)];
        CHECK(s.velocity == Approx(std::hypot(ax, tg)).epsilon(1e-13));
        CHECK(s.mach == Approx(std::hypot(ax, tg) / a).epsilon(1e-13));
        CHECK(s.gap_chord == Approx(2 * M_PI * p.radius[i] / (20 * 0.03)).epsilon(1e-13));
        CHECK(s.incidence == Approx(std::atan2(-tg, ax) - p.stagger[i]).margin(1e-13));
        CHECK(s.density == 1.1);
    }
    p.mode_shapes[1] = Eigen::MatrixXd::Ones(2, 2);
    REQUIRE_THROWS_WITH(rotor_strips(p), Catch::Contains("mode_shapes[1] must be 2 x P = 2 x 1"));
}

TEST_CASE("Theodorsen closed form: tabulated values and the cascade solver's isolated-plate limit",
          "[flutter][aero]") {
    // classical tables of C(k) = F + i G
    CHECK(theodorsen_function(0.1).real() == Approx(0.8319).epsilon(1e-3));
    CHECK(theodorsen_function(0.1).imag() == Approx(-0.1723).epsilon(1e-2));
    CHECK(theodorsen_function(0.5).real() == Approx(0.5979).epsilon(1e-3));
    CHECK(theodorsen_function(0.5).imag() == Approx(-0.1507).epsilon(1e-2));
    CHECK(theodorsen_function(1.0).real() == Approx(0.5394).epsilon(1e-3));
    CHECK(theodorsen_function(1.0).imag() == Approx(-0.1003).epsilon(1e-2));
    // LINSUB at s/c = 1000, M = 0, sigma = 180 deg about an arbitrary axis
    turboflutter::cascade::CascadeParams cp;
    cp.gap_chord = 1000.0;
    cp.ibpa = M_PI;
    cp.pitch_axis = 0.35;
    for (double lam : {0.2, 1.0, 2.0}) {
        cp.reduced_frequency = lam;
        const Eigen::Matrix2cd c = turboflutter::cascade::linsub(cp).coefficients.topLeftCorner<2, 2>();
        const Eigen::Matrix2cd t = theodorsen_coefficients(lam, 0.35);
        CHECK((c - t).norm() < 1e-4 * t.norm());
    }
}

TEST_CASE("strip force matrix: f = rho V c (C00 h_dot + C01 V alpha), m = rho V c^2 (...)", "[flutter][aero]") {
    Strip s;
    s.chord = 0.2; s.velocity = 80.0; s.density = 1.3;
    Eigen::Matrix2cd c;
    c << cd(1, 2), cd(-3, 0.5), cd(0.25, -1), cd(2, 2);
    const double lam = 0.7, w = lam * s.velocity / s.chord;
    const Eigen::Matrix2cd q = strip_force_matrix(s, c, lam);
    const cd h = cd(0.3, -0.1), al = cd(-0.02, 0.05), hd = cd(0, w) * h;
    const cd f = s.density * s.velocity * s.chord * (c(0, 0) * hd + c(0, 1) * s.velocity * al);
    const cd m = s.density * s.velocity * s.chord * s.chord * (c(1, 0) * hd + c(1, 1) * s.velocity * al);
    CHECK(std::abs(q(0, 0) * h + q(0, 1) * al - f) < 1e-12 * std::abs(f));
    CHECK(std::abs(q(1, 0) * h + q(1, 1) * al - m) < 1e-12 * std::abs(m));
}
