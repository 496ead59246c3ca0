#pragma once
/// \file collocation.hpp
/// Collocation points and quadrature of the cascade integral equation (internal).
///
/// Vortices at x_l = (1 - cos psi_l)/2, psi_l = pi l / Np (l = 0..Np-1; the trailing edge
/// psi = pi carries no vortex: Kutta condition); upwash points x'_m = (1 - cos eps_m)/2,
/// eps_m = pi (2m + 1) / (2 Np) (eq. 3.82-3.83).  With vortex strengths
/// Gamma_l = w_l gamma(psi_l) sin(psi_l) / 2 (w_l = pi/Np, half at the leading edge) the
/// interlaced sets integrate the Cauchy part of the kernel exactly for the cosine series of
/// gamma sin(psi).  The logarithmic part D(z) log|z| is integrated exactly through the
/// Chebyshev expansion log|cos psi - cos eps| = -log 2 - 2 sum_k cos(k psi) cos(k eps) / k:
/// `log_correction(m, l)` is added, times D(z_ml), to the kernel matrix.

#include <Eigen/Core>
#include <memory>

namespace turboflutter::cascade::detail {

struct Collocation {
    int n_points = 0;
    Eigen::VectorXd x;       ///< vortex positions (chords from the LE)
    Eigen::VectorXd xp;      ///< upwash (collocation) positions
    Eigen::VectorXd weight;  ///< w_l
    Eigen::MatrixXd log_correction;  ///< W^log_ml / w_l - log|cos psi_l - cos eps_m|
};

/// Cached, thread-safe.
std::shared_ptr<const Collocation> collocation(int n_points);

}  // namespace turboflutter::cascade::detail
