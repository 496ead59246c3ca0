// Benchmark of turboflutter::rotor against the three speed targets of the rotor issue:
//   1. all roots of a 24-blade, 1-DOF rotor                  <= 1 ms
//   2. all roots of a 120-blade, 4-DOF mistuned rotor        <= 1 s
//   3. 1000 Monte Carlo 24-blade rotors on two threads       <= 2 s
// Synthetic but realistic inputs (no cascade solve inside the timings): blade frequencies of a few
// hundred rad/s, a block-circulant aerodynamic stiffness of a few per cent of the structural one with
// influence coefficients decaying with blade distance, 3 % random stiffness mistuning.
//
// Usage: bench_rotor [repeats_small=200] [repeats_large=3] [mc_samples=1000] [threads=2]
#include "bench_machine.hpp"

#include <turboflutter/rotor.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace tr = turboflutter::rotor;
using cd = std::complex<double>;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Stacked per-wave aerodynamic stiffness: L_K decaying like 1/(1 + d^2), d the blade distance.
Eigen::MatrixXcd aero_waves(int n, int g, double scale, std::mt19937& rng) {
    std::normal_distribution<double> nd(0.0, 1.0);
    Eigen::MatrixXcd blocks(n * g, g);
    for (int K = 0; K < n; ++K) {
        const int d = std::min(K, n - K);
        for (int j = 0; j < g; ++j)
            for (int i = 0; i < g; ++i) blocks(K * g + i, j) = scale * cd(nd(rng), 0.3 * nd(rng)) / (1.0 + d * d);
    }
    // back to travelling-wave coefficients, so that A = influence_coefficients(l) is block-circulant
    return tr::travelling_wave_coefficients(tr::circulant_from_blocks(blocks), n);
}

}  // namespace

int main(int argc, char** argv) {
    const int reps_small = argc > 1 ? std::atoi(argv[1]) : 200;
    const int reps_large = argc > 2 ? std::atoi(argv[2]) : 3;
    const int mc_samples = argc > 3 ? std::atoi(argv[3]) : 1000;
    const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
    std::mt19937 rng(2024);
    std::printf("bench_rotor on %s\n", machine().c_str());
    std::printf("dense eigensolver: %s\n\n", tr::eigensolver_backend().c_str());

    // 1. 24 blades, one DOF (Table 2.1 blade).
    {
        const int n = 24;
        const Eigen::MatrixXd m = Eigen::MatrixXd::Constant(1, 1, 0.01), k = Eigen::MatrixXd::Constant(1, 1, 3364.0);
        const Eigen::MatrixXcd A = tr::influence_coefficients(aero_waves(n, 1, 150.0, rng));
        const Eigen::MatrixXd M = tr::block_diagonal(m, n);
        const Eigen::MatrixXd K = tr::block_diagonal(tr::mistune(k, tr::random_mistuning(n, 0.03, 1)));
        std::vector<double> t;
        double sink = 0.0;
        for (int r = 0; r < reps_small; ++r) {
            const auto t0 = Clock::now();
            const tr::FrozenResult res = tr::frozen_eigenvalues(M, K, A);
            t.push_back(seconds(t0, Clock::now()));
            sink += res.s(0).imag();
        }
        const double ms = 1e3 * median(t);
        std::printf("1. 24 blades x 1 DOF, all 24 roots:         %8.3f ms per rotor (median of %d)   target 1 ms: %.2f x %s\n",
                    ms, reps_small, ms / 1.0, ms <= 1.0 ? "(met)" : "(NOT met)");
        if (sink == 0.0) std::printf(" ");
    }

    // 2. 120 blades, 4 DOFs, mistuned.
    {
        const int n = 120, g = 4;
        Eigen::MatrixXd mb(g, g), kb = Eigen::MatrixXd::Zero(g, g);
        mb.setIdentity();
        mb(0, 1) = mb(1, 0) = 0.1;
        mb(2, 3) = mb(3, 2) = -0.05;
        const double w[g] = {300.0, 750.0, 1300.0, 2100.0};
        for (int i = 0; i < g; ++i) kb(i, i) = w[i] * w[i];
        const Eigen::MatrixXcd A = tr::influence_coefficients(aero_waves(n, g, 0.02 * w[0] * w[0], rng));
        const Eigen::MatrixXd M = tr::block_diagonal(mb, n);
        const Eigen::MatrixXd K = tr::block_diagonal(tr::mistune(kb, tr::random_mistuning(n, 0.03, 2)));
        std::vector<double> t, tv;
        for (int r = 0; r < reps_large; ++r) {
            auto t0 = Clock::now();
            const tr::FrozenResult res = tr::frozen_eigenvalues(M, K, A);
            t.push_back(seconds(t0, Clock::now()));
            if (!res.converged) std::printf("   (not converged: %s)\n", res.message.c_str());
        }
        {
            tr::FrozenOptions opt;
            opt.n_blades = n;
            opt.compute_vectors = true;
            const auto t0 = Clock::now();
            const tr::FrozenResult res = tr::frozen_eigenvalues(M, K, A, opt);
            tv.push_back(seconds(t0, Clock::now()));
            if (res.blade_vectors.cols() != n * g) return 1;
        }
        const double s = median(t);
        std::printf("2. 120 blades x 4 DOFs mistuned, 480 roots: %8.3f s (median of %d)             target 1 s: %.2f x %s\n",
                    s, reps_large, s / 1.0, s <= 1.0 ? "(met)" : "(NOT met)");
        std::printf("   with eigenvectors in the three coordinate systems: %.3f s\n", tv[0]);
    }

    // 3. Monte Carlo, 1000 rotors of 24 blades.
    {
        tr::MonteCarloParams p;
        p.mass_blade = Eigen::MatrixXd::Constant(1, 1, 0.01);
        p.stiffness_blade = Eigen::MatrixXd::Constant(1, 1, 3364.0);
        p.aero_stiffness = tr::influence_coefficients(aero_waves(24, 1, 150.0, rng));
        p.n_blades = 24;
        p.std_dev = 0.03;
        p.n_samples = mc_samples;
        p.seed = 7;
        p.threads = 1;
        auto t0 = Clock::now();
        const tr::MonteCarloResult r1 = tr::monte_carlo(p);
        const double s1 = seconds(t0, Clock::now());
        p.threads = threads;
        t0 = Clock::now();
        const tr::MonteCarloResult r2 = tr::monte_carlo(p);
        const double s2 = seconds(t0, Clock::now());
        const bool same = (r1.max_real - r2.max_real).cwiseAbs().maxCoeff() == 0.0;
        std::printf("3. Monte Carlo %d x 24 blades, %d threads:  %8.3f s (1 thread: %.3f s, speed-up %.2f)   target 2 s: %.2f x %s\n",
                    mc_samples, threads, s2, s1, s1 / s2, s2 / 2.0, s2 <= 2.0 ? "(met)" : "(NOT met)");
        std::printf("   results identical for 1 and %d threads: %s; unstable fraction %.3f, mean max Re s %.3f 1/s\n",
                    threads, same ? "yes" : "NO", r2.unstable_fraction, r2.mean_max_real);
    }
    return 0;
}
