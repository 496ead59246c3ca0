#pragma once
/// \file smith_common.hpp
/// Helpers shared by the Smith-kernel sources (internal): constants of the summation, power-series
/// arithmetic, exp(z) - 1, the Chebyshev cosine table and the per-thread round-robin cache.

#include <cmath>
#include <complex>
#include <vector>

#include "cascade/smith_kernel.hpp"
#include "core/constants.hpp"

namespace turboflutter::cascade::detail::smith_common {

using ::turboflutter::detail::kPi;
using ::turboflutter::detail::kTwoPi;
inline constexpr cdouble kI(0.0, 1.0);
// The window of exact harmonics reaches kWindowRadii acoustic radii (10 and 8 were measured: no
// faster); the asymptotic order the tail then needs, ceil(38 / log(kWindowRadii)) = 14, is below
// the order kept by the lambda = 1 cache.  From series_tol 1e-11 on the shorter asymptotic series
// make a window of kLooseWindowRadii cheaper (Table 6.1 p-k sweep at 1e-7: 2.4 % fewer
// instructions).
inline constexpr double kWindowRadii = 16.0;
inline constexpr double kLooseWindowRadii = 10.0;
inline constexpr int kMaxAsymOrder = 14;

// Truncated power series in u of length L.
using Series = std::vector<cdouble>;

// exp(z) - 1 without cancellation for small |z|
inline cdouble cexpm1(cdouble z) {
    const double x = z.real(), y = z.imag();
    const double sh = std::sin(0.5 * y);
    return {std::expm1(x) * std::cos(y) - 2.0 * sh * sh, std::exp(x) * std::sin(y)};
}

// cos(pi k (j + 1/2) / N) at [k N + j] = T_k at the Chebyshev nodes of the first kind (per thread)
inline const std::vector<double>& chebyshev_cos(int N) {
    thread_local std::vector<std::vector<double>> cache;
    if (static_cast<int>(cache.size()) <= N) cache.resize(static_cast<std::size_t>(N) + 1);
    auto& c = cache[static_cast<std::size_t>(N)];
    if (c.empty()) {
        c.resize(static_cast<std::size_t>(N) * N);
        for (int k = 0; k < N; ++k)
            for (int j = 0; j < N; ++j) c[static_cast<std::size_t>(k) * N + j] = std::cos(kPi * k * (j + 0.5) / N);
    }
    return c;
}

// Look-up in a small per-thread round-robin cache: the first entry with match(e), else the next
// slot refilled by fill(e) (the entries are functions of their keys: results do not depend on the
// cache state).
template <class Entry, int N, class Match, class Fill>
const Entry& cache_lookup(Entry (&cache)[N], int& next, Match match, Fill fill) {
    for (const Entry& e : cache)
        if (match(e)) return e;
    Entry& e = cache[next];
    next = (next + 1) % N;
    fill(e);
    return e;
}

inline Series mul(const Series& a, const Series& b) {
    const std::size_t L = a.size();
    Series r(L, 0.0);
    for (std::size_t i = 0; i < L; ++i) {
        if (a[i] == 0.0) continue;
        for (std::size_t j = 0; i + j < L; ++j) r[i + j] += a[i] * b[j];
    }
    return r;
}

inline Series inv(const Series& a) {
    const std::size_t L = a.size();
    Series r(L, 0.0);
    r[0] = 1.0 / a[0];
    for (std::size_t n = 1; n < L; ++n) {
        cdouble acc = 0.0;
        for (std::size_t k = 1; k <= n; ++k) acc += a[k] * r[n - k];
        r[n] = -acc / a[0];
    }
    return r;
}

}  // namespace turboflutter::cascade::detail::smith_common
