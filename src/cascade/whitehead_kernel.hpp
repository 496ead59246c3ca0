#pragma once
/// \file whitehead_kernel.hpp
/// Whitehead's incompressible (M = 0) flat-plate cascade kernel, theory text section 3.3
/// (eq. 3.10-3.15), evaluated to near machine precision.
///
/// Conventions (those of LINSUB / the AGARD manual):
/// - time factor exp(+i w t), reduced frequency lambda = w c / U on the full chord;
/// - all lengths in chords; z = (x' - x)/c is the chordwise distance from a vortex at x on
///   blade 0 to the point x' on the chord line of blade 0 where the upwash is evaluated;
/// - blade m carries the vortex at x_m = x + m s sin(theta), y_m = m s cos(theta) with
///   strength Gamma_0 exp(i m sigma) (sigma: blade m leads blade 0 by m sigma);
/// - circulation positive anticlockwise: an isolated vortex induces the upwash
///   +Gamma/(2 pi (x' - x)), i.e. V(z) -> +1/(2 pi z) as z -> 0 (z > 0 is downstream).
///
/// With s/c = h, u = z e^{i theta}/h and v = z e^{-i theta}/h (eq. 3.13)
///   V(z) = (1/(4h)) [ e^{i theta} e^{-(pi - sigma) u} / sinh(pi u)
///                   + e^{-i theta} e^{(pi - sigma) v} / sinh(pi v) ],   0 < sigma < 2 pi,
/// evaluated with exponentials of non-positive real part only (no overflow for any z).
/// At sigma = 0 the constant V(-inf) = -(cos theta + i sin theta)/(2h) of that formula is
/// subtracted (eq. 3.14).  The result equals the symmetric lattice sum of eq. 3.13 (first
/// line) minus its own upstream limit -cos(theta)/(2h); both say "no induced velocity far
/// upstream".  Hence V is discontinuous at sigma = 0 for fixed z: as sigma -> 0+ (0-),
/// V(z) -> V^{sigma=0}(z) - e^{+i theta}/(2h) (resp. - e^{-i theta}/(2h)), because for
/// small |sigma| the row's field decays upstream only like exp(-|sigma| |z| cos(theta)/h).
/// The kernel K below is unaffected by adding a constant to V (the constant's wake
/// cancels it exactly), so for lambda > 0 K is continuous in sigma at 0: the slow mode
/// -e^{+/- i theta}/(2h) exp(|sigma| e^{+/- i theta} z/h) (sign of sigma) gives
/// K(sigma) - K(0) ~ -|sigma| e^{+/- 2 i theta}/(2 i lambda h^2) for small lambda, i.e. the
/// approach is linear in sigma but slow when lambda h^2 is small.  At lambda = 0, K = V
/// keeps the jump (the limits sigma -> 0 and lambda -> 0 do not commute).
///
/// The wake integral of eq. 3.15 is computed without truncating the upstream range: the
/// two halves of V are each quasi-periodic along their row of poles (period i h e^{-/+ i
/// theta}, multiplier e^{+/- i sigma}), which turns the integral from -inf to t0 = -1 into
/// one finite complex path integral divided by expm1(i lambda period +/- i sigma).  The
/// rest, from t0 to z along the real axis, is integrated with the pole 1/(2 pi t)
/// subtracted analytically (its principal value gives the log term) and Gauss-Legendre
/// panels graded towards the complex poles of the neighbouring blades.
///
/// Validity: any h > 0, |theta| < pi/2, lambda >= 0, any finite sigma, any finite z != 0.
/// Accuracy (measured against an independent 30-digit reference and checked by the tests):
/// about 1e-15 relative typically, <= ~1e-13 relative to max(|K|, |V|) for z in [-1, 1] \ {0},
/// h in [0.2, 1000], |theta| <= 89 deg, lambda in [0, 10], any sigma.  The evaluation is
/// backward stable: the worst cases (small h cos(theta), z next to the real part
/// n h sin(theta) of a neighbouring blade's image pole, where V has a sharp peak) are
/// values whose condition number is ~1e3-1e5, and there the error stays below
/// 2 (condition number) x 1.1e-16.  Larger |z| works but costs more (more poles and
/// oscillations between -1 and z).
///
/// Cost: the batch call computes the upstream integral once; for the real-axis part a large
/// batch builds Chebyshev panels independent of the points and evaluates the antiderivative
/// of the interpolant at each point (a small batch integrates Gauss-Legendre panels from one
/// sorted point to the next; the cheaper is chosen).  Measured (one core, -O2, CPU time):
/// 0.5-0.7 us per value for 400 points and 0.3-0.5 us for 2500 in ordinary geometries, up
/// to 2.6 / 1.0 us at h = 0.2, theta = 89 deg (many near-real poles).  A single call costs
/// 15-300 us (everything from scratch): prefer the batch.
///
/// All functions throw turboflutter::InvalidArgument for non-finite inputs, h <= 0,
/// |theta| >= pi/2, lambda < 0, and (V, K) for z == 0.

#include <complex>

namespace turboflutter::cascade::detail {

/// Inputs of the incompressible cascade kernel.  Angles in radians.
struct WhiteheadInputs {
    double gap_chord;          ///< h = s/c, > 0
    double stagger;            ///< theta [rad], |theta| < pi/2
    double reduced_frequency;  ///< lambda = w c / U, >= 0
    double ibpa;               ///< sigma [rad], any finite value (wrapped to (-pi, pi])
};

/// Upwash V(z) induced on blade 0's chord line at chordwise distance z (chords) by the row
/// of unit point vortices of strengths exp(i m sigma) (eq. 3.13; V(-inf) subtracted at
/// sigma = 0, eq. 3.14).  Normalised so that V(z) -> 1/(2 pi z) as z -> 0.  z != 0.
std::complex<double> whitehead_v(double z, const WhiteheadInputs& in);

/// Full kernel (eq. 3.15): K(z) = V(z) - i lambda exp(-i lambda z) PV int_{-inf}^{z}
/// exp(i lambda z1) V(z1) dz1, i.e. the bound vortex row plus its shed wakes.  The integral
/// is a principal value through the pole at z1 = 0.  K = V at lambda = 0 (and for
/// lambda < 1e-300).  z != 0.
std::complex<double> whitehead_kernel(double z, const WhiteheadInputs& in);

/// Batch version: out[i] = whitehead_kernel(z[i], in) for i < n (n >= 0).  The points are
/// sorted internally and the wake integral is accumulated from -inf through them, so the
/// cost per point falls with n.  Results agree with the single-point call to rounding.
void whitehead_kernel(const double* z, int n, const WhiteheadInputs& in,
                      std::complex<double>* out);

/// Coefficient D(z) = -(i lambda / (2 pi)) exp(-i lambda z) of the logarithmic singularity:
/// K(z) = 1/(2 pi z) + D(z) log|z| + (a function smooth through z = 0).  Any finite z.
std::complex<double> whitehead_log_coefficient(double z, const WhiteheadInputs& in);

}  // namespace turboflutter::cascade::detail
