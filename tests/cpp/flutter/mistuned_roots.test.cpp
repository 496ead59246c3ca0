// Mistuned p-k: every tuned root exactly once, several fixed points of a branch, the Monte Carlo
// of mistuned p-k and the frozen-frequency route from a BladeModel.
#include <catch2/catch.hpp>

#include "turboflutter/cascade/linsub.hpp"
#include "turboflutter/flutter.hpp"
#include "turboflutter/rotor/influence.hpp"
#include "turboflutter/rotor/mistuning.hpp"
#include "../fixtures/compressor_rotor.hpp"
#include "../fixtures/small_blade.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <set>
#include <vector>

using namespace turboflutter::flutter;
using cd = std::complex<double>;
using small_blade_fixture::small_blade;
using small_blade_fixture::wave_aero;

namespace {

std::vector<double> waves(int n) {
    std::vector<double> s;
    for (int k = 0; k < n; ++k) s.push_back(2.0 * M_PI * k / n);
    return s;
}

// tuned rotor through mistuned_pk against pk at the N IBPAs: the labelled roots agree (wave, mode)
// by (wave, mode), every (wave, mode) occurs once, and as a set (greedy one-to-one nearest match)
void require_tuned_equal(const BladeModel& blade, int nb, const AeroProvider& aero, double tol) {
    PkOptions o;
    o.selection = RootSelection::Frequency;
    o.tol = 1e-3 * tol;  // both iterations well inside the comparison's tolerance
    const PkResult tw = pk(blade, waves(nb), o, aero);
    REQUIRE(tw.converged);
    const MistunedPkResult mr = mistuned_pk(tuned_rotor(blade, nb), o, aero);
    INFO(mr.message);
    REQUIRE(mr.converged);
    const int p = blade.n_modes();
    REQUIRE(mr.roots.size() == static_cast<size_t>(nb * p));
    std::set<std::pair<int, int>> labels;
    for (size_t i = 0; i < mr.roots.size(); ++i) {
        const PkRoot& r = mr.roots[i];
        labels.insert({mr.wave[i], r.start_mode});
        const PkRoot& t = tw.root(mr.wave[i], r.start_mode);
        INFO("wave " << mr.wave[i] << " mode " << r.start_mode);
        CHECK(std::abs(r.eigenvalue - t.eigenvalue) < tol * std::abs(t.eigenvalue));
        CHECK(r.multiplicity == t.multiplicity);
        // the tuned root is a pure travelling wave: all its energy in its own wave
        CHECK(mr.ibpa_content(static_cast<Eigen::Index>(i), mr.wave[i]) == Approx(1.0).epsilon(1e-9));
    }
    CHECK(labels.size() == static_cast<size_t>(nb * p));
    std::vector<char> used(mr.roots.size(), 0);
    for (const PkRoot& t : tw.roots) {
        size_t best = used.size();
        double d = INFINITY;
        for (size_t i = 0; i < mr.roots.size(); ++i)
            if (!used[i] && std::abs(mr.roots[i].eigenvalue - t.eigenvalue) < d)
                d = std::abs(mr.roots[i].eigenvalue - t.eigenvalue), best = i;
        REQUIRE(best < used.size());
        used[best] = 1;
        CHECK(d < tol * std::abs(t.eigenvalue));
    }
    CHECK(mr.non_unique == tw.non_unique);
}

// Frozen roots of a 1- or 2-mode blade at w, composed here from strip_force_matrix: the companion
// matrix of s^2 M + s (C - Im F / w) + (K - Re F) (independent of the library's state matrix).
std::vector<cd> frozen_roots_here(const BladeModel& b, double w, double sigma, const AeroProvider& aero) {
    const int p = b.n_modes();
    Eigen::MatrixXcd f = Eigen::MatrixXcd::Zero(p, p);
    for (size_t m = 0; m < b.strips.size(); ++m) {
        const Strip& s = b.strips[m];
        const double lam = w * s.chord / s.velocity;
        const Eigen::MatrixXcd u = s.mode_shape.cast<cd>();
        f += s.span * (u.transpose() * strip_force_matrix(s, aero(s, static_cast<int>(m), lam, sigma), lam) * u);
    }
    const Eigen::MatrixXcd mi = b.structure.mass.cast<cd>().inverse();
    const Eigen::MatrixXcd k = b.structure.stiffness.cast<cd>() - f.real().cast<cd>();
    const Eigen::MatrixXcd c = b.structure.damping_or_zero().cast<cd>() - f.imag().cast<cd>() / w;
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2 * p, 2 * p);
    a.topRightCorner(p, p).setIdentity();
    a.bottomLeftCorner(p, p) = -mi * k;
    a.bottomRightCorner(p, p) = -mi * c;
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(a, false);
    std::vector<cd> out;
    for (int j = 0; j < 2 * p; ++j)
        if (es.eigenvalues()(j).imag() > 0) out.push_back(es.eigenvalues()(j));
    std::sort(out.begin(), out.end(), [](cd x, cd y) { return x.imag() < y.imag(); });
    return out;
}

// every reported fixed point s is one: the frozen root of its mode at w = Im s is s, and the
// returned root is the least stable of them
void require_fixed_points(const BladeModel& b, const PkRoot& r, double sigma, int mode, const AeroProvider& aero) {
    REQUIRE(r.fixed_points.size() == static_cast<size_t>(r.multiplicity));
    double zmin = INFINITY;
    for (size_t j = 0; j < r.fixed_points.size(); ++j) {
        const cd s = r.fixed_points[j];
        const auto roots = frozen_roots_here(b, s.imag(), sigma, aero);
        REQUIRE(roots.size() > static_cast<size_t>(mode));
        CHECK(std::abs(roots[static_cast<size_t>(mode)] - s) < 1e-6 * std::abs(s));
        if (j > 0) CHECK(s.imag() - r.fixed_points[j - 1].imag() > 1e-5 * s.imag());
        zmin = std::min(zmin, -s.real() / std::abs(s));
    }
    CHECK(r.damping_ratio == Approx(zmin).epsilon(1e-6));
}

// One pitch mode on two strips; strip 0 has, at IBPA sigma_star only, a dispersive bump of its
// stiffness coefficient centred on its acoustic resonance, strong enough for three fixed points
struct BumpCase {
    BladeModel blade;
    AeroProvider aero;
    double sigma_star = 0, w_res = 0;
};

BumpCase bump_case(int nb, int n_star) {
    BumpCase c;
    c.sigma_star = 2.0 * M_PI * n_star / nb;
    for (int j = 0; j < 2; ++j) {
        Strip s;
        s.chord = 0.1; s.span = 0.05; s.gap_chord = 1.0 - 0.3 * j; s.stagger = 0.5; s.mach = 0.5 - 0.3 * j;
        s.velocity = 100.0 + 20 * j; s.density = 1.2; s.pitch_axis = 0.4;
        s.mode_shape = Eigen::Matrix<double, 2, 1>(0.0, 1.0 - 0.3 * j);
        c.blade.strips.push_back(s);
    }
    const Strip& s0 = c.blade.strips[0];
    // the strip's resonance: the reduced frequency at which an r = 0 resonance IBPA is sigma_star
    // (cascade::resonance_ibpa, bisection)
    double lam_r = NAN;
    for (int side = 0; side < 2 && !std::isfinite(lam_r); ++side) {
        auto f = [&](double lam) {
            const auto r = turboflutter::cascade::resonance_ibpa(s0.gap_chord, s0.stagger, s0.mach, lam);
            return (side == 0 ? r.first : r.second) - c.sigma_star;
        };
        double a = 0.05, b = 8.0;
        if ((f(a) > 0) == (f(b) > 0)) continue;
        for (int it = 0; it < 200; ++it) {
            const double m = 0.5 * (a + b);
            ((f(m) > 0) == (f(a) > 0) ? a : b) = m;
        }
        lam_r = 0.5 * (a + b);
    }
    REQUIRE(std::isfinite(lam_r));
    c.w_res = lam_r * s0.velocity / s0.chord;
    const double mass = 1e-4, area = s0.span * s0.density * s0.velocity * s0.velocity * s0.chord * s0.chord;
    c.blade.structure = modal_structure(Eigen::VectorXd::Constant(1, mass), Eigen::VectorXd::Constant(1, c.w_res / (2 * M_PI)));
    const double gam = 0.002 * lam_r;                            // half-width of the bump in lambda
    const double beta = -10.0 * 0.002 * c.w_res * c.w_res * mass / area;  // bump 5 widths deep (see docs)
    const double sig = c.sigma_star;
    c.aero = [lam_r, gam, beta, sig](const Strip&, int m, double lambda, double sigma) {
        Eigen::Matrix2cd cb = Eigen::Matrix2cd::Zero();
        cb(1, 1) = cd(0.01 * std::sin(sigma), -0.5 * (1.0 + 0.3 * std::cos(sigma)));  // no two IBPAs alike
        if (m == 0 && std::abs(std::remainder(sigma - sig, 2 * M_PI)) < 1e-9) {
            const double x = (lambda - lam_r) / gam;
            cb(1, 1) += beta * x / (1 + x * x) * cd(1.0, 0.2);
        }
        return cb;
    };
    return c;
}

}  // namespace

TEST_CASE("Table 6.1 rotor: the tuned rotor through mistuned_pk gives pk's roots one-to-one; IBPA 75 deg "
          "bending has three fixed points", "[flutter][mistuned][table61]") {
    const BladeModel blade = table61::model();
    const AeroProvider aero = linsub_aero();
    // 3e-8: the tables of the waves crossing a resonance are checked to 3e-7 of a block (about the
    // LINSUB series tolerance 1e-7 of the solves there); pk solves those waves exactly
    require_tuned_equal(blade, table61::kBlades, aero, 3e-8);
    // the branch at IBPA 75 deg (n = 5) crosses a strip's acoustic resonance (sign change of
    // resonance IBPA - sigma over its bracket on some strip), and has three fixed points
    PkOptions o;
    o.selection = RootSelection::Frequency;
    const double sigma = 2 * M_PI * 5 / table61::kBlades;
    const PkResult r = pk(blade, {sigma}, o, aero);
    const PkRoot& b = r.root(0, 0);
    const double w = b.eigenvalue.imag();
    bool crossing = false;
    for (const Strip& s : blade.strips) {
        auto d = [&](double wq) {
            const auto ri = turboflutter::cascade::resonance_ibpa(s.gap_chord, s.stagger, s.mach, wq * s.chord / s.velocity);
            return std::make_pair(ri.first - sigma, ri.second - sigma);
        };
        const auto lo = d(0.97 * w), hi = d(1.03 * w);
        crossing = crossing || (lo.first > 0) != (hi.first > 0) || (lo.second > 0) != (hi.second > 0);
    }
    CHECK(crossing);
    CHECK(r.non_unique);
    CHECK(b.scanned);
    REQUIRE(b.multiplicity == 3);
    require_fixed_points(blade, b, sigma, 0, aero);
}

TEST_CASE("a resonance crossing one strip: three fixed points found and verified; tuned mistuned_pk equals pk",
          "[flutter][mistuned][fixed_points]") {
    const int nb = 6;
    const BumpCase c = bump_case(nb, 2);
    const PkResult r = pk(c.blade, {c.sigma_star, 0.0}, PkOptions{}, c.aero);
    REQUIRE(r.converged);
    const PkRoot& b = r.root(0, 0);
    CHECK(b.scanned);
    REQUIRE(b.multiplicity == 3);
    require_fixed_points(c.blade, b, c.sigma_star, 0, c.aero);
    // independently: the sign changes of Im s(w) - w on a fine grid over the bracket
    int changes = 0;
    double prev = NAN;
    for (int i = 0; i <= 4000; ++i) {
        const double w = c.w_res * (0.97 + 0.06 * i / 4000.0);
        const double g = frozen_roots_here(c.blade, w, c.sigma_star, c.aero)[0].imag() - w;
        if (std::isfinite(prev) && (g > 0) != (prev > 0)) ++changes;
        prev = g;
    }
    CHECK(changes == 3);
    // IBPA 0 has no bump: one fixed point, and the default scan leaves it alone (no resonance
    // of strip 0 near it) or finds one
    CHECK(r.root(1, 0).multiplicity == 1);
    // scan off: the iteration's own fixed point, not flagged
    PkOptions off;
    off.scan = FixedPointScan::Off;
    const PkRoot& u = pk(c.blade, {c.sigma_star}, off, c.aero).root(0, 0);
    CHECK_FALSE(u.scanned);
    CHECK(u.multiplicity == 1);
    require_tuned_equal(c.blade, nb, c.aero, 1e-8);
}

TEST_CASE("scan options are validated", "[flutter][mistuned][validation]") {
    PkOptions o;
    o.scan_width = 0.6;
    REQUIRE_THROWS_WITH(o.validate(), Catch::Contains("scan_width"));
}

TEST_CASE("frequency mistuning: blade-alone frequencies scale by 1 + delta; measured frequencies are reproduced",
          "[flutter][mistuned]") {
    const BladeModel blade = small_blade();
    CHECK(frequency_to_stiffness_mistuning(0.1) == Approx(0.21).epsilon(1e-14));
    REQUIRE_THROWS_WITH(frequency_to_stiffness_mistuning(-1.0), Catch::Contains("delta"));
    const std::vector<double> delta{0.0, 0.02, -0.015, 0.01};
    const MistunedPkResult off = mistuned_pk(frequency_mistuned_rotor(blade, delta), PkOptions{}, no_aero());
    REQUIRE(off.converged);
    // blade j alone: sqrt(eig(M^-1 K)) (1 + delta_j)
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> g(blade.structure.stiffness, blade.structure.mass);
    std::vector<double> expected;
    for (double d : delta)
        for (int k = 0; k < 2; ++k) expected.push_back(std::sqrt(g.eigenvalues()(k)) * (1 + d));
    std::sort(expected.begin(), expected.end());
    for (size_t i = 0; i < expected.size(); ++i)
        CHECK(off.roots[i].eigenvalue.imag() == Approx(expected[i]).epsilon(1e-10));
    // measured (ping-test) frequencies of mode 0 in Hz
    const double f0 = std::sqrt(g.eigenvalues()(0)) / (2 * M_PI);
    const std::vector<double> f{f0 * 1.01, f0 * 0.98, f0};
    const MistunedPkResult m = mistuned_pk(measured_frequency_rotor(blade, f, 0), PkOptions{}, no_aero());
    std::vector<double> got;
    for (int i = 0; i < 3; ++i) got.push_back(m.roots[static_cast<size_t>(i)].frequency_hz);
    std::vector<double> want = f;
    std::sort(want.begin(), want.end());
    for (int i = 0; i < 3; ++i) CHECK(got[static_cast<size_t>(i)] == Approx(want[static_cast<size_t>(i)]).epsilon(1e-10));
    REQUIRE_THROWS_WITH(measured_frequency_rotor(blade, {f0, -1.0}, 0), Catch::Contains("blade_frequency_hz[1]"));
    REQUIRE_THROWS_WITH(measured_frequency_rotor(blade, {f0}, 2), Catch::Contains("frequency_mode"));
}

TEST_CASE("rotor_aero_matrix: each travelling wave is an eigenvector with A_n; frozen Monte Carlo equals the "
          "hand assembly", "[flutter][mistuned][frozen]") {
    const BladeModel blade = small_blade();
    const int nb = 5, p = 2;
    const double w = 2000.0;
    const AeroProvider aero = wave_aero();
    const Eigen::MatrixXcd l = rotor_aero_matrix(blade, nb, w, aero);
    REQUIRE(l.rows() == nb * p);
    Eigen::MatrixXcd stacked(nb * p, p);
    for (int n = 0; n < nb; ++n) {
        const double sig = 2 * M_PI * n / nb;
        Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(p, p);
        for (size_t m = 0; m < blade.strips.size(); ++m) {
            const Strip& s = blade.strips[m];
            const double lam = w * s.chord / s.velocity;
            const Eigen::MatrixXcd u = s.mode_shape.cast<cd>();
            a += s.span * (u.transpose() * strip_force_matrix(s, aero(s, static_cast<int>(m), lam, sig), lam) * u);
        }
        stacked.middleRows(n * p, p) = a;
        // motion q exp(i j sigma) on blade j: load A_n q exp(i j sigma) on blade j
        for (int c = 0; c < p; ++c) {
            Eigen::VectorXcd x(nb * p), y(nb * p);
            for (int j = 0; j < nb; ++j) {
                x.segment(j * p, p) = Eigen::VectorXcd::Unit(p, c) * std::exp(cd(0, j * sig));
                y.segment(j * p, p) = a.col(c) * std::exp(cd(0, j * sig));
            }
            CHECK((l * x - y).norm() < 1e-12 * y.norm());
        }
    }
    // frozen Monte Carlo with the helper's matrix and with the hand assembly
    turboflutter::rotor::MonteCarloParams mc;
    mc.mass_blade = blade.structure.mass;
    mc.stiffness_blade = blade.structure.stiffness;
    mc.n_blades = nb;
    mc.std_dev = 0.02;
    mc.n_samples = 20;
    mc.seed = 7;
    mc.aero_stiffness = l;
    const auto a = turboflutter::rotor::monte_carlo(mc);
    mc.aero_stiffness = turboflutter::rotor::influence_coefficients(stacked);
    const auto b = turboflutter::rotor::monte_carlo(mc);
    for (int i = 0; i < mc.n_samples; ++i)
        CHECK(std::abs(a.least_stable(i) - b.least_stable(i)) < 1e-9 * std::abs(b.least_stable(i)));
    REQUIRE_THROWS_WITH(rotor_aero_matrix(blade, nb, -1.0, aero), Catch::Contains("omega"));
}

TEST_CASE("mistuned_monte_carlo: zero spread gives the tuned least stable root; seeded; any thread count",
          "[flutter][mistuned][montecarlo]") {
    const BladeModel blade = small_blade();
    const int nb = 5;
    const AeroProvider aero = wave_aero();
    MistunedMonteCarloParams prm;
    prm.blade = blade;
    prm.n_blades = nb;
    prm.samples = 3;
    prm.seed = 11;
    const MistunedMonteCarloResult z = mistuned_monte_carlo(prm, aero);
    // tuned: pk at the N IBPAs, least damping ratio over all roots
    const PkResult t = pk(blade, waves(nb), PkOptions{}, aero);
    double zmin = INFINITY;
    int kmin = -1;
    for (int n = 0; n < nb; ++n)
        for (int k = 0; k < 2; ++k)
            if (t.root(n, k).damping_ratio < zmin) zmin = t.root(n, k).damping_ratio, kmin = k;
    CHECK(z.tuned_least_damping_ratio == Approx(zmin).epsilon(1e-9));
    for (int s = 0; s < prm.samples; ++s) {
        CHECK(z.converged[static_cast<size_t>(s)]);
        CHECK(z.least_damping_ratio(s) == Approx(zmin).epsilon(1e-8));
        CHECK(z.mode(s) == kmin);
        CHECK(z.stiffness_mistuning.row(s).cwiseAbs().maxCoeff() == 0.0);
    }
    prm.samples = 6;
    prm.frequency_std = 0.02;
    prm.stiffness_std = 0.01;
    prm.threads = 1;
    const MistunedMonteCarloResult a = mistuned_monte_carlo(prm, aero);
    prm.threads = 3;
    const MistunedMonteCarloResult b = mistuned_monte_carlo(prm, aero);
    for (int s = 0; s < prm.samples; ++s) {
        INFO(a.messages[static_cast<size_t>(s)]);
        CHECK(a.converged[static_cast<size_t>(s)]);
        CHECK(a.least_damping_ratio(s) == b.least_damping_ratio(s));
        CHECK(a.mode(s) == b.mode(s));
        CHECK((a.stiffness_mistuning.row(s) - b.stiffness_mistuning.row(s)).norm() == 0.0);
        CHECK(a.ibpa_content.row(s).sum() == Approx(1.0).epsilon(1e-9));
    }
    // the draws: sample s's blade factors are (1 + delta)^2 (1 + epsilon) from the documented seeds
    const Eigen::VectorXd d = turboflutter::rotor::random_mistuning(nb, 0.02, turboflutter::rotor::sample_seed(11, 2));
    const Eigen::VectorXd e = turboflutter::rotor::random_mistuning(nb, 0.01, turboflutter::rotor::sample_seed(11, 3));
    for (int j = 0; j < nb; ++j)
        CHECK(a.stiffness_mistuning(1, j) == Approx((1 + d(j)) * (1 + d(j)) * (1 + e(j)) - 1).epsilon(1e-14));
    // each sample equals mistuned_pk of its rotor
    std::vector<double> eps(nb);
    for (int j = 0; j < nb; ++j) eps[static_cast<size_t>(j)] = a.stiffness_mistuning(1, j);
    const MistunedPkResult one = mistuned_pk(stiffness_mistuned_rotor(blade, eps), PkOptions{}, aero);
    REQUIRE(one.least_stable >= 0);
    CHECK(one.roots[static_cast<size_t>(one.least_stable)].damping_ratio == Approx(a.least_damping_ratio(1)).epsilon(1e-7));
    // explicit patterns: the same rows give the same samples
    MistunedMonteCarloParams given = prm;
    given.stiffness_mistuning = a.stiffness_mistuning.topRows(2);
    const MistunedMonteCarloResult g = mistuned_monte_carlo(given, aero);
    REQUIRE(g.least_damping_ratio.size() == 2);
    CHECK(g.least_damping_ratio(1) == Approx(a.least_damping_ratio(1)).epsilon(1e-9));
    given.stiffness_mistuning(1, 2) = -1.5;
    REQUIRE_THROWS_WITH(mistuned_monte_carlo(given, aero), Catch::Contains("stiffness_mistuning[1, 2]"));
    prm.frequency_std = 0.5;
    REQUIRE_THROWS_WITH(mistuned_monte_carlo(prm, aero), Catch::Contains("frequency_std"));
}

TEST_CASE("Table 6.1 rotor, 1 % frequency mistuning: every mistuned root is a p-k fixed point of the exact "
          "LINSUB aerodynamics", "[flutter][mistuned][table61]") {
    // the roots come from the tabulated travelling-wave forces (piecewise between the strips'
    // acoustic resonances); here each is checked against A_n(w) solved exactly at its frequency
    const BladeModel blade = table61::model();
    const int nb = table61::kBlades, p = blade.n_modes(), n = nb * p;
    const Eigen::VectorXd d = turboflutter::rotor::random_mistuning(nb, 0.01, 2026);
    const MistunedRotor rotor = frequency_mistuned_rotor(blade, std::vector<double>(d.data(), d.data() + nb));
    PkOptions o;
    o.threads = 2;
    const MistunedPkResult mr = mistuned_pk(rotor, o);
    INFO(mr.message);
    REQUIRE(mr.converged);
    REQUIRE(mr.roots.size() == static_cast<size_t>(n));
    const Strip& s0 = blade.strips[0];
    const AeroProvider aero = linsub_aero();
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), k = m, c = m;
    for (int j = 0; j < nb; ++j) {
        m.block(j * p, j * p, p, p) = rotor.blades[static_cast<size_t>(j)].mass;
        k.block(j * p, j * p, p, p) = rotor.blades[static_cast<size_t>(j)].stiffness;
        c.block(j * p, j * p, p, p) = rotor.blades[static_cast<size_t>(j)].damping_or_zero();
    }
    for (size_t i = 0; i < mr.roots.size(); i += 3) {  // every third root: 16 exact rotor assemblies
        const PkRoot& r = mr.roots[i];
        const double w = r.reduced_frequency(0) * s0.velocity / s0.chord;
        INFO("root " << i << " w " << w);
        CHECK(std::abs(r.eigenvalue.imag() - w) <= o.tol * w);
        Eigen::MatrixXcd l(n, p);
        for (int q = 0; q < nb; ++q) l.middleRows(q * p, p) = generalized_aero_force(blade, w, 2 * M_PI * q / nb, aero);
        const Eigen::MatrixXcd kw = k.cast<cd>() - turboflutter::rotor::influence_coefficients(l.real().cast<cd>());
        const Eigen::MatrixXcd cw =
            c.cast<cd>() - turboflutter::rotor::influence_coefficients(l.imag().cast<cd>()) / w;
        const cd s = r.eigenvalue;
        const Eigen::VectorXcd res = (s * s * m.cast<cd>() + s * cw + kw) * r.eigenvector;
        // relative to the structural terms' size (the residual of exact forces is ~1e-10 of it; a
        // table error of 1e-4 of a block would exceed the bound)
        CHECK(res.norm() <= 1e-9 * (k.norm() * r.eigenvector.norm()));
    }
}
