#include "cascade/collocation.hpp"
#include "core/constants.hpp"

#include <cmath>
#include <map>
#include <mutex>

namespace turboflutter::cascade::detail {

namespace {
using ::turboflutter::detail::kPi;

std::shared_ptr<const Collocation> build(int n) {
    auto c = std::make_shared<Collocation>();
    c->n_points = n;
    c->x.resize(n);
    c->xp.resize(n);
    c->weight.resize(n);
    Eigen::VectorXd psi(n), eps(n);
    for (int l = 0; l < n; ++l) {
        psi[l] = kPi * l / n;
        c->x[l] = 0.5 * (1.0 - std::cos(psi[l]));
        c->weight[l] = (l == 0 ? 0.5 : 1.0) * kPi / n;
    }
    for (int m = 0; m < n; ++m) {
        eps[m] = kPi * (2.0 * m + 1.0) / (2.0 * n);
        c->xp[m] = 0.5 * (1.0 - std::cos(eps[m]));
    }
    // Exact integration of log|cos psi - cos eps_m| g(psi) for g interpolated by the cosine
    // series through the n + 1 nodes psi_l (g = 0 at the trailing edge): DCT-I coefficients
    // g_k = (2/n) sum'' g_l cos(k psi_l), halved at k = 0 and k = n, and
    // int_0^pi log|cos psi - cos eps| cos(k psi) dpsi = -pi cos(k eps)/k (k >= 1), -pi log 2 (k = 0).
    // W(m, l) = sum_k A(m, k) B(k, l): A(m, k) = c_k (2/n) L_k(eps_m), B(k, l) = h_l cos(k psi_l)
    // (O(n^2) cosines and one matrix product)
    Eigen::MatrixXd A(n, n + 1), B(n + 1, n);
    for (int k = 0; k <= n; ++k) {
        const double ck = (k == 0 || k == n) ? 0.5 : 1.0;
        for (int m = 0; m < n; ++m) {
            const double Lk = k == 0 ? -kPi * std::log(2.0) : -kPi / k * std::cos(k * eps[m]);
            A(m, k) = ck * (2.0 / n) * Lk;
        }
        for (int l = 0; l < n; ++l) B(k, l) = (l == 0 ? 0.5 : 1.0) * std::cos(k * psi[l]);
    }
    const Eigen::MatrixXd W = A * B;
    c->log_correction.resize(n, n);
    for (int m = 0; m < n; ++m)
        for (int l = 0; l < n; ++l)
            c->log_correction(m, l) =
                W(m, l) / c->weight[l] - std::log(std::abs(std::cos(psi[l]) - std::cos(eps[m])));
    return c;
}
}  // namespace

std::shared_ptr<const Collocation> collocation(int n_points) {
    static std::mutex mutex;
    static std::map<int, std::shared_ptr<const Collocation>> cache;
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(n_points);
        if (it != cache.end()) return it->second;
    }
    auto c = build(n_points);  // outside the lock (two threads may build the same set: identical)
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(n_points);
    if (it != cache.end()) return it->second;
    if (cache.size() < 64) cache[n_points] = c;
    return c;
}

}  // namespace turboflutter::cascade::detail
