#pragma once
/// \file fourier.hpp
/// Transformation matrices between the three rotor formulations (theory, chapter 2):
/// individual-blade coordinates q_i, travelling-wave coordinates q_beta and standing-wave
/// coordinates q_cs.
///
/// Conventions (shared by every header of turboflutter::rotor):
/// - time factor exp(+i w t); a root s of the rotor problem means a motion exp(s t), s ~ i w;
/// - N blades numbered m = 0..N-1 in the direction of the blade-row axis eta; the inter-blade
///   phase angle of travelling wave n is sigma_n = 2 pi n / N (n = 0..N-1, so sigma in [0, 2 pi)),
///   and in wave n blade m leads blade 0 by m sigma_n: q_m = q_0 exp(i m sigma_n).  This is the
///   LINSUB convention of turboflutter::cascade (whose ibpa is the same angle wrapped to (-pi, pi]);
/// - G degrees of freedom per blade.  Every vector of the whole rotor is blade-major, eq. 2.60:
///   entry m*G + g is DOF g of blade m; travelling-wave vectors (eq. 2.61) have entry n*G + g for
///   wave n; standing-wave vectors (eq. 2.62) have entry j*G + g for standing-wave column j, the
///   columns being ordered c_0, c_1, s_1, c_2, s_2, ... and ending with c_{N/2} (N even) or
///   s_{(N-1)/2} (N odd), eq. 2.52-2.54.
/// - q_i = E q_beta, q_i = P q_cs, q_beta = E^* P q_cs (eq. 2.10, 2.55, 2.63, 2.64), with the
///   block forms E (x) I_G and P (x) I_G for G > 1 (eq. 2.22, 2.58).

#include <Eigen/Core>

#include <complex>
#include <vector>

namespace turboflutter::rotor {

using cdouble = std::complex<double>;

/// Inter-blade phase angle sigma_n = 2 pi n / N [rad] (any integer n; not wrapped).
/// Throws InvalidArgument unless n_blades >= 1.
double ibpa(int n, int n_blades);

/// All N inter-blade phase angles sigma_n = 2 pi n / N, n = 0..N-1, in [0, 2 pi) [rad].
Eigen::VectorXd ibpa_values(int n_blades);

/// Fourier matrix E (eq. 2.8): E(k, l) = exp(i 2 pi k l / N) / sqrt(N), complex unitary
/// (E E^* = E^* E = I, eq. 2.9).  Column n is travelling wave n (blade k of it has phase k sigma_n).
/// With dofs = G > 1 the block form E (x) I_G of eq. 2.22 (N G x N G, blade-major).
/// Throws InvalidArgument unless n_blades >= 1 and dofs >= 1.
Eigen::MatrixXcd fourier_matrix(int n_blades, int dofs = 1);

/// Standing-wave matrix P (eq. 2.52-2.54), real N x N: column 0 is cos(0) = 1, then the pairs
/// cos(k r 2pi/N), sin(k r 2pi/N) for r = 1, 2, ..., and the last column cos(k pi) = (-1)^k for
/// N even.  Row k is blade k.  With dofs = G > 1 the block form P (x) I_G (eq. 2.58).
Eigen::MatrixXd standing_wave_matrix(int n_blades, int dofs = 1);

/// Diagonal of D = P^T P (eq. 2.56, 2.57, 2.59): N for the columns c_0 and (N even) c_{N/2},
/// N/2 for the others; repeated G times per column for dofs = G.  P^{-1} = D^{-1} P^T.
Eigen::VectorXd standing_wave_scale(int n_blades, int dofs = 1);

/// One column of the standing-wave matrix: harmonic r (0..N/2) and whether it is the sine column.
struct StandingWaveColumn {
    int harmonic = 0;   ///< r: the column is cos(k r 2 pi / N) or sin(k r 2 pi / N)
    bool sine = false;  ///< true for s_r, false for c_r
};

/// The N columns of P in order (c_0, c_1, s_1, ...), see standing_wave_matrix().
std::vector<StandingWaveColumn> standing_wave_columns(int n_blades);

/// Permutation T of eq. 2.26-2.27 (real 0/1, T^T T = T T^T = I) for N blades, M spanwise stations
/// and G DOFs per station:  q_station_major = T q_blade_major, where blade-major (the rotor order
/// of this library) has entry (m_blade * M + station) * G + g and station-major (the order of a
/// strip theory, all blades of one station together) has entry (station * N + m_blade) * G + g.
Eigen::MatrixXd permutation_matrix(int n_blades, int n_stations, int dofs_per_station = 1);

}  // namespace turboflutter::rotor
