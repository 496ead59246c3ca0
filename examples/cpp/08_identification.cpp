// Aerodynamic damping identified from a periodic load record, as from CFD (theory section 8.1):
// the SC10 bending case of Table 8.1 at IBPA 180 deg.  The record is synthesised from the cascade
// solver's lift plus a start-up transient and a 2 % second harmonic, then processed as a CFD
// record: harmonic fit over the last whole periods, work per cycle, damping - against the energy
// method applied to the cascade solver directly.  The Python twin adds noise, eight IBPAs and a plot.
#include <turboflutter/cascade.hpp>
#include <turboflutter/energy.hpp>
#include <turboflutter/identification.hpp>

#include <cmath>
#include <complex>
#include <cstdio>

int main() {
    namespace tc = turboflutter::cascade;
    namespace ti = turboflutter::identification;
    const double kPi = 3.14159265358979323846, deg = kPi / 180.0;
    tc::CascadeParams p;
    p.gap_chord = 1.0;
    p.stagger = 45.0 * deg;
    p.mach = 0.7;
    p.reduced_frequency = 0.5;
    p.ibpa = 180.0 * deg;
    const std::complex<double> c00 = tc::linsub(p).coefficients(0, 0);
    const double w = 2 * kPi * 184.56, dt = 5e-5, h0 = 1e-3;  // plunge 0.1 % chord, Table 8.1
    const int n = static_cast<int>(12 * 2 * kPi / w / dt) + 1;
    Eigen::VectorXd t(n), h(n), cl(n);
    const std::complex<double> i(0.0, 1.0), lift = i * p.reduced_frequency * c00 * h0;  // per unit h/c
    for (int k = 0; k < n; ++k) {
        t(k) = k * dt;
        h(k) = h0 * std::cos(w * t(k));
        cl(k) = (lift * std::exp(i * w * t(k))).real() + 0.02 * std::abs(lift) * std::cos(2 * w * t(k) + 0.3) +
                0.5 * std::abs(lift) * std::exp(-t(k) / 0.01) * std::cos(1.7 * w * t(k));
    }
    const ti::HarmonicFit f = ti::harmonic_fit(t, cl, w, 6);
    const double work = ti::work_per_cycle(t, h, cl, w, 6);
    // energy-method normalisation: C_w = 2 * work, damping = -C_w / (pi h0^2)
    const double xi = -2.0 * work / (kPi * h0 * h0);
    const double ref = turboflutter::energy::aerodynamic_damping(p, turboflutter::energy::Mode::Plunge);
    std::printf("SC10 bending, IBPA 180 deg, lambda 0.5: %d samples (%d periods fitted)\n", n, f.periods);
    std::printf("  lift per unit h/c: identified %.5f%+.5fi, cascade solver %.5f%+.5fi (distortion %.2f %%)\n",
                (f.amplitude / h0).real(), (f.amplitude / h0).imag(), (lift / h0).real(), (lift / h0).imag(),
                100 * f.distortion);
    std::printf("  aerodynamic damping: identified %.5f, energy method %.5f (difference %.2e)\n", xi, ref, xi - ref);
    return std::abs(xi - ref) < 1e-3 * std::abs(ref) ? 0 : 1;
}
