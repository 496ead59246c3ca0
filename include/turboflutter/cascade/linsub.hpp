#pragma once
/// \file linsub.hpp
/// Smith's linearized subsonic flat-plate cascade theory, as in Whitehead's LINSUB.
///
/// Conventions (those of LINSUB and the AGARD manual):
/// - time factor exp(+i w t); reduced frequency lambda = w c / U on the full chord;
/// - inter-blade phase angle sigma: blade m leads blade 0 by m*sigma; the leading edge of
///   blade m is displaced by m*s along the circumferential axis (eta);
/// - plunge h normal to the chord (+y), pitch alpha positive anticlockwise (trailing edge
///   towards +y, i.e. nose down) about `pitch_axis`; lift f along +y; moment anticlockwise
///   about the same axis;
/// - all lengths in chords, velocities in U, pressures in rho U^2.
///
/// The coefficient matrix (rows / columns, LINSUB order):
/// - columns: 0 plunge velocity h_dot, 1 pitch alpha, 2 incoming vorticity wave (upwash
///   -w exp(-i lambda x/c)), 3 incoming pressure wave travelling upstream, 4 incoming
///   pressure wave travelling downstream (unit pressure at the leading edge of blade 0);
/// - rows: 0 lift f/(rho U c .), 1 moment m/(rho U c^2 .) (the pitch column carries one
///   more U), 2 shed vorticity (wake sheet strength eps0 exp(-i lambda x/c) referred to the
///   leading edge), 3 outgoing pressure wave travelling upstream, 4 outgoing pressure wave
///   travelling downstream (both at the leading edge of blade 0).
/// Rows and columns 3-4 are exactly zero where the r = 0 acoustic waves are cut off.

#include <Eigen/Core>
#include <complex>
#include <string>
#include <utility>
#include <vector>

namespace turboflutter::cascade {

using cdouble = std::complex<double>;
using Coeff5 = Eigen::Matrix<cdouble, 5, 5>;

/// Default relative summation target of Smith's kernel series (CascadeParams::series_tol; the
/// collocation entries to about 1e-12).
inline constexpr double kDefaultSeriesTol = 1e-13;
/// Loosest accepted CascadeParams::series_tol.
inline constexpr double kMaxSeriesTol = 1e-6;

/// Largest |position| [chords from the leading edge] accepted for a pitch, moment or coefficient
/// axis (beyond it the rigid-body transfer of the coefficients overflows; cf. gap_chord <= 1e4).
inline constexpr double kMaxAxisChords = 1e4;

/// Which kernel function evaluates the induced upwash.
enum class Kernel {
    Auto,       ///< Smith's series, except at M = 0 and sigma = 0 where Whitehead's closed form is used
    Smith,      ///< Smith's compressible wave series (any 0 <= M < 1; singular at M = 0, sigma = 0)
    Whitehead,  ///< Whitehead's incompressible closed form (M = 0 only)
};

/// Parse "auto" | "smith" | "whitehead"; throws InvalidArgument otherwise.
Kernel parse_kernel(const std::string& name);
/// Lower-case name of a kernel.
std::string kernel_name(Kernel k);

/// Number of collocation points for an open cascade (neighbouring blades far from the chord):
/// ceil(9 + 1.25 lambda / (1 - M^2)), in [8, 1024] (calibration: docs/cascade.md).
int default_n_points(double reduced_frequency, double mach = 0.0);

struct CascadeParams;
/// Number of collocation points used when `n_points` = 0: default_n_points(lambda, M), raised
/// to at least 2.5 + 6.5 / d for tight cascades whose neighbouring blades' vortices come within d
/// chords of the chord line (docs/cascade.md).  Throws InvalidArgument (naming n_points) when
/// either rule asks for more than 1024 points.
int default_n_points_for(const CascadeParams& params);

/// Inputs of one cascade solve.  Angles in radians.
struct CascadeParams {
    double gap_chord = 1.0;          ///< s/c, in [1e-3, 1e4]
    double stagger = 0.0;            ///< theta [rad], |theta| < pi/2
    double mach = 0.0;               ///< 0 <= M < 1
    double reduced_frequency = 0.0;  ///< lambda = w c / U, in [0, 100]
    double ibpa = 0.0;               ///< sigma [rad], any finite value, wrapped to (-pi, pi]
    int n_points = 0;                ///< collocation points in [2, 1024]; 0 selects default_n_points_for()
    double pitch_axis = 0.0;         ///< pitch and moment axis, chord fraction from the LE, in [-1e4, 1e4]
    Kernel kernel = Kernel::Auto;
    /// Relative summation target of Smith's kernel series, in [1e-13, 1e-6]: the coefficients stay
    /// within about series_tol of the default's (docs/cascade.md).  Not used by the Whitehead
    /// kernel, nor by the IBPA sweeps that share tail tables (linsub_ibpa_sweep, linsub_grid from
    /// kSweepTableMin IBPAs on): they sum at the default.
    double series_tol = kDefaultSeriesTol;
    /// Accept a solve whose estimated time (linsub_cost_estimate) exceeds kSolveTimeBound; by
    /// default such a solve is refused up front (InvalidArgument naming allow_slow).
    bool allow_slow = false;

    /// Throws InvalidArgument naming the parameter and the allowed range.
    /// Also rejects lambda = sigma = 0 (actuator-disc limit), an exact acoustic resonance and,
    /// unless allow_slow, a solve estimated to take longer than kSolveTimeBound.
    void validate() const;
};

/// Solve-time bound [s] of the bounded domain: without allow_slow, linsub (and every solve of a
/// sweep, grid or p-k) refuses up front an input whose linsub_cost_estimate exceeds it.
inline constexpr double kSolveTimeBound = 1.0;

/// Estimated time [s] of linsub(params) on one core of the reference machine (AMD EPYC 2-vCPU
/// shared VM): c3 n^3 + c2 n^2 + cw n^2 W + ct n J + c0, times the default's verification solve
/// outside its calibrated range, with n the collocation points, W the exact acoustic harmonics
/// per point (~ mach * reduced_frequency * gap_chord / (1 - mach^2)) and J the term-by-term tail
/// terms (~ 1 / sqrt(1 - mach^2)); an upper envelope of measured times (docs/robustness-cascade.md).
/// O(1).  The inputs must be valid (validate() without the time check); throws InvalidArgument
/// for n_points the default cannot provide.
double linsub_cost_estimate(const CascadeParams& params);

/// Result of one cascade solve.
struct CascadeResult {
    Coeff5 coefficients = Coeff5::Zero();  ///< LINSUB matrix (see file comment)
    bool waves_propagate = false;          ///< r = 0 acoustic waves propagate (between the resonances)
    double resonance_ibpa_lower = 0.0;     ///< lower r = 0 resonance IBPA [rad] (eq. 3.36)
    double resonance_ibpa_upper = 0.0;     ///< upper r = 0 resonance IBPA [rad] (eq. 3.36)
    int n_points = 0;                      ///< collocation points used
    Kernel kernel_used = Kernel::Smith;    ///< kernel actually used
    long series_terms = 0;                 ///< kernel series terms evaluated (all matrix entries)
};

/// Wrap an angle to (-pi, pi].
double wrap_ibpa(double sigma);

/// The two r = 0 acoustic-resonance IBPAs (eq. 3.36), lower first [rad].  At lambda = 0 or
/// M = 0 both are 0.  InvalidArgument for s/c not > 0, |stagger| >= pi/2, M outside [0, 1) or
/// lambda < 0 (or any of them non-finite).
std::pair<double, double> resonance_ibpa(double gap_chord, double stagger, double mach,
                                         double reduced_frequency);

/// Solve the cascade problem: the full 5x5 LINSUB coefficient matrix (n_points^2 kernel entries,
/// one dense n_points x n_points solve).  With n_points = 0 and the inputs outside the default's
/// calibrated range (M <= 0.95, lambda <= 25 with lambda M <= 15, neighbouring-blade images >=
/// 0.034 chords from the chord line) the default is verified by a second solve with 1.25 times
/// the points (0.8 times above 1024): the finer result when the two agree to 1e-8, otherwise
/// InvalidArgument naming n_points.  An explicit n_points is used as given.
CascadeResult linsub(const CascadeParams& params);

/// Conventional aerodynamic matrix H_am of eq. 4.14 about `params.pitch_axis`:
/// [[C_L_y, C_L_theta], [C_M_y, C_M_theta]] with theta pitch-up positive (clockwise) about the
/// axis, y plunge displacement in chords, lift per rho U^2 c / 2, moment per rho U^2 c^2 / 2.
Eigen::Matrix2cd aero_matrix(const CascadeParams& params);

/// Solve at many IBPAs for one geometry, Mach number and reduced frequency (`base.ibpa` is
/// ignored), with `threads` worker threads.  From `kSweepTableMin` IBPAs on (Smith kernel) the
/// IBPA-independent kernel tails are tabulated once for the sweep (docs/cascade.md); the results
/// agree with `linsub` to about 1e-12 relative and do not depend on the thread count.
std::vector<CascadeResult> linsub_ibpa_sweep(const CascadeParams& base, const std::vector<double>& ibpa,
                                             int threads = 1);
/// Smallest number of IBPAs for which linsub_ibpa_sweep (and linsub_grid, per reduced frequency)
/// tabulates the kernel tails.
constexpr std::size_t kSweepTableMin = 48;

/// Solve over an IBPA x reduced-frequency grid with `threads` worker threads (per reduced
/// frequency as linsub_ibpa_sweep).
/// Returns ibpa.size() * reduced_frequency.size() matrices, index i_ibpa * n_lambda + i_lambda.
/// The result does not depend on the thread count.
std::vector<Coeff5> linsub_grid(const CascadeParams& base, const std::vector<double>& ibpa,
                                const std::vector<double>& reduced_frequency, int threads = 1);

}  // namespace turboflutter::cascade
