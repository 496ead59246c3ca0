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
///      mass-weighted MAC assignment of the P roots to the P structural modes (tracking.hpp).
///      When fewer than P roots are oscillatory (a pair went real, e.g. beyond a flutter point)
///      both rules use the MAC assignment of the oscillatory roots: the branches left without
///      one fail with a message, the others go on;
///   5. w_k <- Im s (eq. 6.12), accelerated by a secant step on r(w) = Im s(w) - w after the
///      second solve and, once two solves bracket the root of r (opposite signs), by the inverse
///      quadratic interpolation of the last three solves when it falls inside the bracket; a step
///      that leaves the bracket or does not halve |r| is replaced by the Illinois regula falsi step (near an
///      acoustic resonance the coefficients vary like a square root of lambda and the plain
///      steps can cycle); stop when |Im s - w| <= tol * w.
/// Starting frequency (pk()): the distinct requested IBPAs are sorted by their value wrapped to
/// [-pi, pi] and taken as a circle (the last one is a neighbour of the first).  Pass 1 solves every
/// 4th of them (positions 0, 4, 8, ...; every 2nd for 2 or 3 IBPAs) with branch k
/// started from the k-th structural root (aero off, sorted by frequency); each later pass halves
/// the spacing (positions 2, 6, ..., then the odd ones) and starts branch k at each of its IBPAs
/// from the converged frequencies of branch k at the nearest IBPAs of the earlier passes on either
/// side, linearly interpolated in the wrapped IBPA (only one side converged: its frequency;
/// neither: the structural root).  A branch started so that fails before max_iter (a root went real,
/// an aerodynamic error) is run again from the structural root with the eigen-solves left of
/// max_iter (PkRoot::iterations counts both runs).
/// The passes depend on the IBPA values only, so the roots do not depend on the order of the
/// requested IBPAs or on the thread count (the threads work over the (IBPA, mode) pairs of one
/// pass at a time), and a repeated IBPA is solved once and gets identical roots.  The start only
/// changes where the iteration begins: a root is converged only when a solve at the returned w
/// gave |Im s - w| <= tol * w.  pk_root() starts from the structural root, or from a given
/// frequency.
/// First solve: a root started from the structural root or from its neighbours is typically
/// 1e-4..5e-2 off, and its first eigen-solve only measures how far: it uses
/// PkOptions::start_aero (by default, for pk's own LINSUB provider, linsub_start_aero: half the
/// collocation points, series_tol 1e-6, about two thirds of a solve's cost), whose solve never passes
/// the convergence test and serves the secant step but not the bracket (a start provider that is
/// wrong only costs eigen-solves, tested with the isolated plate).  Given starts use the main
/// provider throughout.
/// When fewer than P roots of the state matrix are oscillatory (a root went real, e.g. a heavily
/// damped plunge branch far above the flutter speed) the branch stops with converged = false and a
/// message.
/// With PkOptions::track the result's column k is the MAC-tracked mode k (walking the sorted IBPAs
/// from the structural modes); PkRoot::start_mode tells which branch produced it.
/// Cost: one aerodynamic evaluation per strip and eigen-solve: about 4.3 eigen-solves per root from
/// the structural root, about 3 from the neighbours' frequencies (Table 6.1 rotor, 24 IBPAs: 3.8 on
/// average over the sweep, against 4.3 with every root from the structural root), the first of
/// each root with the start provider.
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
    RootSelection selection = RootSelection::Frequency;  ///< branch rule (file comment, step 4)
    /// Provider of the first eigen-solve of a root started from the structural root or from the
    /// neighbouring IBPAs (not of a given start_frequency, which may already be converged).  That
    /// start is typically 1e-4..5e-2 off the root and its solve only steers the iteration: a
    /// cheaper, coarser model serves, and its solve never passes the convergence test (the next
    /// solve, with the main provider, decides; a start solve that fails, by an error or without a
    /// root for the branch, is redone with the main provider).  Empty: the main provider, except for pk's own
    /// default (an empty `aero`), which starts with linsub_start_aero().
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

/// p-k over all requested IBPAs (radians), started as in the file comment ("Starting
/// frequency").  `aero` defaults to linsub_aero().
/// Throws InvalidArgument for invalid input (model, options, non-finite IBPA); a root that does
/// not converge is reported with converged = false and a message, never silently.
PkResult pk(const BladeModel& model, const std::vector<double>& ibpa, const PkOptions& options = {},
            const AeroProvider& aero = AeroProvider());

/// The same with given starting frequencies: branch k at ibpa[i] starts from
/// start_frequency(i, k) [rad/s] (n_ibpa x P; for a repeated IBPA its first occurrence counts)
/// instead of the rule of the file comment, e.g. the converged roots at a neighbouring operating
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
