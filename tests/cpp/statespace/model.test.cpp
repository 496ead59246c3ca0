#include <catch2/catch.hpp>

#include "../closed_forms.hpp"
#include "../typical_section.hpp"
#include "../fixtures/compressor_rotor.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/flutter.hpp"
#include "turboflutter/statespace.hpp"

#include <cmath>
#include <complex>
#include <vector>

using namespace turboflutter::statespace;
namespace fl = turboflutter::flutter;
using cd = std::complex<double>;

namespace {
// Theodorsen's flat plate (the section's aerodynamics) sampled and fitted once: H depends on lambda only
RogerFit theodorsen_fit(double pitch_axis, int n_lags) {
    Eigen::VectorXd lam = Eigen::VectorXd::LinSpaced(60, 0.02, 3.0);
    std::vector<Eigen::MatrixXcd> h;
    for (Eigen::Index k = 0; k < lam.size(); ++k)
        h.push_back(strip_transfer(fl::theodorsen_coefficients(lam(k), pitch_axis), lam(k)));
    RogerOptions o;
    o.n_lags = n_lags;
    return roger_fit(lam, h, o);
}
double max_growth(const StateSpaceModel& ss) {
    const StateSpaceRoots r = state_space_roots(ss);
    REQUIRE(r.complete);
    return r.aeroelastic.real().maxCoeff();
}
}  // namespace

TEST_CASE("state space without aerodynamics: the structural free response", "[statespace][model]") {
    // two uncoupled modes; zero fits leave the structure alone: q0(t) = cos(w0 t) from q0(0) = 1
    fl::BladeModel m = turboflutter_test::section_model(turboflutter_test::Section{}, 50.0);
    m.structure.mass = Eigen::Matrix2d{{2.0, 0.0}, {0.0, 0.5}};
    m.structure.stiffness = Eigen::Matrix2d{{2.0 * 900.0, 0.0}, {0.0, 0.5 * 4900.0}};
    RogerFit zero;
    zero.D0 = zero.D1 = zero.D2 = Eigen::Matrix2d::Zero();
    const StateSpaceModel ss = state_space(m, {zero});
    CHECK(ss.n_states() == 4);
    const StateSpaceRoots r = state_space_roots(ss);
    REQUIRE(r.complete);
    CHECK(std::abs(r.aeroelastic(0) - cd(0, 30.0)) < 1e-10);
    CHECK(std::abs(r.aeroelastic(1) - cd(0, 70.0)) < 1e-10);
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(4);
    z0(0) = 1.0;
    Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 0.5);
    const Eigen::MatrixXd q = free_response(ss, z0, t);
    for (Eigen::Index i = 0; i < t.size(); ++i) {
        CHECK(std::abs(q(0, i) - std::cos(30.0 * t(i))) < 1e-10);
        CHECK(std::abs(q(1, i)) < 1e-12);
    }
    REQUIRE_THROWS_WITH(free_response(ss, Eigen::VectorXd::Zero(3), t), Catch::Contains("z0.size"));
    REQUIRE_THROWS_WITH(state_space(m, {}), Catch::Contains("fits.size"));
    REQUIRE_THROWS_WITH(free_response(ss, z0, Eigen::VectorXd::Constant(1, -1.0)), Catch::Contains("times[0]"));
    REQUIRE_THROWS_WITH(strip_transfer(Eigen::Matrix2cd::Identity(), NAN), Catch::Contains("reduced_frequency"));
    REQUIRE_THROWS_WITH(fit_strips(m, 0.0, Eigen::VectorXd::Constant(5, -0.5), RogerOptions{}, fl::no_aero()),
                        Catch::Contains("reduced_frequency[0]"));
    REQUIRE_THROWS_WITH(zero.evaluate(NAN), Catch::Contains("reduced_frequency"));
}

TEST_CASE("state space of the typical section reproduces the classical Theodorsen flutter point", "[statespace][model]") {
    // Where Re s = 0 the p-k assumption (harmonic motion) is exact, so the state-space flutter
    // speed and frequency must equal the classical ones to the accuracy of the Roger fit.
    const turboflutter_test::Section s;
    double U_f = 0, w_f = 0;
    turboflutter_test::classical_flutter(s, U_f, w_f);
    const RogerFit fit = theodorsen_fit(0.5 * (1.0 + s.a), 4);
    INFO("fit residual " << fit.residual << ", U_f " << U_f << ", w_f " << w_f);
    REQUIRE(fit.residual < 2e-3);
    double lo = 0.8 * U_f, hi = 1.2 * U_f;
    REQUIRE(max_growth(state_space(turboflutter_test::section_model(s, lo), {fit})) < 0);
    REQUIRE(max_growth(state_space(turboflutter_test::section_model(s, hi), {fit})) > 0);
    for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        (max_growth(state_space(turboflutter_test::section_model(s, mid), {fit})) < 0 ? lo : hi) = mid;
    }
    const StateSpaceRoots r = state_space_roots(state_space(turboflutter_test::section_model(s, lo), {fit}));
    Eigen::Index k = 0;
    r.aeroelastic.real().maxCoeff(&k);
    CHECK(std::abs(lo - U_f) <= 5e-3 * U_f);
    CHECK(std::abs(r.aeroelastic(k).imag() - w_f) <= 5e-3 * w_f);
}

TEST_CASE("state space of a cascade strip agrees with p-k at IBPA 0", "[statespace][model]") {
    // LINSUB strip (s/c 1, stagger 45 deg, M 0.7: the theory's table 7.1 cascade), two lags.
    // 1. Every state-space root s solves the fitted aeroelastic equation
    //    T(s) = M s^2 + C s + K - rho V^2 c^2 Dr U^T d H(s c / V) d U, H(x) = D0 + D1 x + D2 x^2 +
    //    sum A_j / (p_j + x), evaluated here directly (T(s) singular: smallest singular value ~ 0).
    // 2. p-k (harmonic motion, exact LINSUB) agrees in frequency to the fit's accuracy and in
    //    damping to first order in the damping ratio (p-k evaluates the aerodynamics at s = i w).
    const turboflutter_test::Section sec;
    double U_f = 0, w_f = 0;
    turboflutter_test::classical_flutter(sec, U_f, w_f);
    fl::BladeModel m = turboflutter_test::section_model(sec, 0.5 * U_f);  // half the isolated flutter speed
    m.strips[0].gap_chord = 1.0;
    m.strips[0].stagger = 45.0 * M_PI / 180.0;
    m.strips[0].mach = 0.7;
    const fl::Strip& st = m.strips[0];
    const double wmax = 1.2 * std::sqrt(m.structure.stiffness(1, 1) / m.structure.mass(1, 1));
    // (lambda = 0 at IBPA 0 is the actuator-disc limit: start just above it)
    const double lmax = wmax * st.chord / st.velocity;
    Eigen::VectorXd lam = Eigen::VectorXd::LinSpaced(30, 0.02 * lmax, lmax);
    RogerOptions o;
    o.n_lags = 2;
    const std::vector<RogerFit> fits = fit_strips(m, 0.0, lam, o);
    INFO("fit residual " << fits[0].residual);
    REQUIRE(fits[0].residual < 2e-2);
    const StateSpaceRoots r = state_space_roots(state_space(m, fits));
    REQUIRE(r.complete);
    const RogerFit& f = fits[0];
    Eigen::Matrix2d d = Eigen::Matrix2d::Zero();
    d(0, 0) = 1.0 / st.chord;
    d(1, 1) = 1.0;
    const Eigen::Matrix2d dU = d * st.mode_shape;
    for (int j = 0; j < 2; ++j) {
        const cd s = r.aeroelastic(j), x = s * st.chord / st.velocity;
        Eigen::Matrix2cd H = f.D0.cast<cd>() + x * f.D1.cast<cd>() + x * x * f.D2.cast<cd>();
        for (Eigen::Index l = 0; l < f.lags.size(); ++l) H += f.A[static_cast<std::size_t>(l)].cast<cd>() / (f.lags(l) + x);
        const Eigen::Matrix2cd T = (m.structure.mass * (s * s) + m.structure.stiffness).cast<cd>() -
                                   st.span * st.density * st.velocity * st.velocity * st.chord * st.chord *
                                       (dU.transpose().cast<cd>() * H * dU.cast<cd>());
        Eigen::JacobiSVD<Eigen::Matrix2cd> svd(T);
        INFO("mode " << j << ": singular values of T(s) " << svd.singularValues().transpose());
        CHECK(svd.singularValues()(1) <= 1e-7 * svd.singularValues()(0));
    }
    const fl::PkResult pk = fl::pk(m, {0.0});
    INFO(pk.message);
    REQUIRE(pk.converged);
    for (int j = 0; j < 2; ++j) {
        const cd a = pk.root(0, j).eigenvalue, b = r.aeroelastic(j);
        const double zeta = -a.real() / std::abs(a);
        INFO("mode " << j << ": p-k " << a << ", state space " << b << ", damping ratio " << zeta);
        CHECK(std::abs(a.imag() - b.imag()) <= 2e-3 * a.imag());
        CHECK(std::abs(a.real() - b.real()) <= std::max(0.6 * zeta, 0.02) * std::abs(a.real()));
    }
}

TEST_CASE("state space of the Table 6.1 rotor at IBPA 0 agrees with p-k (theory table 7.1)", "[statespace][model]") {
    // Ten strips, two lags each.  The fits must not build derivatives out of coalescing lags
    // (cancelling coefficients far above the data), and the roots agree with p-k in frequency
    // closely and in damping to first order in the damping ratio.
    const fl::BladeModel model = table61::model();
    double lam_t = 0.0;
    for (const fl::Strip& s : model.strips) lam_t = std::max(lam_t, 2.0 * M_PI * table61::kFt * s.chord / s.velocity);
    const Eigen::VectorXd lam = Eigen::VectorXd::LinSpaced(40, 0.02, 1.25 * lam_t);
    RogerOptions o;
    o.n_lags = 2;
    const std::vector<RogerFit> fits = fit_strips(model, 0.0, lam, o);
    for (const RogerFit& f : fits) {
        CHECK(f.residual < 1e-2);
        CHECK(f.lags(1) >= 1.5 * f.lags(0) * (1.0 - 1e-12));
        for (const Eigen::MatrixXd& a : f.A) CHECK(a.cwiseAbs().maxCoeff() < 1e3);
    }
    const StateSpaceRoots r = state_space_roots(state_space(model, fits));
    REQUIRE(r.complete);
    const fl::PkResult pk = fl::pk(model, {0.0});
    REQUIRE(pk.converged);
    for (int j = 0; j < 2; ++j) {
        const cd a = pk.root(0, j).eigenvalue, b = r.aeroelastic(j);
        const double zeta = -a.real() / std::abs(a);
        INFO("mode " << j << ": p-k " << a << ", state space " << b);
        CHECK(std::abs(a.imag() - b.imag()) <= 1e-3 * a.imag());
        CHECK(std::abs(a.real() - b.real()) <= 0.6 * zeta * std::abs(a.real()));
    }
}
