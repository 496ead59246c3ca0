#include "turboflutter/flutter/aero.hpp"

#include "turboflutter/core/error.hpp"
#include "cascade/axis.hpp"
#include "core/constants.hpp"

#include <cmath>

namespace turboflutter::flutter {

using turboflutter::detail::require;

namespace {
using ::turboflutter::detail::kPi;
const cdouble kI(0.0, 1.0);
}  // namespace

cdouble theodorsen_function(double k) {
    require(std::isfinite(k) && k > 0, "k", "finite and > 0 (semi-chord reduced frequency)", k);
    if (k < 1e-8) {
        // small-argument forms of k H0^(2)(k) and k H1^(2)(k) (relative error O(k^2 log k)):
        // Y1 ~ -2/(pi k) overflows for subnormal k, the k-scaled Hankel functions do not
        const double L = std::log(k) - 0.69314718055994531 + 0.57721566490153286;  // log(k/2) + Euler gamma (k/2 underflows for subnormal k)
        const cdouble kh1(0.5 * k * k, 2.0 / kPi - k * k / kPi * (L - 0.5));
        const cdouble kh0(k, -2.0 / kPi * k * L);
        return kh1 / (kh1 + kI * kh0);
    }
    if (k > 1e3) {
        // large-argument Hankel asymptotics (H_n ~ sqrt(2 / (pi k)) exp(-i(k - n pi/2 - pi/4))
        // sum_m (-i)^m a_m(n) k^-m): C = 1/2 + 1/(16 k^2) - i (1/(8 k) - 7/(128 k^3)) + O(k^-4),
        // more accurate here than the Bessel functions (which return NaN near the double range)
        return cdouble(0.5 + 0.0625 / (k * k), -(0.125 / k - 0.0546875 / (k * k * k)));
    }
    const cdouble h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
    const cdouble h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
    return h1 / (h1 + kI * h0);
}

Eigen::Matrix2cd theodorsen_coefficients(double lambda, double pitch_axis) {
    require(std::isfinite(lambda) && lambda > 0, "reduced_frequency", "finite and > 0", lambda);
    turboflutter::detail::require_axis(pitch_axis, "pitch_axis");
    const cdouble c = theodorsen_function(0.5 * lambda);
    // LINSUB block about the leading edge (isolated flat plate, M = 0)
    const cdouble c00 = -kPi * c - kI * kPi * lambda / 4.0;
    const cdouble c01 = -kPi * c * (1.0 + 3.0 * kI * lambda / 4.0) - kI * kPi * lambda / 4.0 + kPi * lambda * lambda / 8.0;
    const cdouble c10 = -kPi * c / 4.0 - kI * kPi * lambda / 8.0;
    const cdouble c11 = -(kPi / 4.0) * (c * (1.0 + 3.0 * kI * lambda / 4.0) + 3.0 * kI * lambda / 4.0 -
                                        9.0 * lambda * lambda / 32.0);
    // non-dimensional force matrix on (h/c, alpha) and transfer to the axis at x_p:
    // h_LE = h_P - x_p c alpha, m_P = m_LE - x_p c f  =>  Qp = T^T Q_LE T, T = [[1, -x_p], [0, 1]]
    Eigen::Matrix2cd q;
    q << kI * lambda * c00, c01, kI * lambda * c10, c11;
    Eigen::Matrix2cd t;
    t << 1.0, -pitch_axis, 0.0, 1.0;
    const Eigen::Matrix2cd qp = t.transpose() * q * t;
    Eigen::Matrix2cd out;
    out << qp(0, 0) / (kI * lambda), qp(0, 1), qp(1, 0) / (kI * lambda), qp(1, 1);
    if (!out.allFinite())  // lambda^2 x_p^2 beyond the double range
        throw InvalidArgument("reduced_frequency and pitch_axis: the Theodorsen coefficients at lambda = " +
                              turboflutter::detail::to_string_prec(lambda) + ", x_p = " +
                              turboflutter::detail::to_string_prec(pitch_axis) + " are beyond the double range");
    return out;
}

AeroProvider theodorsen_aero() {
    return [](const Strip& strip, int, double lambda, double) {
        return theodorsen_coefficients(lambda, strip.pitch_axis);
    };
}

AeroProvider no_aero() {
    return [](const Strip&, int, double, double) -> Eigen::Matrix2cd { return Eigen::Matrix2cd::Zero(); };
}

Eigen::Matrix2cd strip_force_matrix(const Strip& strip, const Eigen::Matrix2cd& cb, double lambda) {
    const double q = strip.density * strip.velocity * strip.velocity;
    const double c = strip.chord;
    Eigen::Matrix2cd out;
    out << q * kI * lambda * cb(0, 0), q * c * cb(0, 1), q * kI * lambda * c * cb(1, 0), q * c * c * cb(1, 1);
    return out;
}

}  // namespace turboflutter::flutter
