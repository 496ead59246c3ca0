// Coordinate conversions (eq. 2.10, 2.55-2.56, 2.63-2.67) against the dense matrices, round trips.
#include <catch2/catch.hpp>

#include "rotor_test_helpers.hpp"

#include <turboflutter/core/error.hpp>
#include <turboflutter/rotor/coordinates.hpp>
#include <turboflutter/rotor/fourier.hpp>

#include <limits>

namespace tr = turboflutter::rotor;
using rotor_test::cdouble;

TEST_CASE("Conversions equal the dense products and round-trip to 1e-12", "[rotor][coordinates]") {
    std::mt19937 rng(7);
    for (int n : {1, 2, 3, 4, 5, 6, 7, 12, 17, 24, 64}) {
        for (int g : {1, 3}) {
            const Eigen::MatrixXcd q = rotor_test::random_complex(n * g, 4, rng);
            const Eigen::MatrixXcd E = tr::fourier_matrix(n, g);
            const Eigen::MatrixXd P = tr::standing_wave_matrix(n, g);
            const Eigen::VectorXd D = tr::standing_wave_scale(n, g);
            const Eigen::MatrixXcd Pc = P.cast<cdouble>();
            const Eigen::MatrixXcd Pinv = (D.cwiseInverse().asDiagonal() * P.transpose()).cast<cdouble>();
            const double tol = 1e-12 * q.cwiseAbs().maxCoeff() * n;
            INFO("N = " << n << ", G = " << g);
            CHECK((tr::blade_from_travelling(q, n) - E * q).cwiseAbs().maxCoeff() < tol);
            CHECK((tr::travelling_from_blade(q, n) - E.adjoint() * q).cwiseAbs().maxCoeff() < tol);
            CHECK((tr::blade_from_standing(q, n) - Pc * q).cwiseAbs().maxCoeff() < tol);
            CHECK((tr::standing_from_blade(q, n) - Pinv * q).cwiseAbs().maxCoeff() < tol);
            CHECK((tr::travelling_from_standing(q, n) - E.adjoint() * Pc * q).cwiseAbs().maxCoeff() < tol);
            CHECK((tr::standing_from_travelling(q, n) - Pinv * E * q).cwiseAbs().maxCoeff() < tol);
            // round trips
            const double rt = 1e-12 * q.cwiseAbs().maxCoeff();
            CHECK((tr::travelling_from_blade(tr::blade_from_travelling(q, n), n) - q).cwiseAbs().maxCoeff() < rt);
            CHECK((tr::standing_from_blade(tr::blade_from_standing(q, n), n) - q).cwiseAbs().maxCoeff() < rt);
            CHECK((tr::standing_from_travelling(tr::travelling_from_standing(q, n), n) - q).cwiseAbs().maxCoeff() < rt);
            CHECK((tr::blade_from_standing(tr::standing_from_blade(q, n), n) - q).cwiseAbs().maxCoeff() < rt);
        }
    }
}

TEST_CASE("A standing pair c_r = q, s_r = i q is the forward travelling wave r (eq. 2.66-2.67)", "[rotor][coordinates]") {
    for (int n : {5, 8}) {
        const int r = 2;
        const cdouble amp(0.3, -1.2);
        Eigen::VectorXcd qcs = Eigen::VectorXcd::Zero(n);
        qcs(2 * r - 1) = amp;                 // c_r (columns c0, c1, s1, c2, s2, ...)
        qcs(2 * r) = cdouble(0.0, 1.0) * amp;  // s_r
        const Eigen::VectorXcd qi = tr::blade_from_standing(qcs, n);
        for (int k = 0; k < n; ++k) {
            const cdouble expected = amp * std::exp(cdouble(0.0, k * 2.0 * M_PI * r / n));  // blade k leads by k sigma_r
            CHECK(std::abs(qi(k) - expected) < 1e-14);
        }
        const Eigen::VectorXcd qb = tr::travelling_from_standing(qcs, n);
        for (int w = 0; w < n; ++w) CHECK(std::abs(qb(w) - (w == r ? amp * std::sqrt(double(n)) : cdouble(0.0))) < 1e-14);
    }
}

TEST_CASE("Conversions reject mis-sized and non-finite input", "[rotor][coordinates]") {
    Eigen::MatrixXcd q = Eigen::MatrixXcd::Ones(7, 1);
    CHECK_THROWS_WITH(tr::travelling_from_blade(q, 2), Catch::Contains("q_blade") && Catch::Contains("N*G rows"));
    CHECK_THROWS_AS(tr::blade_from_travelling(q, 0), turboflutter::InvalidArgument);
    q(3, 0) = cdouble(std::numeric_limits<double>::quiet_NaN(), 0.0);
    CHECK_THROWS_WITH(tr::standing_from_blade(q, 7), Catch::Contains("finite"));
}
