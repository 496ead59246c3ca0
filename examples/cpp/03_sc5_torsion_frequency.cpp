// SC5 (Standard Configuration 5, Table 4.2): torsional aerodynamic damping against reduced
// frequency at IBPA = 180 deg (s/c 0.95, stagger 59.3 deg, M 0.5, torsion about mid-chord).
// Prints a table and writes sc5_torsion_damping.png.  C++ twin of
// examples/python/03_sc5_torsion_frequency.py.
//
// Usage: example_03_sc5_torsion_frequency [output_dir | file.png]   (default: current directory)
#include "02_png_plot.hpp"

#include <turboflutter/cascade/linsub.hpp>
#include <turboflutter/energy.hpp>

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
    namespace tc = turboflutter::cascade;
    namespace te = turboflutter::energy;
    constexpr double deg = M_PI / 180.0;

    tc::CascadeParams p;
    p.gap_chord = 0.95;
    p.stagger = 59.3 * deg;
    p.mach = 0.5;
    p.ibpa = 180.0 * deg;
    p.pitch_axis = 0.5;

    const int n = 59;
    const Eigen::ArrayXd lam = Eigen::ArrayXd::LinSpaced(n, 0.05, 1.5);
    const Eigen::ArrayXd xi = te::damping_vs_frequency(p, lam, te::Mode::Pitch, 2);

    std::printf("SC5 torsion about x = 0.5 at IBPA = 180 deg (s/c 0.95, stagger 59.3 deg, M 0.5)\n");
    for (int i = 0; i < n; i += 6)
        std::printf("  lambda %6.3f   damping %+.5f   %s\n", lam(i), xi(i), xi(i) < 0 ? "unstable" : "stable");
    std::printf("damping from %+.4f (lambda %.2f) to %+.4f (lambda %.2f)\n", xi(0), lam(0), xi(n - 1), lam(n - 1));

    example_png::CurvePlot plt;
    for (int i = 0; i < n; ++i) {
        plt.x.push_back(lam(i));
        plt.y.push_back(xi(i));
    }
    plt.title = "SC5 TORSION (X = 0.5), IBPA 180: S/C 0.95, STAGGER 59.3, M 0.5";
    plt.xlabel = "REDUCED FREQUENCY LAMBDA = OMEGA C / U";
    plt.ylabel = "AERODYNAMIC DAMPING";
    const std::string png = example_png::output_path(argc, argv, "sc5_torsion_damping.png");
    if (!plt.write(png)) {
        std::fprintf(stderr, "could not write %s\n", png.c_str());
        return 1;
    }
    std::printf("wrote %s\n", png.c_str());
    return xi.isFinite().all() ? 0 : 1;
}
