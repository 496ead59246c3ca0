#include <catch2/catch.hpp>

#include <turboflutter/cascade/linsub.hpp>
#include <turboflutter/core/error.hpp>
#include <turboflutter/flutter.hpp>
#include <turboflutter/forced.hpp>
#include <turboflutter/rotor/influence.hpp>

#include "../closed_forms.hpp"
#include "forced_helpers.hpp"

#include <cmath>
#include <complex>

using namespace turboflutter;
using namespace turboflutter::forced;
using cd = std::complex<double>;
using forced_test::blade;
using forced_test::linspace;

namespace {
constexpr double kPi = 3.14159265358979323846;
const cd kI(0.0, 1.0);

Eigen::MatrixXd plunge_shape() {
    Eigen::MatrixXd u(2, 1);
    u << 1.0, 0.0;
    return u;
}
Eigen::MatrixXd bending_torsion_shape() {
    Eigen::MatrixXd u(2, 2);
    u << 1.0, 0.1, 0.0, 1.0;  // a little plunge in the torsion mode: coupled
    return u;
}

ForcedProblem problem(const flutter::BladeModel& b, int n_blades, double ibpa) {
    ForcedProblem p;
    p.blade = b;
    p.n_blades = n_blades;
    p.ibpa = ibpa;
    p.excitation.vorticity = {cd(0.5, 0.2)};
    p.excitation.pressure_upstream = {cd(30.0, -10.0)};
    return p;
}

double max_rel(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("isolated plate in plunge under a vorticity wave follows Theodorsen and Sears", "[forced][sears]") {
    // M = 0, gap 1000 chords: LINSUB tends to the isolated plate
    const flutter::BladeModel b = blade(1000.0, 0.0, 0.0, plunge_shape(), {200.0});
    ForcedProblem p;
    p.blade = b;
    p.n_blades = 2;
    p.ibpa = kPi;
    const cd w(0.7, -0.3);  // gust normal velocity at the leading edge [m/s]
    p.excitation.vorticity = {w};
    ForcedOptions o;
    o.aero_samples = 0;
    const std::vector<double> f = {60.0, 150.0, 200.0, 260.0, 400.0};
    const ForcedResult r = response(p, f, o);
    const flutter::Strip& s = b.strips[0];
    const double bsemi = s.chord / 2, rho = s.density, V = s.velocity, m = b.structure.mass(0, 0),
                 k = b.structure.stiffness(0, 0);
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double om = 2 * kPi * f[i], kr = om * bsemi / V;
        const cd C = turboflutter_test::theodorsen(kr);
        const double j0 = std::cyl_bessel_j(0.0, kr), j1 = std::cyl_bessel_j(1.0, kr);
        const cd sears = C * (j0 - kI * j1) + kI * j1;
        const cd w_mid = w * std::exp(-kI * kr);  // gust at mid-chord
        const cd lift_gust = 2 * kPi * rho * V * bsemi * w_mid * sears * s.span;
        // h up: Theodorsen lift -pi rho b^2 h'' - 2 pi rho V b C h'
        const cd z = k - om * om * m - (kPi * rho * bsemi * bsemi * om * om - 2.0 * kPi * rho * V * bsemi * C * kI * om) * s.span;
        const cd h = lift_gust / z;
        INFO("f = " << f[i] << " Hz: " << r.amplitude(static_cast<int>(i), 0, 0) << " vs " << h);
        CHECK(std::abs(r.amplitude(static_cast<int>(i), 0, 0) - h) <= 2e-4 * std::abs(h));
        CHECK(std::abs(r.force(static_cast<Eigen::Index>(i), 0) - lift_gust) <= 2e-4 * std::abs(lift_gust));
    }
}

TEST_CASE("tuned response: equal blade amplitudes, phases stepping by sigma; zero mistuning equals tuned",
          "[forced][tuned]") {
    const int N = 6;
    const flutter::BladeModel b = blade(0.9, 0.4, 0.3, bending_torsion_shape(), {150.0, 320.0}, 0.002);
    const double sigma = engine_order_ibpa(2, N, -1);
    CHECK(sigma == Approx(-2 * kPi * 2 / N));
    ForcedProblem p = problem(b, N, sigma);
    ForcedOptions o;
    o.aero_samples = 0;
    const std::vector<double> f = linspace(120.0, 350.0, 24);
    const ForcedResult t = response(p, f, o);
    CHECK(t.solver_used == "tuned");
    CHECK(t.residual < 1e-13);
    ForcedProblem pm = p;
    pm.blades = mistuned_blades(b.structure, N, std::vector<double>(N, 0.0));
    const ForcedResult m = response(pm, f, o);
    CHECK(m.solver_used == "dense");
    CHECK(max_rel(m.modal_amplitude, t.modal_amplitude) < 1e-10);
    for (int i = 0; i < static_cast<int>(f.size()); ++i)
        for (int j = 1; j < N; ++j)
            for (int q = 0; q < 2; ++q) {
                const cd a0 = m.amplitude(i, 0, q), aj = m.amplitude(i, j, q);
                CHECK(std::abs(aj - a0 * std::exp(kI * (j * sigma))) <= 1e-10 * std::abs(a0));
            }
    // a resonance near the bending mode: the peak lies inside the sweep, next to 150 Hz
    CHECK(t.peak_frequency_hz(0, 0) > 140.0);
    CHECK(t.peak_frequency_hz(0, 0) < 160.0);
}

TEST_CASE("mistuned response satisfies the independently assembled equations", "[forced][mistuned]") {
    const int N = 5;
    const flutter::BladeModel b = blade(0.8, 0.3, 0.4, bending_torsion_shape(), {150.0, 320.0}, 0.001);
    ForcedProblem p = problem(b, N, 2 * kPi * 2 / N);
    p.blades = mistuned_blades(b.structure, N, {0.03, -0.02, 0.01, 0.0, -0.04}, {0.01, 0.0, -0.01, 0.02, 0.0});
    ForcedOptions o;
    o.aero_samples = 0;
    const std::vector<double> f = {140.0, 151.0, 300.0};
    const ForcedResult r = response(p, f, o);
    flutter::LinsubAeroOptions ao;
    ao.series_tol = 1e-13;
    const flutter::AeroProvider aero = flutter::linsub_aero(ao);
    const flutter::Strip& s = b.strips[0];
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double om = 2 * kPi * f[i];
        Eigen::MatrixXcd stacked(2 * N, 2);
        for (int n = 0; n < N; ++n)
            stacked.middleRows(2 * n, 2) = flutter::generalized_aero_force(b, om, cascade::wrap_ibpa(2 * kPi * n / N), aero);
        const Eigen::MatrixXcd L = rotor::influence_coefficients(stacked);
        Eigen::MatrixXcd Z = -L;
        for (int j = 0; j < N; ++j)
            Z.block(2 * j, 2 * j, 2, 2) += (p.blades[j].stiffness - om * om * p.blades[j].mass).cast<cd>() +
                                            kI * om * p.blades[j].damping.cast<cd>();
        // excitation from the LINSUB columns 2 and 3 directly
        cascade::CascadeParams cp;
        cp.gap_chord = s.gap_chord;
        cp.stagger = s.stagger;
        cp.mach = s.mach;
        cp.reduced_frequency = om * s.chord / s.velocity;
        cp.ibpa = p.ibpa;
        cp.pitch_axis = s.pitch_axis;
        const cascade::Coeff5 C = cascade::linsub(cp).coefficients;
        const cd w = p.excitation.vorticity[0], pu = p.excitation.pressure_upstream[0];
        const Eigen::Vector2cd fm(s.density * s.velocity * s.chord * C(0, 2) * w + s.chord * C(0, 3) * pu,
                                  s.density * s.velocity * s.chord * s.chord * C(1, 2) * w + s.chord * s.chord * C(1, 3) * pu);
        const Eigen::Vector2cd F0 = s.span * (s.mode_shape.transpose().cast<cd>() * fm);
        Eigen::VectorXcd F(2 * N);
        for (int j = 0; j < N; ++j) F.segment(2 * j, 2) = F0 * std::exp(kI * (j * p.ibpa));
        const Eigen::VectorXcd q = r.modal_amplitude.row(static_cast<Eigen::Index>(i)).transpose();
        CHECK((Z * q - F).norm() / F.norm() < 1e-12);
    }
    CHECK(r.residual < 1e-12);
}

TEST_CASE("dense and sparse solves agree; truncated coupling reports the dropped part", "[forced][sparse]") {
    const int N = 10;
    const flutter::BladeModel b = blade(0.8, 0.3, 0.4, bending_torsion_shape(), {150.0, 320.0}, 0.001);
    ForcedProblem p = problem(b, N, 2 * kPi * 3 / N);
    std::vector<double> eps(N);
    for (int j = 0; j < N; ++j) eps[j] = 0.02 * std::sin(1.7 * j + 0.3);
    p.blades = mistuned_blades(b.structure, N, eps);
    const std::vector<double> f = linspace(130.0, 330.0, 40);
    ForcedOptions o;
    if (!sparse_available()) {
        // built without SuiteSparse: 'sparse' is refused naming the option, 'auto' solves dense
        o.coupling_neighbours = 1;
        o.solver = Solver::Sparse;
        CHECK_THROWS_WITH(response(p, f, o), Catch::Matchers::Contains("solver") &&
                                                 Catch::Matchers::Contains("SuiteSparse"));
        o.solver = Solver::Auto;
        CHECK(response(p, f, o).solver_used == "dense");
        return;
    }
    o.coupling_neighbours = N / 2;
    o.solver = Solver::Dense;
    const ForcedResult d = response(p, f, o);
    o.solver = Solver::Sparse;
    const ForcedResult s = response(p, f, o);
    CHECK(d.solver_used == "dense");
    CHECK(s.solver_used == "sparse");
    CHECK(max_rel(s.modal_amplitude, d.modal_amplitude) < 1e-10);
    CHECK(d.coupling_dropped == 0.0);
    // k = 1: both paths solve the same truncated system; the dropped part is reported
    o.coupling_neighbours = 1;
    o.solver = Solver::Dense;
    const ForcedResult d1 = response(p, f, o);
    o.solver = Solver::Auto;
    const ForcedResult s1 = response(p, f, o);
    CHECK(s1.solver_used == "sparse");
    CHECK(max_rel(s1.modal_amplitude, d1.modal_amplitude) < 1e-10);
    CHECK(d1.coupling_dropped > 0.0);
    CHECK(d1.coupling_dropped < 0.5);
    CHECK(s1.residual < 1e-12);
    // thread count does not change the result
    o.threads = 3;
    const ForcedResult s3 = response(p, f, o);
    CHECK(max_rel(s3.modal_amplitude, s1.modal_amplitude) == 0.0);
}

TEST_CASE("interpolated aerodynamics stay within the checked tolerance", "[forced][interpolation]") {
    const flutter::BladeModel b = blade(0.9, 0.4, 0.3, bending_torsion_shape(), {150.0, 320.0}, 0.002);
    // sigma = 180 deg: the acoustic waves stay cut off over the band (no cut-on, smooth coefficients)
    ForcedProblem p = problem(b, 8, kPi);
    const std::vector<double> f = linspace(100.0, 400.0, 240);
    ForcedOptions exact;
    exact.aero_samples = 0;
    const ForcedResult e = response(p, f, exact);
    const ForcedResult a = response(p, f, ForcedOptions{});
    INFO("samples " << a.aero_samples << ", error " << a.aero_interpolation_error << ", solves " << a.cascade_solves);
    CHECK(a.aero_samples >= 16);
    CHECK(a.aero_interpolation_error <= 1e-9);
    CHECK(a.cascade_solves < e.cascade_solves / 3);
    CHECK(max_rel(a.modal_amplitude, e.modal_amplitude) < 1e-7);
}

TEST_CASE("a band across an acoustic cut-on is interpolated on either side of it", "[forced][interpolation]") {
    const flutter::BladeModel b = blade(0.9, 0.4, 0.3, bending_torsion_shape(), {150.0, 320.0}, 0.002);
    // sigma = 45 deg: the r = 0 waves cut on where LINSUB's E0 changes sign, lambda_c from its
    // quadratic; the band 200-600 Hz contains it (about 391 Hz)
    const double sigma = kPi / 4, b0 = sigma / 0.9, st = std::sin(0.4), M = 0.3;
    const double lam_c = -b0 * st + b0 * std::sqrt(st * st + (1 - M * M) / (M * M));
    const double f_c = lam_c * 100.0 / 0.1 / (2 * kPi);
    REQUIRE(f_c > 200.0);
    REQUIRE(f_c < 600.0);
    cascade::CascadeParams cp;
    cp.gap_chord = 0.9;
    cp.stagger = 0.4;
    cp.mach = M;
    cp.ibpa = sigma;
    cp.reduced_frequency = 0.999 * lam_c;
    CHECK_FALSE(cascade::linsub(cp).waves_propagate);
    cp.reduced_frequency = 1.001 * lam_c;
    CHECK(cascade::linsub(cp).waves_propagate);
    ForcedProblem p = problem(b, 8, sigma);
    p.excitation.pressure_downstream = {cd(-20.0, 5.0)};
    const std::vector<double> f = linspace(200.0, 600.0, 480);
    ForcedOptions exact;
    exact.aero_samples = 0;
    const ForcedResult e = response(p, f, exact);
    const ForcedResult a = response(p, f, ForcedOptions{});
    INFO("samples " << a.aero_samples << ", error " << a.aero_interpolation_error << ", solves " << a.cascade_solves
                    << " vs " << e.cascade_solves);
    CHECK(a.aero_samples > 0);
    CHECK(a.aero_interpolation_error <= 1e-9);
    CHECK(a.cascade_solves < e.cascade_solves / 2);
    CHECK(max_rel(a.modal_amplitude, e.modal_amplitude) < 1e-7);
    CHECK(max_rel(a.force, e.force) < 1e-7);
}

TEST_CASE("amplification factors of random mistuning lie within [1, Whitehead's bound]", "[forced][montecarlo]") {
    const int N = 8;
    const flutter::BladeModel b = blade(1.0, 0.5, 0.3, plunge_shape(), {150.0}, 0.001);
    ForcedProblem p;
    p.blade = b;
    p.n_blades = N;
    p.ibpa = engine_order_ibpa(3, N, 1);
    p.excitation.vorticity = {cd(1.0, 0.0)};
    MonteCarloOptions mc;
    mc.std_dev = {0.01, 0.03};
    mc.n_samples = 12;
    mc.seed = 7;
    const std::vector<double> f = linspace(138.0, 162.0, 600);
    const MonteCarloResult r = amplification_monte_carlo(p, f, mc);
    CHECK(r.whitehead_bound == Approx((1 + std::sqrt(8.0)) / 2));
    for (Eigen::Index i = 0; i < r.amplification.size(); ++i) {
        INFO("sample " << i << ": " << r.amplification(i));
        CHECK(r.amplification(i) >= 1.0);
        CHECK(r.amplification(i) <= r.whitehead_bound);
    }
    CHECK(r.residual < 1e-12);
    mc.threads = 3;
    const MonteCarloResult r3 = amplification_monte_carlo(p, f, mc);
    CHECK((r3.amplification - r.amplification).cwiseAbs().maxCoeff() == 0.0);
    CHECK((r3.mistuning - r.mistuning).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("invalid forced-response input is rejected naming the parameter", "[forced][errors]") {
    const flutter::BladeModel b = blade(0.9, 0.4, 0.3, bending_torsion_shape(), {150.0, 320.0}, 0.002);
    const std::vector<double> f = {140.0, 150.0};
    auto msg = [&](ForcedProblem p, ForcedOptions o = {}, std::vector<double> ff = {140.0, 150.0}) {
        try {
            response(p, ff, o);
        } catch (const InvalidArgument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    using Catch::Matchers::Contains;
    ForcedProblem p = problem(b, 6, 2 * kPi / 6);
    ForcedProblem none = p;
    none.excitation = {};
    CHECK_THAT(msg(none), Contains("excitation"));
    ForcedProblem wrong = p;
    wrong.excitation.vorticity = {1.0, 2.0};
    CHECK_THAT(msg(wrong), Contains("vorticity"));
    ForcedProblem off = p;
    off.ibpa = 0.3;
    CHECK_THAT(msg(off), Contains("ibpa"));
    ForcedProblem nb = p;
    nb.blades.resize(3, b.structure);
    CHECK_THAT(msg(nb), Contains("blades"));
    CHECK_THAT(msg(p, {}, {}), Contains("frequency_hz"));
    CHECK_THAT(msg(p, {}, {-1.0}), Contains("frequency_hz[0]"));
    ForcedOptions bad;
    bad.threads = 0;
    CHECK_THAT(msg(p, bad), Contains("threads"));
    ForcedProblem huge = p;  // finite, but the response overflows double precision
    huge.excitation.vorticity = {cd(1e307, 0.0)};
    huge.excitation.pressure_upstream.clear();
    CHECK_THAT(msg(huge), Contains("excitation") && Contains("scale them down"));
    ForcedOptions few;
    few.aero_samples = 2;  // too few nodes to interpolate: refused, not silently raised to 4
    CHECK_THAT(msg(p, few), Contains("aero_samples") && Contains("[4, 256]"));
    // negative structural damping: the tuned system flutters at the forcing IBPA
    ForcedProblem unstable = p;
    unstable.blade.structure.damping = -0.05 * unstable.blade.structure.stiffness.cwiseSqrt().cwiseProduct(
                                                   unstable.blade.structure.mass.cwiseSqrt());
    CHECK_THAT(msg(unstable), Contains("unstable") && Contains("ibpa"));
    ForcedOptions nocheck;
    nocheck.check_stability = false;
    CHECK(msg(unstable, nocheck) == "no error");
    CHECK_THROWS_AS(engine_order_ibpa(0, 6, 1), InvalidArgument);
    CHECK_THROWS_AS(engine_order_ibpa(1, 6, 2), InvalidArgument);
    CHECK_THROWS_AS(parse_solver("umfpack"), InvalidArgument);
}

TEST_CASE("engine-order IBPA and the direction of rotation", "[forced][engine_order]") {
    // 24 blades, EO 27 aliases to nodal diameter 3
    CHECK(engine_order_ibpa(27, 24, 1) == Approx(2 * kPi * 3 / 24));
    CHECK(engine_order_ibpa(27, 24, -1) == Approx(-2 * kPi * 3 / 24));
    CHECK(engine_order_ibpa(12, 24, 1) == Approx(kPi));
    CHECK(engine_order_ibpa(12, 24, -1) == Approx(kPi));  // wrapped to (-pi, pi]
    const flutter::BladeModel pos = blade(0.9, 0.4, 0.3, plunge_shape(), {150.0});
    const flutter::BladeModel neg = blade(0.9, -0.4, 0.3, plunge_shape(), {150.0});
    CHECK(rotation_direction(pos) == -1);
    CHECK(rotation_direction(neg) == 1);
}
