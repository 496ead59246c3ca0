#pragma once
/// \file strip.hpp
/// Aerodynamic strips (spanwise stations) of a blade and the blade model (eq. 6.2-6.6).
///
/// Strip conventions (those of LINSUB, see cascade/linsub.hpp):
/// - mode-shape block U_m (2 x P): [h; alpha]_m = U_m q, row 0 plunge h [m] normal to the chord
///   (+y, the LINSUB lift direction), row 1 pitch alpha [rad] positive anticlockwise (trailing
///   edge towards +y) about the strip's pitch axis (chord fraction `pitch_axis` from the LE);
/// - a point at chordwise distance x (from the LE, along the chord towards the TE) moves by
///   y(x) = h + (x - pitch_axis c) alpha;
/// - lift f per unit span along +y, moment per unit span anticlockwise about the pitch axis.

#include "turboflutter/flutter/structure.hpp"

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace turboflutter::flutter {

/// One spanwise station m of the blade.
struct Strip {
    double chord = 0.0;        ///< c_m [m], > 0
    double span = 0.0;         ///< strip width Delta r_m [m], > 0
    double gap_chord = 0.0;    ///< s_m / c_m, > 0 (see gap_chord_from_radius)
    double stagger = 0.0;      ///< stagger [rad] as passed to LINSUB, |stagger| < pi/2
    double mach = 0.0;         ///< relative Mach number M_m, 0 <= M < 1
    double velocity = 0.0;     ///< relative velocity V_m [m/s], > 0
    double density = 0.0;      ///< density rho_m [kg/m^3], > 0
    double pitch_axis = 0.5;   ///< pitch (and moment) axis, chord fraction from the LE, finite
    Eigen::MatrixXd mode_shape;  ///< U_m, 2 x P (row 0 h [m], row 1 alpha [rad] per unit q)
    /// Informational: radius of the station [m] (0 = unknown); not used by the aerodynamics.
    double radius = 0.0;
    /// Informational: steady angle of attack (eq. 6.6) [rad], NaN = unknown; the flat-plate
    /// cascade theory does not use it.
    double incidence = std::numeric_limits<double>::quiet_NaN();

    /// Throws InvalidArgument "strips[<index>].<field> must be <range>, got <value>" for the
    /// first invalid field ("strip.<field>" when index < 0); `n_modes` < 0 skips the mode-shape
    /// column check.
    void validate(int index = 0, int n_modes = -1) const;
};

/// Gap-to-chord ratio of a row of `n_blades` blades at radius r: s/c = 2 pi r / (N c).
double gap_chord_from_radius(double radius, int n_blades, double chord);

/// A blade: structural model plus aerodynamic strips (all strips share the P modes).
struct BladeModel {
    StructuralModel structure;
    std::vector<Strip> strips;

    int n_modes() const { return structure.n_modes(); }
    int n_strips() const { return static_cast<int>(strips.size()); }
    /// structure.validate(), at least one strip, every strip valid with U_m of shape 2 x P.
    void validate() const;
};

/// Sectional mass matrix of a rigid chord about the strip's pitch axis, per unit span:
/// [[m', S'], [S', I']] with m' mass per length, S' = m' (x_cg - x_pitch) c the static moment
/// (positive when the centre of mass lies aft of the pitch axis, consistent with
/// y(x) = h + (x - x_pitch c) alpha) and I' the moment of inertia about the pitch axis.
/// modal_mass() integrates sum_m Delta r_m U_m^T [[m', S'], [S', I']] U_m.
struct SectionInertia {
    double mass_per_length = 0.0;     ///< m' [kg/m], > 0
    double static_moment = 0.0;       ///< S' [kg] about the pitch axis
    double inertia = 0.0;             ///< I' [kg m] about the pitch axis, > S'^2/m'
};

/// Modal mass matrix sum_m Delta r_m U_m^T [[m', S'], [S', I']]_m U_m (one SectionInertia per strip).
Eigen::MatrixXd modal_mass(const std::vector<Strip>& strips, const std::vector<SectionInertia>& sections);

/// Section inertia of a uniform thin flat plate (density rho_s, thickness t, chord c) about the
/// pitch axis at chord fraction x_p: m' = rho_s t c, S' = m' (1/2 - x_p) c,
/// I' = m' c^2 (1/12 + (1/2 - x_p)^2) (thickness neglected against the chord).
SectionInertia flat_plate_section(double material_density, double thickness, double chord,
                                  double pitch_axis);

/// Rotor operating point and geometry for the strip builder of eq. 6.3-6.6.
struct RotorStripsParams {
    std::vector<double> radius;     ///< z_m [m] station radii, > 0
    std::vector<double> span;       ///< Delta r_m [m], > 0 (same length as radius)
    std::vector<double> chord;      ///< c_m [m], > 0 (same length, or one value for all)
    std::vector<double> stagger;    ///< gamma_m [rad] blade stagger (same length, or one value)
    int n_blades = 0;               ///< N >= 1: s_m = 2 pi z_m / N
    double inflow_mach = 0.0;       ///< absolute inflow Mach number Mbar_1 (eq. 6.4), >= 0
    double flow_angle = 0.0;        ///< absolute inflow angle beta_1 [rad], positive in the
                                    ///< direction of rotation from the axis, |beta_1| < pi/2
    double temperature = 0.0;       ///< static temperature T [K], > 0
    double density = 0.0;           ///< rho [kg/m^3], > 0, the same at every station
    double rpm = 0.0;               ///< rotational speed [rev/min], >= 0
    double pitch_axis = 0.5;        ///< chord fraction, same for every station
    double gamma = 1.4;             ///< ratio of specific heats, > 1
    double gas_constant = 287.0;    ///< R [J/(kg K)], > 0
    std::vector<Eigen::MatrixXd> mode_shapes;  ///< U_m (2 x P) per station

    void validate() const;
};

/// Strips of a rotor blade row at an operating point (eq. 6.3-6.6):
/// a = sqrt(gamma R T), V_in = Mbar_1 a, V_m = sqrt(V_in^2 + (Omega z_m)^2 - 2 V_in Omega z_m sin beta_1),
/// M_m = V_m / a, relative flow angle phi_m = atan(Omega z_m / (V_in cos beta_1) - tan beta_1) and
/// steady angle of attack (eq. 6.6) incidence_m = phi_m - gamma_m.  The strip stagger is the
/// blade stagger gamma_m (flat plate at zero incidence, as in the theory); V_m must be > 0 and
/// M_m < 1 (InvalidArgument naming the station otherwise).
std::vector<Strip> rotor_strips(const RotorStripsParams& params);

/// Velocity V_m [m/s] of eq. 6.5 (exposed for tests and plots).
double sectional_velocity(double inflow_velocity, double flow_angle, double omega, double radius);

}  // namespace turboflutter::flutter
