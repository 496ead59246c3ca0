#pragma once
// Helpers shared by the rotor tests (not a test file itself).
#include <Eigen/Dense>

#include <algorithm>
#include <complex>
#include <limits>
#include <random>
#include <vector>

namespace rotor_test {

using cdouble = std::complex<double>;

// Largest distance |a_k - b_pi(k)| / max|b| over a greedy nearest-neighbour matching of two root
// sets of equal size (each root of a is matched to the closest unmatched root of b).
inline double max_matched_distance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
    if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
    std::vector<bool> used(static_cast<std::size_t>(b.size()), false);
    double worst = 0.0;
    const double scale = std::max(1e-300, b.cwiseAbs().maxCoeff());
    for (Eigen::Index i = 0; i < a.size(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        Eigen::Index jbest = -1;
        for (Eigen::Index j = 0; j < b.size(); ++j)
            if (!used[static_cast<std::size_t>(j)] && std::abs(a(i) - b(j)) < best) {
                best = std::abs(a(i) - b(j));
                jbest = j;
            }
        used[static_cast<std::size_t>(jbest)] = true;
        worst = std::max(worst, best / scale);
    }
    return worst;
}

inline Eigen::MatrixXcd random_complex(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng) {
    std::normal_distribution<double> nd(0.0, 1.0);
    Eigen::MatrixXcd m(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
        for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = cdouble(nd(rng), nd(rng));
    return m;
}

// Symmetric positive definite G x G matrix with eigenvalues spread over [lo, hi].
inline Eigen::MatrixXd random_spd(Eigen::Index g, double lo, double hi, std::mt19937& rng) {
    std::normal_distribution<double> nd(0.0, 1.0);
    Eigen::MatrixXd a(g, g);
    for (Eigen::Index j = 0; j < g; ++j)
        for (Eigen::Index i = 0; i < g; ++i) a(i, j) = nd(rng);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
    const Eigen::MatrixXd q = qr.householderQ();
    Eigen::VectorXd d(g);
    for (Eigen::Index k = 0; k < g; ++k) d(k) = g == 1 ? lo : lo + (hi - lo) * double(k) / double(g - 1);
    return q * d.asDiagonal() * q.transpose();
}

}  // namespace rotor_test
