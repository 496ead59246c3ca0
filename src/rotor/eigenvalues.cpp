#include "turboflutter/rotor/eigenvalues.hpp"

#include "turboflutter/rotor/coordinates.hpp"
#include "rotor/checks.hpp"
#include "rotor/eigensolve.hpp"

namespace turboflutter::rotor {

namespace {

using Eigen::Index;
using cdouble = std::complex<double>;
// what F = K - A is made of, in the tuned functions' parameter names
const char* const kForce = "stiffness_blade - aero_coefficients";

// Per-blade check of a tuned rotor's blade matrices and stacked aerodynamic coefficients; returns N.
int check_tuned(const Eigen::Ref<const Eigen::MatrixXd>& mass_blade, const Eigen::Ref<const Eigen::MatrixXd>& stiffness_blade,
                const Eigen::Ref<const Eigen::MatrixXcd>& aero, const Eigen::Ref<const Eigen::MatrixXd>& damping_blade) {
    detail::check_structure(mass_blade, stiffness_blade, damping_blade, "_blade");
    const Index g = mass_blade.rows();
    if (aero.cols() != g || aero.rows() < g || aero.rows() % g != 0)
        throw InvalidArgument("aero_coefficients must be stacked G x G blocks ((N*G) x G with G = " + std::to_string(g) +
                              " from mass_blade), got " + detail::shape(aero.rows(), aero.cols()));
    detail::require_finite(aero, "aero_coefficients");
    const Index n = aero.rows() / g;
    detail::require_n_blades(static_cast<int>(n), "N (aero_coefficients rows / G)");
    return static_cast<int>(n);
}

void append(WaveRoots& out, Index& pos, const detail::QuadraticRoots& r, int wave) {
    out.s.segment(pos, r.s.size()) = r.s;
    out.wave.segment(pos, r.s.size()).setConstant(wave);
    pos += r.s.size();
    if (!r.converged) out.converged = false;
    if (!r.message.empty() && out.message.empty()) out.message = "wave " + std::to_string(wave) + ": " + r.message;
}

}  // namespace

void FrozenOptions::validate() const {
    if (n_blades < 0)
        throw InvalidArgument("n_blades must be >= 0 (0: one DOF per blade), got " + std::to_string(n_blades));
}

FrozenResult frozen_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& mass,
                                const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                                const Eigen::Ref<const Eigen::MatrixXcd>& aero_stiffness,
                                const Eigen::Ref<const Eigen::MatrixXd>& damping, const FrozenOptions& options) {
    options.validate();
    detail::check_structure(mass, stiffness, damping, "");
    const Index n = mass.rows();
    detail::require_shape(aero_stiffness, n, n, "aero_stiffness",
                          "a square " + std::to_string(n) + " x " + std::to_string(n) + " matrix like mass");
    detail::require_finite(aero_stiffness, "aero_stiffness");
    const int n_blades = options.n_blades == 0 ? static_cast<int>(n) : options.n_blades;
    const int g = detail::dofs_from_rows(n, n_blades, "mass");

    const Eigen::MatrixXcd F = stiffness.cast<cdouble>() - aero_stiffness;
    detail::QuadraticRoots r = detail::quadratic_roots(mass, damping, F, options.compute_vectors, "mass",
                                                         "stiffness - aero_stiffness", "damping");
    FrozenResult out;
    out.s = std::move(r.s);
    out.n_blades = n_blades;
    out.dofs = g;
    out.converged = r.converged;
    out.message = std::move(r.message);
    if (options.compute_vectors) {
        out.blade_vectors = std::move(r.vectors);
        out.travelling_vectors = travelling_from_blade(out.blade_vectors, n_blades);
        out.standing_vectors = standing_from_travelling(out.travelling_vectors, n_blades);
    }
    return out;
}

FrozenResult frozen_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& mass,
                                const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                                const Eigen::Ref<const Eigen::MatrixXcd>& aero_stiffness, const FrozenOptions& options) {
    return frozen_eigenvalues(mass, stiffness, aero_stiffness, Eigen::MatrixXd(), options);
}

WaveRoots travelling_wave_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& mass_blade,
                                      const Eigen::Ref<const Eigen::MatrixXd>& stiffness_blade,
                                      const Eigen::Ref<const Eigen::MatrixXcd>& aero_coefficients,
                                      const Eigen::Ref<const Eigen::MatrixXd>& damping_blade) {
    const int n_blades = check_tuned(mass_blade, stiffness_blade, aero_coefficients, damping_blade);
    const Index g = mass_blade.rows();
    WaveRoots out;
    out.s.resize(Index(n_blades) * g);
    out.wave.resize(Index(n_blades) * g);
    Index pos = 0;
    for (int wave = 0; wave < n_blades; ++wave) {
        const Eigen::MatrixXcd F = stiffness_blade.cast<cdouble>() - aero_coefficients.middleRows(Index(wave) * g, g);
        append(out, pos, detail::quadratic_roots(mass_blade, damping_blade, F, false, "mass_blade", kForce, "damping_blade"), wave);
    }
    return out;
}

WaveRoots standing_wave_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& mass_blade,
                                    const Eigen::Ref<const Eigen::MatrixXd>& stiffness_blade,
                                    const Eigen::Ref<const Eigen::MatrixXcd>& aero_coefficients,
                                    const Eigen::Ref<const Eigen::MatrixXd>& damping_blade) {
    const int n_blades = check_tuned(mass_blade, stiffness_blade, aero_coefficients, damping_blade);
    const Index g = mass_blade.rows();
    const cdouble i1(0.0, 1.0);
    WaveRoots out;
    out.s.resize(Index(n_blades) * g);
    out.wave.resize(Index(n_blades) * g);
    Index pos = 0;
    auto block = [&](int wave) { return aero_coefficients.middleRows(Index(wave) * g, g); };
    for (int r = 0; 2 * r <= n_blades; ++r) {
        if (r == 0 || 2 * r == n_blades) {  // c_0 and c_{N/2}: one wave each
            const Eigen::MatrixXcd F = stiffness_blade.cast<cdouble>() - block(r);
            append(out, pos, detail::quadratic_roots(mass_blade, damping_blade, F, false, "mass_blade", kForce, "damping_blade"), r);
            continue;
        }
        const Eigen::MatrixXcd S = 0.5 * (block(r) + block(n_blades - r));
        const Eigen::MatrixXcd D = 0.5 * (block(r) - block(n_blades - r));
        Eigen::MatrixXcd A2(2 * g, 2 * g);
        A2 << S, -i1 * D, i1 * D, S;
        Eigen::MatrixXd M2 = Eigen::MatrixXd::Zero(2 * g, 2 * g), K2 = M2, C2;
        M2.topLeftCorner(g, g) = mass_blade;
        M2.bottomRightCorner(g, g) = mass_blade;
        K2.topLeftCorner(g, g) = stiffness_blade;
        K2.bottomRightCorner(g, g) = stiffness_blade;
        if (damping_blade.size() > 0) {
            C2 = Eigen::MatrixXd::Zero(2 * g, 2 * g);
            C2.topLeftCorner(g, g) = damping_blade;
            C2.bottomRightCorner(g, g) = damping_blade;
        }
        const Eigen::MatrixXcd F = K2.cast<cdouble>() - A2;
        append(out, pos, detail::quadratic_roots(M2, C2, F, false, "mass_blade", kForce, "damping_blade"), r);
    }
    return out;
}

Eigen::MatrixXd block_diagonal(const Eigen::Ref<const Eigen::MatrixXd>& blocks) {
    const Index g = blocks.cols();
    if (g < 1 || blocks.rows() < g || blocks.rows() % g != 0)
        throw InvalidArgument("blocks must be stacked G x G blocks, an (N*G) x G matrix, got " +
                              detail::shape(blocks.rows(), blocks.cols()));
    const Index n = blocks.rows();
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, n);
    for (Index m = 0; m < n / g; ++m) out.block(m * g, m * g, g, g) = blocks.middleRows(m * g, g);
    return out;
}

Eigen::MatrixXd block_diagonal(const Eigen::Ref<const Eigen::MatrixXd>& blade, int n_blades) {
    detail::require_square(blade, "blade");
    detail::require_n_blades(n_blades);
    const Index g = blade.rows();
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(Index(n_blades) * g, Index(n_blades) * g);
    for (Index m = 0; m < n_blades; ++m) out.block(m * g, m * g, g, g) = blade;
    return out;
}

}  // namespace turboflutter::rotor
