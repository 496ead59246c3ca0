// Frozen-frequency eigenvalues: tuned rotors in the three formulations, mistuned rotors, input checks.
#include <catch2/catch.hpp>

#include "rotor_test_helpers.hpp"

#include <turboflutter/core/error.hpp>
#include <turboflutter/rotor/eigenvalues.hpp>
#include <turboflutter/rotor/fourier.hpp>
#include <turboflutter/rotor/influence.hpp>

#include <limits>

namespace tr = turboflutter::rotor;
using rotor_test::cdouble;

namespace {

struct Tuned {
    Eigen::MatrixXd Mb, Kb, Cb;  // blade
    Eigen::MatrixXcd l;          // stacked aerodynamic stiffness per wave
};

// Blade with natural frequencies ~ 1..3 (x 100 rad/s) and an aerodynamic stiffness of a few per cent.
Tuned make_tuned(int n, int g, bool damped, std::mt19937& rng) {
    Tuned t;
    t.Mb = rotor_test::random_spd(g, 0.5, 2.0, rng);
    t.Kb = rotor_test::random_spd(g, 1e4, 9e4, rng);
    if (damped) t.Cb = rotor_test::random_spd(g, 1.0, 4.0, rng);
    t.l = 0.03 * 1e4 * rotor_test::random_complex(n * g, g, rng);
    return t;
}

double residual(const Eigen::MatrixXd& M, const Eigen::MatrixXd& C, const Eigen::MatrixXd& K, const Eigen::MatrixXcd& A,
                cdouble s, const Eigen::VectorXcd& x) {
    Eigen::MatrixXcd Q = s * s * M.cast<cdouble>() + K.cast<cdouble>() - A;
    if (C.size() > 0) Q += s * C.cast<cdouble>();
    const double scale = (std::norm(s) * M.norm() + std::abs(s) * C.norm() + K.norm() + A.norm()) * x.norm();
    return (Q * x).norm() / scale;
}

}  // namespace

TEST_CASE("One DOF, tuned: per-IBPA roots are s_n = i sqrt((k - a_n) / m)", "[rotor][eigen]") {
    const int n = 7;
    const double m = 0.01, k = 3364.0;
    Eigen::VectorXcd a(n);
    for (int w = 0; w < n; ++w) a(w) = cdouble(20.0 * std::cos(w), 15.0 * std::sin(2.0 * w));
    const tr::WaveRoots tw = tr::travelling_wave_eigenvalues(Eigen::MatrixXd::Constant(1, 1, m),
                                                            Eigen::MatrixXd::Constant(1, 1, k), a, Eigen::MatrixXd());
    for (int w = 0; w < n; ++w) {
        const cdouble expected = cdouble(0.0, 1.0) * std::sqrt((k - a(w)) / m);
        CHECK(std::abs(tw.s(w) - expected) < 1e-12 * std::abs(expected));
        CHECK(tw.wave(w) == w);
    }
    // damped: s = (-c + sqrt(c^2 - 4 m (k - a))) / (2 m), the root with Im s > 0
    const double c = 0.05;
    const tr::WaveRoots twd = tr::travelling_wave_eigenvalues(
        Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, k), a, Eigen::MatrixXd::Constant(1, 1, c));
    for (int w = 0; w < n; ++w) {
        const cdouble root = std::sqrt(cdouble(c * c) - 4.0 * m * (k - a(w)));
        cdouble expected = (-c + root) / (2.0 * m);
        if (expected.imag() < 0.0) expected = (-c - root) / (2.0 * m);
        CHECK(std::abs(twd.s(w) - expected) < 1e-11 * std::abs(expected));
    }
}

TEST_CASE("Tuned rotor: blade, travelling-wave and standing-wave roots agree to 1e-10", "[rotor][eigen]") {
    std::mt19937 rng(21);
    for (int n : {1, 2, 3, 4, 5, 8, 9, 24}) {
        for (int g : {1, 2, 3}) {
            for (bool damped : {false, true}) {
                INFO("N = " << n << ", G = " << g << ", damped = " << damped);
                const Tuned t = make_tuned(n, g, damped, rng);
                const Eigen::MatrixXd M = tr::block_diagonal(t.Mb, n), K = tr::block_diagonal(t.Kb, n);
                const Eigen::MatrixXd C = damped ? tr::block_diagonal(t.Cb, n) : Eigen::MatrixXd();
                const Eigen::MatrixXcd A = tr::influence_coefficients(t.l);
                tr::FrozenOptions opt;
                opt.n_blades = n;
                opt.compute_vectors = true;
                const tr::FrozenResult blade = tr::frozen_eigenvalues(M, K, A, C, opt);
                const tr::WaveRoots tw = tr::travelling_wave_eigenvalues(t.Mb, t.Kb, t.l, t.Cb);
                const tr::WaveRoots sw = tr::standing_wave_eigenvalues(t.Mb, t.Kb, t.l, t.Cb);
                REQUIRE(blade.s.size() == n * g);
                CHECK(blade.converged);
                CHECK(blade.message.empty());
                CHECK(blade.dofs == g);
                CHECK((blade.s.imag().array() > 0.0).all());
                CHECK(rotor_test::max_matched_distance(blade.s, tw.s) < 1e-10);
                CHECK(rotor_test::max_matched_distance(sw.s, tw.s) < 1e-10);
                // ascending Im s
                for (int k = 1; k < n * g; ++k) CHECK(blade.s(k).imag() >= blade.s(k - 1).imag());
                // eigenvectors: residual, unit norm, coordinates consistent with E and P
                const Eigen::MatrixXcd E = tr::fourier_matrix(n, g);
                const Eigen::MatrixXd P = tr::standing_wave_matrix(n, g);
                for (int k = 0; k < n * g; ++k) {
                    CHECK(residual(M, C, K, A, blade.s(k), blade.blade_vectors.col(k)) < 1e-12);
                    CHECK(blade.blade_vectors.col(k).norm() == Approx(1.0).epsilon(1e-12));
                    CHECK(blade.travelling_vectors.col(k).norm() == Approx(1.0).epsilon(1e-12));
                    CHECK((E * blade.travelling_vectors.col(k) - blade.blade_vectors.col(k)).norm() < 1e-12);
                    CHECK((P.cast<cdouble>() * blade.standing_vectors.col(k) - blade.blade_vectors.col(k)).norm() < 1e-12);
                }
            }
        }
    }
}

TEST_CASE("Tuned rotor eigenvectors are single travelling waves", "[rotor][eigen]") {
    // With distinct l_n every root belongs to one wave: its travelling-wave vector lives in one block.
    std::mt19937 rng(22);
    const int n = 6, g = 2;
    const Tuned t = make_tuned(n, g, false, rng);
    tr::FrozenOptions opt;
    opt.n_blades = n;
    opt.compute_vectors = true;
    const tr::FrozenResult r =
        tr::frozen_eigenvalues(tr::block_diagonal(t.Mb, n), tr::block_diagonal(t.Kb, n), tr::influence_coefficients(t.l), opt);
    const tr::WaveRoots tw = tr::travelling_wave_eigenvalues(t.Mb, t.Kb, t.l, Eigen::MatrixXd());
    for (int k = 0; k < n * g; ++k) {
        int wave = -1;
        double best = 1e300;
        for (int j = 0; j < n * g; ++j)
            if (std::abs(tw.s(j) - r.s(k)) < best) {
                best = std::abs(tw.s(j) - r.s(k));
                wave = tw.wave(j);
            }
        const double in_wave = r.travelling_vectors.col(k).segment(wave * g, g).norm();
        CHECK(in_wave == Approx(1.0).epsilon(1e-9));
    }
}

TEST_CASE("Mistuned rotor: roots satisfy the equations and are invariant under the standing-wave transform",
          "[rotor][eigen]") {
    std::mt19937 rng(23);
    std::normal_distribution<double> nd(0.0, 0.05);
    for (int n : {6, 7}) {
        const int g = 2;
        const Tuned t = make_tuned(n, g, false, rng);
        Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n * g, n * g), K = M;
        for (int b = 0; b < n; ++b) {
            M.block(b * g, b * g, g, g) = (1.0 + nd(rng)) * t.Mb;
            K.block(b * g, b * g, g, g) = (1.0 + nd(rng)) * t.Kb;
        }
        const Eigen::MatrixXcd A = tr::influence_coefficients(t.l);
        tr::FrozenOptions opt;
        opt.n_blades = n;
        opt.compute_vectors = true;
        const tr::FrozenResult r = tr::frozen_eigenvalues(M, K, A, opt);
        for (int k = 0; k < n * g; ++k) CHECK(residual(M, Eigen::MatrixXd(), K, A, r.s(k), r.blade_vectors.col(k)) < 1e-12);
        // P^T (.) P of every matrix (eq. 2.69) leaves the roots unchanged.
        const Eigen::MatrixXd P = tr::standing_wave_matrix(n, g);
        const tr::FrozenResult rs = tr::frozen_eigenvalues(P.transpose() * M * P, P.transpose() * K * P,
                                                           P.transpose().cast<cdouble>() * A * P.cast<cdouble>(), opt);
        CHECK(rotor_test::max_matched_distance(rs.s, r.s) < 1e-10);
        // The trace identity: sum of s^2 = -trace(M^{-1} (K - A)) (eq. 2.75), exact without damping.
        const cdouble sum_s2 = (r.s.array() * r.s.array()).sum();
        const cdouble trace = -(M.inverse().cast<cdouble>() * (K.cast<cdouble>() - A)).trace();
        CHECK(std::abs(sum_s2 - trace) < 1e-10 * std::abs(trace));
    }
}

TEST_CASE("The eigensolver backend is named", "[rotor][eigen]") {
    const std::string b = tr::eigensolver_backend();
    CHECK((b == "eigen" || b == "lapack-zgeev"));
}

TEST_CASE("A divergent (zero-frequency) pair returns the root with Re s >= 0", "[rotor][eigen]") {
    // k - a < 0 and real: s^2 = (a - k) / m > 0.
    const tr::FrozenResult r = tr::frozen_eigenvalues(Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Constant(1, 1, 1.0),
                                                      Eigen::MatrixXcd::Constant(1, 1, cdouble(9.0, 0.0)));
    CHECK(std::abs(r.s(0) - 2.0) < 1e-14);
}

TEST_CASE("An overdamped rotor says that fewer than N*G roots have Im s > 0", "[rotor][eigen]") {
    // m s^2 + c s + k = 0 with c^2 > 4 m k: two real roots -k/c-ish and -c/m-ish, none with Im s > 0.
    const Eigen::MatrixXd m = Eigen::MatrixXd::Constant(1, 1, 1.0), k = m, c = Eigen::MatrixXd::Constant(1, 1, 10.0);
    const tr::FrozenResult r = tr::frozen_eigenvalues(m, k, Eigen::MatrixXcd::Zero(1, 1), c);
    CHECK(r.message.find("fewer than 1 roots have Im s > 0") != std::string::npos);
    const double root = (-10.0 + std::sqrt(96.0)) / 2.0;  // the larger of the two real roots
    CHECK(std::abs(r.s(0) - root) < 1e-12);
}

TEST_CASE("Frozen eigenvalues reject bad input with clear messages", "[rotor][eigen]") {
    const int n = 4;
    const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n, n), K = 100.0 * M;
    const Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n);
    Eigen::MatrixXd notpd = M;
    notpd(2, 2) = -1.0;
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(notpd, K, A), Catch::Contains("mass") && Catch::Contains("positive definite"));
    Eigen::MatrixXd asym = M;
    asym(0, 1) = 0.5;
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(asym, K, A), Catch::Contains("mass must be symmetric"));
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(M, Eigen::MatrixXd::Identity(3, 3), A),
                      Catch::Contains("stiffness") && Catch::Contains("4 x 4"));
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(M, K, Eigen::MatrixXcd::Zero(4, 3)), Catch::Contains("aero_stiffness"));
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(M, K, A, Eigen::MatrixXd::Identity(2, 2)), Catch::Contains("damping"));
    Eigen::MatrixXd knan = K;
    knan(1, 1) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(M, knan, A), Catch::Contains("stiffness must have finite"));
    tr::FrozenOptions opt;
    opt.n_blades = 3;
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(M, K, A, opt), Catch::Contains("n_blades = 3"));
    opt.n_blades = -1;
    CHECK_THROWS_AS(tr::frozen_eigenvalues(M, K, A, opt), turboflutter::InvalidArgument);
    // tuned solvers
    CHECK_THROWS_WITH(tr::travelling_wave_eigenvalues(Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(2, 2),
                                                      Eigen::MatrixXcd::Zero(5, 2), Eigen::MatrixXd()),
                      Catch::Contains("aero_coefficients"));
    CHECK_THROWS_WITH(tr::standing_wave_eigenvalues(-Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(2, 2),
                                                    Eigen::MatrixXcd::Zero(4, 2), Eigen::MatrixXd()),
                      Catch::Contains("mass_blade"));
    CHECK_THROWS_WITH(tr::block_diagonal(Eigen::MatrixXd::Zero(5, 2)), Catch::Contains("blocks"));
}
