#include "turboflutter/flutter/structure.hpp"

#include "turboflutter/core/error.hpp"
#include "core/constants.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <string>

namespace turboflutter::flutter {

using turboflutter::detail::require;

namespace {

using ::turboflutter::detail::kPi;

void require_finite_matrix(const Eigen::MatrixXd& a, const std::string& name) {
    if (!a.allFinite()) throw InvalidArgument(name + " must have finite entries");
}

bool is_symmetric(const Eigen::MatrixXd& a) {
    const double scale = a.cwiseAbs().maxCoeff();
    return (a - a.transpose()).cwiseAbs().maxCoeff() <= 1e-10 * scale;
}

/// Weights w (size n) with s(x) = sum_j w_j y_j for the natural cubic spline through (x_j, y_j).
Eigen::VectorXd natural_spline_weights(const std::vector<double>& x, double xq) {
    const int n = static_cast<int>(x.size());
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
    if (n == 1) {
        w(0) = 1.0;
        return w;
    }
    int i = 0;  // interval [x_i, x_{i+1}]
    while (i < n - 2 && xq > x[i + 1]) ++i;
    const double h = x[i + 1] - x[i];
    const double a = (x[i + 1] - xq) / h, b = (xq - x[i]) / h;
    w(i) += a;
    w(i + 1) += b;
    if (n == 2) return w;
    // second derivatives m = S y with natural end conditions: solve the tridiagonal system for
    // the interior nodes, one column per data point (n is small).
    const int ni = n - 2;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(ni, ni);
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(ni, n);
    for (int k = 1; k <= n - 2; ++k) {
        const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
        A(k - 1, k - 1) = (h0 + h1) / 3.0;
        if (k - 2 >= 0) A(k - 1, k - 2) = h0 / 6.0;
        if (k < n - 2) A(k - 1, k) = h1 / 6.0;
        R(k - 1, k - 1) += 1.0 / h0;
        R(k - 1, k) += -1.0 / h0 - 1.0 / h1;
        R(k - 1, k + 1) += 1.0 / h1;
    }
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
    S.middleRows(1, ni) = A.partialPivLu().solve(R);
    const double ca = (a * a * a - a) * h * h / 6.0, cb = (b * b * b - b) * h * h / 6.0;
    w += ca * S.row(i).transpose() + cb * S.row(i + 1).transpose();
    return w;
}

}  // namespace

Eigen::MatrixXd StructuralModel::damping_or_zero() const {
    if (damping.size() == 0) return Eigen::MatrixXd::Zero(mass.rows(), mass.cols());
    return damping;
}

void StructuralModel::validate() const {
    const auto p = mass.rows();
    require(p >= 1, "mass.rows", ">= 1 (at least one mode)", static_cast<double>(p));
    if (mass.cols() != p)
        throw InvalidArgument("mass must be square (P x P), got " + std::to_string(mass.rows()) + " x " +
                              std::to_string(mass.cols()));
    if (stiffness.rows() != p || stiffness.cols() != p)
        throw InvalidArgument("stiffness must be P x P = " + std::to_string(p) + " x " + std::to_string(p) +
                              " (as mass), got " + std::to_string(stiffness.rows()) + " x " +
                              std::to_string(stiffness.cols()));
    if (damping.size() != 0 && (damping.rows() != p || damping.cols() != p))
        throw InvalidArgument("damping must be empty or P x P = " + std::to_string(p) + " x " + std::to_string(p) +
                              ", got " + std::to_string(damping.rows()) + " x " + std::to_string(damping.cols()));
    require_finite_matrix(mass, "mass");
    require_finite_matrix(stiffness, "stiffness");
    if (damping.size() != 0) require_finite_matrix(damping, "damping");
    if (!is_symmetric(mass)) throw InvalidArgument("mass must be symmetric (relative tolerance 1e-10)");
    if (!is_symmetric(stiffness)) throw InvalidArgument("stiffness must be symmetric (relative tolerance 1e-10)");
    Eigen::LLT<Eigen::MatrixXd> llt(mass);
    if (llt.info() != Eigen::Success || mass.maxCoeff() <= 0.0)
        throw InvalidArgument("mass must be positive definite (Cholesky factorisation failed)");
}

StructuralModel modal_structure(const Eigen::Ref<const Eigen::VectorXd>& modal_mass,
                                const Eigen::Ref<const Eigen::VectorXd>& frequency_hz,
                                const Eigen::Ref<const Eigen::VectorXd>& damping_ratio) {
    const auto p = modal_mass.size();
    if (frequency_hz.size() != p)
        throw InvalidArgument("frequency_hz must have one entry per mode (" + std::to_string(p) + "), got " +
                              std::to_string(frequency_hz.size()));
    if (damping_ratio.size() != 0 && damping_ratio.size() != p)
        throw InvalidArgument("damping_ratio must be empty or have one entry per mode (" + std::to_string(p) +
                              "), got " + std::to_string(damping_ratio.size()));
    StructuralModel s;
    s.mass = Eigen::MatrixXd::Zero(p, p);
    s.stiffness = Eigen::MatrixXd::Zero(p, p);
    if (damping_ratio.size() != 0) s.damping = Eigen::MatrixXd::Zero(p, p);
    for (Eigen::Index i = 0; i < p; ++i) {
        require(std::isfinite(modal_mass(i)) && modal_mass(i) > 0, "modal_mass[" + std::to_string(i) + "]", "> 0",
                modal_mass(i));
        require(std::isfinite(frequency_hz(i)) && frequency_hz(i) > 0, "frequency_hz[" + std::to_string(i) + "]",
                "> 0", frequency_hz(i));
        const double w = 2.0 * kPi * frequency_hz(i);
        s.mass(i, i) = modal_mass(i);
        s.stiffness(i, i) = modal_mass(i) * w * w;
        if (damping_ratio.size() != 0) {
            require(std::isfinite(damping_ratio(i)) && damping_ratio(i) >= 0,
                    "damping_ratio[" + std::to_string(i) + "]", ">= 0", damping_ratio(i));
            s.damping(i, i) = 2.0 * damping_ratio(i) * modal_mass(i) * w;
        }
    }
    return s;
}

void StructuralTable::validate() const {
    require(!rpm.empty(), "rpm.size", ">= 1", 0.0);
    if (models.size() != rpm.size())
        throw InvalidArgument("models must have one entry per rpm (" + std::to_string(rpm.size()) + "), got " +
                              std::to_string(models.size()));
    for (size_t j = 0; j < rpm.size(); ++j) {
        require(std::isfinite(rpm[j]) && rpm[j] >= 0, "rpm[" + std::to_string(j) + "]", "finite and >= 0", rpm[j]);
        if (j > 0)
            require(rpm[j] > rpm[j - 1], "rpm[" + std::to_string(j) + "]",
                    "strictly increasing (> rpm[" + std::to_string(j - 1) + "] = " +
                        turboflutter::detail::to_string_prec(rpm[j - 1]) + ")",
                    rpm[j]);
        try {
            models[j].validate();
        } catch (const InvalidArgument& e) {
            throw InvalidArgument(e, "models[" + std::to_string(j) + "]: ");
        }
        if (models[j].n_modes() != models[0].n_modes())
            throw InvalidArgument("models[" + std::to_string(j) + "] must have P = " +
                                  std::to_string(models[0].n_modes()) + " modes as models[0], got " +
                                  std::to_string(models[j].n_modes()));
        if ((models[j].damping.size() == 0) != (models[0].damping.size() == 0))
            throw InvalidArgument("models[" + std::to_string(j) +
                                  "].damping must be given for every rpm or for none");
    }
}

StructuralModel StructuralTable::at(double rpm_value) const {
    validate();
    require(std::isfinite(rpm_value) && rpm_value >= 0, "rpm", "finite and >= 0", rpm_value);
    if (rpm.size() == 1) return models[0];  // speed-independent structure
    require(rpm_value >= rpm.front() && rpm_value <= rpm.back(), "rpm",
            "within the tabulated range [" + turboflutter::detail::to_string_prec(rpm.front()) + ", " +
                turboflutter::detail::to_string_prec(rpm.back()) + "]",
            rpm_value);
    std::vector<double> x(rpm.size());
    for (size_t j = 0; j < rpm.size(); ++j) x[j] = rpm[j] * rpm[j];
    const Eigen::VectorXd w = natural_spline_weights(x, rpm_value * rpm_value);
    StructuralModel out;
    const auto p = models[0].n_modes();
    out.mass = Eigen::MatrixXd::Zero(p, p);
    out.stiffness = Eigen::MatrixXd::Zero(p, p);
    const bool damped = models[0].damping.size() != 0;
    if (damped) out.damping = Eigen::MatrixXd::Zero(p, p);
    for (size_t j = 0; j < rpm.size(); ++j) {
        out.mass += w(static_cast<Eigen::Index>(j)) * models[j].mass;
        out.stiffness += w(static_cast<Eigen::Index>(j)) * models[j].stiffness;
        if (damped) out.damping += w(static_cast<Eigen::Index>(j)) * models[j].damping;
    }
    out.mass = 0.5 * (out.mass + out.mass.transpose()).eval();
    out.stiffness = 0.5 * (out.stiffness + out.stiffness.transpose()).eval();
    try {
        out.validate();
    } catch (const InvalidArgument& e) {
        throw InvalidArgument(std::string("interpolated structural model at rpm = ") +
                              turboflutter::detail::to_string_prec(rpm_value) + " is invalid: " + e.what());
    }
    return out;
}

double cantilever_bending_shape(double xi) {
    require(std::isfinite(xi) && xi >= 0 && xi <= 1, "xi", "in [0, 1]", xi);
    // beta L of the first clamped-free mode: root of cos(b) cosh(b) = -1
    const double b = 1.8751040687119611;
    const double k = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b));
    auto f = [&](double x) {
        return std::cosh(b * x) - std::cos(b * x) - k * (std::sinh(b * x) - std::sin(b * x));
    };
    return f(xi) / f(1.0);
}

double cantilever_torsion_shape(double xi) {
    require(std::isfinite(xi) && xi >= 0 && xi <= 1, "xi", "in [0, 1]", xi);
    return std::sin(0.5 * kPi * xi);
}

}  // namespace turboflutter::flutter
