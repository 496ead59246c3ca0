#include "turboflutter/statespace/model.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/core/interrupt.hpp"
#include "turboflutter/flutter/pk.hpp"
#include "turboflutter/flutter/tracking.hpp"
#include "core/constants.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <string>

namespace turboflutter::statespace {

using turboflutter::detail::require;
using turboflutter::detail::require_finite;
using turboflutter::detail::to_string_prec;
using cdouble = std::complex<double>;

namespace {
using ::turboflutter::detail::kPi;
}

Eigen::Matrix2cd strip_transfer(const Eigen::Matrix2cd& c, double reduced_frequency) {
    require_finite(reduced_frequency, "reduced_frequency");
    require(c.allFinite(), "linsub_block", "finite entries", NAN);
    const cdouble il(0.0, reduced_frequency);
    Eigen::Matrix2cd h;
    h << il * c(0, 0), c(0, 1), il * c(1, 0), c(1, 1);
    return h;
}

std::vector<RogerFit> fit_strips(const flutter::BladeModel& model, double ibpa,
                                 const Eigen::Ref<const Eigen::VectorXd>& reduced_frequency,
                                 const RogerOptions& options, const flutter::AeroProvider& aero_in) {
    model.validate();
    turboflutter::detail::require_angle(std::isfinite(ibpa), "ibpa", "finite", ibpa);
    for (Eigen::Index k = 0; k < reduced_frequency.size(); ++k)
        require(std::isfinite(reduced_frequency(k)) && reduced_frequency(k) >= 0.0,
                "reduced_frequency[" + std::to_string(k) + "]", ">= 0 and finite", reduced_frequency(k));
    const flutter::AeroProvider aero = aero_in ? aero_in : flutter::linsub_aero();
    std::vector<RogerFit> fits;
    for (int m = 0; m < model.n_strips(); ++m) {
        const flutter::Strip& s = model.strips[static_cast<std::size_t>(m)];
        std::vector<Eigen::MatrixXcd> h;
        for (Eigen::Index k = 0; k < reduced_frequency.size(); ++k) {
            check_interrupt();  // one cascade solve per sample
            h.push_back(strip_transfer(aero(s, m, reduced_frequency(k), ibpa), reduced_frequency(k)));
        }
        fits.push_back(roger_fit(reduced_frequency, h, options));
    }
    return fits;
}

StateSpaceModel state_space(const flutter::BladeModel& model, const std::vector<RogerFit>& fits) {
    model.validate();
    require(static_cast<int>(fits.size()) == model.n_strips(), "fits.size", "model.n_strips() = " + std::to_string(model.n_strips()),
            static_cast<double>(fits.size()));
    const int p = model.n_modes();
    int na_total = 0;
    for (std::size_t m = 0; m < fits.size(); ++m) {
        require(fits[m].size() == 2, "fits[" + std::to_string(m) + "]", "a 2 x 2 fit", fits[m].size());
        na_total += 2 * static_cast<int>(fits[m].lags.size());
    }
    StateSpaceModel ss;
    ss.n_modes = p;
    ss.n_aero_states = na_total;
    flutter::structural_roots(model.structure, ss.structural_eigenvalues, ss.structural_modes);
    ss.M_ae = model.structure.mass;
    ss.C_ae = model.structure.damping_or_zero();
    ss.K_ae = model.structure.stiffness;
    // force on q per unit aerodynamic state, and the states' inputs
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(p, na_total);          // P x n_a
    Eigen::MatrixXd Bq = Eigen::MatrixXd::Zero(na_total, p);         // x' += Bq q
    Eigen::VectorXd decay = Eigen::VectorXd::Zero(na_total);         // x' -= decay x
    int o = 0;
    for (int m = 0; m < model.n_strips(); ++m) {
        const flutter::Strip& s = model.strips[static_cast<std::size_t>(m)];
        const RogerFit& f = fits[static_cast<std::size_t>(m)];
        Eigen::Matrix2d d = Eigen::Matrix2d::Zero();
        d(0, 0) = 1.0 / s.chord;
        d(1, 1) = 1.0;
        const Eigen::MatrixXd dU = d * s.mode_shape;  // 2 x P
        const double q0 = s.span * s.density * s.velocity * s.velocity * s.chord * s.chord;
        ss.K_ae -= q0 * dU.transpose() * f.D0 * dU;
        ss.C_ae -= q0 * (s.chord / s.velocity) * dU.transpose() * f.D1 * dU;
        ss.M_ae -= q0 * (s.chord / s.velocity) * (s.chord / s.velocity) * dU.transpose() * f.D2 * dU;
        for (Eigen::Index j = 0; j < f.lags.size(); ++j, o += 2) {
            F.middleCols(o, 2) = q0 * dU.transpose();
            Bq.middleRows(o, 2) = (s.velocity / s.chord) * f.A[static_cast<std::size_t>(j)] * dU;
            decay.segment(o, 2).setConstant((s.velocity / s.chord) * f.lags(j));
        }
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(ss.M_ae);
    if (!lu.isInvertible())
        throw InvalidArgument("state_space: the aeroelastic mass matrix M - sum rho c^4 U^T d D2 d U is singular");
    const int n = 2 * p + na_total;
    ss.A = Eigen::MatrixXd::Zero(n, n);
    ss.A.block(0, p, p, p).setIdentity();
    ss.A.block(p, 0, p, p) = -lu.solve(ss.K_ae);
    ss.A.block(p, p, p, p) = -lu.solve(ss.C_ae);
    if (na_total > 0) {
        ss.A.block(p, 2 * p, p, na_total) = lu.solve(F);
        ss.A.block(2 * p, 0, na_total, p) = Bq;
        ss.A.block(2 * p, 2 * p, na_total, na_total) = (-decay).asDiagonal();
    }
    return ss;
}

StateSpaceRoots state_space_roots(const StateSpaceModel& model) {
    require(model.A.rows() == model.A.cols() && model.A.rows() >= 2 * model.n_modes && model.n_modes >= 1, "model.A",
            "square, n_states >= 2 P", static_cast<double>(model.A.rows()));
    Eigen::EigenSolver<Eigen::MatrixXd> es(model.A, true);
    if (es.info() != Eigen::Success) throw std::runtime_error("state_space_roots: eigenvalue solver failed");
    StateSpaceRoots r;
    r.eigenvalues = es.eigenvalues();
    const int p = model.n_modes;
    // oscillatory roots (Im s > 0), assigned one-to-one to the structural roots (header comment)
    std::vector<int> cand;
    for (Eigen::Index j = 0; j < r.eigenvalues.size(); ++j) {
        const cdouble e = r.eigenvalues(j);
        if (e.imag() > 1e-12 * std::abs(e)) cand.push_back(static_cast<int>(j));
    }
    std::vector<int> osc;
    if (static_cast<int>(cand.size()) >= p && model.structural_modes.cols() == p) {
        const int nc = static_cast<int>(cand.size());
        Eigen::MatrixXcd qv(p, nc);
        for (int c = 0; c < nc; ++c) qv.col(c) = es.eigenvectors().col(cand[static_cast<std::size_t>(c)]).head(p);
        const Eigen::MatrixXd macs = flutter::mac_matrix(model.structural_modes, qv);
        Eigen::MatrixXd score = Eigen::MatrixXd::Zero(nc, nc);  // rows beyond P: no mode
        for (int k = 0; k < p; ++k) {
            const cdouble s0 = model.structural_eigenvalues(k);
            for (int c = 0; c < nc; ++c)
                score(k, c) = macs(k, c) / (1.0 + std::abs(r.eigenvalues(cand[static_cast<std::size_t>(c)]) - s0) / std::abs(s0));
        }
        const std::vector<int> perm = flutter::assign_max(score);
        for (int k = 0; k < p; ++k) osc.push_back(cand[static_cast<std::size_t>(perm[static_cast<std::size_t>(k)])]);
    } else {
        osc = cand;
    }
    std::sort(osc.begin(), osc.end(), [&](int a, int b) { return r.eigenvalues(a).imag() < r.eigenvalues(b).imag(); });
    r.complete = static_cast<int>(osc.size()) >= p;
    if (!r.complete)
        r.message = "found " + std::to_string(osc.size()) + " oscillatory structural roots of P = " + std::to_string(p);
    const int nr = std::min(p, static_cast<int>(osc.size()));
    r.aeroelastic.resize(nr);
    r.damping_ratio.resize(nr);
    r.frequency_hz.resize(nr);
    r.modal_vectors.resize(p, nr);
    for (int k = 0; k < nr; ++k) {
        const cdouble e = r.eigenvalues(osc[static_cast<std::size_t>(k)]);
        r.aeroelastic(k) = e;
        r.damping_ratio(k) = -e.real() / std::abs(e);
        r.frequency_hz(k) = e.imag() / (2.0 * kPi);
        const Eigen::VectorXcd q = es.eigenvectors().col(osc[static_cast<std::size_t>(k)]).head(p);
        r.modal_vectors.col(k) = q / q.norm();
    }
    return r;
}

Eigen::MatrixXd free_response(const StateSpaceModel& model, const Eigen::Ref<const Eigen::VectorXd>& z0,
                              const Eigen::Ref<const Eigen::VectorXd>& times) {
    const Eigen::Index n = model.A.rows();
    require(z0.size() == n, "z0.size", "n_states = " + std::to_string(n), static_cast<double>(z0.size()));
    require(z0.allFinite(), "z0", "finite", NAN);
    Eigen::MatrixXd q(model.n_modes, times.size());
    for (Eigen::Index i = 0; i < times.size(); ++i) {
        const double t = times(i);
        require(std::isfinite(t) && t >= 0.0, "times[" + std::to_string(i) + "]", ">= 0 and finite", t);
        check_interrupt();  // one matrix exponential per time
        const Eigen::MatrixXd At = model.A * t;
        const Eigen::MatrixXd E = At.exp();
        q.col(i) = (E * z0).head(model.n_modes);
        // an unstable model's response overflows at late times: refused, never returned as inf/NaN
        if (!q.col(i).allFinite())
            throw InvalidArgument("times[" + std::to_string(i) + "] must be below the time at which the response "
                                  "overflows (a growing root of the model), got " + to_string_prec(t) +
                                  " s: shorten the times or scale z0");
    }
    return q;
}

}  // namespace turboflutter::statespace
