// SC1 (Standard Configuration 1, Table 4.1): torsional aerodynamic damping against IBPA.
// Torsion about mid-chord of the SC1 cascade (s/c 0.75, stagger 55 deg, M 0.18, lambda 0.244) by
// the assumed-mode energy method; prints a table and writes the damping curve, with the acoustic
// resonances marked, to sc1_torsion_damping.png.  C++ twin of examples/python/02_sc1_torsion_ibpa.py.
//
// Usage: example_02_sc1_torsion_ibpa [output_dir | file.png]   (default: current directory)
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
    p.gap_chord = 0.75;
    p.stagger = 55.0 * deg;
    p.mach = 0.18;
    p.reduced_frequency = 0.244;
    p.pitch_axis = 0.5;  // torsion about mid-chord

    // 360 IBPAs at 1-degree steps, offset by half a degree (never exactly at a resonance)
    Eigen::ArrayXd ibpa(360);
    for (int i = 0; i < 360; ++i) ibpa(i) = (-179.5 + i) * deg;
    const Eigen::ArrayXd xi = te::damping_vs_ibpa(p, ibpa, te::Mode::Pitch);
    const auto res = tc::resonance_ibpa(p.gap_chord, p.stagger, p.mach, p.reduced_frequency);

    std::printf("SC1 torsion about x = 0.5 (s/c 0.75, stagger 55 deg, M 0.18, lambda 0.244)\n");
    std::printf("acoustic resonances at IBPA = %.3f and %.3f deg\n", res.first / deg, res.second / deg);
    for (int i = 0; i < 360; i += 30)
        std::printf("  IBPA %8.1f deg   damping %+.5f   %s\n", ibpa(i) / deg, xi(i), xi(i) < 0 ? "unstable" : "stable");
    Eigen::Index imin = 0;
    const double xmin = xi.minCoeff(&imin);
    std::printf("least damped IBPA %.1f deg (damping %+.5f); %d of 360 IBPAs unstable\n", ibpa(imin) / deg, xmin,
                static_cast<int>((xi < 0.0).count()));

    example_png::CurvePlot plt;
    for (int i = 0; i < 360; ++i) {
        plt.x.push_back(ibpa(i) / deg);
        plt.y.push_back(xi(i));
    }
    plt.markers = {res.first / deg, res.second / deg};
    plt.title = "SC1 TORSION (X = 0.5): S/C 0.75, STAGGER 55, M 0.18, LAMBDA 0.244";
    plt.xlabel = "INTER-BLADE PHASE ANGLE [DEG]";
    plt.ylabel = "AERODYNAMIC DAMPING";
    plt.x_tick = 45.0;
    const std::string png = example_png::output_path(argc, argv, "sc1_torsion_damping.png");
    if (!plt.write(png)) {
        std::fprintf(stderr, "could not write %s\n", png.c_str());
        return 1;
    }
    std::printf("wrote %s\n", png.c_str());
    return xi.isFinite().all() ? 0 : 1;
}
