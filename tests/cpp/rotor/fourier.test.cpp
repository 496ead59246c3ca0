// Transformation matrices E, P, D, T (eq. 2.8-2.9, 2.22, 2.26-2.27, 2.52-2.59).
#include <catch2/catch.hpp>

#include <turboflutter/core/error.hpp>
#include <turboflutter/rotor/fourier.hpp>

#include <Eigen/Dense>

#include <cmath>

namespace tr = turboflutter::rotor;
using cdouble = std::complex<double>;

TEST_CASE("Fourier matrix is unitary and matches eq. 2.8 / Fig. 2.8", "[rotor][fourier]") {
    for (int n : {1, 2, 3, 4, 7, 8, 24}) {
        for (int g : {1, 3}) {
            const Eigen::MatrixXcd e = tr::fourier_matrix(n, g);
            REQUIRE(e.rows() == n * g);
            const Eigen::MatrixXcd id = Eigen::MatrixXcd::Identity(n * g, n * g);
            CHECK((e * e.adjoint() - id).cwiseAbs().maxCoeff() < 1e-13);
            CHECK((e.adjoint() * e - id).cwiseAbs().maxCoeff() < 1e-13);
        }
    }
    // Fig. 2.8 (sqrt(N) E for N = 8): row 1 is 1, 0.7071+0.7071i, i, -0.7071+0.7071i, -1, ...
    const Eigen::MatrixXcd e8 = tr::fourier_matrix(8) * std::sqrt(8.0);
    const double h = std::sqrt(0.5);
    const cdouble row1[8] = {{1, 0}, {h, h}, {0, 1}, {-h, h}, {-1, 0}, {-h, -h}, {0, -1}, {h, -h}};
    for (int l = 0; l < 8; ++l) CHECK(std::abs(e8(1, l) - row1[l]) < 1e-4);
    CHECK(std::abs(e8(3, 1) - cdouble(-h, h)) < 1e-4);   // e_{3,1} = exp(i 3 pi / 4)
    CHECK(std::abs(e8(7, 7) - cdouble(h, h)) < 1e-4);    // e_{7,7} = exp(i 49 pi / 4) = exp(i pi / 4)
    // Block form (eq. 2.23): E(x)I_G puts e_{k,l}/sqrt(N) on the diagonal of block (k, l), zeros elsewhere.
    const Eigen::MatrixXcd e2 = tr::fourier_matrix(4, 2);
    const Eigen::MatrixXcd e1 = tr::fourier_matrix(4, 1);
    for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l) {
            CHECK(std::abs(e2(2 * k, 2 * l) - e1(k, l)) < 1e-15);
            CHECK(std::abs(e2(2 * k + 1, 2 * l + 1) - e1(k, l)) < 1e-15);
            CHECK(std::abs(e2(2 * k, 2 * l + 1)) == 0.0);
            CHECK(std::abs(e2(2 * k + 1, 2 * l)) == 0.0);
        }
}

TEST_CASE("IBPA values: sigma_n = 2 pi n / N", "[rotor][fourier]") {
    const Eigen::VectorXd s = tr::ibpa_values(24);
    CHECK(s(0) == 0.0);
    CHECK(s(6) == Approx(M_PI / 2.0).epsilon(1e-15));
    CHECK(s(12) == Approx(M_PI).epsilon(1e-15));
    CHECK(tr::ibpa(1, 4) == Approx(M_PI / 2.0).epsilon(1e-15));
    CHECK_THROWS_AS(tr::ibpa_values(0), turboflutter::InvalidArgument);
}

TEST_CASE("Standing-wave matrix: Fig. 2.11 (N = 6) and P^T P = D for N even and odd", "[rotor][fourier]") {
    // Fig. 2.11, printed to three decimals.
    const double fig[6][6] = {{1, 1, 0, 1, 0, 1},         {1, 0.5, 0.866, -0.5, 0.866, -1},
                              {1, -0.5, 0.866, -0.5, -0.866, 1}, {1, -1, 0, 1, 0, -1},
                              {1, -0.5, -0.866, -0.5, 0.866, 1}, {1, 0.5, -0.866, -0.5, -0.866, -1}};
    const Eigen::MatrixXd p6 = tr::standing_wave_matrix(6);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) CHECK(p6(i, j) == Approx(fig[i][j]).margin(6e-4));

    for (int n : {1, 2, 3, 4, 5, 6, 7, 8, 13, 24}) {
        for (int g : {1, 2}) {
            const Eigen::MatrixXd p = tr::standing_wave_matrix(n, g);
            const Eigen::VectorXd d = tr::standing_wave_scale(n, g);
            CHECK((p.transpose() * p - Eigen::MatrixXd(d.asDiagonal())).cwiseAbs().maxCoeff() < 1e-12);
            // eq. 2.57: first entry N; last entry N for N even, N/2 for N odd (N > 1).
            CHECK(d(0) == double(n));
            if (n > 1) CHECK(d(d.size() - 1) == (n % 2 == 0 ? double(n) : 0.5 * n));
            // P^{-1} = D^{-1} P^T (eq. 2.56)
            CHECK((d.cwiseInverse().asDiagonal() * p.transpose() * p - Eigen::MatrixXd::Identity(n * g, n * g))
                      .cwiseAbs()
                      .maxCoeff() < 1e-12);
        }
    }
    // Column labels: N = 5 -> c0 c1 s1 c2 s2; N = 4 -> c0 c1 s1 c2.
    const auto c5 = tr::standing_wave_columns(5);
    REQUIRE(c5.size() == 5);
    CHECK((c5[4].harmonic == 2 && c5[4].sine));
    const auto c4 = tr::standing_wave_columns(4);
    CHECK((c4[3].harmonic == 2 && !c4[3].sine));
}

TEST_CASE("Permutation T reorders blade-major to station-major (eq. 2.26)", "[rotor][fourier]") {
    const int nb = 3, ns = 2, g = 2;
    const Eigen::MatrixXd t = tr::permutation_matrix(nb, ns, g);
    const int n = nb * ns * g;
    CHECK((t.transpose() * t - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff() == 0.0);
    CHECK((t * t.transpose() - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff() == 0.0);
    // Label every DOF by 100*blade + 10*station + g, blade-major; T must list station by station.
    Eigen::VectorXd blade_major(n);
    int k = 0;
    for (int b = 0; b < nb; ++b)
        for (int m = 0; m < ns; ++m)
            for (int d = 0; d < g; ++d) blade_major(k++) = 100 * b + 10 * m + d;
    const Eigen::VectorXd station_major = t * blade_major;
    k = 0;
    for (int m = 0; m < ns; ++m)
        for (int b = 0; b < nb; ++b)
            for (int d = 0; d < g; ++d) CHECK(station_major(k++) == 100 * b + 10 * m + d);
    CHECK_THROWS_AS(tr::permutation_matrix(0, 1, 1), turboflutter::InvalidArgument);
    CHECK_THROWS_AS(tr::permutation_matrix(2, 0, 1), turboflutter::InvalidArgument);
    CHECK_THROWS_AS(tr::fourier_matrix(4, 0), turboflutter::InvalidArgument);
    CHECK_THROWS_WITH(tr::standing_wave_matrix(-1), Catch::Contains("n_blades"));
}
