// State-space fits and responses on extreme inputs (issue 19 item 4): no non-finite result
// flagged converged or returned as a value.
#include <catch2/catch.hpp>

#include "../typical_section.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/core/interrupt.hpp"
#include "turboflutter/flutter.hpp"
#include "turboflutter/statespace.hpp"

#include <cmath>
#include <complex>
#include <vector>

using namespace turboflutter::statespace;
namespace fl = turboflutter::flutter;
using cd = std::complex<double>;

namespace {
// H(lambda) = 1 + 0.5 i lambda - 0.2 lambda^2 + 0.3 / (0.4 + i lambda), sampled at 5 points
// including lambda = 0 (the zero_weight row)
void rational_samples(Eigen::VectorXd& lam, std::vector<Eigen::MatrixXcd>& h, double scale = 1.0) {
    lam = Eigen::VectorXd(5);
    lam << 0.0, 0.1, 0.3, 0.6, 1.0;
    h.clear();
    for (Eigen::Index k = 0; k < lam.size(); ++k) {
        const cd il(0.0, lam(k));
        h.push_back(Eigen::MatrixXcd::Constant(1, 1, scale * (1.0 + 0.5 * il + 0.2 * il * il + 0.3 / (0.4 + il))));
    }
}
}  // namespace

TEST_CASE("Roger fit: a zero_weight beyond 1e6 is refused, the largest accepted one gives a finite fit",
          "[statespace][roger][robustness]") {
    Eigen::VectorXd lam;
    std::vector<Eigen::MatrixXcd> h;
    rational_samples(lam, h);
    RogerOptions o;
    o.n_lags = 1;
    o.zero_weight = 1e300;  // was: converged = true with a NaN residual
    CHECK_THROWS_WITH(roger_fit(lam, h, o), Catch::Contains("zero_weight") && Catch::Contains("[1, 1e6]"));
    o.zero_weight = 1e6;
    const RogerFit f = roger_fit(lam, h, o);
    CHECK(std::isfinite(f.residual));
    CHECK(f.converged);
    // one lag fits this exactly rational H (lag 0.4): the heavy lambda = 0 weight does not spoil it
    CHECK(f.residual < 1e-8);
    CHECK(std::abs(f.evaluate(0.0)(0, 0) - h[0](0, 0)) < 1e-8);
}

TEST_CASE("Roger fit of samples whose squares overflow is not flagged converged",
          "[statespace][roger][robustness]") {
    Eigen::VectorXd lam;
    std::vector<Eigen::MatrixXcd> h;
    rational_samples(lam, h, 1e200);
    RogerOptions o;
    o.n_lags = 1;
    const RogerFit f = roger_fit(lam, h, o);
    if (!std::isfinite(f.residual)) {
        CHECK_FALSE(f.converged);
        CHECK(f.message.find("not finite") != std::string::npos);
    } else {
        // a fit that stays finite must then be the scaled exact fit
        CHECK(f.residual < 1e-6);
    }
}

TEST_CASE("free response of a growing model: exp(g t) cos(w t), and an error where it overflows",
          "[statespace][model][robustness]") {
    fl::BladeModel m = turboflutter_test::section_model(turboflutter_test::Section{}, 50.0);
    m.structure.mass = Eigen::Matrix2d{{2.0, 0.0}, {0.0, 0.5}};
    m.structure.stiffness = Eigen::Matrix2d{{2.0 * 900.0, 0.0}, {0.0, 0.5 * 4900.0}};
    RogerFit zero;
    zero.D0 = zero.D1 = zero.D2 = Eigen::Matrix2d::Zero();
    StateSpaceModel ss = state_space(m, {zero});
    const double g = 10.0;  // shift every root by +g: q0(t) = exp(g t) cos(30 t) from q0(0) = 1
    ss.A += g * Eigen::MatrixXd::Identity(ss.n_states(), ss.n_states());
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(4);
    z0(0) = 1.0;
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
    const Eigen::MatrixXd q = free_response(ss, z0, t);
    for (Eigen::Index i = 0; i < t.size(); ++i)
        CHECK(std::abs(q(0, i) - std::exp(g * t(i)) * std::cos(30.0 * t(i))) < 1e-9 * std::exp(g * t(i)));
    // exp(10 * 100) overflows: the time is named, no inf returned
    Eigen::VectorXd late(3);
    late << 0.0, 1.0, 100.0;
    CHECK_THROWS_WITH(free_response(ss, z0, late), Catch::Contains("times[2]") && Catch::Contains("overflow"));
}

TEST_CASE("free response and fit sampling check for an interruption", "[statespace][interrupt]") {
    fl::BladeModel m = turboflutter_test::section_model(turboflutter_test::Section{}, 50.0);
    RogerFit zero;
    zero.D0 = zero.D1 = zero.D2 = Eigen::Matrix2d::Zero();
    const StateSpaceModel ss = state_space(m, {zero});
    turboflutter::clear_interrupt();
    turboflutter::request_interrupt();
    CHECK_THROWS_AS(free_response(ss, Eigen::VectorXd::Zero(4), Eigen::VectorXd::LinSpaced(3, 0.0, 1.0)),
                    turboflutter::Interrupted);
    CHECK_THROWS_AS(fit_strips(m, 0.0, Eigen::VectorXd::LinSpaced(6, 0.0, 1.0), RogerOptions{}, fl::theodorsen_aero()),
                    turboflutter::Interrupted);
    turboflutter::clear_interrupt();
    CHECK(free_response(ss, Eigen::VectorXd::Zero(4), Eigen::VectorXd::LinSpaced(3, 0.0, 1.0)).allFinite());
}
