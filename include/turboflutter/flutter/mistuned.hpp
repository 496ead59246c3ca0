#pragma once
/// \file mistuned.hpp
/// p-k of a (mistuned) rotor in individual-blade coordinates (theory eq. 2.31-2.35 with the p-k
/// iteration of eq. 6.7-6.12).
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
/// coefficients of eq. 2.32) and a tuned rotor reproduces the per-IBPA p-k roots exactly.
/// The 2NP complex state matrix [[0, I], [-M^-1 (K - L[Re A]), -M^-1 (C - L[Im A]/w)]] has NP
/// roots with Im s > 0; root r iterates its own w_r (every strip at lambda_m = w_r c_m / V_m,
/// every IBPA evaluated at that w_r) and takes the r-th root by increasing frequency.
/// Cost per iteration and root: N * M aerodynamic evaluations and one 2NP complex eigen-solve.

#include "turboflutter/flutter/pk.hpp"
#include "turboflutter/flutter/strip.hpp"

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

/// Result of mistuned_pk: N*P roots sorted by frequency; eigenvectors of length N*P.
struct MistunedPkResult {
    int n_blades = 0, n_modes = 0, n_strips = 0;
    std::vector<PkRoot> roots;   ///< PkRoot::eigenvector is blade-major (N*P)
    bool converged = false;
    int iterations = 0;
    double residual = 0.0;
    std::string message;
};

/// p-k roots of the rotor in individual-blade coordinates (see file comment).  `aero` defaults
/// to linsub_aero(); options.threads parallelises over roots; options.selection is ignored
/// (frequency rank), options.track is ignored.
MistunedPkResult mistuned_pk(const MistunedRotor& rotor, const PkOptions& options = {},
                             const AeroProvider& aero = AeroProvider());

}  // namespace turboflutter::flutter
