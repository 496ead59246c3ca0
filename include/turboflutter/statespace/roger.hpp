#pragma once
/// \file roger.hpp
/// Roger's rational-function approximation of a frequency-domain aerodynamic matrix (theory
/// eq. 7.2):
///     H(lambda) ~ D0 + D1 (i lambda) + D2 (i lambda)^2 + sum_j A_j / (p_j + i lambda),
/// time factor exp(+i w t), lambda = w c / V, so that i lambda = s c / V is the non-dimensional
/// Laplace variable and each lag p_j > 0 is a stable aerodynamic state with time constant
/// c / (p_j V).  The coefficient matrices are real (H(-lambda) = conj H(lambda): a real
/// time-domain model).
///
/// Fit: linear least squares for the coefficients at given lags (the lambda = 0 sample's real part
/// weighted by `zero_weight`), the lags optimised by Levenberg-Marquardt (variable projection) in
/// log p within [0.01, 2] times the largest sampled lambda and at least a factor 1.5 apart; the
/// algorithm and why: docs/statespace.md.

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

namespace turboflutter::statespace {

/// Options of roger_fit.
struct RogerOptions {
    int n_lags = 2;              ///< number of lags, in [0, 12]
    std::vector<double> lags;    ///< starting lags (> 0, n_lags of them); empty: spread
                                 ///< geometrically over the sampled reduced frequencies
    bool fit_lags = true;        ///< optimise the lags (false: keep the starting lags)
    double zero_weight = 10.0;   ///< weight of the real part of a lambda = 0 sample, in [1, 1e6]
    double tol = 1e-10;          ///< relative change of the residual norm that stops the lag iteration
    int max_iter = 200;          ///< lag iterations, >= 1
    void validate() const;
};

/// A fitted approximation (see the file comment for the form and the conventions).
struct RogerFit {
    Eigen::MatrixXd D0, D1, D2;      ///< nh x nh
    std::vector<Eigen::MatrixXd> A;  ///< one nh x nh matrix per lag
    Eigen::VectorXd lags;            ///< p_j > 0, increasing
    double residual = 0.0;   ///< rms of |H - fit| over the samples and entries / rms of |H|
    double max_error = 0.0;  ///< max |H - fit| over the samples and entries / max |H|
    int iterations = 0;      ///< lag iterations performed
    bool converged = false;  ///< the lag iteration met tol (always true with fit_lags = false)
    std::string message;     ///< why not converged (empty otherwise)

    /// The approximation at reduced frequency lambda (any real value).
    Eigen::MatrixXcd evaluate(double reduced_frequency) const;
    int size() const { return static_cast<int>(D0.rows()); }
};

/// Fits samples H_k = H(lambda_k) (each nh x nh, all the same size) at distinct reduced
/// frequencies lambda_k >= 0.  Needs at least as many real equations as unknowns per entry
/// (2 n_samples >= 3 + n_lags).  Throws InvalidArgument for bad input.
RogerFit roger_fit(const Eigen::Ref<const Eigen::VectorXd>& reduced_frequency,
                   const std::vector<Eigen::MatrixXcd>& samples, const RogerOptions& options = {});

}  // namespace turboflutter::statespace
