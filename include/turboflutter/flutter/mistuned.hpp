#pragma once
/// \file mistuned.hpp
/// p-k of a (mistuned) rotor in individual-blade coordinates (theory eq. 2.31-2.35 with the p-k
/// iteration of eq. 6.7-6.12), its Monte Carlo over random mistuning, and the frozen-frequency
/// whole-rotor aerodynamic matrix.  Method, accuracy and cost: docs/flutter.md ("Mistuned rotors").
///
/// N blades share the strips (aerodynamics of the tuned cascade) but each has its own modal
/// M_j, K_j, C_j (P modes, same mode shapes).  Coordinates are blade-major (entry j*P + p is
/// mode p of blade j) and IBPAs sigma_n = 2 pi n / N with blade j leading blade 0 by j sigma_n
/// (the conventions of turboflutter::rotor and of LINSUB).
///
/// At a frequency w the travelling-wave generalized forces A_n(w) (pk.hpp) give the aerodynamic
/// stiffness and damping in blade coordinates as influence-coefficient matrices
/// (rotor::influence_coefficients, L = E diag(.) E^*):
///     K_AE = -L[Re A_n],   C_AE = -L[Im A_n] / w,
/// so that at s = i w the aerodynamic force is L[A_n] q (the frozen-frequency influence
/// coefficients of eq. 2.32) and a tuned rotor reproduces the per-IBPA p-k roots.
///
/// One branch per (wave n, mode k), started from the tuned reference rotor's p-k root (every blade
/// the mean of the blades' M, K, C) and followed by continuation: a tuned rotor returns the tuned
/// roots, one per (IBPA, mode).  A branch that ends on another's root is restarted; a collision that
/// remains is reported (converged = false, a message naming the other branch).  Cost per iteration
/// and root: one LU factorisation of the N P x N P matrix and N * (strips) aerodynamic evaluations
/// (interpolated from per-strip tables where they pass their accuracy check).

#include "turboflutter/flutter/pk.hpp"
#include "turboflutter/flutter/strip.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace turboflutter::flutter {

/// A rotor of N blades with individual structures and shared strips.
struct MistunedRotor {
    std::vector<StructuralModel> blades;  ///< N >= 1 blade structures, all with P modes
    std::vector<Strip> strips;            ///< strips of every blade (mode shapes 2 x P)
    int n_blades() const { return static_cast<int>(blades.size()); }
    void validate() const;
};

/// Tuned rotor: N copies of `blade`.
MistunedRotor tuned_rotor(const BladeModel& blade, int n_blades);
/// Stiffness-mistuned rotor: blade j has K_j = (1 + epsilon_j) K (epsilon_j > -1).
MistunedRotor stiffness_mistuned_rotor(const BladeModel& blade, const std::vector<double>& epsilon);
/// Frequency-mistuned rotor: every blade-alone frequency of blade j is (1 + delta_j) times the
/// nominal one (delta_j > -1), i.e. K_j = (1 + delta_j)^2 K (frequency_to_stiffness_mistuning).
MistunedRotor frequency_mistuned_rotor(const BladeModel& blade, const std::vector<double>& delta);
/// Frequency mistuning from measured blade-alone frequencies (e.g. a ping test), one per blade
/// [Hz] of the blade's structural mode `frequency_mode` (0-based, by frequency):
/// delta_j = f_j / f_mode - 1 with f_mode the nominal blade's structural frequency of that mode.
std::vector<double> measured_frequency_mistuning(const BladeModel& blade, const std::vector<double>& blade_frequency_hz,
                                                 int frequency_mode = 0);
/// Rotor from measured blade-alone frequencies: frequency_mistuned_rotor of
/// measured_frequency_mistuning.
MistunedRotor measured_frequency_rotor(const BladeModel& blade, const std::vector<double>& blade_frequency_hz,
                                       int frequency_mode = 0);
/// Stiffness mistuning epsilon = (1 + delta)^2 - 1 that scales every natural frequency of a
/// blade by 1 + delta (mass unchanged); delta > -1.
double frequency_to_stiffness_mistuning(double delta);

/// Result of mistuned_pk: N*P roots sorted by frequency; eigenvectors of length N*P.
struct MistunedPkResult {
    int n_blades = 0, n_modes = 0, n_strips = 0;
    std::vector<PkRoot> roots;   ///< PkRoot::eigenvector is blade-major (N*P); start_mode = family k
    std::vector<int> wave;       ///< per root: the travelling wave n of the tuned root it started from
    /// Per root (rows) and wave n (columns): the fraction of the eigenvector's energy in wave n,
    /// sum_p |sum_j x_{j p} exp(-i j sigma_n)|^2 / (N |x|^2); each row sums to 1.
    Eigen::MatrixXd ibpa_content;
    int least_stable = -1;       ///< index of the converged root with the least damping ratio (-1: none)
    PkResult tuned;              ///< the tuned reference p-k (mean blade) at sigma_n, n = 0..N-1
    bool converged = false;
    bool non_unique = false;     ///< some branch has more than one fixed point (PkRoot::multiplicity)
    int iterations = 0;
    double residual = 0.0;
    int continuation_steps = 0;  ///< steps of the mistuning continuation (0: the direct start sufficed)
    int collisions = 0;          ///< branches restarted after ending on another branch's root
    std::string message;
};

/// p-k roots of the rotor in individual-blade coordinates (see file comment).  `aero` defaults
/// to linsub_aero(); options.threads parallelises the tuned reference, the tables and the roots;
/// options.selection and options.track are ignored.
MistunedPkResult mistuned_pk(const MistunedRotor& rotor, const PkOptions& options = {},
                             const AeroProvider& aero = AeroProvider());

/// Whole-rotor aerodynamic matrix in blade coordinates at angular frequency w > 0:
/// L[A_n(w)] = E diag(A_n(w)) E^* (N P x N P, blade-major), the load on the blades for unit
/// motion of each blade DOF (the frozen-frequency influence coefficients of eq. 2.32; the
/// rotor::MonteCarloParams::aero_stiffness of a tuned rotor with these blades).
Eigen::MatrixXcd rotor_aero_matrix(const BladeModel& blade, int n_blades, double omega,
                                   const AeroProvider& aero = AeroProvider(), int threads = 1);

/// Inputs of mistuned_monte_carlo().
struct MistunedMonteCarloParams {
    BladeModel blade;              ///< the nominal blade
    int n_blades = 0;              ///< N >= 2
    double frequency_std = 0.0;    ///< std of delta_j (blade-alone frequency factor 1 + delta_j), in [0, 0.2]
    double stiffness_std = 0.0;    ///< std of epsilon_j (K_j = (1 + epsilon_j) K), in [0, 0.4]
    int samples = 100;             ///< >= 1
    std::uint64_t seed = 0;        ///< sample s draws with rotor::sample_seed(seed, s) (see .cpp)
    int threads = 1;               ///< worker threads over samples, >= 1 (results do not depend on it)
    bool keep_roots = false;       ///< keep every sample's MistunedPkResult
    /// Explicit patterns instead of draws (samples x N, entries > -1): row s is sample s's epsilon
    /// (K_j = (1 + epsilon_j) K); when given, samples = its rows and the standard deviations and
    /// the seed are not used.
    Eigen::MatrixXd stiffness_mistuning;
    PkOptions options;             ///< p-k options (threads ignored: one sample per thread)
    void validate() const;
};

/// Per-sample least stable root of the mistuned p-k.
struct MistunedMonteCarloResult {
    Eigen::VectorXd least_damping_ratio;  ///< (samples): least damping ratio over the N P roots
    Eigen::VectorXi mode;                 ///< (samples): mode family k of that root
    Eigen::MatrixXd ibpa_content;         ///< (samples x N): its travelling-wave energy fractions
    Eigen::VectorXcd eigenvalue;          ///< (samples): its eigenvalue s [1/s]
    Eigen::MatrixXcd eigenvector;         ///< (samples x N P): its blade-major eigenvector
    Eigen::MatrixXd stiffness_mistuning;  ///< (samples x N): the applied epsilon_j (frequency draws converted)
    std::vector<char> converged;          ///< (samples): every root of the sample converged
    std::vector<std::string> messages;    ///< (samples): the sample's message (empty when converged)
    std::vector<MistunedPkResult> roots;  ///< every sample's result when keep_roots
    double tuned_least_damping_ratio = NAN;  ///< of the tuned rotor (the zero-spread sample)
    int tuned_mode = -1;
    int threads_used = 1;
};

/// Monte Carlo of mistuned p-k: `samples` rotors, blade j of sample s with
/// K_j = (1 + delta_j)^2 (1 + epsilon_j) K, delta ~ N(0, frequency_std), epsilon ~ N(0,
/// stiffness_std) (rotor::random_mistuning, seeds sample_seed(seed, 2 s) and sample_seed(seed,
/// 2 s + 1)).  The tuned reference p-k and the aerodynamic tables are computed once (the table
/// intervals widened by 5 standard deviations of the frequency spread) and shared by the samples.
MistunedMonteCarloResult mistuned_monte_carlo(const MistunedMonteCarloParams& params,
                                              const AeroProvider& aero = AeroProvider());

}  // namespace turboflutter::flutter
