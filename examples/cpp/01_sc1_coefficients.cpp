// SC1 (Standard Configuration 1) at IBPA = 0: prints LINSUB's 5x5 coefficient matrix.
// C++ twin of examples/python/01_sc1_coefficients.py.
#include <turboflutter/cascade.hpp>
#include <turboflutter/core/version.hpp>

#include <cmath>
#include <cstdio>

int main() {
    namespace tc = turboflutter::cascade;
    constexpr double deg = M_PI / 180.0;

    tc::CascadeParams p;
    p.gap_chord = 0.75;
    p.stagger = 55.0 * deg;
    p.mach = 0.18;
    p.reduced_frequency = 0.244;
    p.ibpa = 0.0;  // pitch axis at the leading edge (LINSUB's), default n_points, kernel auto

    const tc::CascadeResult r = tc::linsub(p);

    const char* rows[] = {"lift", "moment", "shed vorticity", "upstream wave", "downstream wave"};
    std::printf("turboflutter %s: SC1, IBPA = 0 deg (n_points %d, kernel %s, waves propagate: %s)\n",
                turboflutter::version().c_str(), r.n_points, tc::kernel_name(r.kernel_used).c_str(),
                r.waves_propagate ? "yes" : "no");
    std::printf("%16s %23s %23s %23s %23s %23s\n", "", "plunge vel.", "pitch", "vorticity", "p wave up",
                "p wave down");
    for (int i = 0; i < 5; ++i) {
        std::printf("%16s", rows[i]);
        for (int j = 0; j < 5; ++j)
            std::printf("  %10.5f %+10.5fi", r.coefficients(i, j).real(), r.coefficients(i, j).imag());
        std::printf("\n");
    }
    std::printf("acoustic resonances at IBPA = %.3f and %.3f deg\n", r.resonance_ibpa_lower / deg,
                r.resonance_ibpa_upper / deg);
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            if (!std::isfinite(r.coefficients(i, j).real()) || !std::isfinite(r.coefficients(i, j).imag()))
                return 1;
    return 0;
}
