// Benchmark of turboflutter::forced against the speed targets of the forced-response issue:
//   1. tuned response of the Table 6.1 rotor over 500 frequencies, 1 thread        <= 50 ms
//   2. 120-blade x 4-mode mistuned sweep over 500 frequencies, k = 3 neighbours:
//      sparse (SuiteSparse UMFPACK) at least 10x faster than dense
// 1 times the whole call (cascade solves, p-k stability check at the forcing IBPA, solves). 2 times
// the solves from precomputed aerodynamics (sweep_aero: it does not depend on the solver); the dense
// path is timed on every `stride`-th frequency (its 480 x 480 LU would take most of a minute over
// all 500) and the sparse one on the same frequencies and on all 500; both solve the same truncated
// system, whose agreement is printed.
//
// Usage: bench_forced [repeats=5] [stride=20]
#include "../tests/cpp/fixtures/compressor_rotor.hpp"

#include "bench_machine.hpp"

#include <turboflutter/forced.hpp>
#include <turboflutter/rotor/mistuning.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <time.h>
#include <unistd.h>

namespace fo = turboflutter::forced;
namespace fl = turboflutter::flutter;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// CPU time of the calling thread [s] (on a loaded shared VM the wall time includes waiting for a core)
double thread_cpu() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::vector<double> linspace(double a, double b, int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
    return v;
}

// A 4-mode blade of two strips on a 120-blade row (bending, torsion, 2nd bending, 2nd torsion).
fl::BladeModel blade_120() {
    fl::BladeModel b;
    for (int m = 0; m < 2; ++m) {
        fl::Strip s;
        s.chord = 0.06;
        s.span = 0.05;
        s.gap_chord = 0.9 + 0.1 * m;
        s.stagger = 0.6 + 0.1 * m;
        s.mach = 0.5 + 0.1 * m;
        s.velocity = 170.0 + 30.0 * m;
        s.density = 1.1;
        s.pitch_axis = 0.45;
        Eigen::MatrixXd u(2, 4);
        const double x = 0.6 + 0.4 * m;
        u << x * x, 0.05, std::sin(3.0 * x), 0.02, 0.0, x, 0.0, std::sin(2.5 * x);
        s.mode_shape = u;
        b.strips.push_back(s);
    }
    Eigen::VectorXd mass(4), f(4), zeta(4);
    mass << 0.02, 2e-5, 0.02, 2e-5;
    f << 400.0, 900.0, 1500.0, 2300.0;
    zeta.setConstant(0.002);
    b.structure = fl::modal_structure(mass, f, zeta);
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const int stride = argc > 2 ? std::max(1, std::atoi(argv[2])) : 20;
    std::printf("bench_forced on %s\n", machine().c_str());

    // 1. tuned Table 6.1 rotor, EO 7 (7 upstream vanes), 500 frequencies over both modes
    fo::ForcedProblem t;
    t.blade = table61::model();
    t.n_blades = table61::kBlades;
    t.ibpa = fo::engine_order_ibpa(7, t.n_blades, fo::rotation_direction(t.blade));
    for (const auto& s : t.blade.strips) t.excitation.vorticity.emplace_back(8.0 * std::sin(s.stagger), 0.0);
    const std::vector<double> f1 = linspace(600.0, 2200.0, 500);
    std::vector<double> full, nocheck, cpu;
    fo::ForcedResult rt;
    for (int r = 0; r < repeats; ++r) {
        const double c0 = thread_cpu();
        auto a = Clock::now();
        rt = fo::response(t, f1);
        auto b = Clock::now();
        cpu.push_back(thread_cpu() - c0);
        fo::ForcedOptions o;
        o.check_stability = false;
        const fo::ForcedResult r2 = fo::response(t, f1, o);
        auto c = Clock::now();
        full.push_back(seconds(a, b));
        nocheck.push_back(seconds(b, c));
    }
    std::sort(full.begin(), full.end());
    std::sort(nocheck.begin(), nocheck.end());
    std::sort(cpu.begin(), cpu.end());
    std::printf("1. tuned Table 6.1 rotor, 500 frequencies 600-2200 Hz, 10 strips, 1 thread (%d runs):\n", repeats);
    std::printf("   whole call: wall min %.1f ms, median %.1f ms, thread CPU min %.1f ms (target <= 50 ms); without the "
                "p-k stability check: wall min %.1f ms; %ld cascade solves (%d Chebyshev samples per piece, checked "
                "error %.1e)\n",
                1e3 * full.front(), 1e3 * full[full.size() / 2], 1e3 * cpu.front(), 1e3 * nocheck.front(),
                rt.cascade_solves, rt.aero_samples, rt.aero_interpolation_error);

    // 2. 120 blades x 4 modes, mistuned, k = 3
    if (!fo::sparse_available()) {
        std::printf("2. skipped: this build has no SuiteSparse (sparse_available() is false)\n");
        return 0;
    }
    fo::ForcedProblem m;
    m.blade = blade_120();
    m.n_blades = 120;
    m.ibpa = fo::engine_order_ibpa(9, m.n_blades, 1);
    m.excitation.vorticity = {{3.0, 0.0}, {2.0, 1.0}};
    const Eigen::VectorXd eps = turboflutter::rotor::random_mistuning(120, 0.02, 11);
    m.blades = fo::mistuned_blades(m.blade.structure, 120, std::vector<double>(eps.data(), eps.data() + eps.size()));
    const std::vector<double> f2 = linspace(350.0, 2400.0, 500);
    auto a = Clock::now();
    const fo::SweepAero aero = fo::sweep_aero(m, f2, true);
    auto b = Clock::now();
    std::printf("2. 120 blades x 4 modes x 2 strips, 500 frequencies: aerodynamics (120 IBPAs) %.2f s, %ld cascade "
                "solves (not in the ratio)\n", seconds(a, b), aero.cascade_solves);
    fo::SweepAero sub;
    for (std::size_t i = 0; i < f2.size(); i += static_cast<std::size_t>(stride)) {
        sub.frequency_hz.push_back(aero.frequency_hz[i]);
        sub.force.push_back(aero.force[i]);
        sub.aero.push_back(aero.aero[i]);
    }
    sub.ibpa = aero.ibpa;
    fo::ForcedOptions o;
    o.coupling_neighbours = 3;
    o.solver = fo::Solver::Sparse;
    std::vector<double> ts_all, ts_sub;
    fo::ForcedResult s_sub;
    for (int r = 0; r < std::max(1, repeats / 2); ++r) {
        a = Clock::now();
        const fo::ForcedResult s_all = fo::response(m, aero, o);
        b = Clock::now();
        s_sub = fo::response(m, sub, o);
        auto c = Clock::now();
        ts_all.push_back(seconds(a, b));
        ts_sub.push_back(seconds(b, c));
        if (r == 0)
            std::printf("   sparse (UMFPACK), all 500 frequencies: %.3f s, dropped coupling %.2e, residual %.1e\n",
                        seconds(a, b), s_all.coupling_dropped, s_all.residual);
    }
    o.solver = fo::Solver::Dense;
    a = Clock::now();
    const fo::ForcedResult d_sub = fo::response(m, sub, o);
    b = Clock::now();
    const double td = seconds(a, b);
    const double ts = *std::min_element(ts_sub.begin(), ts_sub.end());
    const double tsa = *std::min_element(ts_all.begin(), ts_all.end());
    const double dev = (s_sub.modal_amplitude - d_sub.modal_amplitude).cwiseAbs().maxCoeff() /
                       d_sub.modal_amplitude.cwiseAbs().maxCoeff();
    const std::size_t ns = sub.frequency_hz.size();
    std::printf("   on the same %zu frequencies: dense %.3f s (%.1f ms each), sparse %.4f s (%.2f ms each): "
                "sparse %.1fx faster (target >= 10x); max |q_sparse - q_dense| / max |q| = %.1e\n",
                ns, td, 1e3 * td / ns, ts, 1e3 * ts / ns, td / ts, dev);
    std::printf("   500 frequencies: sparse %.3f s measured, dense %.1f s at the measured per-frequency time: %.1fx\n",
                tsa, td / ns * 500, td / ns * 500 / tsa);
    return 0;
}
