// Downstream consumer of an installed turboflutter (built by the ctest test cmake_consumer).
#include <turboflutter/turboflutter.hpp>

#include <cmath>
#include <cstdio>
#include <string>

int main() {
    const std::string v = turboflutter::version();
    std::printf("turboflutter %s (SuiteSparse: %s)\n", v.c_str(),
                turboflutter::have_suitesparse() ? "yes" : "no");
    if (v != EXPECTED_VERSION) {
        std::printf("version mismatch: library %s, package config %s\n", v.c_str(), EXPECTED_VERSION);
        return 1;
    }
    namespace tc = turboflutter::cascade;
    tc::CascadeParams p;  // SC1 (Standard Configuration 1), sigma = 0
    p.gap_chord = 0.75;
    p.stagger = 55.0 * M_PI / 180.0;
    p.mach = 0.18;
    p.reduced_frequency = 0.244;
    p.ibpa = 0.0;
    const tc::CascadeResult r = tc::linsub(p);
    std::printf("SC1 sigma=0: C[0][0] = %.6f %+.6fi (n_points %d)\n", r.coefficients(0, 0).real(),
                r.coefficients(0, 0).imag(), r.n_points);
    if (!std::isfinite(std::abs(r.coefficients(0, 0)))) return 1;
    return 0;
}
