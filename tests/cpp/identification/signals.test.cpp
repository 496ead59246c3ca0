#include <catch2/catch.hpp>

#include "turboflutter/core/error.hpp"
#include "turboflutter/identification.hpp"

#include <cmath>
#include <complex>

using namespace turboflutter::identification;
using cd = std::complex<double>;

TEST_CASE("harmonic fit recovers amplitude, phase, mean and harmonics after a transient", "[identification]") {
    // y = 0.3 + Re(Y e^{iwt}) + Re(Y3 e^{3iwt}) + a decaying transient; fit the last 4 periods
    const double w = 2 * M_PI * 184.56;  // the theory's SC10 CFD frequency
    const cd Y(0.0027 * std::cos(0.4), 0.0027 * std::sin(0.4)), Y3(4e-5, -2e-5);
    const int n = 4000;
    Eigen::VectorXd t(n), y(n);
    for (int i = 0; i < n; ++i) {
        t(i) = 5e-5 * i;  // the theory's time step
        const double e = std::exp(-t(i) / 0.01);
        y(i) = 0.3 + (Y * std::exp(cd(0, w * t(i)))).real() + (Y3 * std::exp(cd(0, 3 * w * t(i)))).real() +
               1e-3 * e * std::cos(2 * w * t(i));
    }
    const HarmonicFit f = harmonic_fit(t, y, w, 4, 3);
    CHECK(f.periods == 4);
    // the transient has decayed to 1e-3 e^{-14} by the window: only rounding is left
    CHECK(std::abs(f.amplitude - Y) < 1e-9);
    CHECK(std::abs(f.mean - 0.3) < 1e-9);
    REQUIRE(f.harmonics.size() == 2);
    CHECK(std::abs(f.harmonics[1] - Y3) < 1e-9);
    CHECK(std::abs(f.distortion - std::abs(Y3) / std::abs(Y)) < 1e-6);
    CHECK(f.residual < 1e-6);
    // with the whole record the transient spoils the fit, and the residual says so
    CHECK(harmonic_fit(t, y, w, 0, 3).residual > 1e-3);
}

TEST_CASE("work per cycle of harmonic signals equals pi |Q|^2 Im C", "[identification]") {
    const double w = 50.0;
    const cd Q(0.02, -0.01), C(1.5, -0.7);
    const int n = 20001;
    Eigen::VectorXd t(n), q(n), y(n);
    for (int i = 0; i < n; ++i) {
        t(i) = 10.0 * 2 * M_PI / w * i / (n - 1);  // ten periods
        const cd e = std::exp(cd(0, w * t(i)));
        q(i) = (Q * e).real();
        y(i) = (C * Q * e).real();
    }
    // exact for the piecewise-linear interpolants; their error is (w dt)^2 / 12 ~ 8e-7 relative here
    const double exact = M_PI * std::norm(Q) * C.imag();
    CHECK(std::abs(work_per_cycle(t, q, y, w) - exact) < 4e-6 * std::abs(exact));
    CHECK(std::abs(work_per_cycle(t, q, y, w, 3) - exact) < 4e-6 * std::abs(exact));
    // the same coefficient from the harmonic fits of the two signals
    const cd c = harmonic_fit(t, y, w, 0, 1).amplitude / harmonic_fit(t, q, w, 0, 1).amplitude;
    CHECK(std::abs(c - C) < 1e-9);
}

TEST_CASE("frequency response of a first-order lag from its step response", "[identification]") {
    // y' = (K q - y) / tau driven by the cosine-ramp step of eq. 8.6; exact H = K / (1 + i w tau).
    // The response is integrated with RK4 at a fine step and sampled at dt = tau / 200.
    const double K = 1.7, tau = 0.01, ramp = tau / 10, t0 = 0.002;
    const int sub = 50, n = 200 * 12 + 1;  // 12 time constants: settled to e^-12
    const double dt = tau / 200, h = dt / sub;
    Eigen::VectorXd t(n), q(n), y(n);
    double yy = 0.0;
    auto f = [&](double tt, double v) { return (K * step_motion(tt, 1.0, t0, ramp) - v) / tau; };
    for (int i = 0; i < n; ++i) {
        t(i) = i * dt;
        q(i) = step_motion(t(i), 1.0, t0, ramp);
        y(i) = yy;
        for (int s = 0; s < sub; ++s) {
            const double tt = t(i) + s * h;
            const double k1 = f(tt, yy), k2 = f(tt + h / 2, yy + h / 2 * k1), k3 = f(tt + h / 2, yy + h / 2 * k2),
                         k4 = f(tt + h, yy + h * k3);
            yy += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
    }
    Eigen::VectorXd w(5);
    w << 10.0, 50.0, 100.0, 300.0, 500.0;  // w tau from 0.1 to 5
    const Eigen::VectorXcd H = frequency_response(t, q, y, w);
    for (Eigen::Index k = 0; k < w.size(); ++k) {
        const cd exact = K / (1.0 + cd(0, w(k) * tau));
        INFO("w = " << w(k) << ": identified " << H(k) << ", exact " << exact);
        // piecewise-linear sampling error ~ (w dt)^2 / 12 relative; truncation ~ e^-12
        CHECK(std::abs(H(k) - exact) <= 2e-4 * std::abs(exact));
    }
}

TEST_CASE("identification rejects bad input", "[identification][errors]") {
    Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(100, 0.0, 1.0), y = Eigen::VectorXd::Zero(100);
    REQUIRE_THROWS_WITH(harmonic_fit(t, y, -1.0), Catch::Contains("omega"));
    REQUIRE_THROWS_WITH(harmonic_fit(t, y, 1.0), Catch::Contains("at least one period"));
    REQUIRE_THROWS_WITH(harmonic_fit(t, y, 20.0, 10), Catch::Contains("periods"));
    REQUIRE_THROWS_WITH(harmonic_fit(t, y, 20.0, 0, 0), Catch::Contains("n_harmonics"));
    REQUIRE_THROWS_WITH(harmonic_fit(t, Eigen::VectorXd::Zero(99), 20.0), Catch::Contains("y.size"));
    Eigen::VectorXd bad = t;
    bad(5) = bad(4);
    REQUIRE_THROWS_WITH(harmonic_fit(bad, y, 20.0), Catch::Contains("strictly increasing"));
    bad = y;
    bad(3) = NAN;
    REQUIRE_THROWS_WITH(work_per_cycle(t, y, bad, 20.0), Catch::Contains("y[3]"));
    REQUIRE_THROWS_WITH(frequency_response(t, y, y, Eigen::VectorXd::Constant(1, 5.0)), Catch::Contains("spectrum"));
    REQUIRE_THROWS_WITH(step_motion(0.0, 1.0, 0.0, 0.0), Catch::Contains("tau"));
}
