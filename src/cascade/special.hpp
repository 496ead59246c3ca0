#pragma once
/// \file special.hpp
/// Special functions used by the cascade kernel series (internal).

#include <complex>
#include <cstddef>
#include <vector>

namespace turboflutter::cascade::detail {

/// Bernoulli numbers B_0 .. B_n (B_1 = -1/2), from B_2k = (-1)^(k+1) 2 (2k)! zeta(2k) / (2 pi)^(2k).
const std::vector<double>& bernoulli_numbers();  // n = 96

/// Bernoulli polynomial B_n(x), n <= 95.
double bernoulli_polynomial(int n, double x);

/// Hurwitz zeta zeta(s, a) = sum_{k>=0} (k + a)^(-s) for integer s >= 2 and a > 0 (Euler-Maclaurin).
double hurwitz_zeta(int s, double a);

/// zeta(s, a) for every s = 2 .. s_max (out[s - 2]), one Euler-Maclaurin pass without pow.
void hurwitz_zeta_range(int s_max, double a, double* out);

/// B_0(x) .. B_n(x) (out[0..n]), n <= 95.
void bernoulli_polynomials(int n, double x, double* out);

/// out[i] = exp(re[i] + i im[i]) for n arguments (split real/imaginary arrays), vectorised
/// (AVX2/FMA where the CPU has it).  Relative error a few ulp for re <= 709 and |im| <= 1e5
/// (otherwise, or for NaN, the whole call falls back to std::exp); results for re < -708 are
/// flushed to zero.  The outputs must not alias the inputs.
void cexp_many(const double* re, const double* im, std::size_t n, double* out_re, double* out_im);

/// Digamma psi(x) for x > 0.
double digamma(double x);

}  // namespace turboflutter::cascade::detail
