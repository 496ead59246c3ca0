#pragma once
/// \file pk.hpp
/// p-k flutter eigenvalues of a tuned blade row in travelling-wave coordinates (eq. 6.7-6.12).
///
/// For every requested IBPA sigma and every mode k the solver iterates the frequency w_k:
///   1. each strip's reduced frequency lambda_m = w_k c_m / V_m;
///   2. A(w) = sum_m Delta r_m U_m^T Q_m(lambda_m, sigma) U_m (aero.hpp);
///   3. eigenvalues s of the 2P state matrix
///        [[0, I], [-M^-1 (K - Re A), -M^-1 (C - Im A / w)]]   (eq. 6.10);
///   4. branch k takes one of the P oscillatory roots (Im s > 0) of that matrix by a rule that
///      depends on the matrix only, so two branches cannot settle on the same root:
///      RootSelection::Frequency (default, as NASTRAN's PK method): the k-th by increasing
///      frequency; RootSelection::Mac: the root given to structural mode k by the one-to-one
///      MAC assignment of the P roots to the P structural modes (tracking.hpp);
///   5. w_k <- Im s (eq. 6.12), accelerated by a secant step on r(w) = Im s(w) - w after the
///      second solve; once two solves bracket the root of r (opposite signs), a step that leaves
///      the bracket or does not halve |r| is replaced by the Illinois regula falsi step (near an
///      acoustic resonance the coefficients vary like a square root of lambda and the plain
///      steps can cycle); stop when |Im s - w| <= tol * w.
/// Branch k starts from the k-th structural root (aero off, sorted by frequency).  When fewer than
/// P roots of the state matrix are oscillatory (a root went real, e.g. a heavily damped plunge
/// branch far above the flutter speed) the branch stops with converged = false and a message.
/// With PkOptions::track the result's column k is the MAC-tracked mode k (walking the sorted IBPAs
/// from the structural modes); PkRoot::start_mode tells which branch produced it.
/// Cost: one aerodynamic evaluation per strip and eigen-solve (about 4-5 per root with the secant).
/// Sign convention: time factor exp(s t), stable when Re s < 0; damping ratio zeta = -Re s / |s|.

#include "turboflutter/flutter/aero.hpp"
#include "turboflutter/flutter/strip.hpp"

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace turboflutter::flutter {

/// How branch k picks its root among the P oscillatory roots of the state matrix.
enum class RootSelection {
    Frequency,  ///< k-th root by increasing frequency
    Mac,        ///< root assigned to structural mode k by one-to-one MAC
};

/// Options of the p-k iteration.
struct PkOptions {
    double tol = 1e-8;     ///< relative frequency tolerance, 0 < tol < 1
    int max_iter = 50;     ///< eigen-solves per root, >= 1
    int threads = 1;       ///< worker threads over (IBPA, mode) pairs, >= 1
    bool secant = true;    ///< secant acceleration with the bracket safeguard (false: plain fixed-point iteration of eq. 6.12)
    bool track = true;     ///< relabel modes along the sorted IBPAs by MAC (tracking.hpp)
    RootSelection selection = RootSelection::Frequency;  ///< branch rule (file comment, step 4)
    void validate() const;
};

/// One converged (or not) p-k root.
struct PkRoot {
    std::complex<double> eigenvalue{NAN, NAN};  ///< s [1/s], Im s > 0
    double damping_ratio = NAN;    ///< -Re s / |s|
    double frequency_hz = NAN;     ///< Im s / (2 pi)
    Eigen::VectorXd reduced_frequency;  ///< lambda_m at the returned root, one per strip
    Eigen::VectorXcd eigenvector;  ///< modal vector q (P), unit 2-norm, largest entry real > 0
    int iterations = 0;            ///< eigen-solves performed
    bool converged = false;
    double residual = NAN;         ///< |Im s - w| / w at the returned root
    int start_mode = -1;           ///< structural mode the branch started from
    std::string message;           ///< empty when converged (and distinct from the other branches)
};

/// p-k result over n_ibpa IBPAs and P modes.
struct PkResult {
    std::vector<double> ibpa;      ///< sigma [rad], in the order requested
    int n_modes = 0;
    int n_strips = 0;
    std::vector<PkRoot> roots;     ///< index i_ibpa * n_modes + k
    bool converged = false;        ///< all roots converged
    int iterations = 0;            ///< largest per-root iteration count
    double residual = 0.0;         ///< largest per-root residual
    std::string message;           ///< summary of the non-converged roots (empty when all converged)

    const PkRoot& root(int i_ibpa, int mode) const { return roots.at(static_cast<size_t>(i_ibpa) * n_modes + mode); }
    PkRoot& root(int i_ibpa, int mode) { return roots.at(static_cast<size_t>(i_ibpa) * n_modes + mode); }
    /// (n_ibpa x P) matrix of eigenvalues.
    Eigen::MatrixXcd eigenvalues() const;
};

/// Structural (aerodynamics off) roots with Im s > 0 sorted by frequency, and their modal vectors
/// (columns, normalised as PkRoot::eigenvector).  Throws InvalidArgument when fewer than P roots
/// are oscillatory (e.g. a non-positive stiffness).
void structural_roots(const StructuralModel& structure, Eigen::VectorXcd& eigenvalues,
                      Eigen::MatrixXcd& eigenvectors);

/// p-k over all requested IBPAs (radians).  `aero` defaults to linsub_aero().
/// Throws InvalidArgument for invalid input (model, options, non-finite IBPA); a root that does
/// not converge is reported with converged = false and a message, never silently.
PkResult pk(const BladeModel& model, const std::vector<double>& ibpa, const PkOptions& options = {},
            const AeroProvider& aero = AeroProvider());

/// The p-k iteration of branch `branch` at one IBPA, started from the structural roots
/// (`structural_values`, `structural_vectors` as returned by structural_roots).
PkRoot pk_root(const BladeModel& model, double ibpa, int branch, const Eigen::VectorXcd& structural_values,
               const Eigen::MatrixXcd& structural_vectors, const PkOptions& options, const AeroProvider& aero);

/// Generalized aerodynamic force matrix A(w) = sum_m Delta r_m U_m^T Q_m U_m at angular frequency
/// w > 0 (per-strip lambda_m = w c_m / V_m) and IBPA sigma.
Eigen::MatrixXcd generalized_aero_force(const BladeModel& model, double omega, double ibpa,
                                        const AeroProvider& aero);

/// Eigenvalues (2P) and modal parts of the eigenvectors (P x 2P) of the frozen-frequency
/// state matrix of eq. 6.10 for a given generalized force A evaluated at w > 0.
void frozen_roots(const StructuralModel& structure, const Eigen::MatrixXcd& aero_force, double omega,
                  Eigen::VectorXcd& eigenvalues, Eigen::MatrixXcd& eigenvectors);

}  // namespace turboflutter::flutter
