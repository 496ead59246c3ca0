// Influence coefficients from travelling-wave coefficients and back (eq. 2.13-2.15, 2.33).
#include <catch2/catch.hpp>

#include "rotor_test_helpers.hpp"

#include <turboflutter/core/error.hpp>
#include <turboflutter/rotor/fourier.hpp>
#include <turboflutter/rotor/influence.hpp>

#include <Eigen/Eigenvalues>

namespace tr = turboflutter::rotor;
using rotor_test::cdouble;

TEST_CASE("L = E diag(l) E^* is circulant with eigenvalues l (one DOF)", "[rotor][influence]") {
    std::mt19937 rng(11);
    for (int n : {1, 2, 3, 4, 7, 8, 24, 31}) {
        INFO("N = " << n);
        const Eigen::VectorXcd l = rotor_test::random_complex(n, 1, rng);
        const Eigen::MatrixXcd L = tr::influence_coefficients(l);
        REQUIRE(L.rows() == n);
        const Eigen::MatrixXcd E = tr::fourier_matrix(n);
        // definition (dense products)
        CHECK((L - E * l.asDiagonal() * E.adjoint()).cwiseAbs().maxCoeff() < 1e-13);
        // circulant: L(j, k) depends on (j - k) mod N only, first column L_0 .. L_{N-1} (eq. 2.13)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) CHECK(std::abs(L(j, k) - L((j - k + n) % n, 0)) < 1e-14);
        // eq. 2.14 by direct summation
        for (int K = 0; K < n; ++K) {
            cdouble sum = 0.0;
            for (int m = 0; m < n; ++m) sum += l(m) * std::exp(cdouble(0.0, 2.0 * M_PI * K * m / n));
            CHECK(std::abs(L(K, 0) - sum / double(n)) < 1e-13);
        }
        // the eigenvalues of L are the l_n (the similarity transform of eq. 2.13)
        Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(L, false);
        CHECK(rotor_test::max_matched_distance(es.eigenvalues(), l) < 1e-12);
        // and the inverse recovers l (eq. 2.15)
        CHECK((tr::travelling_wave_coefficients(L, n) - l).cwiseAbs().maxCoeff() < 1e-13);
        CHECK(tr::circulant_deviation(L, n) < 1e-14);
    }
}

TEST_CASE("Block-circulant L for G DOFs per blade (eq. 2.33) and its inverse", "[rotor][influence]") {
    std::mt19937 rng(12);
    for (int n : {2, 5, 6, 16}) {
        for (int g : {2, 3}) {
            INFO("N = " << n << ", G = " << g);
            const Eigen::MatrixXcd l = rotor_test::random_complex(n * g, g, rng);  // stacked blocks
            const Eigen::MatrixXcd L = tr::influence_coefficients(l);
            REQUIRE(L.rows() == n * g);
            // E(x)I diag(l_n) E(x)I^*
            Eigen::MatrixXcd lam = Eigen::MatrixXcd::Zero(n * g, n * g);
            for (int w = 0; w < n; ++w) lam.block(w * g, w * g, g, g) = l.middleRows(w * g, g);
            const Eigen::MatrixXcd E = tr::fourier_matrix(n, g);
            CHECK((L - E * lam * E.adjoint()).cwiseAbs().maxCoeff() < 1e-13);
            // block (j, k) = L_{(j-k) mod N} = influence_blocks
            const Eigen::MatrixXcd blocks = tr::influence_blocks(l);
            for (int j = 0; j < n; ++j)
                for (int k = 0; k < n; ++k)
                    CHECK((L.block(j * g, k * g, g, g) - blocks.middleRows(((j - k + n) % n) * g, g)).cwiseAbs().maxCoeff() <
                          1e-14);
            // eigenvalues of L = union of the eigenvalues of the blocks l_n
            Eigen::VectorXcd expected(n * g);
            for (int w = 0; w < n; ++w) {
                Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(l.middleRows(w * g, g), false);
                expected.segment(w * g, g) = es.eigenvalues();
            }
            Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(L, false);
            CHECK(rotor_test::max_matched_distance(es.eigenvalues(), expected) < 1e-11);
            CHECK((tr::travelling_wave_coefficients(L, n) - l).cwiseAbs().maxCoeff() < 1e-13);
            CHECK(tr::circulant_deviation(L, n) < 1e-14);
        }
    }
}

TEST_CASE("travelling_wave_coefficients of a non-circulant L is the diagonal of E^* L E", "[rotor][influence]") {
    std::mt19937 rng(13);
    const int n = 6, g = 2;
    const Eigen::MatrixXcd L = rotor_test::random_complex(n * g, n * g, rng);
    const Eigen::MatrixXcd E = tr::fourier_matrix(n, g);
    const Eigen::MatrixXcd T = E.adjoint() * L * E;
    const Eigen::MatrixXcd l = tr::travelling_wave_coefficients(L, n);
    for (int w = 0; w < n; ++w) CHECK((l.middleRows(w * g, g) - T.block(w * g, w * g, g, g)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(tr::circulant_deviation(L, n) > 0.5);  // a random matrix is far from block-circulant
    CHECK(tr::circulant_deviation(Eigen::MatrixXcd::Zero(4, 4), 2) == 0.0);
}

TEST_CASE("Influence functions reject bad input", "[rotor][influence]") {
    CHECK_THROWS_WITH(tr::influence_coefficients(Eigen::MatrixXcd::Ones(5, 2)), Catch::Contains("(N*G) x G"));
    CHECK_THROWS_WITH(tr::travelling_wave_coefficients(Eigen::MatrixXcd::Ones(6, 5), 2), Catch::Contains("square"));
    CHECK_THROWS_WITH(tr::travelling_wave_coefficients(Eigen::MatrixXcd::Ones(6, 6), 4), Catch::Contains("N*G rows"));
    Eigen::MatrixXcd bad = Eigen::MatrixXcd::Ones(4, 1);
    bad(2, 0) = cdouble(1.0, std::numeric_limits<double>::infinity());
    CHECK_THROWS_WITH(tr::influence_coefficients(bad), Catch::Contains("finite"));
}
