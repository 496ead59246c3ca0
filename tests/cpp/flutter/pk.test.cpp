#include <catch2/catch.hpp>

#include "../closed_forms.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/flutter.hpp"
#include "turboflutter/rotor/eigenvalues.hpp"
#include "../../../examples/cpp/06_rotor_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

using namespace turboflutter::flutter;
using turboflutter::InvalidArgument;
using cd = std::complex<double>;

namespace {

// ---------------------------------------------------------------------------------------------
// Classical two-degree-of-freedom typical section (Theodorsen's notation, written independently
// of the library): h downward, alpha nose-up about the elastic axis at a*b aft of midchord,
// lift L upward, moment M_ea nose-up.
//   L    = pi rho b^2 (h'' + U a' - b a a'') + 2 pi rho U b C(k) [h' + U a + b (1/2 - a) a']
//   M_ea = pi rho b^2 [b a h'' - U b (1/2 - a) a' - b^2 (1/8 + a^2) a'']
//          + 2 pi rho U b^2 (a + 1/2) C(k) [h' + U a + b (1/2 - a) a']
//   m h'' + S a'' + m w_h^2 h = -L,   S h'' + I a'' + I w_a^2 a = M_ea.
// Flutter (undamped harmonic motion): det Z(w, U) = 0; with U = w b / k, Z / w^2 is
// K Y + B(k), Y = 1/w^2, a quadratic in Y whose real positive root gives the flutter point.
// ---------------------------------------------------------------------------------------------
struct Section {
    double b = 0.5, a = -0.2, x_a = 0.1, r2 = 0.24, mu = 20.0, sigma = 0.4, w_a = 60.0, rho = 1.225;
    double m() const { return mu * M_PI * rho * b * b; }
};

cd theodorsen_c(double k) { return turboflutter_test::theodorsen(k); }

// Z(w, U) / w^2 = K/w^2 - M + aero/w^2 with unit-amplitude harmonic h, alpha
Eigen::Matrix2cd section_b(const Section& s, double k) {
    const double w = 1.0, U = w * s.b / k, b = s.b, a = s.a, rho = s.rho;
    const cd i(0, 1), C = theodorsen_c(k);
    Eigen::Matrix2cd aero;  // columns: unit h, unit alpha; rows: L, -M_ea (moved to the left side)
    for (int col = 0; col < 2; ++col) {
        const cd h = col == 0 ? 1.0 : 0.0, al = col == 1 ? 1.0 : 0.0;
        const cd hd = i * w * h, hdd = -w * w * h, ad = i * w * al, add = -w * w * al;
        const cd circ = hd + U * al + b * (0.5 - a) * ad;
        const cd L = M_PI * rho * b * b * (hdd + U * ad - b * a * add) + 2.0 * M_PI * rho * U * b * C * circ;
        const cd Mea = M_PI * rho * b * b * (b * a * hdd - U * b * (0.5 - a) * ad - b * b * (1.0 / 8.0 + a * a) * add) +
                       2.0 * M_PI * rho * U * b * b * (a + 0.5) * C * circ;
        aero(0, col) = L;
        aero(1, col) = -Mea;
    }
    const double m = s.m(), S = m * s.x_a * b, I = m * s.r2 * b * b;
    Eigen::Matrix2d M{{m, S}, {S, I}};
    return -M.cast<cd>() + aero;  // Z/w^2 = K Y + this
}

// classical flutter speed and frequency: k where a root Y of det(K Y + B(k)) = 0 becomes real
void classical_flutter(const Section& s, double& U_f, double& w_f) {
    const double m = s.m(), I = m * s.r2 * s.b * s.b;
    const double kh = m * std::pow(s.sigma * s.w_a, 2), ka = I * s.w_a * s.w_a;
    auto roots = [&](double k) {
        const Eigen::Matrix2cd B = section_b(s, k);
        // det([[kh Y + B00, B01], [B10, ka Y + B11]]) = kh ka Y^2 + (kh B11 + ka B00) Y + det B
        const cd qa = kh * ka, qb = kh * B(1, 1) + ka * B(0, 0), qc = B(0, 0) * B(1, 1) - B(0, 1) * B(1, 0);
        const cd disc = std::sqrt(qb * qb - 4.0 * qa * qc);
        std::array<cd, 2> y{(-qb + disc) / (2.0 * qa), (-qb - disc) / (2.0 * qa)};
        if (y[0].real() < y[1].real()) std::swap(y[0], y[1]);
        return y;
    };
    // scan k downward (speed upward) for a sign change of Im Y on either branch
    double k_hi = 3.0, k_lo = 0.0;
    int branch = -1;
    for (double k = 3.0; k > 0.02; k -= 0.002) {
        const auto y1 = roots(k), y0 = roots(k + 0.002);
        for (int j = 0; j < 2; ++j)
            if (y1[j].imag() * y0[j].imag() <= 0 && y1[j].real() > 0) {
                branch = j;
                k_lo = k;
                k_hi = k + 0.002;
            }
        if (branch >= 0) break;
    }
    REQUIRE(branch >= 0);
    for (int it = 0; it < 100; ++it) {
        const double km = 0.5 * (k_lo + k_hi);
        if (roots(km)[branch].imag() * roots(k_hi)[branch].imag() <= 0)
            k_lo = km;
        else
            k_hi = km;
    }
    const double k = 0.5 * (k_lo + k_hi);
    w_f = 1.0 / std::sqrt(roots(k)[branch].real());
    U_f = w_f * s.b / k;
}

// the same section as a one-strip BladeModel in the library's (LINSUB) conventions:
// q = (h up [m], alpha anticlockwise = nose down); both signs flipped, so the static moment is
// unchanged: S = m x_a b (centre of mass aft of the axis).
BladeModel section_model(const Section& s, double U) {
    BladeModel m;
    const double mm = s.m(), S = mm * s.x_a * s.b, I = mm * s.r2 * s.b * s.b;
    m.structure.mass = Eigen::Matrix2d{{mm, S}, {S, I}};
    m.structure.stiffness = Eigen::Matrix2d{{mm * std::pow(s.sigma * s.w_a, 2), 0.0}, {0.0, I * s.w_a * s.w_a}};
    Strip st;
    st.chord = 2 * s.b;
    st.span = 1.0;
    st.gap_chord = 1e4;
    st.stagger = 0.0;
    st.mach = 0.0;
    st.velocity = U;
    st.density = s.rho;
    st.pitch_axis = 0.5 * (1.0 + s.a);
    st.mode_shape = Eigen::Matrix2d::Identity();
    m.strips = {st};
    return m;
}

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
