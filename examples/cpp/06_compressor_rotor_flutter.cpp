// p-k flutter eigenvalues of the 24-blade compressor rotor of Table 6.1 (theory chapter 6),
// compared with Table 6.2 (C++ twin of examples/python/06_compressor_rotor_flutter.py).
// Mode shapes: cantilever bending/torsion with the blade's own mass (see 06_rotor_model.hpp);
// Table 6.2 used other (FE) modes, so the comparison is of trend and magnitude.
#include "06_rotor_model.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

int main() {
    namespace tf = turboflutter::flutter;
    const tf::BladeModel m = table61::model();
    std::printf("Table 6.1 rotor: %d blades, %.0f rpm, %d strips; modal masses %.4e kg, %.4e kg m^2\n",
                table61::kBlades, table61::kRpm, table61::kStrips, m.structure.mass(0, 0), m.structure.mass(1, 1));
    const std::vector<double> ibpa = table61::ibpa_15deg();
    tf::PkOptions o;
    o.threads = 2;
    const auto t0 = std::chrono::steady_clock::now();
    const tf::PkResult r = tf::pk(m, ibpa, o);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("p-k: %zu IBPAs x 2 modes in %.2f s on 2 threads, all converged: %s\n", ibpa.size(), sec,
                r.converged ? "yes" : "no");
    if (!r.converged) std::printf("  %s\n", r.message.c_str());
    std::printf("  IBPA   bending p-k            Table 6.2            torsion p-k            Table 6.2\n");
    double db = 0, dt = 0;
    for (size_t i = 0; i < ibpa.size(); ++i) {
        const auto b = r.root(static_cast<int>(i), 0).eigenvalue, t = r.root(static_cast<int>(i), 1).eigenvalue;
        const auto rb = table61::table62_bending()[i], rt = table61::table62_torsion()[i];
        std::printf("  %5.0f  %8.2f %+9.1fi  %8.2f %+9.1fi   %8.2f %+9.1fi  %8.2f %+9.1fi\n", ibpa[i] / table61::kDeg,
                    b.real(), b.imag(), rb.real(), rb.imag(), t.real(), t.imag(), rt.real(), rt.imag());
        db += std::abs(b.real() - rb.real()) / ibpa.size();
        dt += std::abs(t.real() - rt.real()) / ibpa.size();
    }
    std::printf("mean |Re s - Re s(Table 6.2)|: bending %.1f 1/s, torsion %.1f 1/s\n", db, dt);
    bool stable = true;
    for (const auto& q : r.roots) stable = stable && q.eigenvalue.real() < 0;
    std::printf("rotor %s at %.0f rpm\n", stable ? "stable at every IBPA" : "UNSTABLE at some IBPA", table61::kRpm);
    return r.converged ? 0 : 1;
}
