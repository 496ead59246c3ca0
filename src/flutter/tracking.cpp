#include "turboflutter/flutter/tracking.hpp"

#include "turboflutter/core/error.hpp"
#include "flutter/common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace turboflutter::flutter {

double mac(const Eigen::Ref<const Eigen::VectorXcd>& a, const Eigen::Ref<const Eigen::VectorXcd>& b) {
    if (a.size() != b.size())
        throw InvalidArgument("mac: vectors must have the same length, got " + std::to_string(a.size()) + " and " +
                              std::to_string(b.size()));
    if (a.size() == 0) throw InvalidArgument("a must not be empty (mac of two vectors), got length 0");
    if (!a.allFinite() || !b.allFinite()) return 0.0;
    const double na = a.squaredNorm(), nb = b.squaredNorm();
    const double m = std::norm(a.dot(b)) / (na * nb);
    if (std::isfinite(m) && na * nb >= std::numeric_limits<double>::min() && std::isfinite(na * nb))
        return std::min(m, 1.0);
    // the squared norms over- or underflow: MAC is invariant to scaling either vector
    const double sa = a.cwiseAbs().maxCoeff(), sb = b.cwiseAbs().maxCoeff();
    if (!(sa > 0) || !(sb > 0)) return 0.0;
    const Eigen::VectorXcd as = a / sa, bs = b / sb;
    return std::min(std::norm(as.dot(bs)) / (as.squaredNorm() * bs.squaredNorm()), 1.0);
}

Eigen::MatrixXd mac_matrix(const Eigen::Ref<const Eigen::MatrixXcd>& reference,
                           const Eigen::Ref<const Eigen::MatrixXcd>& candidates) {
    Eigen::MatrixXd m(reference.cols(), candidates.cols());
    for (Eigen::Index i = 0; i < reference.cols(); ++i)
        for (Eigen::Index j = 0; j < candidates.cols(); ++j) m(i, j) = mac(reference.col(i), candidates.col(j));
    return m;
}

std::vector<int> assign_max(const Eigen::Ref<const Eigen::MatrixXd>& score) {
    const int n = static_cast<int>(score.rows());
    if (n < 1 || score.cols() != n)
        throw InvalidArgument("assign_max: score must be square n x n with n >= 1, got " +
                              std::to_string(score.rows()) + " x " + std::to_string(score.cols()));
    // Hungarian algorithm (potentials, O(n^3)) minimising cost = -score; 1-based arrays.
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0), minv(n + 1);
    std::vector<int> pcol(n + 1, 0), way(n + 1, 0);
    std::vector<char> used(n + 1);
    auto cost = [&](int i, int j) {
        const double s = score(i - 1, j - 1);
        return std::isfinite(s) ? -s : 0.0;
    };
    for (int i = 1; i <= n; ++i) {
        pcol[0] = i;
        int j0 = 0;
        std::fill(minv.begin(), minv.end(), inf);
        std::fill(used.begin(), used.end(), 0);
        do {
            used[j0] = 1;
            const int i0 = pcol[j0];
            double delta = inf;
            int j1 = 0;
            for (int j = 1; j <= n; ++j) {
                if (used[j]) continue;
                const double cur = cost(i0, j) - u[i0] - v[j];
                if (cur < minv[j]) {
                    minv[j] = cur;
                    way[j] = j0;
                }
                if (minv[j] < delta) {
                    delta = minv[j];
                    j1 = j;
                }
            }
            for (int j = 0; j <= n; ++j) {
                if (used[j]) {
                    u[pcol[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (pcol[j0] != 0);
        do {
            const int j1 = way[j0];
            pcol[j0] = pcol[j1];
            j0 = j1;
        } while (j0);
    }
    std::vector<int> perm(static_cast<size_t>(n));
    for (int j = 1; j <= n; ++j) perm[static_cast<size_t>(pcol[j] - 1)] = j - 1;
    return perm;
}

namespace {

// the vectors in the coordinates of the mass-weighted MAC (L^T v), or as they are
Eigen::MatrixXcd weighted(const PkResult& r, const Eigen::MatrixXcd& v) { return detail::mac_coordinates(r.mass_factor, v); }

// the (weighted) eigenvectors of IBPA i, `fallback` (weighted) columns where a root has none
Eigen::MatrixXcd vectors_of(const PkResult& r, int i, const Eigen::MatrixXcd& fallback) {
    Eigen::MatrixXcd v = fallback;
    for (int k = 0; k < r.n_modes; ++k) {
        const auto& e = r.root(i, k).eigenvector;
        if (e.size() == v.rows() && e.allFinite()) v.col(k) = weighted(r, e);
    }
    return v;
}

// relabel IBPA i of r against the (weighted) vectors prev
void relabel(PkResult& r, int i, const Eigen::MatrixXcd& prev) {
    const int p = r.n_modes;
    Eigen::MatrixXcd cand = Eigen::MatrixXcd::Zero(prev.rows(), p);
    for (int k = 0; k < p; ++k) {
        const auto& e = r.root(i, k).eigenvector;
        if (e.size() == prev.rows()) cand.col(k) = weighted(r, e);
    }
    const std::vector<int> perm = assign_max(mac_matrix(prev, cand));
    std::vector<PkRoot> old(r.roots.begin() + static_cast<long>(i) * p, r.roots.begin() + static_cast<long>(i + 1) * p);
    for (int k = 0; k < p; ++k) r.root(i, k) = old[static_cast<size_t>(perm[static_cast<size_t>(k)])];
}

}  // namespace

void track_ibpa(PkResult& result, const Eigen::Ref<const Eigen::MatrixXcd>& reference) {
    const int n = static_cast<int>(result.ibpa.size());
    if (n == 0 || result.n_modes == 0) return;
    if (reference.cols() != result.n_modes)
        throw InvalidArgument("track_ibpa: reference must have P = " + std::to_string(result.n_modes) + " columns, got " +
                              std::to_string(reference.cols()));
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return result.ibpa[a] < result.ibpa[b]; });
    Eigen::MatrixXcd prev = weighted(result, Eigen::MatrixXcd(reference));
    for (int i : order) {
        relabel(result, i, prev);
        prev = vectors_of(result, i, prev);
    }
}

void track_sweep(std::vector<PkResult>& sweep) {
    for (size_t j = 1; j < sweep.size(); ++j) {
        if (sweep[j].ibpa != sweep[0].ibpa || sweep[j].n_modes != sweep[0].n_modes ||
            sweep[j].roots.size() != sweep[0].roots.size())
            throw InvalidArgument("results[" + std::to_string(j) +
                                  "] must have the IBPAs and modes of results[0] (track_sweep follows each "
                                  "IBPA's modes from point to point)");
        for (int i = 0; i < static_cast<int>(sweep[j].ibpa.size()); ++i) {
            const Eigen::MatrixXcd fallback = Eigen::MatrixXcd::Identity(sweep[0].n_modes, sweep[0].n_modes);
            relabel(sweep[j], i, vectors_of(sweep[j - 1], i, fallback));
        }
    }
}

}  // namespace turboflutter::flutter
