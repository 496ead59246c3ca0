#pragma once
/// \file work.hpp
/// Aerodynamic work per cycle and aerodynamic damping of an assumed harmonic mode, from a
/// given LINSUB-normalised coefficient matrix (theory chapter 4, eq. 4.1-4.13).
///
/// These functions do not call the cascade solver: the coefficients may come from
/// turboflutter::cascade::linsub, from the original LINSUB, from CFD or from a closed form.
///
/// Conventions of the coefficient matrix C (those of include/turboflutter/cascade/linsub.hpp):
/// - time factor exp(+i w t); reduced frequency lambda = w c / U on the full chord;
/// - plunge h normal to the chord (+y), pitch alpha anticlockwise (trailing edge towards +y,
///   nose down) about the reference axis `coefficient_axis` (chord fraction from the LE);
/// - C(0,0) = f / (rho U c h_dot), C(0,1) = f / (rho U^2 c alpha),
///   C(1,0) = m / (rho U c^2 h_dot), C(1,1) = m / (rho U^2 c^2 alpha), lift f along +y,
///   moment m anticlockwise about `coefficient_axis`.  A 5x5 LINSUB matrix may be passed: only
///   its upper-left 2x2 motion block is used.
///
/// Conventions of the motion (Standard Configurations, eq. 4.7-4.9):
/// - y(t) = c Re(plunge exp(i w t)): bending displacement of the pitch axis along +y [chords];
/// - theta(t) = Re(pitch exp(i w t)): torsion about `pitch_axis`, positive nose up (clockwise,
///   i.e. alpha = -theta) [rad];
/// - so the point of the chord at `coefficient_axis` moves by h = y + (pitch_axis -
///   coefficient_axis) c theta (eq. 4.7 with the LINSUB leading-edge axis).
///
/// Work and damping (eq. 4.2-4.5):
/// - W = integral over one cycle of (f dh + m dalpha), the work done BY the flow ON the blade
///   per unit span, W = (1/2) rho U^2 c^2 C_w;
/// - C_w > 0: the flow feeds energy into the vibration (unstable);
/// - damping Xi = -C_w / (pi a^2) with a the amplitude of the reference motion (|plunge| in
///   chords or |pitch| in radians); Xi > 0 is stable.
///
/// The closed form of C_w used (a Hermitian form in the motion) and its derivation: docs/energy.md.

#include <Eigen/Core>
#include <complex>
#include <string>

namespace turboflutter::energy {

using cdouble = std::complex<double>;

/// A pure single-degree-of-freedom mode.
enum class Mode {
    Plunge,  ///< bending: y only (normalisation by |plunge|, chords)
    Pitch,   ///< torsion: theta only (normalisation by |pitch|, radians)
};

/// Parse "plunge" | "pitch" (also "bending" | "torsion"); throws InvalidArgument otherwise.
Mode parse_mode(const std::string& name);
/// Lower-case name of a mode ("plunge" or "pitch").
std::string mode_name(Mode mode);

/// Harmonic motion of a blade section in the Standard-Configuration convention (eq. 4.7-4.9).
struct Motion {
    cdouble plunge{0.0, 0.0};  ///< y_bar exp(i phi_y): bending of the pitch axis along +y [chords]
    cdouble pitch{0.0, 0.0};   ///< theta_bar exp(i phi_theta): torsion, nose up (alpha = -theta) [rad]
    double pitch_axis = 0.5;   ///< torsion axis, chord fraction from the leading edge (finite)

    /// Throws InvalidArgument unless both amplitudes and the axis are finite.
    void validate() const;
};

/// Hermitian work matrix A of the mode coordinates q = (plunge, pitch):
/// C_w = pi q^H A q = pi (A00 |y|^2 + A11 |theta|^2 + 2 Re(conj(y) A01 theta)).
/// Pure-mode dampings are -A00 (plunge) and -A11 (pitch); the eigenvector of the largest
/// eigenvalue of A is the least damped combined mode of unit norm.
/// `coefficients` is 2x2 or 5x5 (see file comment), referred to `coefficient_axis`.
Eigen::Matrix2cd work_matrix(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients,
                             double reduced_frequency, double pitch_axis, double coefficient_axis);

/// Work-per-cycle coefficient C_w (eq. 4.3-4.5) in closed form.  The coefficient matrix is
/// referred to `coefficient_axis`; the motion's torsion is about `motion.pitch_axis`.
double work_per_cycle(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                      const Motion& motion, double coefficient_axis);
/// Same, with the coefficient matrix referred to the motion's own pitch axis (what
/// cascade::linsub returns when CascadeParams::pitch_axis == motion.pitch_axis).
double work_per_cycle(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                      const Motion& motion);

/// Work-per-cycle coefficient by direct numerical integration over one cycle of the real
/// signals (eq. 4.2, 4.5): the lift and the moment are transferred to the pitch axis and
/// C_w = 2 * integral_0^{2 pi} [ f(t') y_dot(t') + M_theta(t') theta_dot(t') ] dt' with the
/// periodic rectangle rule on `n_steps` >= 3 equally spaced instants (exact for the
/// trigonometric integrand of degree 2, to rounding).  An independent route to work_per_cycle.
double work_per_cycle_integrated(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients,
                                 double reduced_frequency, const Motion& motion,
                                 double coefficient_axis, int n_steps = 64);

/// Damping of a pure mode in closed form: Xi_plunge = -2 lambda Re C00 (independent of the axes),
/// Xi_pitch = -2 Im[C11 - d (C01 + i lambda C10) + i lambda d^2 C00] with d = pitch_axis -
/// coefficient_axis (= -2 Im C11 when the matrix is referred to the pitch axis).
double aerodynamic_damping(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                           Mode mode, double pitch_axis, double coefficient_axis);
/// Same, with the coefficient matrix referred to `pitch_axis`.
double aerodynamic_damping(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                           Mode mode, double pitch_axis = 0.5);

/// Damping of a (combined) motion normalised by the amplitude of one of its components:
/// Xi = -C_w / (pi |reference amplitude|^2).  Throws InvalidArgument when that amplitude is 0.
double aerodynamic_damping(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                           const Motion& motion, double coefficient_axis, Mode reference);

/// Xi = -work / (pi amplitude^2) (eq. 4.4).  Throws InvalidArgument unless work is finite and
/// amplitude is finite and non-zero.
double damping_from_work(double work, double amplitude);

}  // namespace turboflutter::energy
