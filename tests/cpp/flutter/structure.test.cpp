#include <catch2/catch.hpp>

#include "turboflutter/core/error.hpp"
#include "turboflutter/flutter/structure.hpp"

#include <Eigen/Dense>
#include <cmath>

using namespace turboflutter::flutter;
using turboflutter::InvalidArgument;

namespace {
StructuralModel two_mode() {
    StructuralModel s;
    s.mass = Eigen::Matrix2d{{2.0, 0.3}, {0.3, 1.0}};
    s.stiffness = Eigen::Matrix2d{{800.0, -50.0}, {-50.0, 3000.0}};
    return s;
}
}  // namespace

TEST_CASE("structural model validation names the matrix", "[flutter][structure]") {
    StructuralModel s = two_mode();
    REQUIRE_NOTHROW(s.validate());
    s.mass(0, 1) = 0.5;  // non-symmetric
    REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("mass must be symmetric"));
    s = two_mode();
    s.mass(1, 1) = -1.0;  // indefinite
    REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("mass must be positive definite"));
    s = two_mode();
    s.stiffness = Eigen::Matrix3d::Identity();
    REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("stiffness must be P x P"));
    s = two_mode();
    s.stiffness(0, 1) = 1.0;
    REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("stiffness must be symmetric"));
    s = two_mode();
    s.damping = Eigen::Matrix2d::Identity();
    s.damping(0, 0) = NAN;
    REQUIRE_THROWS_WITH(s.validate(), Catch::Contains("damping must have finite"));
    s.damping = Eigen::Matrix2d{{0.0, 1.0}, {-1.0, 0.0}};  // gyroscopic (skew) damping is allowed
    REQUIRE_NOTHROW(s.validate());
}

TEST_CASE("modal_structure builds K = m w^2 and C = 2 zeta m w", "[flutter][structure]") {
    const StructuralModel s = modal_structure(Eigen::Vector2d(2.0, 0.5), Eigen::Vector2d(10.0, 30.0),
                                              Eigen::Vector2d(0.01, 0.02));
    const double w1 = 2 * M_PI * 10.0, w2 = 2 * M_PI * 30.0;
    CHECK(s.stiffness(0, 0) == Approx(2.0 * w1 * w1));
    CHECK(s.stiffness(1, 1) == Approx(0.5 * w2 * w2));
    CHECK(s.damping(1, 1) == Approx(2 * 0.02 * 0.5 * w2));
    REQUIRE_THROWS_WITH(modal_structure(Eigen::Vector2d(2.0, -1.0), Eigen::Vector2d(1, 2)),
                        Catch::Contains("modal_mass[1]"));
}

TEST_CASE("structural table reproduces K0 + Omega^2 K1 exactly and is smooth", "[flutter][structure]") {
    const Eigen::Matrix2d k0{{1000.0, 10.0}, {10.0, 5000.0}};
    const Eigen::Matrix2d k1{{2e-4, 1e-5}, {1e-5, 5e-5}};  // per rpm^2
    auto model_at = [&](double rpm) {
        StructuralModel s = two_mode();
        s.stiffness = k0 + rpm * rpm * k1;
        return s;
    };
    for (int n : {2, 3, 5}) {
        StructuralTable t;
        for (int j = 0; j < n; ++j) {
            const double rpm = 20000.0 * j / (n - 1) + (j == 0 ? 0.0 : 0.0);
            t.rpm.push_back(rpm);
            t.models.push_back(model_at(rpm));
        }
        for (double rpm : {0.0, 1234.5, 9999.0, 16926.0, 20000.0}) {
            const StructuralModel s = t.at(rpm);
            CHECK((s.stiffness - model_at(rpm).stiffness).cwiseAbs().maxCoeff() < 1e-9 * 5000.0);
            CHECK((s.mass - two_mode().mass).cwiseAbs().maxCoeff() < 1e-12);
        }
    }
    // a non-linear law: spline error decreases with table density and interpolates the nodes
    auto f = [](double rpm) { return 1000.0 * (1.0 + std::sin(rpm / 8000.0)); };
    StructuralTable t;
    for (int j = 0; j <= 8; ++j) {
        StructuralModel s = two_mode();
        const double rpm = 2500.0 * j;
        s.stiffness(0, 0) = f(rpm);
        t.rpm.push_back(rpm);
        t.models.push_back(s);
    }
    CHECK(t.at(5000.0).stiffness(0, 0) == Approx(f(5000.0)).epsilon(1e-13));
    CHECK(t.at(11111.0).stiffness(0, 0) == Approx(f(11111.0)).epsilon(5e-3));
    REQUIRE_THROWS_WITH(t.at(20001.0), Catch::Contains("rpm must be within the tabulated range"));
    t.rpm[3] = t.rpm[2];
    REQUIRE_THROWS_WITH(t.at(100.0), Catch::Contains("rpm[3] must be strictly increasing"));
}

TEST_CASE("cantilever shapes satisfy the clamped-free beam/shaft problems", "[flutter][structure]") {
    CHECK(cantilever_bending_shape(0.0) == Approx(0.0).margin(1e-14));
    CHECK(cantilever_bending_shape(1.0) == Approx(1.0));
    const double h = 1e-4;
    // clamped: zero slope at the root; free: zero moment and shear at the tip (phi'' = phi''' = 0)
    CHECK((cantilever_bending_shape(h) - cantilever_bending_shape(0.0)) / h == Approx(0.0).margin(1e-3));
    const double hh = 1e-3;
    auto d2 = [&](double x) {
        return (cantilever_bending_shape(x + hh) - 2 * cantilever_bending_shape(x) + cantilever_bending_shape(x - hh)) /
               (hh * hh);
    };
    CHECK(d2(1.0 - hh) == Approx(0.0).margin(2e-2));
    // Rayleigh quotient int phi''^2 / int phi^2 = (beta L)^4 = 12.362 (beta L = 1.875104)
    double num = 0, den = 0;
    const int n = 4000;
    for (int i = 1; i < n; ++i) {
        const double x = static_cast<double>(i) / n;
        if (x + hh > 1.0) break;
        if (x - hh < 0.0) continue;
        num += d2(x) * d2(x) / n;
        den += std::pow(cantilever_bending_shape(x), 2) / n;
    }
    CHECK(num / den == Approx(std::pow(1.875104068711961, 4)).epsilon(5e-3));
    CHECK(cantilever_torsion_shape(1.0) == Approx(1.0));
    CHECK(cantilever_torsion_shape(0.0) == Approx(0.0).margin(1e-15));
    REQUIRE_THROWS_AS(cantilever_torsion_shape(1.5), InvalidArgument);
}
