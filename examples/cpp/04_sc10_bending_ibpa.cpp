// SC10 (Standard Configuration 10, Table 8.1) as a flat plate: bending (plunge) aerodynamic damping
// against IBPA at lambda = 0.5 (s/c 1, stagger 45 deg, M 0.7; thickness and camber ignored).
// Prints a table and writes sc10_bending_damping.png.  C++ twin of
// examples/python/04_sc10_bending_ibpa.py.
//
// Usage: example_04_sc10_bending_ibpa [output_dir | file.png]   (default: current directory)
#include "02_png_plot.hpp"

#include <turboflutter/cascade.hpp>
#include <turboflutter/energy.hpp>

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
    namespace tc = turboflutter::cascade;
    namespace te = turboflutter::energy;
    constexpr double deg = M_PI / 180.0;

    tc::CascadeParams p;
    p.gap_chord = 1.0;
    p.stagger = 45.0 * deg;
    p.mach = 0.7;
    p.reduced_frequency = 0.5;

    Eigen::ArrayXd ibpa(360);
    for (int i = 0; i < 360; ++i) ibpa(i) = (-179.5 + i) * deg;
    const Eigen::ArrayXd xi = te::damping_vs_ibpa(p, ibpa, te::Mode::Plunge, 2);
    const auto res = tc::resonance_ibpa(p.gap_chord, p.stagger, p.mach, p.reduced_frequency);

    std::printf("SC10 flat-plate bending (s/c 1, stagger 45 deg, M 0.7, lambda 0.5)\n");
    std::printf("acoustic resonances at IBPA = %.3f and %.3f deg\n", res.first / deg, res.second / deg);
    for (int i = 0; i < 360; i += 45)
        std::printf("  IBPA %8.1f deg   damping %+.5f   %s\n", ibpa(i) / deg, xi(i), xi(i) < 0 ? "unstable" : "stable");
    Eigen::Index imin = 0;
    const double xmin = xi.minCoeff(&imin);
    std::printf("minimum damping %+.5f at IBPA %.1f deg; %s\n", xmin, ibpa(imin) / deg,
                (xi > 0.0).all() ? "stable at every IBPA" : "UNSTABLE somewhere");

    example_png::CurvePlot plt;
    for (int i = 0; i < 360; ++i) {
        plt.x.push_back(ibpa(i) / deg);
        plt.y.push_back(xi(i));
    }
    plt.markers = {res.first / deg, res.second / deg};
    plt.title = "SC10 FLAT-PLATE BENDING: S/C 1, STAGGER 45, M 0.7, LAMBDA 0.5";
    plt.xlabel = "INTER-BLADE PHASE ANGLE [DEG]";
    plt.ylabel = "AERODYNAMIC DAMPING";
    plt.x_tick = 45.0;
    const std::string png = example_png::output_path(argc, argv, "sc10_bending_damping.png");
    if (!plt.write(png)) {
        std::fprintf(stderr, "could not write %s\n", png.c_str());
        return 1;
    }
    std::printf("wrote %s\n", png.c_str());
    return xi.isFinite().all() ? 0 : 1;
}
