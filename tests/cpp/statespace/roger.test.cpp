#include <catch2/catch.hpp>

#include "../closed_forms.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/statespace.hpp"

#include <cmath>
#include <complex>
#include <vector>

using namespace turboflutter::statespace;
using cd = std::complex<double>;

TEST_CASE("Roger fit recovers an exactly rational transfer matrix, lags included", "[statespace][roger]") {
    // H(lambda) built from known coefficients and lags; the fit starts from other lags
    Eigen::Matrix2d D0{{0.1, -1.2}, {0.3, 0.05}}, D1{{0.8, 0.2}, {-0.1, 0.4}}, D2{{0.05, 0.0}, {0.02, -0.03}};
    Eigen::Matrix2d A1{{0.3, -0.1}, {0.2, 0.05}}, A2{{-0.4, 0.6}, {0.1, -0.2}};
    const double p1 = 0.2, p2 = 0.9;
    Eigen::VectorXd lam = Eigen::VectorXd::LinSpaced(40, 0.0, 2.5);
    std::vector<Eigen::MatrixXcd> h;
    for (Eigen::Index k = 0; k < lam.size(); ++k) {
        const cd s(0.0, lam(k));
        h.push_back(D0.cast<cd>() + s * D1.cast<cd>() + s * s * D2.cast<cd>() + A1.cast<cd>() / (p1 + s) +
                    A2.cast<cd>() / (p2 + s));
    }
    RogerOptions o;
    o.lags = {0.05, 2.0};
    const RogerFit f = roger_fit(lam, h, o);
    INFO(f.message);
    REQUIRE(f.converged);
    CHECK(f.residual < 1e-9);
    CHECK(std::abs(f.lags(0) - p1) < 1e-6);
    CHECK(std::abs(f.lags(1) - p2) < 1e-6);
    CHECK((f.D0 - D0).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((f.D1 - D1).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((f.D2 - D2).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((f.A[0] - A1).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((f.A[1] - A2).cwiseAbs().maxCoeff() < 1e-6);
    // between the samples too
    const cd s(0.0, 1.234);
    const Eigen::MatrixXcd exact = D0.cast<cd>() + s * D1.cast<cd>() + s * s * D2.cast<cd>() + A1.cast<cd>() / (p1 + s) +
                                   A2.cast<cd>() / (p2 + s);
    CHECK((f.evaluate(1.234) - exact).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("Roger fit of Theodorsen's function is at least as good as R. T. Jones' approximation", "[statespace][roger]") {
    // Jones: C(k) ~ 1 - 0.165 ik/(ik + 0.0455) - 0.335 ik/(ik + 0.3), k = lambda / 2, i.e. in
    // Roger's form 0.5 + 0.0075075/(0.0455 + ik) + 0.1005/(0.3 + ik) (two lags, no D1, D2).
    // A two-lag least-squares fit on the same samples must have an rms error no larger.
    Eigen::VectorXd lam = Eigen::VectorXd::LinSpaced(41, 0.0, 2.0);
    std::vector<Eigen::MatrixXcd> h;
    double jones2 = 0.0, ref2 = 0.0;
    for (Eigen::Index j = 0; j < lam.size(); ++j) {
        const double k = lam(j) / 2.0;
        const cd c = k == 0.0 ? cd(1.0) : turboflutter_test::theodorsen(k);
        const cd ik(0.0, k);
        const cd jones = 1.0 - 0.165 * ik / (ik + 0.0455) - 0.335 * ik / (ik + 0.3);
        jones2 += std::norm(c - jones);
        ref2 += std::norm(c);
        h.push_back(Eigen::MatrixXcd::Constant(1, 1, c));
    }
    const double jones_rms = std::sqrt(jones2 / ref2);
    CHECK(jones_rms < 0.02);  // sanity of the reference itself
    RogerOptions o;
    o.n_lags = 2;
    const RogerFit f = roger_fit(lam, h, o);
    INFO("fit rms " << f.residual << ", Jones rms " << jones_rms << ", lags " << f.lags.transpose());
    CHECK(f.residual <= jones_rms);
    CHECK(f.lags.minCoeff() > 0.0);
    // more lags, better fit (nested model families)
    o.n_lags = 4;
    CHECK(roger_fit(lam, h, o).residual < f.residual);
}

TEST_CASE("Roger fit rejects bad input", "[statespace][roger][errors]") {
    Eigen::VectorXd lam(3);
    lam << 0.0, 0.5, 1.0;
    std::vector<Eigen::MatrixXcd> h(3, Eigen::MatrixXcd::Identity(2, 2));
    RogerOptions o;
    o.n_lags = 2;
    CHECK_NOTHROW(roger_fit(lam, h, o));  // 5 equations per entry for 5 unknowns
    o.n_lags = 3;
    REQUIRE_THROWS_WITH(roger_fit(lam, h, o), Catch::Contains("enough samples"));
    o.n_lags = 1;
    o.lags = {-1.0};
    REQUIRE_THROWS_WITH(roger_fit(lam, h, o), Catch::Contains("lags[0]"));
    o.lags.clear();
    lam(1) = -0.5;
    REQUIRE_THROWS_WITH(roger_fit(lam, h, o), Catch::Contains("reduced_frequency[1]"));
    lam(1) = 0.0;
    REQUIRE_THROWS_WITH(roger_fit(lam, h, o), Catch::Contains("distinct"));
    lam(1) = 0.5;
    h[2](0, 0) = NAN;
    REQUIRE_THROWS_WITH(roger_fit(lam, h, o), Catch::Contains("samples[2]"));
    h[2] = Eigen::MatrixXcd::Identity(3, 3);
    REQUIRE_THROWS_WITH(roger_fit(lam, h, o), Catch::Contains("samples[2]"));
    REQUIRE_THROWS_AS(roger_fit(lam, std::vector<Eigen::MatrixXcd>(2, Eigen::MatrixXcd::Identity(2, 2)), o),
                      turboflutter::InvalidArgument);
}
