#include "turboflutter/flutter/strip.hpp"

#include "turboflutter/core/error.hpp"
#include "cascade/axis.hpp"
#include "core/constants.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace turboflutter::flutter {

using turboflutter::detail::require;

namespace {
using ::turboflutter::detail::kPi;

std::string field(int index, const char* name) {
    return index < 0 ? std::string("strip.") + name : "strips[" + std::to_string(index) + "]." + name;
}
}  // namespace

void Strip::validate(int index, int n_modes) const {
    auto pos = [&](double v, const char* name) {
        require(std::isfinite(v) && v > 0, field(index, name), "finite and > 0", v);
    };
    pos(chord, "chord");
    pos(span, "span");
    pos(gap_chord, "gap_chord");
    turboflutter::detail::require_angle(std::isfinite(stagger) && std::abs(stagger) < 0.5 * kPi,
                                        field(index, "stagger"), "finite and in (-90, 90) deg", stagger);
    require(std::isfinite(mach) && mach >= 0 && mach < 1, field(index, "mach"), "in [0, 1)", mach);
    pos(velocity, "velocity");
    pos(density, "density");
    turboflutter::detail::require_axis(pitch_axis, field(index, "pitch_axis"));
    if (mode_shape.rows() != 2 || (n_modes >= 0 && mode_shape.cols() != n_modes))
        throw InvalidArgument(field(index, "mode_shape") + " must be 2 x P" +
                              (n_modes >= 0 ? " = 2 x " + std::to_string(n_modes) : std::string()) + ", got " +
                              std::to_string(mode_shape.rows()) + " x " + std::to_string(mode_shape.cols()));
    if (mode_shape.cols() < 1)
        throw InvalidArgument(field(index, "mode_shape") + " must have at least one column (mode)");
    if (!mode_shape.allFinite()) throw InvalidArgument(field(index, "mode_shape") + " must have finite entries");
    require(std::isfinite(radius) && radius >= 0, field(index, "radius"), "finite and >= 0 (0 = unknown)", radius);
}

double gap_chord_from_radius(double radius, int n_blades, double chord) {
    require(std::isfinite(radius) && radius > 0, "radius", "finite and > 0", radius);
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    require(std::isfinite(chord) && chord > 0, "chord", "finite and > 0", chord);
    const double s_c = 2.0 * kPi * radius / (n_blades * chord);
    if (!(std::isfinite(s_c) && s_c > 0))
        throw InvalidArgument("radius and chord: s/c = 2 pi radius / (n_blades chord) = " +
                              turboflutter::detail::to_string_prec(s_c) + " is outside the double range (radius " +
                              turboflutter::detail::to_string_prec(radius) + ", chord " +
                              turboflutter::detail::to_string_prec(chord) + ")");
    return s_c;
}

void BladeModel::validate() const {
    structure.validate();
    require(!strips.empty(), "strips.size", ">= 1", 0.0);
    for (int m = 0; m < n_strips(); ++m) strips[static_cast<size_t>(m)].validate(m, n_modes());
}

Eigen::MatrixXd modal_mass(const std::vector<Strip>& strips, const std::vector<SectionInertia>& sections) {
    require(!strips.empty(), "strips.size", ">= 1", 0.0);
    if (sections.size() != strips.size())
        throw InvalidArgument("sections must have one entry per strip (" + std::to_string(strips.size()) +
                              "), got " + std::to_string(sections.size()));
    const auto p = strips[0].mode_shape.cols();
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(p, p);
    for (size_t i = 0; i < strips.size(); ++i) {
        const int idx = static_cast<int>(i);
        strips[i].validate(idx, static_cast<int>(p));
        const auto& s = sections[i];
        const std::string nm = "sections[" + std::to_string(i) + "].";
        require(std::isfinite(s.mass_per_length) && s.mass_per_length > 0, nm + "mass_per_length", "> 0",
                s.mass_per_length);
        require(std::isfinite(s.static_moment), nm + "static_moment", "finite", s.static_moment);
        require(std::isfinite(s.inertia) && s.inertia * s.mass_per_length > s.static_moment * s.static_moment,
                nm + "inertia", "> static_moment^2 / mass_per_length (positive definite section)", s.inertia);
        Eigen::Matrix2d ms;
        ms << s.mass_per_length, s.static_moment, s.static_moment, s.inertia;
        m += strips[i].span * strips[i].mode_shape.transpose() * ms * strips[i].mode_shape;
    }
    return 0.5 * (m + m.transpose());
}

SectionInertia flat_plate_section(double material_density, double thickness, double chord, double pitch_axis) {
    require(std::isfinite(material_density) && material_density > 0, "material_density", "> 0", material_density);
    require(std::isfinite(thickness) && thickness > 0, "thickness", "> 0", thickness);
    require(std::isfinite(chord) && chord > 0, "chord", "> 0", chord);
    turboflutter::detail::require_axis(pitch_axis, "pitch_axis");
    SectionInertia s;
    s.mass_per_length = material_density * thickness * chord;
    const double d = (0.5 - pitch_axis) * chord;
    s.static_moment = s.mass_per_length * d;
    s.inertia = s.mass_per_length * (chord * chord / 12.0 + d * d);
    if (!(std::isfinite(s.inertia) && std::isfinite(s.static_moment) && s.mass_per_length > 0 && s.inertia > 0))
        throw InvalidArgument("material_density, thickness and chord: the section's mass " +
                              turboflutter::detail::to_string_prec(s.mass_per_length) + " kg/m and inertia " +
                              turboflutter::detail::to_string_prec(s.inertia) +
                              " kg m are outside the double range");
    return s;
}

double sectional_velocity(double inflow_velocity, double flow_angle, double omega, double radius) {
    const double u = omega * radius;
    const double v2 = inflow_velocity * inflow_velocity + u * u - 2.0 * inflow_velocity * u * std::sin(flow_angle);
    return std::sqrt(std::max(v2, 0.0));
}

void RotorStripsParams::validate() const {
    const size_t m = radius.size();
    require(m >= 1, "radius.size", ">= 1", 0.0);
    auto check_len = [&](const std::vector<double>& v, const char* name, bool allow_one) {
        if (v.size() != m && !(allow_one && v.size() == 1))
            throw InvalidArgument(std::string(name) + " must have " + std::to_string(m) + " entries (one per radius)" +
                                  (allow_one ? " or 1" : "") + ", got " + std::to_string(v.size()));
    };
    check_len(span, "span", false);
    check_len(chord, "chord", true);
    check_len(stagger, "stagger", true);
    for (size_t i = 0; i < m; ++i) {
        const std::string s = "[" + std::to_string(i) + "]";
        require(std::isfinite(radius[i]) && radius[i] > 0, "radius" + s, "finite and > 0", radius[i]);
        require(std::isfinite(span[i]) && span[i] > 0, "span" + s, "finite and > 0", span[i]);
    }
    for (size_t i = 0; i < chord.size(); ++i)
        require(std::isfinite(chord[i]) && chord[i] > 0, "chord[" + std::to_string(i) + "]", "finite and > 0",
                chord[i]);
    for (size_t i = 0; i < stagger.size(); ++i)
        turboflutter::detail::require_angle(std::isfinite(stagger[i]) && std::abs(stagger[i]) < 0.5 * kPi,
                                            "stagger[" + std::to_string(i) + "]", "finite and in (-90, 90) deg",
                                            stagger[i]);
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    require(std::isfinite(inflow_mach) && inflow_mach >= 0, "inflow_mach", "finite and >= 0", inflow_mach);
    turboflutter::detail::require_angle(std::isfinite(flow_angle) && std::abs(flow_angle) < 0.5 * kPi, "flow_angle",
                                        "finite and in (-90, 90) deg", flow_angle);
    require(std::isfinite(temperature) && temperature > 0, "temperature", "finite and > 0 K", temperature);
    require(std::isfinite(density) && density > 0, "density", "finite and > 0", density);
    require(std::isfinite(rpm) && rpm >= 0, "rpm", "finite and >= 0", rpm);
    turboflutter::detail::require_axis(pitch_axis, "pitch_axis");
    require(std::isfinite(gamma) && gamma > 1, "gamma", "> 1", gamma);
    require(std::isfinite(gas_constant) && gas_constant > 0, "gas_constant", "> 0", gas_constant);
    if (mode_shapes.size() != m)
        throw InvalidArgument("mode_shapes must have one 2 x P block per radius (" + std::to_string(m) + "), got " +
                              std::to_string(mode_shapes.size()));
    for (size_t i = 0; i < m; ++i)
        if (mode_shapes[i].rows() != 2 || mode_shapes[i].cols() != mode_shapes[0].cols() ||
            mode_shapes[i].cols() < 1)
            throw InvalidArgument("mode_shapes[" + std::to_string(i) + "] must be 2 x P = 2 x " +
                                  std::to_string(mode_shapes[0].cols()) + ", got " +
                                  std::to_string(mode_shapes[i].rows()) + " x " +
                                  std::to_string(mode_shapes[i].cols()));
}

std::vector<Strip> rotor_strips(const RotorStripsParams& p) {
    p.validate();
    const double a = std::sqrt(p.gamma * p.gas_constant * p.temperature);  // eq. 6.3
    const double v_in = p.inflow_mach * a;                                 // eq. 6.4
    const double omega = p.rpm * 2.0 * kPi / 60.0;
    std::vector<Strip> out(p.radius.size());
    for (size_t i = 0; i < p.radius.size(); ++i) {
        Strip& s = out[i];
        const double z = p.radius[i];
        s.chord = p.chord.size() == 1 ? p.chord[0] : p.chord[i];
        s.stagger = p.stagger.size() == 1 ? p.stagger[0] : p.stagger[i];
        s.span = p.span[i];
        s.radius = z;
        s.gap_chord = gap_chord_from_radius(z, p.n_blades, s.chord);
        s.velocity = sectional_velocity(v_in, p.flow_angle, omega, z);  // eq. 6.5
        s.mach = s.velocity / a;                                        // eq. 6.3
        s.density = p.density;
        s.pitch_axis = p.pitch_axis;
        s.mode_shape = p.mode_shapes[i];
        const double phi = std::atan2(omega * z - v_in * std::sin(p.flow_angle), v_in * std::cos(p.flow_angle));
        s.incidence = phi - s.stagger;  // eq. 6.6
        const std::string st = "station " + std::to_string(i) + " (radius " +
                               turboflutter::detail::to_string_prec(z) + " m)";
        require(s.velocity > 0, "sectional velocity at " + st, "> 0", s.velocity);
        require(s.mach < 1, "sectional Mach number at " + st, "< 1 (subsonic cascade theory)", s.mach);
        s.validate(static_cast<int>(i));
    }
    return out;
}

}  // namespace turboflutter::flutter
