#pragma once
// The classical two-degree-of-freedom typical section of the flutter tests (Theodorsen's
// notation, written independently of the library), its classical flutter point, and the same
// section as a one-strip turboflutter::flutter::BladeModel.  Shared by the flutter and the
// state-space tests.  Requires Catch2 (REQUIRE) and "closed_forms.hpp" before it.

#include "closed_forms.hpp"
#include "turboflutter/flutter.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <complex>

namespace turboflutter_test {

using turboflutter::flutter::BladeModel;
using turboflutter::flutter::Strip;
using cd = std::complex<double>;


// ---------------------------------------------------------------------------------------------
// Classical two-degree-of-freedom typical section (Theodorsen's notation, written independently
// of the library): h downward, alpha nose-up about the elastic axis at a*b aft of midchord,
// lift L upward, moment M_ea nose-up.
//   L    = pi rho b^2 (h'' + U a' - b a a'') + 2 pi rho U b C(k) [h' + U a + b (1/2 - a) a']
//   M_ea = pi rho b^2 [b a h'' - U b (1/2 - a) a' - b^2 (1/8 + a^2) a'']
//          + 2 pi rho U b^2 (a + 1/2) C(k) [h' + U a + b (1/2 - a) a']
//   m h'' + S a'' + m w_h^2 h = -L,   S h'' + I a'' + I w_a^2 a = M_ea.
// Flutter (undamped harmonic motion): det Z(w, U) = 0; with U = w b / k, Z / w^2 is
// K Y + B(k), Y = 1/w^2, a quadratic in Y whose real positive root gives the flutter point.
// ---------------------------------------------------------------------------------------------
struct Section {
    double b = 0.5, a = -0.2, x_a = 0.1, r2 = 0.24, mu = 20.0, sigma = 0.4, w_a = 60.0, rho = 1.225;
    double m() const { return mu * M_PI * rho * b * b; }
};

inline cd theodorsen_c(double k) { return theodorsen(k); }

// Z(w, U) / w^2 = K/w^2 - M + aero/w^2 with unit-amplitude harmonic h, alpha
inline Eigen::Matrix2cd section_b(const Section& s, double k) {
    const double w = 1.0, U = w * s.b / k, b = s.b, a = s.a, rho = s.rho;
    const cd i(0, 1), C = theodorsen_c(k);
    Eigen::Matrix2cd aero;  // columns: unit h, unit alpha; rows: L, -M_ea (moved to the left side)
    for (int col = 0; col < 2; ++col) {
        const cd h = col == 0 ? 1.0 : 0.0, al = col == 1 ? 1.0 : 0.0;
        const cd hd = i * w * h, hdd = -w * w * h, ad = i * w * al, add = -w * w * al;
        const cd circ = hd + U * al + b * (0.5 - a) * ad;
        const cd L = M_PI * rho * b * b * (hdd + U * ad - b * a * add) + 2.0 * M_PI * rho * U * b * C * circ;
        const cd Mea = M_PI * rho * b * b * (b * a * hdd - U * b * (0.5 - a) * ad - b * b * (1.0 / 8.0 + a * a) * add) +
                       2.0 * M_PI * rho * U * b * b * (a + 0.5) * C * circ;
        aero(0, col) = L;
        aero(1, col) = -Mea;
    }
    const double m = s.m(), S = m * s.x_a * b, I = m * s.r2 * b * b;
    Eigen::Matrix2d M{{m, S}, {S, I}};
    return -M.cast<cd>() + aero;  // Z/w^2 = K Y + this
}

// classical flutter speed and frequency: k where a root Y of det(K Y + B(k)) = 0 becomes real
inline void classical_flutter(const Section& s, double& U_f, double& w_f) {
    const double m = s.m(), I = m * s.r2 * s.b * s.b;
    const double kh = m * std::pow(s.sigma * s.w_a, 2), ka = I * s.w_a * s.w_a;
    auto roots = [&](double k) {
        const Eigen::Matrix2cd B = section_b(s, k);
        // det([[kh Y + B00, B01], [B10, ka Y + B11]]) = kh ka Y^2 + (kh B11 + ka B00) Y + det B
        const cd qa = kh * ka, qb = kh * B(1, 1) + ka * B(0, 0), qc = B(0, 0) * B(1, 1) - B(0, 1) * B(1, 0);
        const cd disc = std::sqrt(qb * qb - 4.0 * qa * qc);
        std::array<cd, 2> y{(-qb + disc) / (2.0 * qa), (-qb - disc) / (2.0 * qa)};
        if (y[0].real() < y[1].real()) std::swap(y[0], y[1]);
        return y;
    };
    // scan k downward (speed upward) for a sign change of Im Y on either branch
    double k_hi = 3.0, k_lo = 0.0;
    int branch = -1;
    for (double k = 3.0; k > 0.02; k -= 0.002) {
        const auto y1 = roots(k), y0 = roots(k + 0.002);
        for (int j = 0; j < 2; ++j)
            if (y1[j].imag() * y0[j].imag() <= 0 && y1[j].real() > 0) {
                branch = j;
                k_lo = k;
                k_hi = k + 0.002;
            }
        if (branch >= 0) break;
    }
    REQUIRE(branch >= 0);
    for (int it = 0; it < 100; ++it) {
        const double km = 0.5 * (k_lo + k_hi);
        if (roots(km)[branch].imag() * roots(k_hi)[branch].imag() <= 0)
            k_lo = km;
        else
            k_hi = km;
    }
    const double k = 0.5 * (k_lo + k_hi);
    w_f = 1.0 / std::sqrt(roots(k)[branch].real());
    U_f = w_f * s.b / k;
}

// the same section as a one-strip BladeModel in the library's (LINSUB) conventions:
// q = (h up [m], alpha anticlockwise = nose down); both signs flipped, so the static moment is
// unchanged: S = m x_a b (centre of mass aft of the axis).
inline BladeModel section_model(const Section& s, double U) {
    BladeModel m;
    const double mm = s.m(), S = mm * s.x_a * s.b, I = mm * s.r2 * s.b * s.b;
    m.structure.mass = Eigen::Matrix2d{{mm, S}, {S, I}};
    m.structure.stiffness = Eigen::Matrix2d{{mm * std::pow(s.sigma * s.w_a, 2), 0.0}, {0.0, I * s.w_a * s.w_a}};
    Strip st;
    st.chord = 2 * s.b;
    st.span = 1.0;
    st.gap_chord = 1e4;
    st.stagger = 0.0;
    st.mach = 0.0;
    st.velocity = U;
    st.density = s.rho;
    st.pitch_axis = 0.5 * (1.0 + s.a);
    st.mode_shape = Eigen::Matrix2d::Identity();
    m.strips = {st};
    return m;
}

}  // namespace turboflutter_test
