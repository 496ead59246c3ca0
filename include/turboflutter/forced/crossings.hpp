#pragma once
/// \file crossings.hpp
/// Resonance crossings along a speed sweep: the Campbell diagram of the blade modes with
/// engine-order lines f = EO rpm / 60, the crossings, and at each crossing the p-k damping at
/// that speed and (given an excitation) the resonant forced response.
///
/// The structure comes from the RotorBlade's StructuralTable (blade-alone modes: the same
/// frequencies for every nodal diameter), the flow from its rotor strip builder (eq. 6.3-6.6) at
/// each crossing's speed.  Engine order EO excites nodal diameter EO mod N (aliased to
/// (-N/2, N/2]) at the IBPA engine_order_ibpa(EO, N, rotation).

#include "turboflutter/flutter/boundary.hpp"
#include "turboflutter/forced/response.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace turboflutter::forced {

struct CrossingOptions {
    int rotation = 0;                ///< +1 / -1 (see engine_order_ibpa); 0: rotation_direction of the strips
    int response_points = 201;       ///< frequencies of the resonant sweep at a crossing, >= 3
    /// Half-width of the resonant sweep, relative to the crossing root's frequency: at least
    /// `min_band`, else 8 times its damping ratio.
    double min_band = 0.005;
    ForcedOptions forced;            ///< cascade options and threads (p-k and response)
    void validate() const;
};

/// One crossing of mode `mode` with the engine-order line `engine_order`.
struct Crossing {
    int mode = -1;                   ///< blade mode, by increasing structural frequency
    int engine_order = 0;
    int nodal_diameter = 0;          ///< EO mod N in (-N/2, N/2]
    double ibpa = 0.0;               ///< [rad]
    double rpm = 0.0;                ///< speed of the crossing (structural frequency = EO rpm / 60)
    double frequency_hz = 0.0;       ///< structural frequency there
    bool converged = false;          ///< the p-k root at the crossing converged
    std::complex<double> eigenvalue{NAN, NAN};  ///< p-k root of the mode at that speed and IBPA [1/s]
    double damping_ratio = NAN;      ///< -Re s / |s| (aerodynamic plus structural)
    bool has_response = false;       ///< an excitation was given and the response solved
    /// max |q_mode| over the resonant sweep (tuned): coordinate `mode` of the model, the crossing
    /// mode's own amplitude when the structure is diagonal in the model's coordinates
    double peak_amplitude = NAN;
    double peak_frequency_hz = NAN;
    std::string message;             ///< why something is missing (empty when all is there)
};

struct CampbellResult {
    std::vector<double> rpm;                 ///< the speed grid
    Eigen::MatrixXd frequency_hz;            ///< n_rpm x P structural frequencies (ascending per row)
    std::vector<int> engine_orders;
    int n_blades = 0;
    int rotation = 1;
    std::vector<Crossing> crossings;         ///< sorted by rpm, then mode
};

/// The Campbell diagram on `rpm` (strictly increasing, >= 0, inside the StructuralTable's range,
/// at least two) with the engine orders (each >= 1), its crossings (found between grid points and
/// refined by bisection to 1e-12 relative in rpm), the p-k root of the crossing mode at the
/// crossing speed and IBPA, and with a non-empty `excitation` the tuned resonant response.
/// Throws InvalidArgument naming the parameter for bad input; a crossing whose p-k or response
/// fails is kept with a message.
CampbellResult resonance_crossings(const flutter::RotorBlade& blade, const std::vector<double>& rpm,
                                   const std::vector<int>& engine_orders, const Excitation& excitation = {},
                                   const CrossingOptions& options = {});

}  // namespace turboflutter::forced
