#pragma once
/// \file aero.hpp
/// Aerodynamic providers for the p-k solver and the strip force matrix Q_m (eq. 6.7-6.8).
///
/// A provider returns, for one strip at reduced frequency lambda = w c / V and IBPA sigma [rad],
/// the 2 x 2 block of LINSUB coefficients about the strip's pitch axis (time factor exp(+i w t)):
///     C = [[C00, C01], [C10, C11]],
/// f = rho V c (C00 h_dot + C01 V alpha),   m = rho V c^2 (C10 h_dot + C11 V alpha),
/// with f the lift per unit span along +y and m the moment per unit span anticlockwise about the
/// pitch axis (see cascade/linsub.hpp).  With h_dot = i w h = i lambda (V/c) h this gives the
/// dimensional force per unit span per unit (h [m], alpha [rad]):
///     [f; m] = Q [h; alpha],
///     Q = rho V^2 [[ i lambda C00,      c C01  ],
///                  [ i lambda c C10,  c^2 C11  ]].
/// For harmonic motion Q x = Re(Q) x + (Im(Q)/w) x_dot, so the aerodynamic stiffness and
/// damping of eq. 6.8 are K_A = -Re Q and C_A = -Im Q / w (the generalized aerodynamic force
/// enters the equation of motion as  M q'' + (C + C_AE) q' + (K + K_AE) q = 0  with
/// K_AE = -Re A, C_AE = -Im A / w, A = sum_m Delta r_m U_m^T Q_m U_m).

#include "turboflutter/flutter/strip.hpp"

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <string>

namespace turboflutter::flutter {

using cdouble = std::complex<double>;

/// Aerodynamic provider: (strip, strip index, lambda >= 0, sigma [rad]) -> LINSUB 2x2 block about
/// strip.pitch_axis.  Must be thread-safe when the solver runs on several threads.
using AeroProvider =
    std::function<Eigen::Matrix2cd(const Strip& strip, int strip_index, double reduced_frequency, double ibpa)>;

/// Options of the default provider (the cascade solver turboflutter::cascade::linsub).
struct LinsubAeroOptions {
    int n_points = 0;         ///< collocation points, 0 = cascade::default_n_points_for (the converged default)
    std::string kernel = "auto";  ///< "auto" | "smith" | "whitehead"
    /// Summation target of the kernel series (cascade::CascadeParams::series_tol), in [1e-13, 1e-6].
    /// The p-k default 1e-7 keeps the coefficients within about 1e-7 of the full summation, below
    /// pk's default frequency tolerance in effect (docs/flutter.md); 1e-13 gives the cascade
    /// solver's full accuracy.
    double series_tol = 1e-7;
    void validate() const;
};

/// Provider that calls cascade::linsub with the strip's gap_chord, stagger, mach, pitch_axis.
AeroProvider linsub_aero(const LinsubAeroOptions& options = {});

/// The coarse companion of linsub_aero(options) for the first eigen-solve of a p-k root
/// (PkOptions::start_aero): half the collocation points (of options.n_points, or of the default,
/// at least 8) and series_tol 1e-6, at about two thirds of a solve's cost (its accuracy on the
/// Table 6.1 rotor: docs/flutter.md).
AeroProvider linsub_start_aero(const LinsubAeroOptions& options = {});

/// Isolated incompressible flat plate (Theodorsen; Sears is not needed for motion), converted
/// to the LINSUB normalisation about strip.pitch_axis: the limit s/c -> infinity, M = 0 of LINSUB.
/// Ignores gap, stagger, Mach and IBPA.  Requires lambda > 0.
AeroProvider theodorsen_aero();

/// The LINSUB block of the isolated flat plate about chord fraction `pitch_axis` at lambda > 0.
Eigen::Matrix2cd theodorsen_coefficients(double reduced_frequency, double pitch_axis);

/// Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)), Hankel functions of the second kind,
/// k = lambda / 2 > 0 (semi-chord reduced frequency).
cdouble theodorsen_function(double k);

/// Provider that returns zero (aerodynamics switched off).
AeroProvider no_aero();

/// Dimensional strip force matrix Q (see file comment) from the LINSUB block.
Eigen::Matrix2cd strip_force_matrix(const Strip& strip, const Eigen::Matrix2cd& linsub_block,
                                    double reduced_frequency);

}  // namespace turboflutter::flutter
