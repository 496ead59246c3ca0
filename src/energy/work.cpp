/// \file work.cpp
/// Work per cycle and aerodynamic damping from a LINSUB-normalised coefficient matrix.
///
/// Derivation (time factor exp(i w t), t' = w t, all signals x(t) = Re(X exp(i t'))):
/// - over one cycle, integral_0^{2 pi} Re(F e^{it'}) Re(i X e^{it'}) dt' = pi Re(F conj(i X))
///   = pi Im(F conj(X));
/// - with the coefficient matrix referred to the point x0 = coefficient_axis, the blade's
///   plunge at x0 and its anticlockwise rotation are (in chords and radians)
///   hh = y + d theta, aa = -theta, d = pitch_axis - x0 (nose-up theta lifts the points ahead
///   of the axis);
/// - loads: f / (rho U^2 c) = i lambda C00 hh + C01 aa, m / (rho U^2 c^2) = i lambda C10 hh + C11 aa
///   (h_dot / U = i lambda hh);
/// - W = integral (f dh + m dalpha) = rho U^2 c^2 pi Im(f^ conj(hh) + m^ conj(aa)), and
///   C_w = W / (rho U^2 c^2 / 2) = 2 pi Im(p^H D p) with p = (hh, aa) = T q, T = [[1, d], [0, -1]],
///   q = (y, theta), D = C diag(i lambda, 1);
/// - so C_w = pi q^H A q with the Hermitian A = -i (B - B^H), B = T^T D T (B = H_am / 2 of eq. 4.14).

#include "turboflutter/energy/work.hpp"

#include "turboflutter/core/error.hpp"
#include "cascade/axis.hpp"
#include "core/constants.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace turboflutter::energy {

namespace {

using detail::require;
using detail::require_finite;

using ::turboflutter::detail::kPi;

void check_coefficients(const Eigen::Ref<const Eigen::MatrixXcd>& c) {
    const bool shape_ok = (c.rows() == 2 && c.cols() == 2) || (c.rows() == 5 && c.cols() == 5);
    if (!shape_ok) {
        throw InvalidArgument("coefficients must be a 2x2 or 5x5 LINSUB matrix, got " +
                              std::to_string(c.rows()) + "x" + std::to_string(c.cols()));
    }
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            const cdouble v = c(i, j);
            if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
                throw InvalidArgument("coefficients(" + std::to_string(i) + "," + std::to_string(j) +
                                      ") must be finite, got (" + detail::to_string_prec(v.real()) + "," +
                                      detail::to_string_prec(v.imag()) + ")");
            }
        }
    }
}

void check_frequency(double lambda) {
    require(std::isfinite(lambda) && lambda >= 0.0, "reduced_frequency", "finite and >= 0", lambda);
}

void check_complex(cdouble v, const std::string& name) {
    require_finite(v.real(), name + " (real part)");
    require_finite(v.imag(), name + " (imaginary part)");
}

}  // namespace

Mode parse_mode(const std::string& name) {
    if (name == "plunge" || name == "bending") return Mode::Plunge;
    if (name == "pitch" || name == "torsion") return Mode::Pitch;
    throw InvalidArgument("mode must be \"plunge\" or \"pitch\" (also \"bending\" or \"torsion\"), got \"" +
                          name + "\"");
}

std::string mode_name(Mode mode) { return mode == Mode::Plunge ? "plunge" : "pitch"; }

void Motion::validate() const {
    check_complex(plunge, "plunge");
    check_complex(pitch, "pitch");
    detail::require_axis(pitch_axis, "pitch_axis");
}

Eigen::Matrix2cd work_matrix(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                             double pitch_axis, double coefficient_axis) {
    check_coefficients(coefficients);
    check_frequency(reduced_frequency);
    detail::require_axis(pitch_axis, "pitch_axis");
    detail::require_axis(coefficient_axis, "coefficient_axis");
    const cdouble il(0.0, reduced_frequency);
    const double d = pitch_axis - coefficient_axis;
    Eigen::Matrix2cd D;
    D << il * coefficients(0, 0), coefficients(0, 1), il * coefficients(1, 0), coefficients(1, 1);
    Eigen::Matrix2cd T;
    T << 1.0, d, 0.0, -1.0;
    const Eigen::Matrix2cd B = T.transpose() * D * T;
    Eigen::Matrix2cd A = cdouble(0.0, -1.0) * (B - B.adjoint());
    // exactly Hermitian: real diagonal, conjugate off-diagonal pair
    A(0, 0) = A(0, 0).real();
    A(1, 1) = A(1, 1).real();
    A(1, 0) = std::conj(A(0, 1));
    return A;
}

double work_per_cycle(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                      const Motion& motion, double coefficient_axis) {
    motion.validate();
    const Eigen::Matrix2cd A = work_matrix(coefficients, reduced_frequency, motion.pitch_axis, coefficient_axis);
    // the quadratic form of the amplitudes scaled to at most 1 (no intermediate overflow), then
    // the scale squared: a C_w beyond the double range is refused, never returned as +-inf
    const double scale = std::max(std::abs(motion.plunge), std::abs(motion.pitch));
    if (scale == 0.0) return 0.0;
    const cdouble y = motion.plunge / scale;
    const cdouble th = motion.pitch / scale;
    const double form = A(0, 0).real() * std::norm(y) + A(1, 1).real() * std::norm(th) +
                        2.0 * (std::conj(y) * A(0, 1) * th).real();
    const double w = kPi * form * scale * scale;
    if (!std::isfinite(w))
        throw InvalidArgument("plunge and pitch: the work per cycle C_w = " + detail::to_string_prec(kPi * form) +
                              " x " + detail::to_string_prec(scale) +
                              "^2 is beyond the double range; scale the amplitudes down (C_w is quadratic in them)");
    return w;
}

double work_per_cycle(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                      const Motion& motion) {
    return work_per_cycle(coefficients, reduced_frequency, motion, motion.pitch_axis);
}

double work_per_cycle_integrated(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients,
                                 double reduced_frequency, const Motion& motion, double coefficient_axis,
                                 int n_steps) {
    check_coefficients(coefficients);
    check_frequency(reduced_frequency);
    motion.validate();
    detail::require_axis(coefficient_axis, "coefficient_axis");
    require(n_steps >= 3, "n_steps", ">= 3", static_cast<double>(n_steps));

    const cdouble il(0.0, reduced_frequency);
    const double d = motion.pitch_axis - coefficient_axis;
    // complex amplitudes of the motion at the reference point of the coefficients
    const cdouble hh = motion.plunge + d * motion.pitch;
    const cdouble aa = -motion.pitch;
    // loads per rho U^2 c (lift) and rho U^2 c^2 (moment, anticlockwise about coefficient_axis)
    const cdouble F = il * coefficients(0, 0) * hh + coefficients(0, 1) * aa;
    const cdouble M = il * coefficients(1, 0) * hh + coefficients(1, 1) * aa;
    // moment transferred to the pitch axis, positive nose up (work-conjugate to theta)
    const cdouble Mth = -M + d * F;
    const cdouble ydot = cdouble(0.0, 1.0) * motion.plunge;  // d(y/c)/dt'
    const cdouble thdot = cdouble(0.0, 1.0) * motion.pitch;  // d(theta)/dt'

    const double dt = 2.0 * kPi / n_steps;
    double sum = 0.0;
    for (int n = 0; n < n_steps; ++n) {
        const double t = n * dt;
        const cdouble e(std::cos(t), std::sin(t));
        const double f_t = (F * e).real();
        const double m_t = (Mth * e).real();
        const double ydot_t = (ydot * e).real();
        const double thdot_t = (thdot * e).real();
        sum += f_t * ydot_t + m_t * thdot_t;
    }
    // W / (rho U^2 c^2) = integral; C_w = W / (rho U^2 c^2 / 2)
    const double w = 2.0 * sum * dt;
    if (!std::isfinite(w))
        throw InvalidArgument("plunge and pitch: the integrated work per cycle is beyond the double range; scale "
                              "the amplitudes down (C_w is quadratic in them)");
    return w;
}

double aerodynamic_damping(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                           Mode mode, double pitch_axis, double coefficient_axis) {
    check_coefficients(coefficients);
    check_frequency(reduced_frequency);
    detail::require_axis(pitch_axis, "pitch_axis");
    detail::require_axis(coefficient_axis, "coefficient_axis");
    if (mode == Mode::Plunge) {
        // C_w = 2 pi Im(i lambda C00) |y|^2 = 2 pi lambda Re(C00) |y|^2
        return -2.0 * reduced_frequency * coefficients(0, 0).real();
    }
    // unit nose-up pitch: hh = d, aa = -1
    const cdouble il(0.0, reduced_frequency);
    const double d = pitch_axis - coefficient_axis;
    const cdouble c_eff = coefficients(1, 1) - d * (coefficients(0, 1) + il * coefficients(1, 0)) +
                          il * d * d * coefficients(0, 0);
    return -2.0 * c_eff.imag();
}

double aerodynamic_damping(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                           Mode mode, double pitch_axis) {
    return aerodynamic_damping(coefficients, reduced_frequency, mode, pitch_axis, pitch_axis);
}

double aerodynamic_damping(const Eigen::Ref<const Eigen::MatrixXcd>& coefficients, double reduced_frequency,
                           const Motion& motion, double coefficient_axis, Mode reference) {
    motion.validate();
    const double amp = reference == Mode::Plunge ? std::abs(motion.plunge) : std::abs(motion.pitch);
    if (!(amp > 0.0)) {
        throw InvalidArgument(std::string(reference == Mode::Plunge ? "plunge" : "pitch") +
                              " amplitude must be non-zero for a damping normalised by the " +
                              mode_name(reference) + " amplitude, got 0");
    }
    const double w = work_per_cycle(coefficients, reduced_frequency, motion, coefficient_axis);
    return damping_from_work(w, amp);
}

double damping_from_work(double work, double amplitude) {
    require_finite(work, "work");
    require(std::isfinite(amplitude) && amplitude != 0.0, "amplitude", "finite and non-zero", amplitude);
    const double xi = -(work / (kPi * amplitude)) / amplitude;
    if (!std::isfinite(xi))
        throw InvalidArgument("amplitude: the damping -work / (pi amplitude^2) = -" + detail::to_string_prec(work) +
                              " / (pi " + detail::to_string_prec(amplitude) +
                              "^2) is beyond the double range; use a larger amplitude");
    return xi;
}

}  // namespace turboflutter::energy
