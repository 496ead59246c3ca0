#pragma once
/// \file fft.hpp
/// Internal: discrete Fourier transform over the blade (or wave) index of blade-major data.

#include <Eigen/Core>

#include <complex>

namespace turboflutter::rotor::detail {

/// y = sum over blocks: for x with N*G rows (block k = rows k*G .. k*G+G-1) and any number of
/// columns, returns y with block n = sum_k block_k(x) * exp(sign * i 2 pi k n / N), sign = +1 or -1,
/// unscaled.  O(N log N) per sequence (mixed-radix FFT).
Eigen::MatrixXcd dft_blocks(const Eigen::Ref<const Eigen::MatrixXcd>& x, int n_blades, int sign);

}  // namespace turboflutter::rotor::detail
