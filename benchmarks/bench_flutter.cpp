// Benchmark of the flutter module on the Table 6.1 rotor (24 IBPAs x 2 modes x 10 strips):
//  1. the full p-k sweep on one thread (issue 5 target: <= 50 ms), with the number and cost of the
//     cascade-solver calls, and the same sweep with a closed-form aerodynamic provider (the p-k
//     machinery alone), with fewer collocation points, with the cascade solver's full summation
//     target (series_tol 1e-13 instead of linsub_aero's 1e-7, no coarse first solves) and with a looser frequency tolerance;
//  2. a 50-point rpm flutter boundary (12000..22000 rpm) on two threads (target: <= 3 s).
//
// Usage: bench_flutter [repetitions=3] [boundary_points=50]   (boundary_points 0 skips part 2)
#include "bench_machine.hpp"
#include "../tests/cpp/fixtures/compressor_rotor.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace tf = turboflutter::flutter;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
    const int npts = argc > 2 ? std::max(0, std::atoi(argv[2])) : 50;
    std::printf("bench_flutter: %s, %u hardware threads\n", cpu_name().c_str(), std::thread::hardware_concurrency());
    const tf::BladeModel model = table61::model();
    const std::vector<double> ibpa = table61::ibpa_15deg();

    std::atomic<long> calls{0}, start_calls{0};
    const tf::AeroProvider linsub = tf::linsub_aero();
    const tf::AeroProvider counted = [&](const tf::Strip& s, int m, double l, double sg) {
        calls.fetch_add(1, std::memory_order_relaxed);
        return linsub(s, m, l, sg);
    };
    // the coarse first solve of each root (PkOptions::start_aero), counted as well
    const tf::AeroProvider linsub_start = tf::linsub_start_aero();
    const tf::AeroProvider counted_start = [&](const tf::Strip& s, int m, double l, double sg) {
        calls.fetch_add(1, std::memory_order_relaxed);
        start_calls.fetch_add(1, std::memory_order_relaxed);
        return linsub_start(s, m, l, sg);
    };
    tf::PkOptions o;
    o.threads = 1;
    o.start_aero = counted_start;
    std::vector<double> t_lin, t_th;
    int max_it = 0;
    bool conv = true;
    for (int r = 0; r < reps; ++r) {
        calls = 0;
        start_calls = 0;
        auto t0 = std::chrono::steady_clock::now();
        const tf::PkResult res = tf::pk(model, ibpa, o, counted);
        t_lin.push_back(seconds_since(t0));
        max_it = res.iterations;
        conv = conv && res.converged;
        t0 = std::chrono::steady_clock::now();
        tf::PkOptions oth = o;
        oth.start_aero = tf::AeroProvider();  // the closed form throughout
        const tf::PkResult th = tf::pk(model, ibpa, oth, tf::theodorsen_aero());
        t_th.push_back(seconds_since(t0));
    }
    std::sort(t_lin.begin(), t_lin.end());
    std::sort(t_th.begin(), t_th.end());
    std::printf("full p-k sweep (24 IBPAs x 2 modes x 10 strips, 1 thread, LINSUB): min %.1f ms, median %.1f ms "
                "(target 50 ms); %ld cascade solves (%ld of them the coarse first solves of the roots), %.0f us each "
                "on average; max %d eigen-solves per root; converged %s\n",
                1e3 * t_lin.front(), 1e3 * t_lin[t_lin.size() / 2], calls.load(), start_calls.load(),
                1e6 * t_lin.front() / std::max(1L, calls.load()), max_it, conv ? "yes" : "no");
    std::printf("same sweep, closed-form isolated-plate aerodynamics (p-k machinery alone): min %.2f ms\n",
                1e3 * t_th.front());
    {
        // accuracy / speed trade-off: fewer collocation points in the cascade solver
        const tf::PkResult ref = tf::pk(model, ibpa, o);
        // largest |ds| / |Re s| against the default's roots
        auto deviation = [&](const tf::PkResult& r) {
            double err = 0;
            for (size_t i = 0; i < r.roots.size(); ++i)
                err = std::max(err, std::abs(r.roots[i].eigenvalue - ref.roots[i].eigenvalue) /
                                        std::abs(ref.roots[i].eigenvalue.real()));
            return err;
        };
        for (int np : {6, 8, 12}) {
            tf::LinsubAeroOptions lo;
            lo.n_points = np;
            tf::PkOptions ov = o;
            ov.start_aero = tf::linsub_start_aero(lo);
            const auto t0 = std::chrono::steady_clock::now();
            const tf::PkResult r = tf::pk(model, ibpa, ov, tf::linsub_aero(lo));
            const double t = seconds_since(t0);
            const double err = deviation(r);
            std::printf("  with n_points = %2d: %.1f ms, max |ds| / |Re s| vs default = %.1e\n", np, 1e3 * t, err);
        }
        // the cascade solver's full summation target instead of the p-k default series_tol 1e-7
        {
            tf::LinsubAeroOptions lo;
            lo.series_tol = 1e-13;
            tf::PkOptions ov = o;
            ov.start_aero = tf::AeroProvider();  // every solve at the full summation target
            const auto t0 = std::chrono::steady_clock::now();
            const tf::PkResult r = tf::pk(model, ibpa, ov, tf::linsub_aero(lo));
            const double t = seconds_since(t0);
            const double err = deviation(r);
            std::printf("  with series_tol = 1e-13 (full summation): %.1f ms, max |ds| / |Re s| vs default = %.1e\n",
                        1e3 * t, err);
        }
        // and a looser frequency tolerance
        for (double tol : {1e-6, 1e-4}) {
            tf::PkOptions ot = o;
            ot.tol = tol;
            calls = 0;
            const auto t0 = std::chrono::steady_clock::now();
            const tf::PkResult r = tf::pk(model, ibpa, ot, counted);
            const double t = seconds_since(t0);
            const double err = deviation(r);
            std::printf("  with tol = %.0e: %.1f ms, %ld cascade solves, max |ds| / |Re s| vs default = %.1e\n", tol,
                        1e3 * t, calls.load(), err);
        }
    }

    if (npts >= 2) {
        std::vector<double> rpm;
        for (int j = 0; j < npts; ++j) rpm.push_back(12000.0 + 10000.0 * j / (npts - 1));
        tf::BoundaryOptions bo;
        bo.threads = 2;
        bo.pk.start_aero = counted_start;
        calls = 0;
        const auto t0 = std::chrono::steady_clock::now();
        const tf::BoundaryResult br = tf::flutter_boundary(
            tf::sweep_builder(table61::rotor_blade(), tf::SweepParameter::Rpm), rpm, ibpa, bo, counted);
        const double t = seconds_since(t0);
        std::printf("rpm flutter boundary (%d points 12000..22000 rpm x 24 IBPAs x 2 modes, 2 threads): %.2f s "
                    "(target 3 s); %ld cascade solves; %zu crossings; converged %s\n",
                    npts, t, calls.load(), br.crossings.size(), br.converged ? "yes" : "no");
        for (const auto& c : br.crossings)
            std::printf("  crossing: rpm %.1f, IBPA %.0f deg, mode %d, %.1f Hz, %s\n", c.parameter,
                        c.ibpa / table61::kDeg, c.mode, c.frequency_hz, c.direction > 0 ? "destabilising" : "stabilising");
    }
    return 0;
}
