// Benchmark of the cascade solver over an IBPA x reduced-frequency grid (linsub_grid).
//
//   bench_cascade [n_ibpa=360] [n_lambda=100] [n_points=20] [threads=2] [repeats=3]
//
// SC1 geometry (s/c 0.75, stagger 55 deg, M 0.18); IBPA evenly spaced over (-180, 180] (offset by
// half a step), reduced frequency evenly spaced over [0.05, 2].  Prints the machine, then for one
// thread and for `threads` threads the best wall time of `repeats` runs, microseconds per solve,
// solves per second, the speed-up and whether both results agree bit for bit.
#include <turboflutter/cascade/linsub.hpp>
#include <turboflutter/core/version.hpp>

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace {

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
        }
    }
    return "unknown CPU";
}

std::string machine() {
    utsname u{};
    std::string s = cpu_model();
    if (uname(&u) == 0) s += std::string(" | ") + u.sysname + " " + u.release + " " + u.machine;
    s += " | " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
    return s;
}

int arg(int argc, char** argv, int i, int fallback) {
    if (argc <= i) return fallback;
    char* end = nullptr;
    const long v = std::strtol(argv[i], &end, 10);
    if (end == argv[i] || *end != '\0' || v < 1 || v > 100000000) {
        std::fprintf(stderr, "argument %d must be a positive integer, got '%s'\n", i, argv[i]);
        std::exit(2);
    }
    return static_cast<int>(v);
}

struct Timing {
    double best_s = std::numeric_limits<double>::infinity();
    std::vector<turboflutter::cascade::Coeff5> result;
};

Timing run(const turboflutter::cascade::CascadeParams& base, const std::vector<double>& ibpa,
           const std::vector<double>& lam, int threads, int repeats) {
    Timing t;
    for (int k = 0; k < repeats; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        auto res = turboflutter::cascade::linsub_grid(base, ibpa, lam, threads);
        const auto t1 = std::chrono::steady_clock::now();
        t.best_s = std::min(t.best_s, std::chrono::duration<double>(t1 - t0).count());
        if (k == 0) t.result = std::move(res);
    }
    return t;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
        std::printf("usage: %s [n_ibpa=360] [n_lambda=100] [n_points=20] [threads=2] [repeats=3]\n", argv[0]);
        return 0;
    }
    const int n_ibpa = arg(argc, argv, 1, 360);
    const int n_lambda = arg(argc, argv, 2, 100);
    const int n_points = arg(argc, argv, 3, 20);
    const int threads = arg(argc, argv, 4, 2);
    const int repeats = arg(argc, argv, 5, 3);

    namespace tc = turboflutter::cascade;
    const double deg = M_PI / 180.0;
    tc::CascadeParams base;
    base.gap_chord = 0.75;
    base.stagger = 55.0 * deg;
    base.mach = 0.18;
    base.n_points = n_points;

    std::vector<double> ibpa(n_ibpa), lam(n_lambda);
    for (int i = 0; i < n_ibpa; ++i) ibpa[i] = (-180.0 + 360.0 * (i + 0.5) / n_ibpa) * deg;
    for (int j = 0; j < n_lambda; ++j) lam[j] = n_lambda == 1 ? 0.244 : 0.05 + (2.0 - 0.05) * j / (n_lambda - 1);
    const double solves = static_cast<double>(n_ibpa) * n_lambda;

    std::printf("turboflutter %s bench_cascade\n", turboflutter::version().c_str());
    std::printf("machine: %s\n", machine().c_str());
    std::printf("grid: %d IBPA x %d reduced frequencies = %.0f solves, n_points %d, SC1 geometry, best of %d\n",
                n_ibpa, n_lambda, solves, n_points, repeats);

    run(base, ibpa, std::vector<double>(lam.begin(), lam.begin() + std::min(n_lambda, 2)), 1, 1);  // warm-up
    const Timing t1 = run(base, ibpa, lam, 1, repeats);
    std::printf("threads  1: %9.4f s  %9.3f us/solve  %12.0f solves/s\n", t1.best_s, 1e6 * t1.best_s / solves,
                solves / t1.best_s);
    if (threads != 1) {
        const Timing tn = run(base, ibpa, lam, threads, repeats);
        bool same = tn.result.size() == t1.result.size();
        for (std::size_t k = 0; same && k < tn.result.size(); ++k) same = (tn.result[k] == t1.result[k]);
        std::printf("threads %2d: %9.4f s  %9.3f us/solve  %12.0f solves/s\n", threads, tn.best_s,
                    1e6 * tn.best_s / solves, solves / tn.best_s);
        std::printf("speed-up %d threads / 1 thread: %.2fx; results identical: %s\n", threads, t1.best_s / tn.best_s,
                    same ? "yes" : "NO");
        if (!same) return 1;
    }
    return 0;
}
