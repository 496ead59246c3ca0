// State-space model of the Table 6.1 compressor rotor at IBPA 0 (theory chapter 7, Table 7.1):
// every strip's LINSUB transfer matrix fitted with two Roger lags, the blade as a linear
// state-space system (eq. 7.3-7.8), its eigenvalues against the p-k roots of the same model
// (example 06's assumed cantilever mode shapes), and the free response to a bending deflection.
// The Python twin (examples/python/07_state_space.py) also plots the fit and the response.
#include "06_rotor_model.hpp"

#include <turboflutter/flutter.hpp>
#include <turboflutter/statespace.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ts = turboflutter::statespace;
namespace tf = turboflutter::flutter;

int main() {
    const tf::BladeModel model = table61::model();
    double lam_t = 0.0;
    for (const tf::Strip& s : model.strips) lam_t = std::max(lam_t, 2.0 * M_PI * table61::kFt * s.chord / s.velocity);
    // lambda = 0 at IBPA 0 is the actuator-disc limit: start just above it
    const Eigen::VectorXd lam = Eigen::VectorXd::LinSpaced(40, 0.02, 1.25 * lam_t);
    ts::RogerOptions o;
    o.n_lags = 2;
    const std::vector<ts::RogerFit> fits = ts::fit_strips(model, 0.0, lam, o);
    double worst = 0.0;
    for (const auto& f : fits) worst = std::max(worst, f.residual);
    const ts::StateSpaceModel ss = ts::state_space(model, fits);
    const ts::StateSpaceRoots r = ts::state_space_roots(ss);
    const tf::PkResult pk = tf::pk(model, {0.0});
    std::printf("Table 6.1 rotor, IBPA 0: %d strips fitted over lambda in [%.2f, %.2f] (worst residual %.1e); "
                "%d states (%d aerodynamic)\n",
                model.n_strips(), lam(0), lam(lam.size() - 1), worst, ss.n_states(), ss.n_aero_states);
    if (!r.complete || !pk.converged) {
        std::printf("incomplete: %s %s\n", r.message.c_str(), pk.message.c_str());
        return 1;
    }
    const char* names[2] = {"bending", "torsion"};
    std::printf("  mode      p-k                    state space            dRe/|Re|   dIm/Im\n");
    for (int k = 0; k < 2; ++k) {
        const auto a = pk.root(0, k).eigenvalue, b = r.aeroelastic(k);
        std::printf("  %-8s  %8.2f %+10.1fi   %8.2f %+10.1fi   %+6.2f %%   %+7.3f %%\n", names[k], a.real(), a.imag(),
                    b.real(), b.imag(), 100 * (b.real() - a.real()) / std::abs(a.real()),
                    100 * (b.imag() - a.imag()) / a.imag());
    }
    std::printf("  Table 7.1 (other mode shapes): p-k -146.27+5131.9i, -469.13+11531i; state space "
                "-136.79+5132i, -428.79+11536i\n");
    // free response to a 0.1 mm bending deflection: the envelope decays like exp(Re s t)
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(ss.n_states());
    z0(0) = 1e-4;
    Eigen::VectorXd t(3);
    t << 0.0, 0.005, 0.01;
    const Eigen::MatrixXd q = ts::free_response(ss, z0, t);
    std::printf("free response q1 [mm]: t = 0: %.4f, 5 ms: %.4f, 10 ms: %.4f (envelope exp(%.0f t): %.4f at 10 ms)\n",
                1e3 * q(0, 0), 1e3 * q(0, 1), 1e3 * q(0, 2), r.aeroelastic(0).real(),
                1e3 * z0(0) * std::exp(r.aeroelastic(0).real() * 0.01));
    return 0;
}
