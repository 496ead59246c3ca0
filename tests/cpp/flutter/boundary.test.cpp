// flutter_boundary: sweeps where roots stop converging, failed points, unrefined crossings,
// interruption.
#include <catch2/catch.hpp>

#include "turboflutter/core/error.hpp"
#include "turboflutter/core/interrupt.hpp"
#include "turboflutter/flutter.hpp"
#include "../fixtures/robust_blade.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <vector>

using namespace turboflutter::flutter;
using turboflutter::InvalidArgument;

namespace {

constexpr double kPi = 3.14159265358979323846;

using robust_blade_fixture::robust_blade;

// Every root of the result is either converged with a finite eigenvalue, or flagged (not
// converged, with a message); every converged crossing has Re s ~ 0 at its parameter inside its
// bracket; an unconverged one lies inside its bracket too.
void check_honest(const BoundaryResult& b) {
    REQUIRE(b.sweep.size() == b.parameter.size());
    REQUIRE(b.point_failed.size() == b.parameter.size());
    REQUIRE(b.point_messages.size() == b.parameter.size());
    for (size_t j = 0; j < b.sweep.size(); ++j) {
        CHECK(b.point_failed[j] == !b.point_messages[j].empty());
        for (const PkRoot& r : b.sweep[j].roots) {
            if (r.converged) {
                CHECK(std::isfinite(r.eigenvalue.real()));
                CHECK(std::isfinite(r.eigenvalue.imag()));
                CHECK(r.eigenvalue.imag() > 0);
            } else {
                CHECK_FALSE(r.message.empty());
            }
        }
    }
    for (const Crossing& c : b.crossings) {
        CHECK(c.parameter >= c.bracket_low);
        CHECK(c.parameter <= c.bracket_high);
        if (c.converged) {
            CHECK(std::abs(c.eigenvalue.real()) <= 1e-6 * std::abs(c.eigenvalue) + 1e-9);
        } else {
            CHECK_FALSE(c.message.empty());
            CHECK_FALSE(b.converged);
        }
    }
    // the message is bounded: at most 3 kinds x (10 lines + 1 count line)
    CHECK(std::count(b.message.begin(), b.message.end(), '\n') <= 32);
}

}  // namespace

TEST_CASE("flutter boundary where a root goes non-oscillatory along a LINSUB sweep: no crash, honest flags",
          "[flutter][boundary][robustness]") {
    // regression: a root that failed before its first eigen-solve (no eigenvector) was copied into
    // the crossing's P x P reference matrix (an out-of-bounds read: a segmentation fault)
    SECTION("density scale 1..100, two points") {
        const BoundaryResult b = flutter_boundary(sweep_builder(robust_blade(), SweepParameter::DensityScale),
                                                  {1.0, 100.0}, {0.0});
        check_honest(b);
    }
    SECTION("a callback scaling the density, two points") {
        const BoundaryResult b =
            flutter_boundary([](double v) { return robust_blade(1.2 * v); }, {1.0, 100.0}, {0.0});
        check_honest(b);
    }
    SECTION("two strips, density scale 10..30, eight IBPAs") {
        std::vector<double> sig;
        for (int d = -180; d < 180; d += 45) sig.push_back(d * kPi / 180.0);
        const BoundaryResult b = flutter_boundary(sweep_builder(robust_blade(1.2, 2), SweepParameter::DensityScale),
                                                  {10.0, 30.0}, sig);
        check_honest(b);
        // regression: an unrefined onset crossing was reported at its bracket end (parameter 10, where
        // Re s is -16): an unconverged crossing is an estimate strictly inside its bracket, with no root
        REQUIRE_FALSE(b.crossings.empty());
        for (const Crossing& c : b.crossings) {
            if (c.converged) continue;
            CHECK(c.parameter > c.bracket_low);
            CHECK(c.parameter < c.bracket_high);
            CHECK(std::isnan(c.eigenvalue.real()));
            CHECK(c.message.find("bracket") != std::string::npos);
        }
        const double pc = b.critical_parameter();
        if (!b.critical_converged()) {
            for (const Crossing& c : b.crossings)
                if (c.direction > 0 && c.parameter == pc) CHECK_FALSE(c.converged);
        }
    }
}

TEST_CASE("flutter boundary keeps going: a point outside the structural table is flagged, the others computed",
          "[flutter][boundary][robustness]") {
    // a rotor-like sweep over rpm: the structure is tabulated over [1000, 3000] rpm, the sweep
    // asks for 3500 as well (the builder refuses it); the other points must equal independent
    // p-k solves at those rpm
    const BladeModel base = robust_blade();
    StructuralTable table;
    table.rpm = {1000.0, 3000.0};
    table.models = {base.structure, base.structure};
    table.models[1].stiffness *= 1.1;
    const ModelBuilder builder = [&](double rpm) {
        BladeModel m = base;
        m.structure = table.at(rpm);
        return m;
    };
    const AeroProvider aero = theodorsen_aero();
    const std::vector<double> sorted{1000.0, 2000.0, 2999.0, 3500.0};
    const std::vector<double> sig{0.0, kPi / 2};
    BoundaryOptions o;
    const BoundaryResult b = flutter_boundary(builder, sorted, sig, o, aero);
    REQUIRE(b.point_failed == std::vector<bool>{false, false, false, true});
    CHECK(b.point_messages[3].find("rpm") != std::string::npos);
    CHECK(b.point_messages[3].find("3500") != std::string::npos);
    CHECK_FALSE(b.converged);
    CHECK(b.message.find("sweep point 3 failed") != std::string::npos);
    for (const PkRoot& r : b.sweep[3].roots) {
        CHECK_FALSE(r.converged);
        CHECK(std::isnan(r.eigenvalue.real()));
    }
    for (size_t j = 0; j < 3; ++j) {
        REQUIRE(b.sweep[j].converged);
        const PkResult ref = pk(builder(sorted[j]), sig, o.pk, aero);
        for (int i = 0; i < 2; ++i)
            for (int k = 0; k < 2; ++k) {
                double best = 1e300;  // the same roots (columns may be relabelled by the tracking)
                for (int c = 0; c < 2; ++c)
                    best = std::min(best, std::abs(b.sweep[j].root(i, k).eigenvalue - ref.root(i, c).eigenvalue));
                CHECK(best <= 1e-6 * std::abs(ref.root(i, k).eigenvalue));
            }
    }
    // every point invalid: an error naming the problem, before any work
    CHECK_THROWS_WITH(flutter_boundary(builder, {4000.0, 5000.0}, sig, o, aero),
                      Catch::Contains("every sweep point") && Catch::Contains("rpm"));
    // models with different numbers of modes: an error up front
    const ModelBuilder mixed = [&](double v) {
        if (v < 1.5) return base;
        BladeModel m = base;
        m.structure = modal_structure(Eigen::Vector3d(0.5, 2e-4, 1e-4), Eigen::Vector3d(80.0, 250.0, 400.0));
        for (auto& s : m.strips) s.mode_shape = Eigen::MatrixXd::Identity(2, 3);
        return m;
    };
    CHECK_THROWS_AS(flutter_boundary(mixed, {1.0, 2.0}, sig, o, aero), InvalidArgument);
}

TEST_CASE("flutter boundary: the failed-point message is bounded (ten lines, then a count)",
          "[flutter][boundary][robustness]") {
    const BladeModel base = robust_blade();
    const ModelBuilder builder = [&](double v) {
        if (v > 2.5) throw InvalidArgument("value out of the table");
        return base;
    };
    std::vector<double> values;
    for (int j = 0; j < 30; ++j) values.push_back(1.0 + j);  // 28 of 30 fail
    const BoundaryResult b = flutter_boundary(builder, values, {0.0}, {}, no_aero());
    CHECK(std::count(b.point_failed.begin(), b.point_failed.end(), true) == 28);
    CHECK(std::count(b.message.begin(), b.message.end(), '\n') == 10);  // 10 lines + the count line
    CHECK(b.message.find("and 18 more failed sweep points (28 in all)") != std::string::npos);
}

TEST_CASE("interruption: a requested interrupt stops p-k and boundary work with turboflutter::Interrupted",
          "[flutter][boundary][interrupt]") {
    turboflutter::clear_interrupt();
    const BladeModel m = robust_blade();
    // requested before the call: nothing is computed
    turboflutter::request_interrupt();
    CHECK_THROWS_AS(pk(m, {0.0}, {}, theodorsen_aero()), turboflutter::Interrupted);
    CHECK_THROWS_AS(flutter_boundary(sweep_builder(m, SweepParameter::DensityScale), {1.0, 2.0}, {0.0}, {},
                                     theodorsen_aero()),
                    turboflutter::Interrupted);
    turboflutter::clear_interrupt();
    // requested inside the call, by the model builder at the last sweep point (the models are built
    // first, then the p-k runs on two threads), so that it falls before the multi-threaded work
    // whatever the machine's speed: that work stops with Interrupted
    std::vector<double> values;
    for (int j = 0; j < 4000; ++j) values.push_back(1.0 + 1e-3 * j);
    BoundaryOptions o;
    o.threads = 2;
    const ModelBuilder scale = sweep_builder(m, SweepParameter::DensityScale);
    std::atomic<int> built{0};
    const ModelBuilder builder = [&](double v) {
        if (++built == 4000) turboflutter::request_interrupt();
        return scale(v);
    };
    bool interrupted = false;
    try {
        flutter_boundary(builder, values, {0.0, 1.0, 2.0}, o, theodorsen_aero());
    } catch (const turboflutter::Interrupted&) {
        interrupted = true;
    }
    CHECK(built.load() == 4000);
    CHECK(interrupted);
    CHECK(turboflutter::interrupt_requested());
    turboflutter::clear_interrupt();
    // cleared: the work runs again
    CHECK(pk(m, {0.0}, {}, theodorsen_aero()).converged);
}
