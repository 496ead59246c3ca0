// p-k roots that do not converge are NaN (PkRoot), never their last iterate (issue 19 item 4).
#include <catch2/catch.hpp>

#include "turboflutter/flutter.hpp"
#include "../fixtures/robust_blade.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>

using namespace turboflutter::flutter;
using robust_blade_fixture::robust_blade;

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TEST_CASE("unconverged p-k roots: NaN values and vectors, iterations and residual kept, the last iterate in the message",
          "[flutter][pk][robustness]") {
    const BladeModel m = robust_blade();
    PkOptions o;
    o.max_iter = 1;  // one eigen-solve measures the distance from the structural start only
    const PkResult r = pk(m, {0.0, kPi / 2}, o, theodorsen_aero());
    REQUIRE_FALSE(r.converged);
    for (const PkRoot& q : r.roots) {
        CHECK_FALSE(q.converged);
        CHECK(std::isnan(q.eigenvalue.real()));
        CHECK(std::isnan(q.eigenvalue.imag()));
        CHECK(std::isnan(q.damping_ratio));
        CHECK(std::isnan(q.frequency_hz));
        CHECK(q.eigenvector.size() == 0);
        CHECK(q.reduced_frequency.size() == 0);
        CHECK(q.iterations == 1);
        CHECK(std::isfinite(q.residual));
        CHECK(q.residual > o.tol);
        CHECK(q.message.find("max_iter = 1") != std::string::npos);
        CHECK(q.message.find("last iterate") != std::string::npos);
    }
    // the default budget converges the same roots: the NaN marks the budget, not the model
    const PkResult ok = pk(m, {0.0, kPi / 2}, PkOptions{}, theodorsen_aero());
    REQUIRE(ok.converged);
    for (const PkRoot& q : ok.roots) {
        CHECK(std::isfinite(q.eigenvalue.real()));
        CHECK(q.eigenvector.size() == 2);
    }
    // pk_root from a given start: the same rule
    Eigen::VectorXcd s0;
    Eigen::MatrixXcd v0;
    structural_roots(m.structure, s0, v0);
    const PkRoot q = pk_root(m, 0.0, 0, s0, v0, o, theodorsen_aero(), 2 * kPi * 80.0);
    CHECK_FALSE(q.converged);
    CHECK(std::isnan(q.eigenvalue.real()));
}
