#include <catch2/catch.hpp>

#include "../closed_forms.hpp"
#include "../typical_section.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/flutter.hpp"
#include "turboflutter/rotor/eigenvalues.hpp"
#include "../fixtures/compressor_rotor.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

using namespace turboflutter::flutter;
using turboflutter::InvalidArgument;
using cd = std::complex<double>;
using turboflutter_test::Section;
using turboflutter_test::classical_flutter;
using turboflutter_test::section_model;

namespace {
BladeModel two_strip_model() {
    BladeModel m;
    m.structure = modal_structure(Eigen::Vector2d(0.05, 0.002), Eigen::Vector2d(300.0, 900.0));
    m.structure.mass(0, 1) = m.structure.mass(1, 0) = 0.001;
    m.structure.stiffness(0, 1) = m.structure.stiffness(1, 0) = 3000.0;
    for (int j = 0; j < 3; ++j) {
        Strip s;
        s.chord = 0.05 + 0.01 * j;
        s.span = 0.02;
        s.gap_chord = 0.9 + 0.1 * j;
        s.stagger = 0.5 + 0.1 * j;
        s.mach = 0.3 + 0.1 * j;
        s.velocity = 120.0 + 20 * j;
        s.density = 1.1;
        s.pitch_axis = 0.4;
        s.mode_shape = Eigen::Matrix2d{{0.2 + 0.4 * j, 0.05 * j}, {0.01 * j, 0.3 + 0.3 * j}};
        m.strips.push_back(s);
    }
    return m;
}

// a smooth, IBPA-dependent synthetic provider (cheap, independent of the cascade solver)
AeroProvider synthetic_aero() {
    return [](const Strip& s, int, double lambda, double sigma) {
        Eigen::Matrix2cd c = theodorsen_coefficients(lambda, s.pitch_axis);
        const cd f = 1.0 + 0.3 * std::exp(cd(0, sigma)) / (1.0 + s.gap_chord);
        return Eigen::Matrix2cd(c * f);
    };
}

}  // namespace

TEST_CASE("aerodynamics off: p-k roots are the structural roots", "[flutter][pk]") {
    // diagonal system with known roots, rotated by an orthogonal matrix into a full M, K, C
    const Eigen::Vector3d m{1.5, 0.7, 2.0}, w{100.0, 230.0, 410.0}, z{0.01, 0.03, 0.002};
    Eigen::Matrix3d Mq = m.asDiagonal(), Kq, Cq;
    Kq = (m.array() * w.array().square()).matrix().asDiagonal();
    Cq = (2.0 * z.array() * m.array() * w.array()).matrix().asDiagonal();
    const Eigen::Matrix3d T = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    BladeModel model;
    model.structure.mass = T.transpose() * Mq * T;
    model.structure.stiffness = T.transpose() * Kq * T;
    model.structure.damping = T.transpose() * Cq * T;
    model.structure.mass = 0.5 * (model.structure.mass + model.structure.mass.transpose()).eval();
    model.structure.stiffness = 0.5 * (model.structure.stiffness + model.structure.stiffness.transpose()).eval();
    Strip s;
    s.chord = 0.1; s.span = 0.1; s.gap_chord = 1.0; s.stagger = 0.3; s.mach = 0.5; s.velocity = 150; s.density = 1.2;
    s.mode_shape = Eigen::MatrixXd::Ones(2, 3);
    model.strips = {s};
    const PkResult r = pk(model, {0.0, 1.0, -2.0}, PkOptions{}, no_aero());
    REQUIRE(r.converged);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
            const cd exact(-z(k) * w(k), w(k) * std::sqrt(1.0 - z(k) * z(k)));
            CHECK(std::abs(r.root(i, k).eigenvalue - exact) < 1e-9 * w(k));
            CHECK(r.root(i, k).damping_ratio == Approx(z(k)).epsilon(1e-8));
            CHECK(r.root(i, k).iterations == 1);
            // eigenvector = column k of T^T (the k-th modal direction), up to phase
            const Eigen::VectorXcd e = T.transpose().col(k).cast<cd>();
            CHECK(mac(r.root(i, k).eigenvector, e) == Approx(1.0).epsilon(1e-9));
        }
}

TEST_CASE("isolated typical section reproduces the classical Theodorsen flutter point", "[flutter][pk][theodorsen]") {
    const Section s;
    double U_f = 0, w_f = 0;
    classical_flutter(s, U_f, w_f);
    // sanity: the classical value for these data is about U/(b w_a) = 2.1-2.2 at w/w_a ~ 0.6
    CHECK(U_f / (s.b * s.w_a) > 1.8);
    CHECK(U_f / (s.b * s.w_a) < 2.6);

    // p-k below and above the flutter speed: one branch changes the sign of its damping
    const PkResult below = pk(section_model(s, 0.97 * U_f), {M_PI}, PkOptions{}, theodorsen_aero());
    const PkResult above = pk(section_model(s, 1.03 * U_f), {M_PI}, PkOptions{}, theodorsen_aero());
    REQUIRE(below.converged);
    REQUIRE(above.converged);
    int n_unstable_below = 0, n_unstable_above = 0;
    for (int k = 0; k < 2; ++k) {
        n_unstable_below += below.root(0, k).eigenvalue.real() > 0;
        n_unstable_above += above.root(0, k).eigenvalue.real() > 0;
    }
    CHECK(n_unstable_below == 0);
    CHECK(n_unstable_above == 1);

    // flutter boundary over the velocity scale: the critical speed and frequency match
    const BladeModel base = section_model(s, U_f);
    BoundaryOptions bo;
    bo.xtol = 1e-10;
    const BoundaryResult br =
        flutter_boundary(sweep_builder(base, SweepParameter::VelocityScale), {0.6, 0.85, 1.02}, {M_PI}, bo,
                         theodorsen_aero());
    INFO(br.message);
    REQUIRE(br.converged);
    REQUIRE(!br.crossings.empty());
    const Crossing& c = br.crossings.front();
    CHECK(c.direction == 1);
    CHECK(c.parameter == Approx(1.0).epsilon(1e-6));
    CHECK(c.eigenvalue.imag() == Approx(w_f).epsilon(1e-6));
    CHECK(br.critical_parameter() == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("one strip, one mode: the p-k root is the frozen-frequency root at the converged lambda", "[flutter][pk]") {
    BladeModel m;
    m.structure = modal_structure(Eigen::VectorXd::Constant(1, 0.01), Eigen::VectorXd::Constant(1, 200.0));
    Strip s;
    s.chord = 0.08; s.span = 0.3; s.gap_chord = 0.8; s.stagger = 0.6; s.mach = 0.4; s.velocity = 140; s.density = 1.2;
    s.pitch_axis = 0.3;
    s.mode_shape = Eigen::Vector2d(0.3, 0.8);
    m.strips = {s};
    const AeroProvider aero = synthetic_aero();
    for (double sigma : {-2.0, 0.0, 1.3}) {
        const PkResult r = pk(m, {sigma}, PkOptions{}, aero);
        REQUIRE(r.converged);
        const PkRoot& root = r.root(0, 0);
        const double lam = root.reduced_frequency(0);
        const double w = lam * s.velocity / s.chord;
        // independent frozen-frequency root: m s^2 - (Im A / w) s - Re A + k = 0 with
        // A = span U^T Q U, Q from f = rho V c (C00 h_dot + C01 V alpha), m = rho V c^2 (...)
        const Eigen::Matrix2cd C = aero(s, 0, lam, sigma);
        const cd i(0, 1);
        const double h = 0.3, al = 0.8;
        const cd hdot = i * w * h;
        const cd lift = s.density * s.velocity * s.chord * (C(0, 0) * hdot + C(0, 1) * s.velocity * al);
        const cd mom = s.density * s.velocity * s.chord * s.chord * (C(1, 0) * hdot + C(1, 1) * s.velocity * al);
        const cd A = s.span * (h * lift + al * mom);
        const double mm = m.structure.mass(0, 0), kk = m.structure.stiffness(0, 0);
        const double cc = -A.imag() / w, ke = kk - A.real();
        const cd root_exact = (-cc + std::sqrt(cd(cc * cc - 4 * mm * ke))) / (2 * mm);
        CHECK(std::abs(root.eigenvalue - root_exact) < 1e-10 * std::abs(root_exact));
        CHECK(std::abs(root.eigenvalue.imag() - w) <= 1e-8 * w);
        CHECK(root.damping_ratio == Approx(-root_exact.real() / std::abs(root_exact)).epsilon(1e-9));
        // the rotor formulations' frozen-frequency root (complex stiffness A at the converged lambda,
        // one blade) is the same root up to O(zeta^2): p-k splits A into stiffness and damping at w
        const auto fr = turboflutter::rotor::frozen_eigenvalues(m.structure.mass, m.structure.stiffness,
                                                                Eigen::MatrixXcd::Constant(1, 1, A));
        REQUIRE(fr.s.size() == 1);
        const double z = root.damping_ratio;
        CHECK(std::abs(fr.s(0) - root.eigenvalue) <= (2.0 * z * z + 1e-10) * std::abs(root.eigenvalue));
        CHECK(std::abs(fr.s(0).imag() - root.eigenvalue.imag()) <= 2.0 * z * z * root.eigenvalue.imag() + 1e-9);
    }
}

TEST_CASE("p-k results do not depend on the order of IBPAs or strips, nor on the thread count", "[flutter][pk]") {
    const BladeModel m = two_strip_model();
    const AeroProvider aero = synthetic_aero();
    const std::vector<double> sig{-3.0, -1.0, 0.0, 0.5, 2.0, 3.1};
    const PkResult r1 = pk(m, sig, PkOptions{}, aero);
    REQUIRE(r1.converged);
    std::vector<double> sig2(sig.rbegin(), sig.rend());
    BladeModel m2 = m;
    std::reverse(m2.strips.begin(), m2.strips.end());
    PkOptions o2;
    o2.threads = 2;
    const PkResult r2 = pk(m2, sig2, o2, aero);
    REQUIRE(r2.converged);
    const int n = static_cast<int>(sig.size());
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < 2; ++k) {
            const PkRoot& a = r1.root(i, k);
            const PkRoot& b = r2.root(n - 1 - i, k);
            CHECK(std::abs(a.eigenvalue - b.eigenvalue) < 1e-9 * std::abs(a.eigenvalue));
            CHECK(a.reduced_frequency(0) == Approx(b.reduced_frequency(2)).epsilon(1e-8));
        }
}

TEST_CASE("p-k starts from the neighbouring IBPAs: exactly order- and thread-independent, the same roots, fewer "
          "eigen-solves",
          "[flutter][pk]") {
    const BladeModel m = two_strip_model();
    const AeroProvider aero = synthetic_aero();
    std::vector<double> sig;
    for (int j = 0; j < 12; ++j) sig.push_back(-M_PI + 2.0 * M_PI * j / 12.0);
    sig.push_back(0.5 + 2.0 * M_PI);  // the same wrapped IBPA as 0.5 below, a different value
    sig.push_back(0.5);
    PkOptions o;
    o.track = false;  // column k = branch k
    const PkResult r1 = pk(m, sig, o, aero);
    REQUIRE(r1.converged);
    // shuffled, with repeated IBPAs, on 3 threads: bit-identical roots
    std::vector<size_t> order{5, 13, 0, 12, 5, 7, 1, 11, 3, 13, 9, 2, 4, 10, 8, 6, 0};
    std::vector<double> sig2;
    for (size_t j : order) sig2.push_back(sig[j]);
    PkOptions o2 = o;
    o2.threads = 3;
    const PkResult r2 = pk(m, sig2, o2, aero);
    REQUIRE(r2.converged);
    Eigen::VectorXcd s0;
    Eigen::MatrixXcd v0;
    structural_roots(m.structure, s0, v0);
    int n_seeded = 0, n_structural = 0;
    for (size_t i = 0; i < order.size(); ++i)
        for (int k = 0; k < 2; ++k) {
            const PkRoot& a = r1.root(static_cast<int>(order[i]), k);
            const PkRoot& b = r2.root(static_cast<int>(i), k);
            CHECK(a.eigenvalue == b.eigenvalue);
            CHECK(a.iterations == b.iterations);
            CHECK(a.reduced_frequency == b.reduced_frequency);
            CHECK(a.eigenvector == b.eigenvector);
        }
    for (size_t i = 0; i < sig.size(); ++i)
        for (int k = 0; k < 2; ++k) {
            const PkRoot& a = r1.root(static_cast<int>(i), k);
            // the same root as from the structural start, to the tolerance
            const PkRoot c = pk_root(m, sig[i], k, s0, v0, o, aero);
            REQUIRE(c.converged);
            CHECK(std::abs(a.eigenvalue - c.eigenvalue) < 1e-7 * std::abs(c.eigenvalue));
            n_seeded += a.iterations;
            n_structural += c.iterations;
            // the residual is that of a solve at the returned frequency
            const double w = a.reduced_frequency(0) * m.strips[0].velocity / m.strips[0].chord;
            Eigen::VectorXcd ev;
            Eigen::MatrixXcd vec;
            frozen_roots(m.structure, generalized_aero_force(m, w, sig[i], aero), w, ev, vec);
            double best = 1e300;
            for (Eigen::Index j = 0; j < ev.size(); ++j) best = std::min(best, std::abs(ev(j) - a.eigenvalue));
            CHECK(best <= 1e-12 * std::abs(a.eigenvalue));
            CHECK(std::abs(a.eigenvalue.imag() - w) <= o.tol * w);
            CHECK(a.residual <= o.tol);
        }
    INFO("eigen-solves: " << n_seeded << " from the neighbours, " << n_structural << " from the structural roots");
    CHECK(n_seeded < n_structural);
    // 0.5 and 0.5 + 2 pi: the same root (the synthetic aerodynamics are 2 pi-periodic)
    for (int k = 0; k < 2; ++k)
        CHECK(std::abs(r1.root(12, k).eigenvalue - r1.root(13, k).eigenvalue) < 1e-7 * std::abs(r1.root(13, k).eigenvalue));
}

TEST_CASE("p-k from given start frequencies: at the converged roots every root converges at once, NaN keeps the "
          "rule, a failing start falls back, bad shapes and values are rejected",
          "[flutter][pk]") {
    const BladeModel m = two_strip_model();
    const AeroProvider aero = synthetic_aero();
    const std::vector<double> sig{-2.5, -1.0, 0.2, 1.5, 3.0, 0.2};
    PkOptions o;
    o.track = false;  // column k = branch k
    const PkResult ref = pk(m, sig, o, aero);
    REQUIRE(ref.converged);
    const Eigen::Index n = static_cast<Eigen::Index>(sig.size());
    const auto omega_of = [&](const PkRoot& r) { return r.reduced_frequency(0) * m.strips[0].velocity / m.strips[0].chord; };
    Eigen::MatrixXd at(n, 2), none = Eigen::MatrixXd::Constant(n, 2, NAN);
    for (Eigen::Index i = 0; i < n; ++i)
        for (int k = 0; k < 2; ++k) at(i, k) = omega_of(ref.root(static_cast<int>(i), k));
    const PkResult r_at = pk(m, sig, o, aero, at);
    REQUIRE(r_at.converged);
    const PkResult r_none = pk(m, sig, o, aero, none);
    for (int i = 0; i < static_cast<int>(n); ++i)
        for (int k = 0; k < 2; ++k) {
            CHECK(r_at.root(i, k).iterations == 1);  // the start is a converged frequency
            CHECK(r_at.root(i, k).eigenvalue == ref.root(i, k).eigenvalue);
            CHECK(r_none.root(i, k).eigenvalue == ref.root(i, k).eigenvalue);  // NaN: the default rule, exactly
            CHECK(r_none.root(i, k).iterations == ref.root(i, k).iterations);
        }
    // a start far off (a tenth of the root) still converges to the same root; one where the
    // aerodynamics fail falls back to the structural root
    Eigen::MatrixXd off = none;
    off(3, 1) = 0.1 * at(3, 1);
    off(1, 0) = 1234.5;
    const AeroProvider failing = [&](const Strip& s, int j, double lambda, double sigma) -> Eigen::Matrix2cd {
        const double w = lambda * m.strips[0].velocity / m.strips[0].chord;
        if (std::abs(w - 1234.5) <= 1e-9 * 1234.5) throw std::runtime_error("failure at the start");
        return aero(s, j, lambda, sigma);
    };
    const PkResult r_off = pk(m, sig, o, failing, off);
    INFO(r_off.message);
    REQUIRE(r_off.converged);
    CHECK(std::abs(r_off.root(3, 1).eigenvalue - ref.root(3, 1).eigenvalue) < 1e-7 * std::abs(ref.root(3, 1).eigenvalue));
    CHECK(std::abs(r_off.root(1, 0).eigenvalue - ref.root(1, 0).eigenvalue) < 1e-7 * std::abs(ref.root(1, 0).eigenvalue));
    CHECK(r_off.root(1, 0).iterations > 1);
    // invalid starts
    CHECK_THROWS_WITH(pk(m, sig, o, aero, Eigen::MatrixXd::Constant(n, 3, NAN)), Catch::Contains("start_frequency must have shape"));
    Eigen::MatrixXd neg = none;
    neg(2, 1) = -5.0;
    CHECK_THROWS_WITH(pk(m, sig, o, aero, neg), Catch::Contains("start_frequency[2, 1]"));
    neg(2, 1) = INFINITY;
    CHECK_THROWS_AS(pk(m, sig, o, aero, neg), InvalidArgument);
}

TEST_CASE("flutter boundary with continuation along the sweep: the independent p-k roots at every point, the "
          "same for any thread count",
          "[flutter][pk][boundary]") {
    const BladeModel base = two_strip_model();
    const AeroProvider aero = synthetic_aero();
    const ModelBuilder builder = sweep_builder(base, SweepParameter::VelocityScale);
    std::vector<double> scale;
    for (int j = 0; j < 41; ++j) scale.push_back(0.5 + 0.025 * j);  // nine chains (8 x 5 points + 1)
    const std::vector<double> sig{-2.0, -0.5, 1.0, 2.6};
    BoundaryOptions bo;
    bo.threads = 1;
    const BoundaryResult b1 = flutter_boundary(builder, scale, sig, bo, aero);
    bo.threads = 3;
    const BoundaryResult b3 = flutter_boundary(builder, scale, sig, bo, aero);
    REQUIRE(b1.converged);
    REQUIRE(b3.converged);
    PkOptions o;
    int it_cont = 0, it_indep = 0;
    for (size_t j = 0; j < scale.size(); ++j) {
        const PkResult indep = pk(builder(scale[j]), sig, o, aero);
        REQUIRE(indep.converged);
        for (int i = 0; i < static_cast<int>(sig.size()); ++i)
            for (int k = 0; k < 2; ++k) {
                const PkRoot& a = b1.sweep[j].root(i, k);
                CHECK(a.eigenvalue == b3.sweep[j].root(i, k).eigenvalue);
                CHECK(a.iterations == b3.sweep[j].root(i, k).iterations);
                // the same root as the p-k at that point alone (the same tracked column: the
                // branches keep their frequency order on this sweep)
                bool found = false;
                for (int c = 0; c < 2; ++c)
                    found = found || std::abs(indep.root(i, c).eigenvalue - a.eigenvalue) < 1e-7 * std::abs(a.eigenvalue);
                CHECK(found);
                it_cont += a.iterations;
                it_indep += indep.root(i, k).iterations;
            }
    }
    INFO("eigen-solves: " << it_cont << " with continuation, " << it_indep << " independently");
    CHECK(it_cont < it_indep);
    REQUIRE(b1.crossings.size() == b3.crossings.size());
    for (size_t c = 0; c < b1.crossings.size(); ++c) CHECK(b1.crossings[c].parameter == b3.crossings[c].parameter);
}

TEST_CASE("flutter boundary: a continued point whose start used up max_iter is solved again with pk's own starts",
          "[flutter][pk][boundary]") {
    // the stiffness jumps by 4 (the frequencies by 2) between sweep points 4 and 5; point 5 is
    // the second of its chain (16 points: chains of two), so it starts from point 4's roots, half
    // its own, and with max_iter = the eigen-solves pk needs from its own starts that start
    // cannot converge (checked below: the test fails rather than pass without the re-solve)
    const BladeModel base = two_strip_model();
    const AeroProvider aero = synthetic_aero();
    std::vector<double> values;
    for (int j = 0; j < 16; ++j) values.push_back(1.0 + 0.01 * j);
    const ModelBuilder builder = [&](double p) {
        BladeModel m = base;
        if (p > 1.045) m.structure.stiffness *= 4.0;
        return m;
    };
    const std::vector<double> sig{-1.0, 0.8};
    PkOptions o;
    const PkResult own5 = pk(builder(values[5]), sig, o, aero);
    REQUIRE(own5.converged);
    o.max_iter = own5.iterations;
    const PkResult at4 = pk(builder(values[4]), sig, o, aero);
    REQUIRE(at4.converged);
    Eigen::MatrixXd start(static_cast<Eigen::Index>(sig.size()), 2);
    for (int i = 0; i < static_cast<int>(sig.size()); ++i)
        for (int c = 0; c < 2; ++c) start(i, at4.root(i, c).start_mode) = at4.root(i, c).eigenvalue.imag();
    const PkResult seeded = pk(builder(values[5]), sig, o, aero, start);
    REQUIRE_FALSE(seeded.converged);  // the continuation start alone fails at this budget
    BoundaryOptions bo;
    bo.pk = o;
    bo.threads = 2;
    const BoundaryResult b = flutter_boundary(builder, values, sig, bo, aero);
    REQUIRE(b.sweep[5].converged);
    const PkResult own5_budget = pk(builder(values[5]), sig, o, aero);
    REQUIRE(own5_budget.converged);
    for (int i = 0; i < static_cast<int>(sig.size()); ++i)
        for (int k = 0; k < 2; ++k) {
            bool found = false;  // the same roots as pk's own starts (the columns may be relabelled by tracking)
            for (int c = 0; c < 2; ++c) found = found || b.sweep[5].root(i, k).eigenvalue == own5_budget.root(i, c).eigenvalue;
            CHECK(found);
        }
    CHECK(b.converged);
}

TEST_CASE("pk_root from a given frequency; a start from the neighbouring IBPAs that fails falls back to the "
          "structural root",
          "[flutter][pk]") {
    const BladeModel m = two_strip_model();
    const AeroProvider aero = synthetic_aero();
    Eigen::VectorXcd s0;
    Eigen::MatrixXcd v0;
    structural_roots(m.structure, s0, v0);
    const PkOptions o;
    const auto omega_of = [&](const PkRoot& r) { return r.reduced_frequency(0) * m.strips[0].velocity / m.strips[0].chord; };
    const PkRoot ref = pk_root(m, 0.2, 1, s0, v0, o, aero);
    REQUIRE(ref.converged);
    REQUIRE(ref.iterations >= 3);
    const PkRoot at_root = pk_root(m, 0.2, 1, s0, v0, o, aero, omega_of(ref));
    CHECK(at_root.converged);
    CHECK(at_root.iterations == 1);
    CHECK(std::abs(at_root.eigenvalue - ref.eigenvalue) < 1e-7 * std::abs(ref.eigenvalue));
    const PkRoot bad = pk_root(m, 0.2, 1, s0, v0, o, aero, -1.0);
    CHECK_FALSE(bad.converged);
    CHECK_THAT(bad.message, Catch::Contains("not positive"));

    // IBPAs -1, 0.2, 1.5: 0.2 is started from the linear interpolation of the roots at -1 and 1.5;
    // an aerodynamic failure right there sends it back to the structural root
    const std::vector<double> sig{1.5, 0.2, -1.0};
    double seed[2];
    for (int k = 0; k < 2; ++k) {
        const double wa = omega_of(pk_root(m, -1.0, k, s0, v0, o, aero));
        const double wc = omega_of(pk_root(m, 1.5, k, s0, v0, o, aero));
        seed[k] = (1.3 * wa + 1.2 * wc) / 2.5;
    }
    const AeroProvider failing = [&](const Strip& s, int j, double lambda, double sigma) -> Eigen::Matrix2cd {
        const double w = lambda * m.strips[0].velocity / m.strips[0].chord;
        if (sigma == 0.2 && j == 0)
            for (double w0 : seed)
                if (std::abs(w - w0) <= 1e-9 * w0) throw std::runtime_error("failure at the seed");
        return aero(s, j, lambda, sigma);
    };
    PkOptions ot;
    ot.track = false;
    const PkResult r = pk(m, sig, ot, failing);
    INFO(r.message);
    REQUIRE(r.converged);
    for (int k = 0; k < 2; ++k) {
        const PkRoot c = pk_root(m, 0.2, k, s0, v0, o, aero);
        CHECK(r.root(1, k).iterations == c.iterations + 1);
        CHECK(r.root(1, k).eigenvalue == c.eigenvalue);
        CHECK(r.root(1, k).message.empty());
    }
}

TEST_CASE("p-k convergence: secant and fixed point agree; non-convergence is reported", "[flutter][pk]") {
    const BladeModel m = two_strip_model();
    const AeroProvider aero = synthetic_aero();
    PkOptions fp;
    fp.secant = false;
    fp.max_iter = 200;
    const PkResult a = pk(m, {0.7}, PkOptions{}, aero);
    const PkResult b = pk(m, {0.7}, fp, aero);
    REQUIRE(a.converged);
    REQUIRE(b.converged);
    for (int k = 0; k < 2; ++k) {
        CHECK(std::abs(a.root(0, k).eigenvalue - b.root(0, k).eigenvalue) < 1e-7 * std::abs(a.root(0, k).eigenvalue));
        CHECK(a.root(0, k).iterations <= b.root(0, k).iterations);
        CHECK(a.root(0, k).residual <= 1e-8);
    }
    PkOptions one;
    one.max_iter = 1;
    const PkResult c = pk(m, {0.7}, one, aero);
    CHECK_FALSE(c.converged);
    CHECK_FALSE(c.root(0, 0).converged);
    CHECK_THAT(c.root(0, 0).message, Catch::Contains("not converged after max_iter = 1"));
    CHECK_THAT(c.message, Catch::Contains("mode 0"));
    // an aerodynamic failure is a status, not an exception
    const AeroProvider bad = [](const Strip&, int, double, double) -> Eigen::Matrix2cd {
        throw InvalidArgument("exact acoustic resonance");
    };
    const PkResult d = pk(m, {0.7}, PkOptions{}, bad);
    CHECK_FALSE(d.converged);
    CHECK_THAT(d.root(0, 1).message, Catch::Contains("exact acoustic resonance"));
}

TEST_CASE("p-k of kHz modes with modal masses 1e4 apart converges to tol 1e-12, independent of the modal scaling",
          "[flutter][pk]") {
    // one strip, bending 822 Hz and torsion 1882 Hz with the Table 6.1 blade's modal masses: the
    // textbook state matrix [[0, I], [-M^-1 K, -M^-1 C]] has entries of 1e8 against eigenvalues of
    // 1e4 and is far from normal, which limits its eigenvalues to ~1e-8 relative accuracy
    const auto model = [](double g) {
        // torsion coordinate scaled by g: the same physics (M -> G M G, K -> G K G, U -> U G)
        const Eigen::Matrix2d G = Eigen::Vector2d(1.0, g).asDiagonal();
        const Eigen::Matrix2d M = Eigen::Vector2d(7.6e-4, 8.2e-8).asDiagonal();
        const double wb = 2 * M_PI * 822.0, wt = 2 * M_PI * 1882.0;
        const Eigen::Matrix2d K = M * Eigen::Vector2d(wb * wb, wt * wt).asDiagonal();
        BladeModel m;
        m.structure.mass = G * M * G;
        m.structure.stiffness = G * K * G;
        Strip s;
        s.chord = 0.0254;
        s.span = 0.0216;
        s.gap_chord = 0.95;
        s.stagger = 44.0 * M_PI / 180.0;
        s.mach = 0.7;
        s.velocity = 240.0;
        s.density = 0.9461;
        s.pitch_axis = 0.5;
        s.mode_shape = G;
        m.strips.push_back(s);
        return m;
    };
    std::vector<double> ibpa;
    for (int i = 0; i < 8; ++i) ibpa.push_back((-180.0 + 45.0 * i) * M_PI / 180.0);
    PkOptions o;
    o.tol = 1e-12;
    const AeroProvider aero = synthetic_aero();
    const PkResult a = pk(model(1.0), ibpa, o, aero);
    REQUIRE(a.converged);
    for (double g : {1e-3, 1e3}) {
        const PkResult b = pk(model(g), ibpa, o, aero);
        REQUIRE(b.converged);
        for (size_t i = 0; i < ibpa.size(); ++i)
            for (int k = 0; k < 2; ++k) {
                const cd sa = a.root(static_cast<int>(i), k).eigenvalue, sb = b.root(static_cast<int>(i), k).eigenvalue;
                CHECK(std::abs(sa - sb) <= 1e-11 * std::abs(sa));
            }
    }
}

TEST_CASE("invalid models and options name the strip and field", "[flutter][pk][validation]") {
    BladeModel m = two_strip_model();
    const AeroProvider aero = synthetic_aero();
    m.strips[1].mach = 1.0;
    REQUIRE_THROWS_WITH(pk(m, {0.0}, PkOptions{}, aero), Catch::Contains("strips[1].mach must be in [0, 1)"));
    m = two_strip_model();
    m.strips[2].velocity = 0.0;
    REQUIRE_THROWS_WITH(pk(m, {0.0}, PkOptions{}, aero), Catch::Contains("strips[2].velocity"));
    m = two_strip_model();
    m.strips[0].density = NAN;
    REQUIRE_THROWS_WITH(pk(m, {0.0}, PkOptions{}, aero), Catch::Contains("strips[0].density"));
    m = two_strip_model();
    m.strips[1].mode_shape = Eigen::MatrixXd::Ones(2, 3);
    REQUIRE_THROWS_WITH(pk(m, {0.0}, PkOptions{}, aero), Catch::Contains("strips[1].mode_shape must be 2 x P = 2 x 2"));
    m = two_strip_model();
    m.structure.mass(0, 1) = 0.2;
    REQUIRE_THROWS_WITH(pk(m, {0.0}, PkOptions{}, aero), Catch::Contains("mass must be symmetric"));
    m = two_strip_model();
    m.structure.mass = -m.structure.mass;
    REQUIRE_THROWS_WITH(pk(m, {0.0}, PkOptions{}, aero), Catch::Contains("mass must be positive definite"));
    m = two_strip_model();
    PkOptions o;
    o.tol = 0.0;
    REQUIRE_THROWS_WITH(pk(m, {0.0}, o, aero), Catch::Contains("tol must be in (0, 1)"));
    REQUIRE_THROWS_WITH(pk(m, {NAN}, PkOptions{}, aero), Catch::Contains("ibpa[0]"));
}

TEST_CASE("linsub_aero's default series_tol (1e-7) moves the p-k roots by less than the frequency tolerance",
          "[flutter][pk]") {
    // the cascade coefficients at series_tol 1e-7 are within 1e-7 of those at the full summation
    // target 1e-13 (cascade tests); the p-k roots of a three-strip cascade model with each agree
    // to 1e-7 of |Re s| and their frequencies to the tolerance 1e-8, and both converge
    const BladeModel m = two_strip_model();
    LinsubAeroOptions full;
    full.series_tol = 1e-13;
    CHECK(LinsubAeroOptions{}.series_tol == 1e-7);
    const std::vector<double> ibpa = {-2.5, -0.4, 0.0, 1.1, 3.0};
    const PkResult a = pk(m, ibpa, PkOptions{}, linsub_aero());
    const PkResult b = pk(m, ibpa, PkOptions{}, linsub_aero(full));
    REQUIRE(a.converged);
    REQUIRE(b.converged);
    for (size_t i = 0; i < ibpa.size(); ++i)
        for (int k = 0; k < 2; ++k) {
            const cd sa = a.root(static_cast<int>(i), k).eigenvalue, sb = b.root(static_cast<int>(i), k).eigenvalue;
            INFO("ibpa " << ibpa[i] << " mode " << k << ": " << sa << " vs " << sb);
            CHECK(std::abs(sa - sb) <= 1e-7 * std::abs(sb.real()));
            CHECK(std::abs(sa.imag() - sb.imag()) <= 1e-8 * sb.imag());
        }
    LinsubAeroOptions bad;
    bad.series_tol = 1e-3;
    CHECK_THROWS_WITH(linsub_aero(bad), Catch::Contains("series_tol"));
    CHECK_THROWS_WITH(linsub_start_aero(bad), Catch::Contains("series_tol"));
    LinsubAeroOptions bad_points;
    bad_points.n_points = 1;
    CHECK_THROWS_WITH(linsub_start_aero(bad_points), Catch::Contains("n_points"));
}

TEST_CASE("PkOptions::start_aero only steers: its solve never converges a root, a wrong one changes no root",
          "[flutter][pk]") {
    const BladeModel m = two_strip_model();
    const std::vector<double> ibpa = {-2.0, 0.4, 1.5};
    // aerodynamics off: the structural start is the root; without a start provider it converges in
    // one eigen-solve, with one the start's solve is not accepted and the next one (the same
    // frequency) converges
    PkOptions with_start;
    with_start.start_aero = no_aero();
    const PkResult a = pk(m, ibpa, PkOptions{}, no_aero());
    const PkResult b = pk(m, ibpa, with_start, no_aero());
    REQUIRE(a.converged);
    REQUIRE(b.converged);
    for (size_t i = 0; i < ibpa.size(); ++i)
        for (int k = 0; k < 2; ++k) {
            CHECK(a.root(static_cast<int>(i), k).iterations == 1);
            CHECK(b.root(static_cast<int>(i), k).iterations == 2);
            CHECK(b.root(static_cast<int>(i), k).eigenvalue == a.root(static_cast<int>(i), k).eigenvalue);
        }
    // a start provider without the cascade effect (the isolated plate) or the coarse LINSUB
    // companion: the cascade roots of the main provider, to the frequency tolerance's effect
    const PkResult ref = pk(m, ibpa, PkOptions{}, linsub_aero());
    PkOptions wrong;
    wrong.start_aero = theodorsen_aero();
    PkOptions coarse;
    coarse.start_aero = linsub_start_aero();
    const PkResult w = pk(m, ibpa, wrong, linsub_aero());
    const PkResult c = pk(m, ibpa, coarse, linsub_aero());
    const PkResult d = pk(m, ibpa);  // pk's default: linsub_aero() with linsub_start_aero() first
    REQUIRE(ref.converged);
    INFO(w.message);
    REQUIRE(w.converged);
    REQUIRE(c.converged);
    REQUIRE(d.converged);
    for (size_t i = 0; i < ibpa.size(); ++i)
        for (int k = 0; k < 2; ++k) {
            const cd s0 = ref.root(static_cast<int>(i), k).eigenvalue;
            INFO("ibpa " << ibpa[i] << " mode " << k);
            CHECK(std::abs(w.root(static_cast<int>(i), k).eigenvalue - s0) <= 1e-6 * std::abs(s0.real()));
            CHECK(std::abs(c.root(static_cast<int>(i), k).eigenvalue - s0) <= 1e-6 * std::abs(s0.real()));
            CHECK(d.root(static_cast<int>(i), k).eigenvalue == c.root(static_cast<int>(i), k).eigenvalue);
        }
    // a start provider that fails: that solve is redone with the main provider (the same roots
    // and eigen-solve counts as without one)
    PkOptions failing;
    failing.start_aero = [](const Strip&, int, double, double) -> Eigen::Matrix2cd {
        throw std::runtime_error("start provider failure");
    };
    const PkResult f = pk(m, ibpa, failing, linsub_aero());
    REQUIRE(f.converged);
    for (size_t i = 0; i < ibpa.size(); ++i)
        for (int k = 0; k < 2; ++k) {
            CHECK(f.root(static_cast<int>(i), k).eigenvalue == ref.root(static_cast<int>(i), k).eigenvalue);
            CHECK(f.root(static_cast<int>(i), k).iterations == ref.root(static_cast<int>(i), k).iterations);
        }
}

TEST_CASE("linsub_start_aero: the coarse LINSUB companion is within 1e-5 of linsub_aero on the Table 6.1 strips",
          "[flutter][aero]") {
    const BladeModel model = table61::model();
    const AeroProvider fine = linsub_aero(), coarse = linsub_start_aero();
    for (size_t j = 0; j < model.strips.size(); j += 3)
        for (double lambda : {0.55, 1.25})
            for (double sigma : {-2.6, -0.5, 1.3}) {
                const Eigen::Matrix2cd f = fine(model.strips[j], static_cast<int>(j), lambda, sigma);
                const Eigen::Matrix2cd g = coarse(model.strips[j], static_cast<int>(j), lambda, sigma);
                INFO("strip " << j << " lambda " << lambda << " sigma " << sigma);
                CHECK((f - g).cwiseAbs().maxCoeff() <= 1e-5 * f.cwiseAbs().maxCoeff());
                CHECK((f - g).cwiseAbs().maxCoeff() > 0.0);  // it is a different (cheaper) solve
            }
}

TEST_CASE("p-k converges where the frequency steps cycle near an acoustic resonance", "[flutter][pk]") {
    // Table 6.1 rotor at 19959 rpm, IBPA -150 deg, torsion branch: the strips' reduced
    // frequencies sit next to an acoustic resonance, where the coefficients vary like a square
    // root of lambda; plain fixed-point and secant steps cycled there (50 eigen-solves, residual
    // 1.3 %).  The bracketed (Illinois) safeguard must converge, and the root must be a fixed
    // point: the frozen-frequency roots at the returned frequency contain it.
    const BladeModel model = table61::model(19959.183673469386);
    Eigen::VectorXcd s0;
    Eigen::MatrixXcd v0;
    structural_roots(model.structure, s0, v0);
    const AeroProvider aero = linsub_aero();
    const PkOptions o;
    const double ibpa = -150.0 * table61::kDeg;
    const PkRoot r = pk_root(model, ibpa, 1, s0, v0, o, aero);
    INFO(r.message);
    REQUIRE(r.converged);
    CHECK(r.iterations < 20);
    CHECK(r.residual <= o.tol);
    const double omega = r.reduced_frequency(0) * model.strips[0].velocity / model.strips[0].chord;
    Eigen::VectorXcd ev;
    Eigen::MatrixXcd vec;
    frozen_roots(model.structure, generalized_aero_force(model, omega, ibpa, aero), omega, ev, vec);
    double best = 1e300;
    for (Eigen::Index j = 0; j < ev.size(); ++j) best = std::min(best, std::abs(ev(j) - r.eigenvalue));
    CHECK(best <= 1e-12 * std::abs(r.eigenvalue));
    CHECK(std::abs(r.eigenvalue.imag() - omega) <= 1e-8 * omega);
}
