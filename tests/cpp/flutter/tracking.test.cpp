#include <catch2/catch.hpp>

#include "turboflutter/flutter.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <random>

using namespace turboflutter::flutter;

TEST_CASE("assign_max finds the best one-to-one assignment (brute force check)", "[flutter][tracking]") {
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 1; n <= 6; ++n)
        for (int trial = 0; trial < 20; ++trial) {
            Eigen::MatrixXd s(n, n);
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) s(i, j) = u(gen);
            std::vector<int> perm(static_cast<size_t>(n));
            std::iota(perm.begin(), perm.end(), 0);
            double best = -1;
            do {
                double t = 0;
                for (int i = 0; i < n; ++i) t += s(i, perm[static_cast<size_t>(i)]);
                best = std::max(best, t);
            } while (std::next_permutation(perm.begin(), perm.end()));
            const std::vector<int> a = assign_max(s);
            double t = 0;
            std::vector<int> used(static_cast<size_t>(n), 0);
            for (int i = 0; i < n; ++i) {
                t += s(i, a[static_cast<size_t>(i)]);
                used[static_cast<size_t>(a[static_cast<size_t>(i)])]++;
            }
            CHECK(t == Approx(best).epsilon(1e-12));
            for (int c : used) CHECK(c == 1);
        }
}

TEST_CASE("MAC is phase and scale invariant and one for parallel vectors", "[flutter][tracking]") {
    Eigen::VectorXcd a(3), b(3);
    a << std::complex<double>(1, 2), 3.0, std::complex<double>(0, -1);
    b = a * std::complex<double>(-0.3, 2.0);
    CHECK(mac(a, b) == Approx(1.0));
    Eigen::VectorXcd e0 = Eigen::VectorXcd::Zero(3), e1 = Eigen::VectorXcd::Zero(3);
    e0(0) = 1.0;
    e1(1) = 1.0;
    CHECK(mac(e0, e1) == 0.0);
    CHECK(mac(e0, Eigen::VectorXcd::Zero(3)) == 0.0);
}
