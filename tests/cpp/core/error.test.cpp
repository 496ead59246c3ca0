// InvalidArgument: the structured form the Python translator restates in the caller's units.
#include <catch2/catch.hpp>

#include <turboflutter/cascade/linsub.hpp>
#include <turboflutter/core/error.hpp>
#include <turboflutter/energy/work.hpp>

#include <cmath>
#include <string>

using turboflutter::ArgumentUnit;
using turboflutter::InvalidArgument;

TEST_CASE("InvalidArgument keeps parameter, requirement, value and unit", "[core][error]") {
    const InvalidArgument e("mach", "in [0, 1)", 1.5);
    CHECK(std::string(e.what()) == "mach must be in [0, 1), got 1.5");
    CHECK(e.parameter() == "mach");
    CHECK(e.requirement() == "in [0, 1)");
    CHECK(e.value() == 1.5);
    CHECK(e.unit() == ArgumentUnit::None);
    CHECK(e.structured());

    // an angle: the value in both units in what()
    const InvalidArgument a("stagger", "in (-90, 90) deg", 2.0, ArgumentUnit::Angle);
    CHECK(std::string(a.what()) == "stagger must be in (-90, 90) deg, got 2 rad (114.59155902616465 deg)");
    CHECK(a.unit() == ArgumentUnit::Angle);
}

TEST_CASE("InvalidArgument takes the parameter from the leading name of a free-text message", "[core][error]") {
    CHECK(InvalidArgument("strips[2].chord must be > 0").parameter() == "strips[2].chord");
    CHECK(InvalidArgument("ibpa: exactly at an acoustic resonance").parameter() == "ibpa");
    CHECK(InvalidArgument("start_frequency[1, 0] must be > 0").parameter() == "start_frequency[1, 0]");
    CHECK(InvalidArgument("the model is singular").parameter().empty());
    CHECK(InvalidArgument("plunge and pitch: overflow").parameter() == "plunge");
    CHECK(InvalidArgument("(bad) message").parameter().empty());
    CHECK_FALSE(InvalidArgument("x must be 1").structured());
    CHECK(std::isnan(InvalidArgument("x must be 1").value()));
}

TEST_CASE("InvalidArgument in a context keeps the structure", "[core][error]") {
    const InvalidArgument inner("mach", "in [0, 1)", 1.5);
    const InvalidArgument outer(InvalidArgument(inner, "", " (at point 3)"), "model builder at parameter = 2: ");
    CHECK(std::string(outer.what()) == "model builder at parameter = 2: mach must be in [0, 1), got 1.5 (at point 3)");
    CHECK(outer.parameter() == "mach");
    CHECK(outer.prefix() == "model builder at parameter = 2: ");
    CHECK(outer.suffix() == " (at point 3)");
    CHECK(outer.value() == 1.5);
}

TEST_CASE("library checks of angles are flagged as angles", "[core][error]") {
    turboflutter::cascade::CascadeParams p;
    p.gap_chord = 1.0;
    p.mach = 0.5;
    p.reduced_frequency = 1.0;
    p.stagger = 1.6;  // > pi / 2
    try {
        p.validate();
        FAIL("no exception");
    } catch (const InvalidArgument& e) {
        CHECK(e.parameter() == "stagger");
        CHECK(e.unit() == ArgumentUnit::Angle);
        CHECK(e.value() == 1.6);
        CHECK(e.requirement() == "finite and in (-90, 90) deg");
    }
}

TEST_CASE("an overflowing work per cycle is an error, not an infinity", "[core][error]") {
    Eigen::Matrix2cd c;
    c << std::complex<double>(-3.0, -0.5), std::complex<double>(-3.2, -1.0), std::complex<double>(-0.8, -0.2),
        std::complex<double>(-0.7, -0.6);
    turboflutter::energy::Motion m;
    m.plunge = 1e200;
    m.pitch = 1e200;
    m.pitch_axis = 0.5;
    CHECK_THROWS_WITH(turboflutter::energy::work_per_cycle(c, 0.5, m, 0.5), Catch::Contains("plunge and pitch"));
    // large but representable: exactly quadratic in the amplitudes
    m.plunge = 1.0;
    m.pitch = 1.0;
    const double w1 = turboflutter::energy::work_per_cycle(c, 0.5, m, 0.5);
    m.plunge = 1e150;
    m.pitch = 1e150;
    CHECK(turboflutter::energy::work_per_cycle(c, 0.5, m, 0.5) == Approx(w1 * 1e300).epsilon(1e-13));
}
