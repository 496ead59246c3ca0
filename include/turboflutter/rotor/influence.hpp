#pragma once
/// \file influence.hpp
/// Aerodynamic influence coefficients L of a tuned rotor from the travelling-wave coefficients
/// l(sigma_n), and back (eq. 2.13-2.15, 2.33).  Conventions: fourier.hpp.
///
/// Travelling-wave coefficients are given per wave n = 0..N-1 (sigma_n = 2 pi n / N) as "stacked
/// blocks": an (N*G) x G matrix whose block n (rows n*G .. n*G+G-1) is the G x G coefficient
/// matrix l_n (for G = 1 simply the column of the N values l_n).  Row = force DOF, column = motion
/// DOF: the load on a rotor vibrating in wave n with amplitude u per blade is l_n u per blade.
///
/// L = E diag(l_n) E^* (block form for G > 1, blade-major) is block-circulant: block (j, k) is
/// L_{(j - k) mod N}, the load on blade j due to unit motion of blade k, with
///   L_K = (1/N) sum_n l_n exp(+i 2 pi K n / N),   l_n = sum_K L_K exp(-i 2 pi K n / N).
/// So L_0 is the self term of one blade, L_1 the load on blade j + 1 due to blade j.  The sums are
/// evaluated by FFT (O(G^2 N log N)); filling the dense L is O(G^2 N^2).

#include <Eigen/Core>

namespace turboflutter::rotor {

/// The N influence blocks L_K (K = 0..N-1) as stacked blocks ((N*G) x G), eq. 2.14 blockwise.
/// l: stacked travelling-wave coefficients; N = l.rows() / l.cols().
/// Throws InvalidArgument unless l is non-empty with rows a multiple of cols, and finite.
Eigen::MatrixXcd influence_blocks(const Eigen::Ref<const Eigen::MatrixXcd>& l);

/// The block-circulant N*G x N*G influence-coefficient matrix L = E diag(l_n) E^* (eq. 2.13, 2.33).
Eigen::MatrixXcd influence_coefficients(const Eigen::Ref<const Eigen::MatrixXcd>& l);

/// The block-circulant matrix with block (j, k) = L_{(j - k) mod N} from stacked blocks L_K.
Eigen::MatrixXcd circulant_from_blocks(const Eigen::Ref<const Eigen::MatrixXcd>& blocks);

/// Travelling-wave coefficients (stacked, (N*G) x G) of an N*G x N*G influence matrix:
/// the diagonal blocks of E^* L E, i.e. l_n = sum_K Lbar_K exp(-i 2 pi K n / N) with Lbar_K the
/// mean of the N blocks on block-diagonal K of L.  Exact inverse of influence_coefficients() for a
/// block-circulant L; for any other L the projection onto the block-circulant matrices (see
/// circulant_deviation()).  Throws InvalidArgument for a non-square L, N not dividing its size,
/// or non-finite entries.
Eigen::MatrixXcd travelling_wave_coefficients(const Eigen::Ref<const Eigen::MatrixXcd>& L, int n_blades);

/// ||L - C(L)||_F / ||L||_F with C(L) the block-circulant projection used by
/// travelling_wave_coefficients(): 0 (to rounding) for a tuned rotor's L.  0 for L = 0.
double circulant_deviation(const Eigen::Ref<const Eigen::MatrixXcd>& L, int n_blades);

}  // namespace turboflutter::rotor
