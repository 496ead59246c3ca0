// Benchmark of the energy module: a 360-point aerodynamic-damping curve over IBPA on one thread
// (target of issue 3: <= 10 ms), for SC1 torsion about mid-chord and SC10 flat-plate bending, plus
// the cost of the energy formulas alone on given coefficient matrices.
//
// Usage: bench_energy [repetitions]   (default 20; prints min / median wall-clock times)
#include <turboflutter/cascade/linsub.hpp>
#include <turboflutter/energy.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace tc = turboflutter::cascade;
namespace te = turboflutter::energy;
constexpr double deg = M_PI / 180.0;

std::string cpu_name() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line)) {
        if (line.rfind("model name", 0) == 0) {
            const auto pos = line.find(':');
            return pos == std::string::npos ? line : line.substr(pos + 2);
        }
    }
    return "unknown CPU";
}

template <class F>
std::pair<double, double> time_ms(int reps, F f) {
    std::vector<double> t;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        const auto t1 = std::chrono::steady_clock::now();
        t.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(t.begin(), t.end());
    return {t.front(), t[t.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
    const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
    std::printf("bench_energy: %s, %u hardware threads, compiler %s, 1 thread used, %d repetitions\n",
                cpu_name().c_str(), std::thread::hardware_concurrency(),
#if defined(__clang__)
                "clang " __clang_version__,
#elif defined(__GNUC__)
                "gcc " __VERSION__,
#else
                "unknown",
#endif
                reps);

    Eigen::ArrayXd ibpa(360);
    for (int i = 0; i < 360; ++i) ibpa(i) = (-179.5 + i) * deg;

    struct Case {
        const char* name;
        double s, stagger_deg, mach, lambda, axis;
        te::Mode mode;
    };
    const Case cases[] = {
        {"SC1 torsion (s/c 0.75, 55 deg, M 0.18, lambda 0.244, x 0.5)", 0.75, 55.0, 0.18, 0.244, 0.5, te::Mode::Pitch},
        {"SC10 bending (s/c 1, 45 deg, M 0.7, lambda 0.5)", 1.0, 45.0, 0.7, 0.5, 0.5, te::Mode::Plunge},
    };
    double checksum = 0.0;
    for (const Case& c : cases) {
        tc::CascadeParams p;
        p.gap_chord = c.s;
        p.stagger = c.stagger_deg * deg;
        p.mach = c.mach;
        p.reduced_frequency = c.lambda;
        p.pitch_axis = c.axis;
        Eigen::ArrayXd xi;
        const auto t = time_ms(reps, [&] { xi = te::damping_vs_ibpa(p, ibpa, c.mode, 1); });
        checksum += xi.sum();
        // the same 360 cascade solves alone: the energy layer's own cost is the difference
        const auto ts = time_ms(reps, [&] {
            for (Eigen::Index i = 0; i < ibpa.size(); ++i) {
                tc::CascadeParams q = p;
                q.ibpa = ibpa(i);
                checksum += 1e-300 * tc::linsub(q).coefficients(0, 0).real();
            }
        });
        std::printf("360-point damping curve, %s:\n"
                    "  curve min %.3f ms, median %.3f ms (%.1f us per IBPA; n_points %d) -> target <= 10 ms: %s\n"
                    "  the 360 cascade::linsub solves alone: min %.3f ms, median %.3f ms\n",
                    c.name, t.first, t.second, 1e3 * t.first / 360.0, tc::default_n_points_for(p),
                    t.first <= 10.0 ? "met" : "NOT met", ts.first, ts.second);
    }

    // The energy formulas alone (closed form and time integration) on 360 given matrices.
    std::vector<Eigen::Matrix2cd> mats(360);
    for (int i = 0; i < 360; ++i) {
        const double s = ibpa(i);
        mats[static_cast<size_t>(i)] << std::complex<double>(-3.0 + std::cos(s), -0.5), std::complex<double>(-3.2, -1.0),
            std::complex<double>(-0.8, -0.2 * std::sin(s)), std::complex<double>(-0.7, -0.6 + 0.3 * std::sin(s));
    }
    double acc = 0.0;
    const auto tf = time_ms(reps, [&] {
        for (const auto& m : mats) acc += te::aerodynamic_damping(m, 0.244, te::Mode::Pitch, 0.5, 0.0);
    });
    te::Motion mo;
    mo.plunge = {0.01, 0.0};
    mo.pitch = {0.0, 0.02};
    mo.pitch_axis = 0.5;
    const auto ti = time_ms(reps, [&] {
        for (const auto& m : mats) acc += te::work_per_cycle_integrated(m, 0.244, mo, 0.0, 64);
    });
    std::printf("energy formulas only, 360 given matrices: closed-form damping %.4f ms, "
                "time integration (64 steps) %.4f ms (min of %d)\n",
                tf.first, ti.first, reps);
    std::printf("(checksum %.6g)\n", checksum + 1e-300 * acc);
    return 0;
}
