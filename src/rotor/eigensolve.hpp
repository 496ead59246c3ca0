#pragma once
/// \file eigensolve.hpp
/// Internal: roots of the quadratic eigenproblem det(s^2 M + s C + K - A) = 0 (dense).

#include <Eigen/Core>

#include <complex>
#include <string>

namespace turboflutter::rotor::detail {

struct QuadraticRoots {
    Eigen::VectorXcd s;        ///< n roots, Im s >= 0, sorted by ascending Im s then Re s
    Eigen::MatrixXcd vectors;  ///< n x n right eigenvectors (unit 2-norm, largest entry real > 0), if asked
    bool converged = true;
    std::string message;
};

/// Roots with Im s >= 0 of det(s^2 M + s C + F) = 0 with F = K - A (n x n complex), M symmetric
/// positive definite (checked: InvalidArgument naming `mass_name`), C empty or all zero for no
/// damping.  Undamped: the eigenvalues mu of M^{-1} F give s = i sqrt(mu) (principal root; a
/// zero-frequency pair returns the root with Re s >= 0).  Damped: the n roots of largest Im s of
/// the 2n x 2n companion form (zero-frequency ties: the larger Re s first).
/// The scaled matrices M^-1 F and M^-1 C must be finite with max |entry| 0 or in [1e-290, 1e300]
/// (checked before the eigensolver: InvalidArgument naming `mass_name`, `force_name` (what F is
/// made of, in the caller's terms) and `damping_name`); non-finite roots give converged = false.
QuadraticRoots quadratic_roots(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::MatrixXd>& C,
                               const Eigen::Ref<const Eigen::MatrixXcd>& F, bool compute_vectors,
                               const std::string& mass_name = "mass",
                               const std::string& force_name = "stiffness - aero_stiffness",
                               const std::string& damping_name = "damping");

/// Throws InvalidArgument naming `name` unless M is symmetric (to 1e-10 relative) and positive definite.
void require_spd(const Eigen::Ref<const Eigen::MatrixXd>& M, const std::string& name);

}  // namespace turboflutter::rotor::detail
