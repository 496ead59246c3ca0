#include <catch2/catch.hpp>

#include <turboflutter/core/error.hpp>
#include <turboflutter/core/version.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

TEST_CASE("version() matches the VERSION file", "[core][version]") {
    // tests/cpp/core -> repository root
    std::ifstream in(std::string(TURBOFLUTTER_SOURCE_DIR) + "/VERSION");
    REQUIRE(in.good());
    std::string line;
    std::getline(in, line);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    CHECK(turboflutter::version() == line);
}

TEST_CASE("reference directory is reachable", "[core][reference]") {
    std::ifstream in(std::string(TURBOFLUTTER_TEST_DATA_DIR) + "/linsub_reference.json");
    CHECK(in.good());
}

TEST_CASE("require_finite throws InvalidArgument naming the parameter", "[core][error]") {
    using turboflutter::InvalidArgument;
    CHECK_NOTHROW(turboflutter::detail::require_finite(1.0, "mach"));
    try {
        turboflutter::detail::require_finite(std::numeric_limits<double>::quiet_NaN(), "mach");
        FAIL("no exception");
    } catch (const std::invalid_argument& e) {
        CHECK(std::string(e.what()).find("mach") != std::string::npos);
    }
    CHECK_THROWS_AS(turboflutter::detail::require(false, "gap_chord", "> 0", -1.0), InvalidArgument);
}
