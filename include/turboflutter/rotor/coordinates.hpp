#pragma once
/// \file coordinates.hpp
/// Conversions between individual-blade (q_i), travelling-wave (q_beta) and standing-wave (q_cs)
/// coordinates of a rotor of N blades with G DOFs each (conventions: fourier.hpp).
///
///   q_i = E q_beta            q_beta = E^* q_i                 (eq. 2.10)
///   q_i = P q_cs              q_cs   = D^{-1} P^T q_i          (eq. 2.55, 2.56, 2.63)
///   q_beta = E^* P q_cs       q_cs   = D^{-1} P^T E q_beta     (eq. 2.64)
///
/// Each input holds one vector per column (N*G rows, any number of columns; complex, as for
/// harmonic amplitudes or eigenvectors).  G is rows / N.  The transforms use an FFT over the blade
/// index (O(N log N) per vector, not the dense O(N^2) products); E^* P is applied in O(N): wave r
/// of q_beta is sqrt(N) (c_r - i s_r) / 2 and wave N - r is sqrt(N) (c_r + i s_r) / 2.
/// Throws InvalidArgument for n_blades < 1, a row count that is not a multiple of N, or
/// non-finite entries.

#include <Eigen/Core>

namespace turboflutter::rotor {

/// q_i = E q_beta.
Eigen::MatrixXcd blade_from_travelling(const Eigen::Ref<const Eigen::MatrixXcd>& q_travelling, int n_blades);
/// q_beta = E^* q_i.
Eigen::MatrixXcd travelling_from_blade(const Eigen::Ref<const Eigen::MatrixXcd>& q_blade, int n_blades);
/// q_i = P q_cs.
Eigen::MatrixXcd blade_from_standing(const Eigen::Ref<const Eigen::MatrixXcd>& q_standing, int n_blades);
/// q_cs = D^{-1} P^T q_i.
Eigen::MatrixXcd standing_from_blade(const Eigen::Ref<const Eigen::MatrixXcd>& q_blade, int n_blades);
/// q_beta = E^* P q_cs.
Eigen::MatrixXcd travelling_from_standing(const Eigen::Ref<const Eigen::MatrixXcd>& q_standing, int n_blades);
/// q_cs = D^{-1} P^T E q_beta.
Eigen::MatrixXcd standing_from_travelling(const Eigen::Ref<const Eigen::MatrixXcd>& q_travelling, int n_blades);

}  // namespace turboflutter::rotor
