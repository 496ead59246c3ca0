#include "turboflutter/flutter/mistuned.hpp"

#include "turboflutter/core/error.hpp"
#include "flutter/common.hpp"
#include "turboflutter/rotor/influence.hpp"
#include "core/constants.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

namespace turboflutter::flutter {

using turboflutter::detail::require;
using turboflutter::detail::to_string_prec;

namespace {
using ::turboflutter::detail::kPi;


struct RotorMatrices {
    Eigen::MatrixXd m, k, c;
};

RotorMatrices assemble(const MistunedRotor& r) {
    const int n = r.n_blades(), p = r.blades[0].n_modes();
    RotorMatrices a{Eigen::MatrixXd::Zero(n * p, n * p), Eigen::MatrixXd::Zero(n * p, n * p),
                    Eigen::MatrixXd::Zero(n * p, n * p)};
    for (int j = 0; j < n; ++j) {
        a.m.block(j * p, j * p, p, p) = r.blades[static_cast<size_t>(j)].mass;
        a.k.block(j * p, j * p, p, p) = r.blades[static_cast<size_t>(j)].stiffness;
        a.c.block(j * p, j * p, p, p) = r.blades[static_cast<size_t>(j)].damping_or_zero();
    }
    return a;
}

// oscillatory roots (Im s > 0) of the complex state matrix, sorted by frequency
void rotor_roots(const RotorMatrices& s, const Eigen::LLT<Eigen::MatrixXd>& llt, const Eigen::MatrixXcd& lr,
                 const Eigen::MatrixXcd& li, double omega, std::vector<std::complex<double>>& ev,
                 std::vector<Eigen::VectorXcd>& vec) {
    const Eigen::Index n = s.m.rows();
    Eigen::MatrixXcd kk = s.k.cast<cdouble>(), cc = s.c.cast<cdouble>();
    if (lr.size()) {
        kk -= lr;
        cc -= li / omega;
    }
    // balanced first-order form (detail::balanced_state_matrix, as pk's frozen_roots)
    const Eigen::MatrixXd lower = llt.matrixL();
    const Eigen::MatrixXcd a = detail::balanced_state_matrix(lower, kk, cc);
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(a, true);
    if (es.info() != Eigen::Success) throw std::runtime_error("complex eigenvalue solver failed");
    std::vector<int> idx;
    for (Eigen::Index j = 0; j < 2 * n; ++j)
        if (es.eigenvalues()(j).imag() > 1e-12 * std::abs(es.eigenvalues()(j))) idx.push_back(static_cast<int>(j));
    std::stable_sort(idx.begin(), idx.end(),
                     [&](int x, int y) { return es.eigenvalues()(x).imag() < es.eigenvalues()(y).imag(); });
    ev.clear();
    vec.clear();
    for (int j : idx) {
        ev.push_back(es.eigenvalues()(j));
        vec.push_back(detail::modal_from_balanced(lower, es.eigenvectors().col(j).head(n)));
    }
}

}  // namespace

void MistunedRotor::validate() const {
    require(!blades.empty(), "blades.size", ">= 1", 0.0);
    for (size_t j = 0; j < blades.size(); ++j) {
        try {
            blades[j].validate();
        } catch (const InvalidArgument& e) {
            throw InvalidArgument("blades[" + std::to_string(j) + "]: " + e.what());
        }
        if (blades[j].n_modes() != blades[0].n_modes())
            throw InvalidArgument("blades[" + std::to_string(j) + "] must have P = " +
                                  std::to_string(blades[0].n_modes()) + " modes as blades[0], got " +
                                  std::to_string(blades[j].n_modes()));
    }
    require(!strips.empty(), "strips.size", ">= 1", 0.0);
    for (size_t m = 0; m < strips.size(); ++m) strips[m].validate(static_cast<int>(m), blades[0].n_modes());
}

MistunedRotor tuned_rotor(const BladeModel& blade, int n_blades) {
    blade.validate();
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    return MistunedRotor{std::vector<StructuralModel>(static_cast<size_t>(n_blades), blade.structure), blade.strips};
}

MistunedRotor stiffness_mistuned_rotor(const BladeModel& blade, const std::vector<double>& epsilon) {
    blade.validate();
    require(!epsilon.empty(), "epsilon.size", ">= 1 (one entry per blade)", 0.0);
    MistunedRotor r;
    r.strips = blade.strips;
    for (size_t j = 0; j < epsilon.size(); ++j) {
        require(std::isfinite(epsilon[j]) && epsilon[j] > -1, "epsilon[" + std::to_string(j) + "]", "> -1",
                epsilon[j]);
        StructuralModel s = blade.structure;
        s.stiffness *= 1.0 + epsilon[j];
        r.blades.push_back(s);
    }
    return r;
}

MistunedPkResult mistuned_pk(const MistunedRotor& rotor, const PkOptions& options, const AeroProvider& aero_in) {
    rotor.validate();
    options.validate();
    const AeroProvider aero = aero_in ? aero_in : linsub_aero();
    const int nb = rotor.n_blades(), p = rotor.blades[0].n_modes(), n = nb * p;
    const RotorMatrices s = assemble(rotor);
    Eigen::LLT<Eigen::MatrixXd> llt(s.m);
    BladeModel blade{rotor.blades[0], rotor.strips};

    std::vector<std::complex<double>> ev0;
    std::vector<Eigen::VectorXcd> vec0;
    rotor_roots(s, llt, Eigen::MatrixXcd(), Eigen::MatrixXcd(), 1.0, ev0, vec0);
    if (static_cast<int>(ev0.size()) != n)
        throw InvalidArgument("every blade structure must have P oscillatory modes with the aerodynamics off (found " +
                              std::to_string(ev0.size()) + " of N P = " + std::to_string(n) + ")");

    MistunedPkResult res;
    res.n_blades = nb;
    res.n_modes = p;
    res.n_strips = static_cast<int>(rotor.strips.size());
    res.roots.resize(static_cast<size_t>(n));

    auto solve_root = [&](int r) {
        PkRoot root;
        root.start_mode = r;
        double omega = ev0[static_cast<size_t>(r)].imag();
        detail::FrequencyIteration step(options.secant);
        std::vector<std::complex<double>> ev;
        std::vector<Eigen::VectorXcd> vec;
        for (int it = 1; it <= options.max_iter; ++it) {
            root.iterations = it;
            try {
                Eigen::MatrixXcd re(n, p), im(n, p);
                for (int k = 0; k < nb; ++k) {
                    const Eigen::MatrixXcd a = generalized_aero_force(blade, omega, 2.0 * kPi * k / nb, aero);
                    re.middleRows(k * p, p) = a.real().cast<cdouble>();
                    im.middleRows(k * p, p) = a.imag().cast<cdouble>();
                }
                rotor_roots(s, llt, rotor::influence_coefficients(re), rotor::influence_coefficients(im), omega, ev,
                            vec);
            } catch (const std::exception& e) {
                root.message = std::string("aerodynamics/eigen-solve failed at iteration ") + std::to_string(it) +
                               ": " + e.what();
                return root;
            }
            if (static_cast<int>(ev.size()) != n) {
                root.message = "only " + std::to_string(ev.size()) + " of N P = " + std::to_string(n) +
                               " roots are oscillatory at iteration " + std::to_string(it);
                return root;
            }
            const std::complex<double> sv = ev[static_cast<size_t>(r)];
            const double g = sv.imag(), res_w = g - omega;
            root.eigenvalue = sv;
            root.damping_ratio = -sv.real() / std::abs(sv);
            root.frequency_hz = g / (2.0 * kPi);
            root.eigenvector = vec[static_cast<size_t>(r)];
            root.reduced_frequency.resize(res.n_strips);
            for (int m = 0; m < res.n_strips; ++m)
                root.reduced_frequency(m) =
                    omega * rotor.strips[static_cast<size_t>(m)].chord / rotor.strips[static_cast<size_t>(m)].velocity;
            root.residual = std::abs(res_w) / omega;
            if (std::abs(res_w) <= options.tol * omega) {
                root.converged = true;
                return root;
            }
            omega = step.next(omega, g);
        }
        root.message = "p-k iteration not converged after max_iter = " + std::to_string(options.max_iter) +
                       " eigen-solves (relative frequency residual " + to_string_prec(root.residual) + ")";
        return root;
    };

    detail::parallel_for(static_cast<size_t>(n), options.threads,
                         [&](size_t r) { res.roots[r] = solve_root(static_cast<int>(r)); });

    res.converged = true;
    std::ostringstream msg;
    int bad = 0;
    for (int r = 0; r < n; ++r) {
        const PkRoot& q = res.roots[static_cast<size_t>(r)];
        res.iterations = std::max(res.iterations, q.iterations);
        if (std::isfinite(q.residual)) res.residual = std::max(res.residual, q.residual);
        if (!q.converged) {
            res.converged = false;
            if (bad++ < 5) msg << (bad > 1 ? "; " : "") << "root " << r << ": " << q.message;
        }
    }
    res.message = msg.str();
    return res;
}

}  // namespace turboflutter::flutter
