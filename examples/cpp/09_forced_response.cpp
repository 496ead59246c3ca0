// Forced response of the Table 6.1 compressor rotor to the wakes of an upstream row of 7 stator
// vanes (C++ twin of examples/python/09_forced_response.py): the Campbell diagram's EO 3 and EO 7
// crossings with their p-k damping, then at the EO 7 (torsion) crossing the tuned and the mistuned
// (2 % stiffness standard deviation, seeded) responses over the resonance and the amplification
// factor, dense and with 3 coupled neighbours (sparse, when SuiteSparse is available).
// Wake: an axial velocity defect of 5 % of the inflow velocity; its component normal to strip m's
// chord is w_m = 0.05 V_x sin(stagger_m), in phase on every strip (radial wakes).
#include "06_rotor_model.hpp"

#include <turboflutter/forced.hpp>
#include <turboflutter/rotor/mistuning.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace {

constexpr int kVanes = 7;
constexpr double kWakeDefect = 0.05, kMistuningStd = 0.02;

turboflutter::forced::Excitation wake(const turboflutter::flutter::BladeModel& m) {
    const double vx = table61::kInflowMach * std::sqrt(1.4 * 287.0 * table61::kTemperature);
    turboflutter::forced::Excitation e;
    for (const auto& s : m.strips) e.vorticity.emplace_back(kWakeDefect * vx * std::sin(s.stagger), 0.0);
    return e;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main() {
    namespace fo = turboflutter::forced;
    const turboflutter::flutter::RotorBlade blade = table61::rotor_blade();
    std::vector<double> rpm;
    for (int i = 0; i <= 40; ++i) rpm.push_back(12000.0 + 250.0 * i);
    fo::CrossingOptions co;
    co.response_points = 101;
    auto t0 = std::chrono::steady_clock::now();
    const fo::CampbellResult camp = fo::resonance_crossings(blade, rpm, {3, kVanes}, wake(blade.model()), co);
    std::printf("Table 6.1 rotor behind %d vanes: %zu crossings in 12000-22000 rpm (%.2f s), rotation %+d\n", kVanes,
                camp.crossings.size(), seconds_since(t0), camp.rotation);
    const fo::Crossing* x = nullptr;
    for (const fo::Crossing& c : camp.crossings) {
        std::printf("  mode %d x EO %d: %8.1f rpm, %7.1f Hz, ND %+d, damping ratio %.3f %%, peak |q| %.3e at %.1f Hz %s\n",
                    c.mode, c.engine_order, c.rpm, c.frequency_hz, c.nodal_diameter, 100 * c.damping_ratio,
                    c.peak_amplitude, c.peak_frequency_hz, c.message.c_str());
        if (c.engine_order == kVanes) x = &c;
    }
    if (x == nullptr || !x->converged) {
        std::printf("no converged EO %d crossing\n", kVanes);
        return 1;
    }

    fo::ForcedProblem p;
    {
        turboflutter::flutter::RotorBlade at = blade;
        at.strips.rpm = x->rpm;
        p.blade = at.model();
    }
    p.n_blades = table61::kBlades;
    p.ibpa = fo::engine_order_ibpa(kVanes, p.n_blades, fo::rotation_direction(p.blade));
    p.excitation = wake(p.blade);
    const double f_res = x->eigenvalue.imag() / (2 * M_PI);
    const double band = std::min(std::max(4 * x->damping_ratio, 0.01), 0.25) * f_res;
    std::vector<double> f;
    for (int i = 0; i <= 400; ++i) f.push_back(f_res - band + 2 * band * i / 400);
    t0 = std::chrono::steady_clock::now();
    const fo::ForcedResult tuned = fo::response(p, f);
    std::printf("\ntuned at %.1f rpm, IBPA %+.2f deg, %zu frequencies: %.1f ms; torsion peak |q| %.4e at %.2f Hz\n",
                x->rpm, p.ibpa * 180 / M_PI, f.size(), 1e3 * seconds_since(t0), tuned.peak_amplitude(0, 1),
                tuned.peak_frequency_hz(0, 1));

    const Eigen::VectorXd eps =
        turboflutter::rotor::random_mistuning(p.n_blades, kMistuningStd, 2026, turboflutter::rotor::Distribution::Normal);
    p.blades = fo::mistuned_blades(p.blade.structure, p.n_blades, std::vector<double>(eps.data(), eps.data() + eps.size()));
    t0 = std::chrono::steady_clock::now();
    const fo::ForcedResult mis = fo::response(p, f);
    const double af = fo::amplification_factor(mis, tuned);
    std::printf("mistuned (%.0f %% std, %s): %.2f s, residual %.1e, amplification factor %.3f (Whitehead bound %.3f)\n",
                100 * kMistuningStd, mis.solver_used.c_str(), seconds_since(t0), mis.residual, af,
                fo::whitehead_bound(p.n_blades));
    bool ok = af >= 1.0 - 1e-12 && af <= fo::whitehead_bound(p.n_blades) && mis.residual < 1e-10;
    if (fo::sparse_available()) {
        fo::ForcedOptions o;
        o.coupling_neighbours = 3;
        t0 = std::chrono::steady_clock::now();
        const fo::ForcedResult sp = fo::response(p, f, o);
        const double dev = (sp.modal_amplitude - mis.modal_amplitude).cwiseAbs().maxCoeff() /
                           mis.modal_amplitude.cwiseAbs().maxCoeff();
        std::printf("k = 3 neighbours (%s): %.2f s, dropped coupling %.2f %%, largest change %.2f %% of the peak\n",
                    sp.solver_used.c_str(), seconds_since(t0), 100 * sp.coupling_dropped, 100 * dev);
        ok = ok && sp.residual < 1e-10;
    }
    std::printf("%s\n", ok ? "ok" : "FAILED: amplification outside [1, Whitehead's bound] or a large residual");
    return ok ? 0 : 1;
}
