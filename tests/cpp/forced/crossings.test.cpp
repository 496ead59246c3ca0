#include <catch2/catch.hpp>

#include <turboflutter/core/error.hpp>
#include <turboflutter/flutter.hpp>
#include <turboflutter/forced.hpp>

#include <cmath>

using namespace turboflutter;
using namespace turboflutter::forced;

TEST_CASE("resonance crossings of K = K0 + Omega^2 K1 modes with engine-order lines", "[forced][crossings]") {
    // one-station rotor blade, bending and torsion; f_k^2 = f0_k^2 + c_k (rpm/60)^2 exactly
    flutter::RotorBlade rb;
    auto& sp = rb.strips;
    sp.radius = {0.5};
    sp.span = {0.1};
    sp.chord = {0.1};
    sp.stagger = {0.6};
    sp.n_blades = 20;
    sp.inflow_mach = 0.3;
    sp.temperature = 288.0;
    sp.density = 1.2;
    sp.rpm = 3000.0;
    sp.pitch_axis = 0.4;
    Eigen::MatrixXd u = Eigen::MatrixXd::Identity(2, 2);
    sp.mode_shapes = {u};
    const double m[2] = {0.5, 0.002}, f0[2] = {80.0, 260.0}, c[2] = {1.5, 0.5};
    flutter::StructuralModel s0, s1;
    s0.mass = s1.mass = Eigen::Vector2d(m[0], m[1]).asDiagonal();
    s0.stiffness = Eigen::Matrix2d::Zero();
    s1.stiffness = Eigen::Matrix2d::Zero();
    const double rpm1 = 6000.0;
    for (int k = 0; k < 2; ++k) {
        s0.stiffness(k, k) = m[k] * std::pow(2 * M_PI * f0[k], 2);
        const double f1sq = f0[k] * f0[k] + c[k] * std::pow(rpm1 / 60.0, 2);
        s1.stiffness(k, k) = m[k] * 4 * M_PI * M_PI * f1sq;
    }
    rb.structure.rpm = {0.0, rpm1};
    rb.structure.models = {s0, s1};
    std::vector<double> rpm;
    for (int i = 0; i <= 30; ++i) rpm.push_back(1000.0 + 5000.0 * i / 30);
    Excitation ex;
    ex.vorticity = {std::complex<double>(1.0, 0.0)};
    const CampbellResult r = resonance_crossings(rb, rpm, {2, 4}, ex);
    CHECK(r.rotation == -1);
    // closed form: (EO n)^2 = f0^2 + c n^2, n = rpm/60  ->  n = f0 / sqrt(EO^2 - c)
    int found = 0;
    for (int eo : {2, 4})
        for (int k = 0; k < 2; ++k) {
            const double n = f0[k] / std::sqrt(eo * eo - c[k]);
            const double rpm_c = 60.0 * n;
            if (rpm_c < rpm.front() || rpm_c > rpm.back()) continue;
            bool ok = false;
            for (const Crossing& x : r.crossings)
                if (x.engine_order == eo && x.mode == k) {
                    CHECK(x.rpm == Approx(rpm_c).epsilon(1e-9));
                    CHECK(x.frequency_hz == Approx(eo * n).epsilon(1e-9));
                    CHECK(x.nodal_diameter == eo);
                    CHECK(x.ibpa == Approx(-2 * M_PI * eo / 20));
                    CHECK(x.converged);
                    CHECK(x.damping_ratio > 0.0);
                    CHECK(x.has_response);
                    CHECK(x.peak_amplitude > 0.0);
                    // the resonant peak sits at the aeroelastic frequency of the p-k root
                    CHECK(x.peak_frequency_hz == Approx(x.eigenvalue.imag() / (2 * M_PI)).epsilon(2e-3));
                    ok = true;
                }
            CHECK(ok);
            ++found;
        }
    CHECK(found >= 3);
    CHECK(static_cast<int>(r.crossings.size()) == found);
    CHECK_THROWS_AS(resonance_crossings(rb, {1000.0}, {2}), InvalidArgument);
    CHECK_THROWS_AS(resonance_crossings(rb, rpm, {0}), InvalidArgument);
}
