#pragma once
/// \file checks.hpp
/// Internal input checks of turboflutter::rotor (throw turboflutter::InvalidArgument).

#include "turboflutter/core/error.hpp"

#include <Eigen/Core>

#include <string>

namespace turboflutter::rotor::detail {

inline std::string shape(Eigen::Index rows, Eigen::Index cols) {
    return std::to_string(rows) + " x " + std::to_string(cols);
}

/// n_blades >= 1 (and <= a sane bound so that N*G fits comfortably).
inline void require_n_blades(int n_blades, const std::string& name = "n_blades") {
    if (n_blades < 1 || n_blades > 1000000)
        throw InvalidArgument(name + " must be an integer in [1, 1000000], got " + std::to_string(n_blades));
}

inline void require_dofs(int dofs, const std::string& name = "dofs") {
    if (dofs < 1 || dofs > 100000)
        throw InvalidArgument(name + " must be an integer in [1, 100000], got " + std::to_string(dofs));
}

/// Every entry finite (real or complex matrices).
template <class Derived>
void require_finite(const Eigen::MatrixBase<Derived>& a, const std::string& name) {
    for (Eigen::Index j = 0; j < a.cols(); ++j)
        for (Eigen::Index i = 0; i < a.rows(); ++i) {
            const auto v = a(i, j);
            if (!std::isfinite(std::real(v)) || !std::isfinite(std::imag(v)))
                throw InvalidArgument(name + " must have finite entries, got a non-finite value at (" +
                                      std::to_string(i) + ", " + std::to_string(j) + ")");
        }
}

template <class Derived>
void require_shape(const Eigen::MatrixBase<Derived>& a, Eigen::Index rows, Eigen::Index cols,
                   const std::string& name, const std::string& what) {
    if (a.rows() != rows || a.cols() != cols)
        throw InvalidArgument(name + " must be " + what + " (" + shape(rows, cols) + "), got " +
                              shape(a.rows(), a.cols()));
}

template <class Derived>
void require_square(const Eigen::MatrixBase<Derived>& a, const std::string& name) {
    if (a.rows() != a.cols() || a.rows() == 0)
        throw InvalidArgument(name + " must be a non-empty square matrix, got " + shape(a.rows(), a.cols()));
}

/// Number of blades N divides the number of rows; returns G = rows / N.
inline int dofs_from_rows(Eigen::Index rows, int n_blades, const std::string& name) {
    require_n_blades(n_blades);
    if (rows < n_blades || rows % n_blades != 0)
        throw InvalidArgument(name + " must have N*G rows with N = n_blades = " + std::to_string(n_blades) +
                              " and an integer G >= 1, got " + std::to_string(rows) + " rows");
    return static_cast<int>(rows / n_blades);
}

/// Real structural matrices mass<suffix>, stiffness<suffix>, damping<suffix>: square, equal sizes,
/// finite (damping may be empty).
inline void check_structure(const Eigen::Ref<const Eigen::MatrixXd>& mass, const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                            const Eigen::Ref<const Eigen::MatrixXd>& damping, const std::string& suffix) {
    const std::string prefix = "mass" + suffix;
    require_square(mass, prefix);
    const Eigen::Index n = mass.rows();
    const std::string what = "a square " + std::to_string(n) + " x " + std::to_string(n) + " matrix";
    require_shape(stiffness, n, n, "stiffness" + suffix, what + " like " + prefix);
    if (damping.size() > 0) require_shape(damping, n, n, "damping" + suffix, what + " like " + prefix + " (or empty)");
    require_finite(mass, prefix);
    require_finite(stiffness, "stiffness" + suffix);
    if (damping.size() > 0) require_finite(damping, "damping" + suffix);
}

}  // namespace turboflutter::rotor::detail
