// Mistuning patterns, the eigenvalue centroid and its first-order prediction, Monte Carlo.
#include <catch2/catch.hpp>

#include "rotor_test_helpers.hpp"

#include <turboflutter/core/error.hpp>
#include <turboflutter/rotor/eigenvalues.hpp>
#include <turboflutter/rotor/influence.hpp>
#include <turboflutter/rotor/mistuning.hpp>

#include <limits>

namespace tr = turboflutter::rotor;
using rotor_test::cdouble;

TEST_CASE("Alternate and random mistuning patterns", "[rotor][mistuning]") {
    const Eigen::VectorXd a = tr::alternate_mistuning(6, -0.1);
    const double expected[6] = {0.0, -0.1, 0.0, -0.1, 0.0, -0.1};
    for (int m = 0; m < 6; ++m) CHECK(a(m) == expected[m]);
    const Eigen::VectorXd z = tr::alternate_mistuning(4, 0.05, true);
    CHECK(z(0) == 0.05);
    CHECK(z(1) == -0.05);
    CHECK(z.sum() == Approx(0.0).margin(1e-16));

    // Reproducible for a seed, different for another, with the requested spread.
    const Eigen::VectorXd r1 = tr::random_mistuning(20000, 0.03, 42);
    const Eigen::VectorXd r2 = tr::random_mistuning(20000, 0.03, 42);
    const Eigen::VectorXd r3 = tr::random_mistuning(20000, 0.03, 43);
    CHECK((r1 - r2).cwiseAbs().maxCoeff() == 0.0);
    CHECK((r1 - r3).cwiseAbs().maxCoeff() > 0.01);
    for (auto dist : {tr::Distribution::Normal, tr::Distribution::Uniform}) {
        const Eigen::VectorXd r = tr::random_mistuning(20000, 0.03, 7, dist);
        const double mean = r.mean();
        const double sd = std::sqrt((r.array() - mean).square().sum() / (r.size() - 1));
        CHECK(std::abs(mean) < 5.0 * 0.03 / std::sqrt(20000.0));  // 5 standard errors
        CHECK(sd == Approx(0.03).epsilon(0.03));
        if (dist == tr::Distribution::Uniform) CHECK(r.cwiseAbs().maxCoeff() <= std::sqrt(3.0) * 0.03);
    }
    CHECK(tr::random_mistuning(5, 0.0, 1).cwiseAbs().maxCoeff() == 0.0);
    CHECK_THROWS_WITH(tr::random_mistuning(5, -0.1, 1), Catch::Contains("std_dev"));
    CHECK_THROWS_WITH(tr::alternate_mistuning(5, -1.5), Catch::Contains("amplitude"));
    CHECK_THROWS_WITH(tr::alternate_mistuning(0, 0.1), Catch::Contains("n_blades"));
    CHECK(tr::parse_distribution("uniform") == tr::Distribution::Uniform);
    CHECK_THROWS_WITH(tr::parse_mistuning_kind("damping"), Catch::Contains("'mass' or 'stiffness'"));
}

TEST_CASE("mistune scales each blade block", "[rotor][mistuning]") {
    Eigen::MatrixXd kb(2, 2);
    kb << 4.0, 1.0, 1.0, 3.0;
    const Eigen::VectorXd eps = tr::alternate_mistuning(3, 0.2);
    const Eigen::MatrixXd blocks = tr::mistune(kb, eps);
    REQUIRE(blocks.rows() == 6);
    CHECK((blocks.middleRows(2, 2) - 1.2 * kb).cwiseAbs().maxCoeff() < 1e-15);
    CHECK((blocks.middleRows(4, 2) - kb).cwiseAbs().maxCoeff() == 0.0);
    Eigen::VectorXd bad = eps;
    bad(1) = -1.0;
    CHECK_THROWS_WITH(tr::mistune(kb, bad), Catch::Contains("eps") && Catch::Contains("> -1"));
}

namespace {

// Exact centroids (from the roots) and predicted ones for a rotor with mistuning h*e and
// aerodynamics h*A_ref: both perturbations of size h (the small-perturbation regime of eq. 2.77-2.78).
struct CentroidCase {
    Eigen::MatrixXd Mb, Kb;
    Eigen::MatrixXcd l;  // reference aerodynamic travelling-wave stiffness (scaled by h)
    Eigen::VectorXd e;   // reference pattern (scaled by h)
};

double centroid_error(const CentroidCase& c, double h, tr::MistuningKind kind) {
    const int n = static_cast<int>(c.e.size());
    const Eigen::Index g = c.Mb.rows();
    const Eigen::VectorXd eps = h * c.e;
    const Eigen::MatrixXcd l = h * c.l;
    const Eigen::MatrixXd Mblocks = kind == tr::MistuningKind::Mass ? tr::mistune(c.Mb, eps) : tr::mistune(c.Mb, 0.0 * eps);
    const Eigen::MatrixXd Kblocks = kind == tr::MistuningKind::Stiffness ? tr::mistune(c.Kb, eps) : tr::mistune(c.Kb, 0.0 * eps);
    const Eigen::MatrixXcd A = tr::influence_coefficients(l);
    tr::FrozenOptions opt;
    opt.n_blades = n;
    const tr::FrozenResult r = tr::frozen_eigenvalues(tr::block_diagonal(Mblocks), tr::block_diagonal(Kblocks), A, opt);
    const Eigen::VectorXcd exact = tr::eigenvalue_centroid(r.s, n);
    const Eigen::MatrixXcd L0 = tr::influence_blocks(l).topRows(g);
    const tr::CentroidPrediction p = tr::predict_centroid(c.Mb, c.Kb, L0, eps.mean(), kind);
    // error relative to the size of the perturbation of the frequencies
    return (exact - p.centroid).cwiseAbs().maxCoeff() / p.tuned_frequency.maxCoeff();
}

}  // namespace

TEST_CASE("Centroid relation holds to first order: error shrinks like eps^2 (eq. 2.81-2.86)", "[rotor][mistuning]") {
    std::mt19937 rng(31);
    for (int g : {1, 2}) {
        for (auto kind : {tr::MistuningKind::Mass, tr::MistuningKind::Stiffness}) {
            const int n = 12;
            CentroidCase c;
            c.Mb = rotor_test::random_spd(g, 1.0, 1.5, rng);
            c.Kb = rotor_test::random_spd(g, 1e4, 4e4, rng);  // well separated mode families for G = 2
            c.l = 1e3 * rotor_test::random_complex(n * g, g, rng);
            c.e = tr::random_mistuning(n, 1.0 / 3.0, 5) + Eigen::VectorXd::Constant(n, 0.3);  // non-zero mean
            INFO("G = " << g << ", kind = " << (kind == tr::MistuningKind::Mass ? "mass" : "stiffness"));
            const double e1 = centroid_error(c, 0.04, kind);
            const double e2 = centroid_error(c, 0.02, kind);
            const double e3 = centroid_error(c, 0.01, kind);
            CHECK(e1 < 1e-2);
            CHECK(e2 / e3 > 3.3);  // second order: halving h quarters the error
            CHECK(e2 / e3 < 4.7);
            CHECK(e1 / e2 > 3.0);
            CHECK(e1 / e2 < 5.0);
        }
    }
}

TEST_CASE("Centroid prediction for one DOF equals eq. 2.85-2.86", "[rotor][mistuning]") {
    const double m = 0.01, k = 3364.0, w = std::sqrt(k / m), eps = -0.05;
    const cdouble a0(12.0, -3.0);
    const tr::CentroidPrediction p = tr::predict_centroid(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, k),
                                                          Eigen::MatrixXcd::Constant(1, 1, a0), eps, tr::MistuningKind::Mass);
    CHECK(p.tuned_frequency(0) == Approx(w).epsilon(1e-14));
    const double omega_shift = -0.5 * eps * w - (a0.real() / m) * (1.0 - eps) / (2.0 * w);  // eq. 2.85
    const double sigma_shift = (a0.imag() / m) * (1.0 - eps) / (2.0 * w);                    // eq. 2.86
    CHECK(p.shift(0).imag() == Approx(omega_shift).epsilon(1e-12));
    CHECK(p.shift(0).real() == Approx(sigma_shift).epsilon(1e-12));
    CHECK(std::abs(p.centroid(0) - (cdouble(0.0, w) + p.shift(0))) < 1e-12);
    CHECK_THROWS_WITH(tr::predict_centroid(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, -k),
                                           Eigen::MatrixXcd::Constant(1, 1, a0), eps),
                      Catch::Contains("stiffness_blade"));
}

TEST_CASE("Eigenvalue centroid groups roots by mode family", "[rotor][mistuning]") {
    Eigen::VectorXcd s(6);
    s << cdouble(-1, 10), cdouble(1, 11), cdouble(0, 30), cdouble(-2, 31), cdouble(0, 12), cdouble(5, 29);
    const Eigen::VectorXcd c = tr::eigenvalue_centroid(s, 3);
    REQUIRE(c.size() == 2);
    CHECK(std::abs(c(0) - cdouble(0, 11)) < 1e-14);
    CHECK(std::abs(c(1) - cdouble(1, 30)) < 1e-14);
    CHECK_THROWS_WITH(tr::eigenvalue_centroid(s, 4), Catch::Contains("N*G rows"));
}

TEST_CASE("Monte Carlo: seeded, thread-count independent, reproducible samples", "[rotor][mistuning]") {
    std::mt19937 rng(41);
    const int n = 10;
    tr::MonteCarloParams p;
    p.mass_blade = Eigen::MatrixXd::Constant(1, 1, 0.01);
    p.stiffness_blade = Eigen::MatrixXd::Constant(1, 1, 3364.0);
    const Eigen::MatrixXcd l = 30.0 * rotor_test::random_complex(n, 1, rng);
    p.aero_stiffness = tr::influence_coefficients(l);
    p.n_blades = n;
    p.std_dev = 0.02;
    p.n_samples = 40;
    p.seed = 1234;
    p.threads = 1;
    const tr::MonteCarloResult r1 = tr::monte_carlo(p);
    p.threads = 3;
    const tr::MonteCarloResult r3 = tr::monte_carlo(p);
    CHECK(r3.threads_used == 3);
    CHECK((r1.max_real - r3.max_real).cwiseAbs().maxCoeff() == 0.0);
    CHECK((r1.mistuning - r3.mistuning).cwiseAbs().maxCoeff() == 0.0);
    CHECK(r1.converged);
    // each sample is the rotor of its pattern
    for (int j : {0, 17, 39}) {
        const Eigen::VectorXd eps = r1.mistuning.row(j).transpose();
        CHECK((eps - tr::random_mistuning(n, 0.02, tr::sample_seed(1234, j))).cwiseAbs().maxCoeff() == 0.0);
        const tr::FrozenResult f =
            tr::frozen_eigenvalues(tr::block_diagonal(Eigen::MatrixXd::Constant(1, 1, 0.01), n),
                                   tr::block_diagonal(tr::mistune(p.stiffness_blade, eps)), p.aero_stiffness);
        CHECK(r1.max_real(j) == Approx(f.s.real().maxCoeff()).epsilon(1e-12));
    }
    // tuned rotor's least stable root is the largest Re of the per-IBPA roots
    const tr::WaveRoots tw = tr::travelling_wave_eigenvalues(p.mass_blade, p.stiffness_blade, l, Eigen::MatrixXd());
    CHECK(r1.tuned_least_stable.real() == Approx(tw.s.real().maxCoeff()).epsilon(1e-10));
    // statistics
    const double mean = r1.max_real.mean();
    CHECK(r1.mean_max_real == Approx(mean).epsilon(1e-14));
    CHECK(r1.unstable_fraction == double((r1.max_real.array() > 0.0).count()) / 40.0);
    // zero spread: every sample is the tuned rotor
    p.std_dev = 0.0;
    p.n_samples = 3;
    const tr::MonteCarloResult r0 = tr::monte_carlo(p);
    CHECK(std::abs(r0.max_real(2) - r0.tuned_least_stable.real()) < 1e-9 * std::abs(r0.tuned_least_stable));
    // validation
    p.n_samples = 0;
    CHECK_THROWS_WITH(tr::monte_carlo(p), Catch::Contains("n_samples"));
    p.n_samples = 5;
    p.threads = 0;
    CHECK_THROWS_WITH(tr::monte_carlo(p), Catch::Contains("threads"));
    p.threads = 1;
    p.n_blades = 7;
    CHECK_THROWS_WITH(tr::monte_carlo(p), Catch::Contains("aero_stiffness"));
}
