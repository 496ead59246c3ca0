#pragma once
// Small blades for the forced-response tests.
#include <turboflutter/flutter.hpp>

#include <cmath>
#include <vector>

namespace forced_test {

namespace fl = turboflutter::flutter;

/// One strip (chord 0.1 m, span 0.5 m, V = 100 m/s, rho = 1.2) with the given cascade geometry and
/// mode shape (2 x P); structure: modal masses 2 kg, frequencies f_hz, damping ratio zeta.
inline fl::BladeModel blade(double gap_chord, double stagger, double mach, const Eigen::MatrixXd& shape,
                            const std::vector<double>& f_hz, double zeta = 0.0, double pitch_axis = 0.4) {
    fl::Strip s;
    s.chord = 0.1;
    s.span = 0.5;
    s.gap_chord = gap_chord;
    s.stagger = stagger;
    s.mach = mach;
    s.velocity = 100.0;
    s.density = 1.2;
    s.pitch_axis = pitch_axis;
    s.mode_shape = shape;
    const int P = static_cast<int>(f_hz.size());
    Eigen::VectorXd m = Eigen::VectorXd::Constant(P, 2.0), f(P), z = Eigen::VectorXd::Constant(P, zeta);
    for (int p = 0; p < P; ++p) f(p) = f_hz[static_cast<std::size_t>(p)];
    fl::BladeModel b;
    b.strips = {s};
    b.structure = fl::modal_structure(m, f, zeta > 0 ? z : Eigen::VectorXd());
    return b;
}

inline std::vector<double> linspace(double a, double b, int n) {
    std::vector<double> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = a + (b - a) * i / (n - 1);
    return v;
}

}  // namespace forced_test
