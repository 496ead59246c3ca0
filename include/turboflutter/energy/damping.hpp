#pragma once
/// \file damping.hpp
/// Assumed-mode energy method on the flat-plate cascade: work per cycle and aerodynamic
/// damping computed with the cascade solver (turboflutter::cascade::linsub), vectorised over
/// inter-blade phase angle and reduced frequency (theory chapter 4).
///
/// Sign conventions: those of work.hpp.  Motion in the Standard-Configuration convention:
/// plunge y [chords] of the pitch axis along +y (normal to the chord), torsion theta [rad] nose up
/// (alpha = -theta) about CascadeParams::pitch_axis.  C_w > 0 means the flow feeds energy into
/// the vibration; the damping Xi = -C_w / (pi amplitude^2) is positive for stable motion.
/// Angles (stagger, IBPA) in radians; the IBPA follows the solver's convention (blade m leads
/// blade 0 by m sigma) and sigma + 2 pi gives the same result.
/// Every function validates its inputs (CascadeParams::validate(), plus those below) and throws
/// InvalidArgument naming the parameter and the allowed range.

#include "turboflutter/cascade/linsub.hpp"
#include "turboflutter/energy/work.hpp"

#include <Eigen/Core>

namespace turboflutter::energy {

/// Damping of a pure mode of the cascade described by `params` (pitch about params.pitch_axis).
double aerodynamic_damping(const cascade::CascadeParams& params, Mode mode);

/// Work-per-cycle coefficient C_w of the combined mode (plunge, pitch) about params.pitch_axis.
double work_per_cycle(const cascade::CascadeParams& params, cdouble plunge, cdouble pitch);

/// Per-point cascade inputs of a vectorised evaluation.  Every array has length n or 1 (a length-1
/// array is broadcast); n is the longest length.  Angles in radians.
struct CascadeSweep {
    Eigen::ArrayXd gap_chord = Eigen::ArrayXd::Constant(1, 1.0);          ///< s/c > 0
    Eigen::ArrayXd stagger = Eigen::ArrayXd::Zero(1);                     ///< |theta| < pi/2
    Eigen::ArrayXd mach = Eigen::ArrayXd::Zero(1);                        ///< 0 <= M < 1
    Eigen::ArrayXd reduced_frequency = Eigen::ArrayXd::Constant(1, 0.1);  ///< lambda >= 0
    Eigen::ArrayXd ibpa = Eigen::ArrayXd::Zero(1);                        ///< sigma, finite
    Eigen::ArrayXd pitch_axis = Eigen::ArrayXd::Constant(1, 0.5);         ///< chord fraction, finite
    int n_points = 0;                                                     ///< 0: solver default
    cascade::Kernel kernel = cascade::Kernel::Auto;

    /// Common length n (throws InvalidArgument if the lengths are neither n nor 1, or any is empty).
    Eigen::Index size() const;
    /// Checks the lengths and every point's CascadeParams (names the failing index).
    void validate() const;
    /// The cascade parameters of point i (no validation).
    cascade::CascadeParams at(Eigen::Index i) const;
};

/// Pure-mode damping at every point of the sweep, evaluated on `threads` in [1, 256] worker threads
/// (the result does not depend on the thread count).
Eigen::ArrayXd aerodynamic_damping(const CascadeSweep& sweep, Mode mode, int threads = 1);

/// C_w at every point of the sweep for the combined mode with complex amplitudes `plunge` [chords]
/// and `pitch` [rad] (each of length n or 1).
Eigen::ArrayXd work_per_cycle(const CascadeSweep& sweep, const Eigen::Ref<const Eigen::ArrayXcd>& plunge,
                              const Eigen::Ref<const Eigen::ArrayXcd>& pitch, int threads = 1);

/// Damping curve over IBPA for the cascade `base` (its ibpa is ignored).
Eigen::ArrayXd damping_vs_ibpa(const cascade::CascadeParams& base, const Eigen::Ref<const Eigen::ArrayXd>& ibpa,
                               Mode mode, int threads = 1);

/// Damping curve over reduced frequency for the cascade `base` (its reduced_frequency is ignored).
Eigen::ArrayXd damping_vs_frequency(const cascade::CascadeParams& base,
                                    const Eigen::Ref<const Eigen::ArrayXd>& reduced_frequency, Mode mode,
                                    int threads = 1);

/// Damping over the IBPA x reduced-frequency grid, element (i_ibpa, i_lambda), through
/// cascade::linsub_grid.
Eigen::MatrixXd damping_grid(const cascade::CascadeParams& base, const Eigen::Ref<const Eigen::ArrayXd>& ibpa,
                             const Eigen::Ref<const Eigen::ArrayXd>& reduced_frequency, Mode mode, int threads = 1);

}  // namespace turboflutter::energy
