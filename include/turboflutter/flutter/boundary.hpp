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
    double parameter = NAN;          ///< critical parameter value
    double ibpa = NAN;               ///< sigma [rad]
    int ibpa_index = -1;
    int mode = -1;                   ///< tracked mode label (column of the sweep results)
    std::complex<double> eigenvalue{NAN, NAN};  ///< root at the critical value (Re s ~ 0)
    double frequency_hz = NAN;
    int direction = 0;               ///< +1: becomes unstable with increasing p, -1: becomes stable
    double bracket_low = NAN, bracket_high = NAN;  ///< final bracket
    int iterations = 0;              ///< p-k solves in the refinement
    bool converged = false;
    std::string message;
};

/// Sweep result.
struct BoundaryResult {
    std::vector<double> parameter;   ///< swept values as given
    std::vector<PkResult> sweep;     ///< tracked p-k result at every value
    std::vector<Crossing> crossings; ///< sorted by parameter
    bool converged = false;          ///< every sweep root and every crossing converged
    std::string message;
    /// Lowest parameter value at which some root becomes unstable (NaN if none).
    double critical_parameter() const;
};

/// Sweep `values` (strictly monotone, >= 2 values) and locate every zero crossing.
BoundaryResult flutter_boundary(const ModelBuilder& builder, const std::vector<double>& values,
                                const std::vector<double>& ibpa, const BoundaryOptions& options = {},
                                const AeroProvider& aero = AeroProvider());

}  // namespace turboflutter::flutter
