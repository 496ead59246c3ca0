// Rotor eigenvalue functions on extreme inputs (issue 19 item 2): the scaled matrices M^-1 F and
// M^-1 C are checked before the eigensolver (LAPACK's xerbla exits the process on a NaN, and the
// balancing loop did not end on entries of 1.7e308); non-finite roots are never converged.
#include <catch2/catch.hpp>

#include <turboflutter/core/error.hpp>
#include <turboflutter/rotor/eigenvalues.hpp>
#include <turboflutter/rotor/influence.hpp>
#include <turboflutter/rotor/mistuning.hpp>

#include <cmath>
#include <complex>

namespace tr = turboflutter::rotor;
using cdouble = std::complex<double>;
using turboflutter::InvalidArgument;

namespace {

Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

// stacked per-wave coefficients n (1 + i), n = 0..7, of the reproducers
Eigen::MatrixXcd ramp_coefficients() {
    Eigen::MatrixXcd a(8, 1);
    for (int n = 0; n < 8; ++n) a(n, 0) = cdouble(n, n);
    return a;
}

}  // namespace

TEST_CASE("tuned rotor functions refuse an overflowing M^-1 F before LAPACK, naming the inputs",
          "[rotor][eigen][robustness]") {
    // m = 1e-306, k = 1e4: M^-1 K = 1e310 overflows (was: ZGEBAL's xerbla, exit status 0, or NaN
    // roots flagged converged)
    CHECK_THROWS_WITH(tr::standing_wave_eigenvalues(scalar(1e-306), scalar(1e4), ramp_coefficients(), Eigen::MatrixXd()),
                      Catch::Contains("mass_blade") && Catch::Contains("stiffness_blade") &&
                          Catch::Contains("rescale"));
    CHECK_THROWS_AS(tr::travelling_wave_eigenvalues(scalar(1e-306), scalar(1e4), ramp_coefficients(), Eigen::MatrixXd()),
                    InvalidArgument);
    // a denormal mass on the diagonal of a mistuned-form rotor
    Eigen::MatrixXcd l(8, 1);
    for (int n = 0; n < 8; ++n) l(n, 0) = cdouble(n + 1.0, 0.5 * (n + 1.0));
    const Eigen::MatrixXcd A = tr::influence_coefficients(l);
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(Eigen::MatrixXd(Eigen::VectorXd::Constant(8, 5e-324).asDiagonal()),
                                             Eigen::MatrixXd(Eigen::VectorXd::Constant(8, 1e4).asDiagonal()), A),
                      Catch::Contains("mass"));
}

TEST_CASE("frozen eigenvalues with entries of 1.7e308 end with an error instead of hanging",
          "[rotor][eigen][robustness]") {
    const Eigen::MatrixXcd huge = Eigen::MatrixXcd::Constant(8, 8, cdouble(1.7e308, 0.0));
    CHECK_THROWS_WITH(tr::frozen_eigenvalues(Eigen::MatrixXd::Identity(8, 8),
                                             Eigen::MatrixXd(Eigen::VectorXd::Constant(8, 1e4).asDiagonal()), huge),
                      Catch::Contains("aero_stiffness") && Catch::Contains("rescale"));
}

TEST_CASE("the range check keeps representable scalings: s = i sqrt(k / m) for k / m = 1e-200 and 1e200",
          "[rotor][eigen][robustness]") {
    for (double k : {1e-200, 1e200}) {
        const tr::FrozenResult r = tr::frozen_eigenvalues(Eigen::MatrixXd::Identity(4, 4),
                                                          Eigen::MatrixXd::Identity(4, 4) * k,
                                                          Eigen::MatrixXcd::Zero(4, 4));
        REQUIRE(r.converged);
        for (Eigen::Index j = 0; j < r.s.size(); ++j) {
            CHECK(std::abs(r.s(j).imag() - std::sqrt(k)) <= 1e-12 * std::sqrt(k));
            CHECK(std::abs(r.s(j).real()) <= 1e-12 * std::sqrt(k));
        }
    }
}

TEST_CASE("Monte Carlo: an overflowing mistuned stiffness and oversized sample counts are refused",
          "[rotor][mistuning][robustness]") {
    tr::MonteCarloParams p;
    p.mass_blade = scalar(1.0);
    p.stiffness_blade = scalar(1.7e308);  // (1 + eps) k overflows for eps > 0.06
    p.aero_stiffness = Eigen::MatrixXcd::Zero(8, 8);
    p.n_blades = 8;
    p.std_dev = 0.5;
    p.n_samples = 3;
    CHECK_THROWS_WITH(tr::monte_carlo(p), Catch::Contains("stiffness_blade"));
    // caller-sized work: the result stores n_samples x N patterns
    p.stiffness_blade = scalar(1e4);
    p.std_dev = 0.01;
    p.n_samples = 20000000;
    CHECK_THROWS_WITH(tr::monte_carlo(p), Catch::Contains("n_samples * n_blades"));
}
