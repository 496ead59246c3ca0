#pragma once
/// \file eigenvalues.hpp
/// Frozen-frequency eigenvalues of tuned and mistuned rotors (theory, eq. 2.16-2.19, 2.32-2.35,
/// 2.41-2.48, 2.68-2.73).  Conventions: fourier.hpp.
///
/// A rotor of N blades with G DOFs each, blade-major (entry m*G + g is DOF g of blade m), obeys
///     M q'' + C q' + K q = A q,
/// with M (symmetric positive definite), C (optional) and K real N*G x N*G matrices (per-blade
/// blocks on the diagonal for structurally uncoupled blades, unequal blocks for a mistuned rotor)
/// and A the complex aerodynamic stiffness: the influence coefficients L scaled by the dynamic
/// pressure and the strip size (e.g. A = 1/2 rho V^2 c^2 dr L of eq. 2.16, or rho U^2 c^2 dr L with
/// LINSUB's normalisation), frozen at one reduced frequency.  The roots s of
///     det(s^2 M + s C + K - A) = 0
/// with motion q exp(s t) (s = sigma + i w) are the aeroelastic eigenvalues; a rotor is stable when
/// every Re s < 0.  Of the 2 N G roots the N G "physical" ones with Im s > 0 are returned (a
/// statically divergent pair, Im s = 0, gives its root with Re s > 0).
///
/// Damped rotors: a message is set when fewer than NG roots have Im s > 0 (among zero-frequency
/// roots the one of larger Re s, the less stable, is kept).  Dense, O((NG)^3); the solution
/// route (undamped through M^{-1}(K - A), damped through the companion form): docs/rotor.md.

#include <Eigen/Core>

#include <string>

namespace turboflutter::rotor {

/// Options of frozen_eigenvalues().
struct FrozenOptions {
    int n_blades = 0;              ///< N >= 1 dividing the system size N*G; 0: one DOF per blade (N = size)
    bool compute_vectors = false;  ///< also return eigenvectors in the three coordinate systems

    /// Throws InvalidArgument unless n_blades >= 0.
    void validate() const;
};

/// Result of frozen_eigenvalues().
struct FrozenResult {
    Eigen::VectorXcd s;  ///< the N*G roots with Im s >= 0, ascending Im s (then Re s)
    /// Column k: eigenvector of s(k) in blade coordinates (unit 2-norm, largest entry real > 0);
    /// empty unless compute_vectors.
    Eigen::MatrixXcd blade_vectors;
    Eigen::MatrixXcd travelling_vectors;  ///< E^* blade_vectors (unit 2-norm too: E is unitary)
    Eigen::MatrixXcd standing_vectors;    ///< D^{-1} P^T blade_vectors
    int n_blades = 0;                     ///< N
    int dofs = 0;                         ///< G
    bool converged = true;                ///< false if the eigenvalue iteration failed
    std::string message;                  ///< empty, or what went wrong / what to watch
};

/// Frozen-frequency roots of a (tuned or mistuned) rotor in blade coordinates.
/// mass, stiffness: real n x n (n = N*G); damping: real n x n, or an empty (0 x 0) matrix for none;
/// aero_stiffness: complex n x n.  Throws InvalidArgument for mis-sized or non-finite inputs, a
/// mass that is not symmetric positive definite, or N not dividing n.
FrozenResult frozen_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& mass,
                                const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                                const Eigen::Ref<const Eigen::MatrixXcd>& aero_stiffness,
                                const Eigen::Ref<const Eigen::MatrixXd>& damping,
                                const FrozenOptions& options = FrozenOptions{});

/// Undamped overload.
FrozenResult frozen_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& mass,
                                const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                                const Eigen::Ref<const Eigen::MatrixXcd>& aero_stiffness,
                                const FrozenOptions& options = FrozenOptions{});

/// Roots of a tuned rotor solved one formulation block at a time.
struct WaveRoots {
    Eigen::VectorXcd s;   ///< N*G roots, grouped by wave (see the functions), ascending Im s in a group
    Eigen::VectorXi wave; ///< per root: IBPA index n (travelling) or harmonic r (standing)
    bool converged = true;
    std::string message;
};

/// Tuned rotor in travelling-wave coordinates (eq. 2.19, 2.48): for each n = 0..N-1 the G roots of
/// det(s^2 M_b + s C_b + K_b - A_n) = 0, where A_n is block n of the stacked ((N*G) x G) aerodynamic
/// travelling-wave stiffness `aero_coefficients` (the scaled l(sigma_n)).  Roots ordered by n.
/// mass_blade, stiffness_blade (and damping_blade, or 0 x 0 for none): real G x G of one blade.
WaveRoots travelling_wave_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& mass_blade,
                                      const Eigen::Ref<const Eigen::MatrixXd>& stiffness_blade,
                                      const Eigen::Ref<const Eigen::MatrixXcd>& aero_coefficients,
                                      const Eigen::Ref<const Eigen::MatrixXd>& damping_blade);

/// Tuned rotor in standing-wave coordinates (eq. 2.68-2.69): P^T (.) P decouples the rotor into the
/// harmonics r = 0..floor(N/2).  r = 0 and (N even) r = N/2 are G x G problems with A_0, A_{N/2};
/// every other r couples c_r and s_r in a 2G x 2G problem with aerodynamic stiffness
///     [[S, -i D], [i D, S]],   S = (A_r + A_{N-r}) / 2,   D = (A_r - A_{N-r}) / 2,
/// and block-diagonal structure diag(M_b, M_b) etc.  Roots ordered by r (2G roots for a pair).
WaveRoots standing_wave_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& mass_blade,
                                    const Eigen::Ref<const Eigen::MatrixXd>& stiffness_blade,
                                    const Eigen::Ref<const Eigen::MatrixXcd>& aero_coefficients,
                                    const Eigen::Ref<const Eigen::MatrixXd>& damping_blade);

/// The dense complex eigensolver this library was built with: "lapack-zgeev" (built with
/// TURBOFLUTTER_HAVE_LAPACK) or "eigen" (Eigen's ComplexEigenSolver).
std::string eigensolver_backend();

/// Block-diagonal N*G x N*G matrix from stacked per-blade blocks ((N*G) x G, block m = blade m).
Eigen::MatrixXd block_diagonal(const Eigen::Ref<const Eigen::MatrixXd>& blocks);

/// Block-diagonal N*G x N*G matrix repeating one G x G blade matrix N times (a tuned rotor).
Eigen::MatrixXd block_diagonal(const Eigen::Ref<const Eigen::MatrixXd>& blade, int n_blades);

}  // namespace turboflutter::rotor
