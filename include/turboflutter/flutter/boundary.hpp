#pragma once
/// \file boundary.hpp
/// Flutter boundary: zero crossings of Re s over a swept operating parameter (docs/flutter.md).
///
/// The blade model is rebuilt at every parameter value p by a builder (a user callback, or one of
/// the built-in sweeps below); p-k is solved for every requested IBPA at every value, continued
/// along the sweep from the neighbouring converged frequencies, with the modes tracked by MAC
/// (tracking.hpp); every sign change of Re s between two neighbouring converged points is refined
/// to a Crossing (regula falsi to `xtol`, at most `max_refine` p-k solves).  The results do not
/// depend on `threads`.  Cost: one p-k solve per value and IBPA, plus the refinement per crossing.
///
/// Sweeps keep going (docs/robustness.md): a value where the builder refuses (InvalidArgument) or
/// whose p-k throws is a failed point (BoundaryResult::point_failed, point_messages; NaN roots),
/// the other values are computed; a crossing is bracketed across failed or unconverged points.
/// Only a model invalid at every value, models with different numbers of modes, or invalid
/// arguments throw.  An unrefined crossing has converged = false, a NaN eigenvalue and, as
/// parameter, the linear interpolation of Re s inside its last bracket (never a bracket end).
/// The work checks for an interruption (core/interrupt.hpp) before every model, p-k task and
/// eigen-solve.

#include "turboflutter/flutter/pk.hpp"
#include "turboflutter/flutter/strip.hpp"
#include "turboflutter/flutter/structure.hpp"

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace turboflutter::flutter {

/// Rebuilds the blade model at parameter value p.  Must be thread-safe when threads > 1.
using ModelBuilder = std::function<BladeModel(double parameter)>;

/// A rotor blade whose strips and structure follow the operating point (rpm sweeps).
struct RotorBlade {
    RotorStripsParams strips;      ///< geometry, mode shapes and the nominal operating point
    StructuralTable structure;     ///< matrices vs rpm (one entry = speed independent)
    /// Model at the operating point in `strips` (structure interpolated at strips.rpm).
    BladeModel model() const;
};

/// Built-in sweep parameters.
enum class SweepParameter {
    VelocityScale,   ///< BladeModel: V_m and M_m multiplied by p (speed of sound kept), p > 0
    DensityScale,    ///< BladeModel: rho_m multiplied by p, p > 0
    Rpm,             ///< RotorBlade: rotational speed [rev/min]
    InflowMach,      ///< RotorBlade: absolute inflow Mach number
    Density,         ///< RotorBlade: inflow density [kg/m^3]
};

/// Parse "velocity_scale" | "density_scale" | "rpm" | "inflow_mach" | "density".
SweepParameter parse_sweep_parameter(const std::string& name);

/// Builder for a BladeModel sweep (VelocityScale or DensityScale).
ModelBuilder sweep_builder(const BladeModel& base, SweepParameter parameter);
/// Builder for a RotorBlade sweep (Rpm, InflowMach or Density).
ModelBuilder sweep_builder(const RotorBlade& base, SweepParameter parameter);

/// Options of the boundary search.
struct BoundaryOptions {
    PkOptions pk;            ///< p-k options (pk.threads is ignored: `threads` below is used)
    double xtol = 1e-6;      ///< stop when the bracket is <= xtol * (initial bracket width), (0, 1)
    int max_refine = 60;     ///< p-k solves per crossing, >= 1
    int threads = 1;         ///< worker threads over the chains of sweep points and over the crossings, >= 1
    void validate() const;
};

/// One zero crossing of Re s.
struct Crossing {
    double parameter = NAN;          ///< critical parameter value (converged false: an estimate inside the bracket)
    double ibpa = NAN;               ///< sigma [rad]
    int ibpa_index = -1;
    int mode = -1;                   ///< tracked mode label (column of the sweep results)
    std::complex<double> eigenvalue{NAN, NAN};  ///< root at the critical value (Re s ~ 0); NaN unless converged
    double frequency_hz = NAN;                  ///< Im s / (2 pi); NaN unless converged
    int direction = 0;               ///< +1: becomes unstable with increasing p, -1: becomes stable
    double bracket_low = NAN, bracket_high = NAN;  ///< final bracket
    int iterations = 0;              ///< p-k solves in the refinement
    bool converged = false;          ///< refined to xtol (else see message)
    std::string message;             ///< why the refinement stopped (empty when converged)
};

/// Sweep result.
struct BoundaryResult {
    std::vector<double> parameter;   ///< swept values as given
    std::vector<PkResult> sweep;     ///< tracked p-k result at every value (failed points: NaN roots)
    std::vector<Crossing> crossings; ///< sorted by parameter
    /// Per value: true when the point could not be computed (the builder refused it, or its p-k
    /// threw); a point that was computed but has unconverged roots is not failed (see sweep[j]).
    std::vector<bool> point_failed;
    std::vector<std::string> point_messages;  ///< per value: why it failed (one line; empty when fine)
    bool converged = false;          ///< no failed point, every sweep root and every crossing converged
    std::string message;             ///< at most ten lines per kind of problem, then counts
    /// Lowest parameter value at which some root becomes unstable (NaN if none).
    double critical_parameter() const;
    /// True when the crossing that gives critical_parameter() is refined to xtol (false: an
    /// estimate inside its bracket, see that crossing's message; also false when there is none).
    bool critical_converged() const;
};

/// Largest number of sweep values accepted by flutter_boundary (each is a p-k solve).
inline constexpr size_t kMaxSweepPoints = 100000;

/// Sweep `values` (strictly monotone, 2 .. kMaxSweepPoints values) and locate every zero crossing.
BoundaryResult flutter_boundary(const ModelBuilder& builder, const std::vector<double>& values,
                                const std::vector<double>& ibpa, const BoundaryOptions& options = {},
                                const AeroProvider& aero = AeroProvider());

}  // namespace turboflutter::flutter
