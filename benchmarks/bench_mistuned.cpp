// Benchmark of the mistuned p-k against the tuned p-k of the same rotor (issue 16 target: the
// mistuned p-k of a rotor costs at most 10x the tuned p-k, one thread, same number of roots):
//  1. the Table 6.1 rotor (24 blades x 2 modes x 10 strips);
//  2. a 30-blade fan at 5500 rpm, 3 modes (1F, 2F bending, 1T torsion), 8 and 16 strips.
// Per rotor: the tuned p-k at the N IBPAs 2 pi n / N; mistuned_pk of the tuned rotor; mistuned_pk
// of a frequency-mistuned rotor (1 % standard deviation, seeded); and the per-sample cost of a
// mistuned_monte_carlo of `samples` such rotors (its tuned reference and tables computed once). LINSUB
// aerodynamics (the library's defaults), one thread; the minimum over the repetitions.
//
// Usage: bench_mistuned [repetitions=2] [samples=4] [rotor ...]   (samples 0 skips the Monte Carlo;
//        rotors: table61 fan8 fan16, all by default)
#include "../tests/cpp/fixtures/compressor_rotor.hpp"

#include "bench_machine.hpp"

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

namespace {

namespace tf = turboflutter::flutter;

template <class F>
double min_seconds(int reps, F&& f) {
    double best = INFINITY;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

// Second bending mode of a uniform clamped-free beam at xi = r / L in [0, 1] (beta L = 4.69409),
// scaled to 1 at the tip.
double second_bending_shape(double xi) {
    const double b = 4.694091133, sg = 1.018467319;
    auto phi = [&](double x) {
        return std::cosh(b * x) - std::cos(b * x) - sg * (std::sinh(b * x) - std::sin(b * x));
    };
    return phi(xi) / phi(1.0);
}

// A 30-blade fan at 5500 rpm: hub 0.18 m, tip 0.45 m, chord 0.12 m, stagger 35 -> 60 deg from the
// axis, axial inflow Mach 0.45 (tip relative Mach 0.88), 1F / 2F / 1T of a clamped-free titanium
// plate 4 mm thick at 128 / 340 / 450 Hz.
tf::BladeModel fan(int n_strips) {
    tf::RotorStripsParams p;
    const double hub = 0.18, tip = 0.45, chord = 0.12, dr = (tip - hub) / n_strips;
    for (int j = 0; j < n_strips; ++j) {
        const double r = hub + (j + 0.5) * dr, xi = (r - hub) / (tip - hub);
        p.radius.push_back(r);
        p.span.push_back(dr);
        p.stagger.push_back((35.0 + 25.0 * j / std::max(1, n_strips - 1)) * table61::kDeg);
        Eigen::MatrixXd u = Eigen::MatrixXd::Zero(2, 3);
        u(0, 0) = tf::cantilever_bending_shape(xi);
        u(0, 1) = second_bending_shape(xi);
        u(1, 2) = tf::cantilever_torsion_shape(xi);
        p.mode_shapes.push_back(u);
    }
    p.chord = {chord};
    p.n_blades = 30;
    p.inflow_mach = 0.45;
    p.temperature = 288.15;
    p.density = 1.225;
    p.rpm = 5500.0;
    p.pitch_axis = 0.45;
    tf::BladeModel m;
    m.strips = tf::rotor_strips(p);
    const tf::SectionInertia sec = tf::flat_plate_section(4430.0, 0.004, chord, 0.45);
    const Eigen::MatrixXd mass = tf::modal_mass(m.strips, std::vector<tf::SectionInertia>(m.strips.size(), sec));
    m.structure = tf::modal_structure(mass.diagonal(), Eigen::Vector3d(128.0, 340.0, 450.0));
    m.structure.mass = mass;  // keep the inertial coupling of the shapes
    return m;
}

std::vector<double> waves(int n) {
    std::vector<double> s;
    for (int k = 0; k < n; ++k) s.push_back(2.0 * M_PI * k / n);
    return s;
}

void run(const char* name, const tf::BladeModel& blade, int nb, int reps, int samples) {
    tf::PkOptions o;
    o.threads = 1;
    std::printf("%s: %d blades x %d modes x %d strips = %d roots\n", name, nb, blade.n_modes(), blade.n_strips(),
                nb * blade.n_modes());
    tf::PkResult tuned;
    const double t_tuned = min_seconds(reps, [&] { tuned = tf::pk(blade, waves(nb), o); });
    std::printf("  tuned p-k (N IBPAs):                 %8.3f s  converged %s, non-unique branches %s\n", t_tuned,
                tuned.converged ? "yes" : "no", tuned.non_unique ? "yes" : "no");
    tf::MistunedPkResult mt;
    const double t_mt = min_seconds(reps, [&] { mt = tf::mistuned_pk(tf::tuned_rotor(blade, nb), o); });
    std::printf("  mistuned_pk, tuned rotor:            %8.3f s  = %5.2f x tuned  converged %s, collisions %d\n", t_mt,
                t_mt / t_tuned, mt.converged ? "yes" : "no", mt.collisions);
    const Eigen::VectorXd d = turboflutter::rotor::random_mistuning(nb, 0.01, 2026);
    const tf::MistunedRotor rotor = tf::frequency_mistuned_rotor(blade, std::vector<double>(d.data(), d.data() + nb));
    tf::MistunedPkResult mm;
    const double t_mm = min_seconds(reps, [&] { mm = tf::mistuned_pk(rotor, o); });
    std::printf("  mistuned_pk, 1 %% frequency mistuning: %8.3f s  = %5.2f x tuned  converged %s, collisions %d, "
                "continuation steps %d\n",
                t_mm, t_mm / t_tuned, mm.converged ? "yes" : "no", mm.collisions, mm.continuation_steps);
    tf::MistunedMonteCarloParams mc;
    mc.blade = blade;
    mc.n_blades = nb;
    mc.frequency_std = 0.01;
    mc.samples = samples;
    mc.seed = 2026;
    mc.threads = 1;
    mc.options = o;
    tf::MistunedMonteCarloResult mr;
    const double t_mc = samples > 0 ? min_seconds(1, [&] { mr = tf::mistuned_monte_carlo(mc); }) : 0.0;
    int mc_conv = 0;
    for (char c : mr.converged) mc_conv += c ? 1 : 0;
    if (samples > 0)
        std::printf("  mistuned_monte_carlo, %d samples:     %8.3f s  = %5.2f x tuned per sample (%d converged)\n",
                    samples, t_mc, t_mc / samples / t_tuned, mc_conv);
    for (size_t i = 0; i < mr.converged.size(); ++i)
        if (!mr.converged[i]) std::printf("    sample %zu: %s\n", i, mr.messages[i].c_str());
    if (!mm.converged) std::printf("    mistuned_pk: %s\n", mm.message.c_str());
    std::printf("  target: mistuned_pk <= 10 x tuned: %s\n", std::max(t_mt, t_mm) <= 10 * t_tuned ? "met" : "missed");
}

}  // namespace

int main(int argc, char** argv) {
    const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2;
    const int samples = argc > 2 ? std::max(0, std::atoi(argv[2])) : 4;
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line at a time, also into a pipe
    std::printf("bench_mistuned: %s, %u hardware threads, %d repetitions (minimum)\n", cpu_name().c_str(),
                std::thread::hardware_concurrency(), reps);
    auto wanted = [&](const char* name) {
        if (argc <= 3) return true;
        for (int a = 3; a < argc; ++a)
            if (std::string(argv[a]) == name) return true;
        return false;
    };
    if (wanted("table61")) run("Table 6.1 rotor", table61::model(), table61::kBlades, reps, samples);
    if (wanted("fan8")) run("30-blade fan, 8 strips", fan(8), 30, reps, samples);
    if (wanted("fan16")) run("30-blade fan, 16 strips", fan(16), 30, reps, samples);
    return 0;
}
