#pragma once
/// \file pk.hpp
/// p-k flutter eigenvalues of a tuned blade row in travelling-wave coordinates (eq. 6.7-6.12).
///
/// For every requested IBPA sigma [rad] and mode k the frequency w_k [rad/s] is iterated: every
/// strip at lambda_m = w_k c_m / V_m, A(w) = sum_m Delta r_m U_m^T Q_m U_m (aero.hpp), the roots s
/// of the 2P state matrix [[0, I], [-M^-1 (K - Re A), -M^-1 (C - Im A / w)]] (eq. 6.10), and
/// w_k <- Im s (eq. 6.12, secant-accelerated with a bracket safeguard) until |Im s - w| <= tol * w.
/// Branch k picks its root by a rule of the matrix alone (RootSelection), so two branches never
/// share a root.  The roots do not depend on the order of the IBPAs nor on the thread count; a root
/// that does not converge is reported (converged = false and a message), never silently.
/// Time factor exp(s t), stable when Re s < 0; damping ratio zeta = -Re s / |s|.
/// Cost: one aerodynamic evaluation per strip and one O(P^3) eigen-solve per iteration, a few
/// iterations per root.  The algorithm (root selection, starting frequencies, the coarse first
/// solve) and its measurements: docs/flutter.md.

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
    Mac,        ///< root assigned to structural mode k by one-to-one mass-weighted MAC
};

/// Which converged branches get the fixed-point scan (docs/flutter.md, "Non-unique p-k roots").
enum class FixedPointScan {
    Off,        ///< none
    Resonance,  ///< those with an acoustic resonance of some strip inside the scan bracket (default)
    Always,     ///< every converged branch
};

/// Options of the p-k iteration.
struct PkOptions {
    double tol = 1e-8;     ///< relative frequency tolerance, 0 < tol < 1
    int max_iter = 50;     ///< eigen-solves per root, >= 1
    int threads = 1;       ///< worker threads over (IBPA, mode) pairs, >= 1
    bool secant = true;    ///< secant acceleration with the bracket safeguard (false: plain fixed-point iteration of eq. 6.12)
    bool track = true;     ///< relabel modes along the sorted IBPAs by MAC (tracking.hpp)
    RootSelection selection = RootSelection::Frequency;  ///< branch rule (docs/flutter.md, "Root selection")
    /// Provider of the first eigen-solve of a root started by pk()'s rule (not of a given
    /// start_frequency).  That solve only steers the iteration and never passes the convergence
    /// test; a start solve that fails is redone with the main provider (docs/flutter.md, "Coarse
    /// first solve").  Empty: the main provider, except for pk's own default (an empty `aero`),
    /// which starts with linsub_start_aero().
    AeroProvider start_aero;
    /// Fixed-point scan of converged branches: the residual Im s(w) - w of the branch sampled over
    /// [w (1 - scan_width), w (1 + scan_width)] around the root (finer around each strip's
    /// resonance frequencies), each sign change refined to tol.  A branch with several fixed
    /// points returns the least stable one and lists all (PkRoot::multiplicity, fixed_points).
    /// Away from resonances the coefficients vary slowly with w and the fixed point is unique,
    /// hence the default scans only where a resonance lies in the bracket.
    FixedPointScan scan = FixedPointScan::Resonance;
    double scan_width = 0.03;  ///< relative half-width of the scan bracket, in (0, 0.5)
    void validate() const;
};

/// One converged (or not) p-k root.  A root that did not converge (converged = false) has a NaN
/// eigenvalue, damping ratio and frequency and empty reduced_frequency and eigenvector; its
/// iterations, residual (of the last eigen-solve, NaN when none gave the branch a root) and
/// message (why, and the last iterate when there was one) are kept.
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
    bool scanned = false;          ///< the fixed-point scan ran on this branch (PkOptions::scan)
    /// Fixed points of the branch's frequency iteration found by the scan (1: unique, or not
    /// scanned); when > 1 this root is the least stable of them.
    int multiplicity = 1;
    std::vector<std::complex<double>> fixed_points;  ///< their eigenvalues s, by frequency (multiplicity > 1)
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
    bool non_unique = false;       ///< some branch has more than one fixed point (PkRoot::multiplicity)
    /// Upper Cholesky factor L^T of the modal mass M = L L^T (P x P): mode tracking compares
    /// eigenvectors by the mass-weighted MAC |a^H M b|^2 / (a^H M a b^H M b), the plain MAC of
    /// L^T a and L^T b, which does not depend on how the modal coordinates are scaled.  Empty:
    /// the plain MAC of the modal vectors.
    Eigen::MatrixXd mass_factor;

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

/// p-k over all requested IBPAs (radians), each branch started from the structural root or from
/// the converged roots at neighbouring IBPAs (docs/flutter.md, "Starting frequencies").  `aero`
/// defaults to linsub_aero().
/// Throws InvalidArgument for invalid input (model, options, non-finite IBPA); a root that does
/// not converge is reported with converged = false and a message, never silently.
PkResult pk(const BladeModel& model, const std::vector<double>& ibpa, const PkOptions& options = {},
            const AeroProvider& aero = AeroProvider());

/// The same with given starting frequencies: branch k at ibpa[i] starts from
/// start_frequency(i, k) [rad/s] (n_ibpa x P; for a repeated IBPA its first occurrence counts)
/// instead of the rule of pk() above, e.g. the converged roots at a neighbouring operating
/// point (flutter_boundary).  A NaN entry keeps the rule for that root; a start that fails before
/// max_iter is run again from the structural root, as a start from the neighbouring IBPAs.  The
/// convergence test is unchanged.  Throws InvalidArgument for a wrong shape or an entry that is
/// neither NaN nor positive and finite.
PkResult pk(const BladeModel& model, const std::vector<double>& ibpa, const PkOptions& options,
            const AeroProvider& aero, const Eigen::Ref<const Eigen::MatrixXd>& start_frequency);

/// The p-k iteration of branch `branch` at one IBPA, started from the structural root
/// Im structural_values(branch) (`structural_values`, `structural_vectors` as returned by
/// structural_roots); the vectors are the reference of RootSelection::Mac.
PkRoot pk_root(const BladeModel& model, double ibpa, int branch, const Eigen::VectorXcd& structural_values,
               const Eigen::MatrixXcd& structural_vectors, const PkOptions& options, const AeroProvider& aero);

/// The same iteration started from the frequency w = start_frequency [rad/s] instead of the
/// structural root (e.g. a converged root of the same branch at a neighbouring IBPA); no fallback
/// to the structural root; a start that is not positive and finite gives converged = false and a
/// message.
PkRoot pk_root(const BladeModel& model, double ibpa, int branch, const Eigen::VectorXcd& structural_values,
               const Eigen::MatrixXcd& structural_vectors, const PkOptions& options, const AeroProvider& aero,
               double start_frequency);

/// Generalized aerodynamic force matrix A(w) = sum_m Delta r_m U_m^T Q_m U_m at angular frequency
/// w > 0 (per-strip lambda_m = w c_m / V_m) and IBPA sigma.
Eigen::MatrixXcd generalized_aero_force(const BladeModel& model, double omega, double ibpa,
                                        const AeroProvider& aero);

/// Eigenvalues (2P) and modal parts of the eigenvectors (P x 2P) of the frozen-frequency
/// state matrix of eq. 6.10 for a given generalized force A evaluated at w > 0.  Solved in the
/// balanced form (mass-orthonormal coordinates y = L^T q, M = L L^T, and the state (y, y'/w_r)
/// with w_r^2 the mean |diagonal| of L^-1 (K - Re A) L^-T): the same eigenvalues, to near machine precision also
/// for kHz modes with disparate modal masses.
void frozen_roots(const StructuralModel& structure, const Eigen::MatrixXcd& aero_force, double omega,
                  Eigen::VectorXcd& eigenvalues, Eigen::MatrixXcd& eigenvectors);

}  // namespace turboflutter::flutter
