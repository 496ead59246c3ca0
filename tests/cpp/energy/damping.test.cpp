// Tests of the energy method on the cascade solver (turboflutter::cascade::linsub).
//
// Independent expected values:
// - Theodorsen's isolated flat plate (see work.test.cpp for the formulas), C(k) from
//   std::cyl_bessel_j / std::cyl_neumann, against the cascade at s/c = 1000, sigma = 180 deg, M = 0
//   (interference ~ (c/s)^2);
// - the original LINSUB program's printed SC1 matrix at sigma = 0 (tests/data/linsub_reference.json, about the
//   leading edge, 5 digits);
// - the conventional aerodynamic matrix H_am (cascade::aero_matrix, eq. 4.14): C_w = pi Im(q^H H q);
// - statements of the theory text: flat-plate bending is stable at every IBPA (section 4.1.1),
//   SC1 torsion is unstable for some IBPAs (Fig. 4.2).

#include <catch2/catch.hpp>

#include "../closed_forms.hpp"

#include "turboflutter/cascade/linsub.hpp"
#include "turboflutter/core/error.hpp"
#include "turboflutter/energy.hpp"

#include <cmath>
#include <complex>
#include <limits>

namespace tc = turboflutter::cascade;
namespace te = turboflutter::energy;
using cd = std::complex<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
const cd I(0.0, 1.0);

using turboflutter_test::theodorsen_pitch_damping;
using turboflutter_test::theodorsen_plunge_damping;

tc::CascadeParams isolated(double lambda, double axis) {
    tc::CascadeParams p;
    p.gap_chord = 1000.0;
    p.stagger = 0.0;
    p.mach = 0.0;
    p.reduced_frequency = lambda;
    p.ibpa = kPi;
    p.pitch_axis = axis;
    return p;
}

tc::CascadeParams sc1(double ibpa_deg, double axis = 0.5) {
    tc::CascadeParams p;
    p.gap_chord = 0.75;
    p.stagger = 55.0 * kDeg;
    p.mach = 0.18;
    p.reduced_frequency = 0.244;
    p.ibpa = ibpa_deg * kDeg;
    p.pitch_axis = axis;
    return p;
}

te::Motion motion(cd y, cd th, double axis) {
    te::Motion m;
    m.plunge = y;
    m.pitch = th;
    m.pitch_axis = axis;
    return m;
}

}  // namespace

TEST_CASE("isolated-plate limit: plunge damping vs Theodorsen", "[energy][cascade]") {
    for (double lambda : {0.1, 0.5, 1.0, 2.0}) {
        INFO("lambda = " << lambda);
        const double xi = te::aerodynamic_damping(isolated(lambda, 0.5), te::Mode::Plunge);
        CHECK(xi == Approx(theodorsen_plunge_damping(lambda)).epsilon(2e-5));
    }
}

TEST_CASE("isolated-plate limit: pitch damping vs Theodorsen", "[energy][cascade]") {
    for (double x : {0.0, 0.25, 0.5, 0.75}) {
        INFO("x = " << x);
        const double xi = te::aerodynamic_damping(isolated(0.5, x), te::Mode::Pitch);
        CHECK(xi == Approx(theodorsen_pitch_damping(0.5, x)).epsilon(2e-5).margin(1e-6));
    }
}

TEST_CASE("SC1 at sigma = 0: damping from the printed LINSUB matrix", "[energy][cascade]") {
    Eigen::Matrix2cd le;  // tests/data/linsub_reference.json, sc1_sigma0, about the leading edge
    le << cd(-1.1855, -0.15821), cd(-1.1676, -0.38969), cd(-0.23677, -0.085012), cd(-0.22547, -0.18912);
    for (double x : {0.0, 0.5}) {
        const double expected = te::aerodynamic_damping(le, 0.244, te::Mode::Pitch, x, 0.0);
        CHECK(te::aerodynamic_damping(sc1(0.0, x), te::Mode::Pitch) == Approx(expected).margin(3e-4));
    }
    CHECK(te::aerodynamic_damping(sc1(0.0), te::Mode::Plunge) ==
          Approx(te::aerodynamic_damping(le, 0.244, te::Mode::Plunge, 0.5, 0.0)).margin(3e-4));
}

TEST_CASE("cascade: closed form equals time integration; axis transfer equals an axis solve", "[energy][cascade]") {
    for (double s : {-160.0, -70.0, 0.0, 45.0, 135.0}) {
        INFO("ibpa = " << s);
        const tc::CascadeParams p = sc1(s, 0.5);
        const tc::CascadeResult r = tc::linsub(p);
        const double xi = te::aerodynamic_damping(p, te::Mode::Pitch);
        CHECK(xi == Approx(-2.0 * r.coefficients(1, 1).imag()));
        const double w = te::work_per_cycle_integrated(r.coefficients, p.reduced_frequency, motion(0.0, 0.01, 0.5), 0.5);
        CHECK(te::damping_from_work(w, 0.01) == Approx(xi).epsilon(1e-10).margin(1e-13));
        const double wh = te::work_per_cycle_integrated(r.coefficients, p.reduced_frequency, motion(0.02, 0.0, 0.5), 0.5);
        CHECK(te::damping_from_work(wh, 0.02) == Approx(te::aerodynamic_damping(p, te::Mode::Plunge)).epsilon(1e-10));
        // the leading-edge matrix (LINSUB's own axis), motion about mid-chord
        const tc::CascadeResult r0 = tc::linsub(sc1(s, 0.0));
        CHECK(te::aerodynamic_damping(r0.coefficients, p.reduced_frequency, te::Mode::Pitch, 0.5, 0.0) ==
              Approx(xi).epsilon(1e-7).margin(1e-9));
        const te::Motion m = motion(cd(0.01, 0.004), cd(-0.003, 0.02), 0.5);
        CHECK(te::work_per_cycle(r0.coefficients, p.reduced_frequency, m, 0.0) ==
              Approx(te::work_per_cycle(p, m.plunge, m.pitch)).epsilon(1e-7).margin(1e-12));
    }
}

TEST_CASE("cascade: work per cycle equals pi Im(q^H H_am q) of the conventional matrix", "[energy][cascade]") {
    const cd y = 0.02 * std::exp(I * 0.3), th = 0.015 * std::exp(-I * 1.1);
    for (double s : {-90.0, 30.0, 120.0}) {
        const tc::CascadeParams p = sc1(s, 0.4);
        const Eigen::Matrix2cd H = tc::aero_matrix(p);
        Eigen::Vector2cd q(y, th);
        const double expected = kPi * (q.adjoint() * H * q)(0, 0).imag();
        CHECK(te::work_per_cycle(p, y, th) == Approx(expected).epsilon(1e-9).margin(1e-12));
    }
}

TEST_CASE("cascade: periodicity, thread count, grid and amplitude independence", "[energy][cascade]") {
    tc::CascadeParams base = sc1(0.0);
    Eigen::ArrayXd ibpa(7);
    ibpa << -170, -100, -30, 10, 60, 110, 175;
    ibpa *= kDeg;
    const Eigen::ArrayXd xi = te::damping_vs_ibpa(base, ibpa, te::Mode::Pitch, 1);
    const Eigen::ArrayXd xi2 = te::damping_vs_ibpa(base, ibpa, te::Mode::Pitch, 2);
    const Eigen::ArrayXd xi_shift = te::damping_vs_ibpa(base, ibpa + 2.0 * kPi, te::Mode::Pitch, 1);
    const Eigen::ArrayXd xi_shift2 = te::damping_vs_ibpa(base, ibpa - 4.0 * kPi, te::Mode::Pitch, 1);
    Eigen::ArrayXd lam(2);
    lam << 0.244, 0.6;
    const Eigen::MatrixXd grid = te::damping_grid(base, ibpa, lam, te::Mode::Pitch, 2);
    for (Eigen::Index i = 0; i < ibpa.size(); ++i) {
        CHECK(xi2(i) == xi(i));
        CHECK(xi_shift(i) == Approx(xi(i)).epsilon(1e-12));
        CHECK(xi_shift2(i) == Approx(xi(i)).epsilon(1e-12));
        CHECK(grid(i, 0) == Approx(xi(i)).epsilon(1e-12));
        tc::CascadeParams p = base;
        p.ibpa = ibpa(i);
        p.reduced_frequency = 0.6;
        CHECK(grid(i, 1) == Approx(te::aerodynamic_damping(p, te::Mode::Pitch)).epsilon(1e-12));
        p.reduced_frequency = 0.244;
        for (double a : {1e-4, 0.05, 3.0}) {
            CHECK(-te::work_per_cycle(p, 0.0, cd(0.0, a)) / (kPi * a * a) == Approx(xi(i)).epsilon(1e-12));
        }
    }
    // sweep over reduced frequency
    const Eigen::ArrayXd xl = te::damping_vs_frequency(sc1(60.0), lam, te::Mode::Plunge);
    CHECK(xl(1) == Approx(te::damping_grid(base, Eigen::ArrayXd::Constant(1, 60.0 * kDeg), lam, te::Mode::Plunge)(0, 1))
                       .epsilon(1e-12));
}

TEST_CASE("theory statements: SC1 torsion changes sign over IBPA, flat-plate SC10 bending is stable",
          "[energy][cascade]") {
    Eigen::ArrayXd ibpa(72);
    for (int i = 0; i < 72; ++i) ibpa(i) = (-177.5 + 5.0 * i) * kDeg;
    const Eigen::ArrayXd t = te::damping_vs_ibpa(sc1(0.0), ibpa, te::Mode::Pitch);
    CHECK(t.minCoeff() < 0.0);
    CHECK(t.maxCoeff() > 0.0);
    tc::CascadeParams sc10;
    sc10.gap_chord = 1.0;
    sc10.stagger = 45.0 * kDeg;
    sc10.mach = 0.7;
    sc10.reduced_frequency = 0.5;
    const Eigen::ArrayXd b = te::damping_vs_ibpa(sc10, ibpa, te::Mode::Plunge);
    CHECK(b.minCoeff() > 0.0);
}

TEST_CASE("near an acoustic resonance the damping is finite and continuous on each side", "[energy][cascade]") {
    const tc::CascadeParams p = sc1(0.0);
    const auto res = tc::resonance_ibpa(p.gap_chord, p.stagger, p.mach, p.reduced_frequency);
    for (double r : {res.first, res.second}) {
        for (double side : {-1.0, 1.0}) {
            Eigen::ArrayXd s(5);
            s << 1e-2, 1e-3, 1e-4, 1e-5, 1e-6;
            s = r + side * s * kDeg;
            const Eigen::ArrayXd xi = te::damping_vs_ibpa(p, s, te::Mode::Pitch);
            REQUIRE(xi.isFinite().all());
            const double d_first = std::abs(xi(1) - xi(0));
            const double d_last = std::abs(xi(4) - xi(3));
            CHECK(d_last < d_first);
            CHECK(d_last < 0.05 * std::max(1.0, std::abs(xi(4))));
        }
    }
    tc::CascadeParams at = p;
    at.ibpa = res.second;
    CHECK_THROWS_AS(te::aerodynamic_damping(at, te::Mode::Pitch), turboflutter::InvalidArgument);
}

TEST_CASE("cascade: invalid input", "[energy][cascade]") {
    using turboflutter::InvalidArgument;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    tc::CascadeParams bad = sc1(10.0);
    bad.gap_chord = -1.0;
    CHECK_THROWS_WITH(te::aerodynamic_damping(bad, te::Mode::Pitch), Catch::Contains("gap_chord"));
    CHECK_THROWS_WITH(te::work_per_cycle(sc1(10.0), cd(nan, 0.0), 0.0), Catch::Contains("plunge"));
    CHECK_THROWS_WITH(te::work_per_cycle(sc1(10.0), 0.0, cd(0.0, nan)), Catch::Contains("pitch"));
    te::CascadeSweep s;
    s.ibpa = Eigen::ArrayXd::LinSpaced(3, 0.1, 1.0);
    s.reduced_frequency = Eigen::ArrayXd::Constant(2, 0.3);
    CHECK_THROWS_WITH(te::aerodynamic_damping(s, te::Mode::Pitch), Catch::Contains("reduced_frequency"));
    s.reduced_frequency = Eigen::ArrayXd::Constant(1, 0.3);
    CHECK_THROWS_WITH(te::aerodynamic_damping(s, te::Mode::Pitch, 0), Catch::Contains("threads"));
    s.mach = Eigen::ArrayXd::Constant(3, 0.5);
    s.mach(2) = 1.5;
    CHECK_THROWS_WITH(te::aerodynamic_damping(s, te::Mode::Pitch), Catch::Contains("mach") && Catch::Contains("point 2"));
    CHECK_THROWS_WITH(te::damping_vs_ibpa(sc1(0.0), Eigen::ArrayXd(0), te::Mode::Pitch), Catch::Contains("ibpa"));
}
