#pragma once
/// \file special.hpp
/// Special functions used by the cascade kernel series (internal).

#include <complex>
#include <vector>

namespace turboflutter::cascade::detail {

/// Bernoulli numbers B_0 .. B_n (B_1 = -1/2), from B_2k = (-1)^(k+1) 2 (2k)! zeta(2k) / (2 pi)^(2k).
const std::vector<double>& bernoulli_numbers();  // n = 96

/// Bernoulli polynomial B_n(x), n <= 95.
double bernoulli_polynomial(int n, double x);

/// Hurwitz zeta zeta(s, a) = sum_{k>=0} (k + a)^(-s) for integer s >= 2 and a > 0 (Euler-Maclaurin).
double hurwitz_zeta(int s, double a);

/// Digamma psi(x) for x > 0.
double digamma(double x);

}  // namespace turboflutter::cascade::detail
