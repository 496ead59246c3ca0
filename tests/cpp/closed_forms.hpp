#pragma once
// Classical closed forms shared by the C++ tests (independent of the library): Theodorsen's
// function and the isolated flat plate's plunge and pitch damping in the energy-method
// normalisation (README closed forms; lambda = omega c / U = 2 k).

#include <cmath>
#include <complex>

namespace turboflutter_test {

/// Theodorsen C(k) = H1(k) / (H1(k) + i H0(k)), Hankel functions of the second kind.
inline std::complex<double> theodorsen(double k) {
    const std::complex<double> h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
    const std::complex<double> h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
    return h1 / (h1 + std::complex<double>(0.0, 1.0) * h0);
}

/// Plunge damping of the isolated plate, 2 pi lambda Re C(lambda / 2).
inline double theodorsen_plunge_damping(double lambda) {
    return 2.0 * 3.14159265358979323846 * lambda * theodorsen(lambda / 2.0).real();
}

/// Pitch damping of the isolated plate about the chord fraction x.
inline double theodorsen_pitch_damping(double lambda, double x) {
    const double kPi = 3.14159265358979323846;
    const double k = lambda / 2.0, a = 2.0 * x - 1.0;
    const std::complex<double> C = theodorsen(k);
    return -(kPi / 2.0) * (-k * (0.5 - a) + 2.0 * (a + 0.5) * (C.imag() + C.real() * k * (0.5 - a)));
}

}  // namespace turboflutter_test
