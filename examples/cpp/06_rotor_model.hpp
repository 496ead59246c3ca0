// The 24-blade compressor rotor of Table 6.1 (theory chapter 6) as a turboflutter::flutter model,
// shared by examples/cpp/06_compressor_rotor_flutter.cpp and 07_state_space.cpp.
//
// Mode shapes are an assumption of this example (the theory gives none): first bending and first
// torsion of a uniform clamped-free blade (hub clamped) whose mass distribution is the blade's own,
// a flat titanium plate 0.26 mm thick with its centre of mass at mid-chord (the pitch axis); the
// modal masses are integrated over the strips and the stiffnesses set from 822 Hz and 1882 Hz.
#pragma once

#include <turboflutter/flutter.hpp>

#include <cmath>
#include <complex>
#include <vector>

namespace table61 {

namespace tf = turboflutter::flutter;
constexpr double kDeg = M_PI / 180.0;
constexpr int kBlades = 24, kStrips = 10;
constexpr double kRpm = 16926.0, kHub = 0.0862, kTip = 0.10778, kChord = 0.0254;
constexpr double kStaggerHub = 41.9, kStaggerTip = 47.06;
constexpr double kInflowMach = 0.495, kTemperature = 301.67, kDensity = 0.9461;
constexpr double kRhoTi = 4428.785, kThickness = 0.00026, kFb = 822.0, kFt = 1882.0, kPitchAxis = 0.5;

inline tf::RotorStripsParams strips_params(double rpm = kRpm) {
    tf::RotorStripsParams p;
    const double dr = (kTip - kHub) / kStrips;
    for (int j = 0; j < kStrips; ++j) {
        const double r = kHub + (j + 0.5) * dr, xi = (r - kHub) / (kTip - kHub);
        p.radius.push_back(r);
        p.span.push_back(dr);
        p.stagger.push_back((kStaggerHub + (kStaggerTip - kStaggerHub) * j / (kStrips - 1)) * kDeg);
        Eigen::MatrixXd u = Eigen::MatrixXd::Zero(2, 2);
        u(0, 0) = tf::cantilever_bending_shape(xi);
        u(1, 1) = tf::cantilever_torsion_shape(xi);
        p.mode_shapes.push_back(u);
    }
    p.chord = {kChord};
    p.n_blades = kBlades;
    p.inflow_mach = kInflowMach;
    p.temperature = kTemperature;
    p.density = kDensity;
    p.rpm = rpm;
    p.pitch_axis = kPitchAxis;
    return p;
}

inline tf::StructuralModel structure(const std::vector<tf::Strip>& strips) {
    const tf::SectionInertia sec = tf::flat_plate_section(kRhoTi, kThickness, kChord, kPitchAxis);
    tf::StructuralModel s;
    s.mass = tf::modal_mass(strips, std::vector<tf::SectionInertia>(strips.size(), sec));
    const double wb = 2 * M_PI * kFb, wt = 2 * M_PI * kFt;
    s.stiffness = Eigen::MatrixXd::Zero(2, 2);
    s.stiffness(0, 0) = s.mass(0, 0) * wb * wb;
    s.stiffness(1, 1) = s.mass(1, 1) * wt * wt;
    return s;
}

inline tf::BladeModel model(double rpm = kRpm) {
    tf::BladeModel m;
    m.strips = tf::rotor_strips(strips_params(rpm));
    m.structure = structure(m.strips);
    return m;
}

/// Speed-independent structure (the theory tabulates the frequencies at 16926 rpm only).
inline tf::RotorBlade rotor_blade() {
    tf::RotorBlade b;
    b.strips = strips_params();
    b.structure.rpm = {0.0};
    b.structure.models = {structure(tf::rotor_strips(b.strips))};
    return b;
}

inline std::vector<double> ibpa_15deg() {
    std::vector<double> s;
    for (int k = -180; k < 180; k += 15) s.push_back(k * kDeg);
    return s;
}

/// Table 6.2: IBPA -180..165 step 15 deg; bending and torsion eigenvalues [1/s].
inline const std::vector<std::complex<double>>& table62_bending() {
    static const std::vector<std::complex<double>> v{
        {-496.22, 5399.1}, {-456.86, 5414}, {-412.28, 5420.2}, {-364.9, 5417.2}, {-316.9, 5405.7},
        {-270.11, 5386.4}, {-226.1, 5360.6}, {-186.36, 5329.1}, {-152.73, 5292.9}, {-128.34, 5253},
        {-119.64, 5214.7}, {-74.735, 5150.8}, {-146.27, 5131.9}, {-182.22, 5137.3}, {-213.67, 5156.5},
        {-242.27, 5190.2}, {-247.71, 5250.6}, {-343.62, 5385}, {-542.93, 5331.2}, {-561.52, 5293.7},
        {-566.54, 5301}, {-563.3, 5323.2}, {-550.64, 5350.4}, {-528.06, 5377}};
    return v;
}
inline const std::vector<std::complex<double>>& table62_torsion() {
    static const std::vector<std::complex<double>> v{
        {-1332.8, 11104}, {-1267.7, 11087}, {-1243.6, 11125}, {-1229.8, 11181}, {-1214.5, 11245},
        {-1193.4, 11310}, {-1167.4, 11373}, {-1144.1, 11438}, {-1146, 11530}, {-1095, 12011},
        {-564.63, 11730}, {-519.84, 11610}, {-469.13, 11531}, {-427.54, 11466}, {-397.34, 11410},
        {-379.62, 11365}, {-375.17, 11331}, {-384.4, 11312}, {-407.04, 11309}, {-440.5, 11330},
        {-490.14, 11400}, {-605.58, 11517}, {-760.12, 11694}, {-1063.2, 11607}};
    return v;
}

}  // namespace table61
