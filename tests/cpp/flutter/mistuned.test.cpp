#include <catch2/catch.hpp>

#include "turboflutter/flutter.hpp"
#include "../fixtures/small_blade.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

using namespace turboflutter::flutter;
using cd = std::complex<double>;
using small_blade_fixture::small_blade;
using small_blade_fixture::wave_aero;

namespace {

std::vector<cd> sorted(std::vector<cd> v) {
    std::sort(v.begin(), v.end(), [](cd a, cd b) { return a.imag() < b.imag(); });
    return v;
}

}  // namespace

TEST_CASE("tuned rotor: p-k in blade coordinates equals the per-IBPA p-k", "[flutter][mistuned]") {
    const BladeModel blade = small_blade();
    const int n = 6;
    const AeroProvider aero = wave_aero();
    std::vector<double> sig;
    for (int k = 0; k < n; ++k) sig.push_back(2.0 * M_PI * k / n);
    const PkResult tw = pk(blade, sig, PkOptions{}, aero);
    REQUIRE(tw.converged);
    std::vector<cd> expected;
    for (const auto& r : tw.roots) expected.push_back(r.eigenvalue);
    expected = sorted(expected);
    PkOptions o;
    o.threads = 2;
    const MistunedPkResult mr = mistuned_pk(tuned_rotor(blade, n), o, aero);
    INFO(mr.message);
    REQUIRE(mr.converged);
    REQUIRE(mr.roots.size() == expected.size());
    std::vector<cd> got;
    for (const auto& r : mr.roots) got.push_back(r.eigenvalue);
    got = sorted(got);
    for (size_t i = 0; i < got.size(); ++i) CHECK(std::abs(got[i] - expected[i]) < 1e-8 * std::abs(expected[i]));
    // each blade-coordinate eigenvector of the tuned rotor is a travelling wave: |q_j| equal on all blades
    for (const auto& r : mr.roots) {
        const Eigen::VectorXcd& v = r.eigenvector;
        double nb0 = v.segment(0, 2).norm();
        for (int j = 1; j < n; ++j) CHECK(v.segment(2 * j, 2).norm() == Approx(nb0).epsilon(1e-3));
    }
}

TEST_CASE("mistuned rotor: aerodynamics off gives each blade's roots; cyclic relabelling changes nothing",
          "[flutter][mistuned]") {
    const BladeModel blade = small_blade();
    const std::vector<double> eps{0.0, 0.04, -0.03, 0.02, -0.05};
    const MistunedRotor rotor = stiffness_mistuned_rotor(blade, eps);
    const MistunedPkResult off = mistuned_pk(rotor, PkOptions{}, no_aero());
    REQUIRE(off.converged);
    std::vector<cd> expected;
    for (double e : eps) {
        StructuralModel s = blade.structure;
        s.stiffness *= 1.0 + e;
        // undamped: s = i sqrt(eig(M^-1 K)), independent of the state-matrix route
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> g(s.stiffness, s.mass);
        for (int k = 0; k < 2; ++k) expected.push_back(cd(0.0, std::sqrt(g.eigenvalues()(k))));
    }
    expected = sorted(expected);
    for (size_t i = 0; i < expected.size(); ++i)
        CHECK(std::abs(off.roots[i].eigenvalue - expected[i]) < 1e-9 * std::abs(expected[i]));

    const AeroProvider aero = wave_aero();
    const MistunedPkResult a = mistuned_pk(rotor, PkOptions{}, aero);
    std::vector<double> shifted(eps.begin() + 2, eps.end());
    shifted.insert(shifted.end(), eps.begin(), eps.begin() + 2);
    const MistunedPkResult b = mistuned_pk(stiffness_mistuned_rotor(blade, shifted), PkOptions{}, aero);
    INFO(a.message);
    REQUIRE(a.converged);
    REQUIRE(b.converged);
    for (size_t i = 0; i < a.roots.size(); ++i)
        CHECK(std::abs(a.roots[i].eigenvalue - b.roots[i].eigenvalue) < 1e-8 * std::abs(a.roots[i].eigenvalue));
    // mistuning spreads the tuned eigenvalues but keeps their centroid to first order (eq. 2.86)
    const MistunedPkResult t = mistuned_pk(tuned_rotor(blade, 5), PkOptions{}, aero);
    double ca = 0, ct = 0;
    for (int i = 0; i < 5; ++i) {
        ca += a.roots[static_cast<size_t>(i)].eigenvalue.real() / 5;
        ct += t.roots[static_cast<size_t>(i)].eigenvalue.real() / 5;
    }
    CHECK(std::abs(ca - ct) < 0.05 * std::abs(ct));
}

TEST_CASE("mistuned rotor validation", "[flutter][mistuned][validation]") {
    const BladeModel blade = small_blade();
    REQUIRE_THROWS_WITH(stiffness_mistuned_rotor(blade, {0.0, -1.5}), Catch::Contains("epsilon[1]"));
    MistunedRotor r = tuned_rotor(blade, 3);
    r.blades[2].mass(0, 0) = -1;
    REQUIRE_THROWS_WITH(mistuned_pk(r, PkOptions{}, wave_aero()), Catch::Contains("blades[2]"));
}
