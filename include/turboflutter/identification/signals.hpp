#pragma once
/// \file signals.hpp
/// Identification of aerodynamic responses from sampled signals, as from CFD or a test
/// (theory chapter 8).  Time factor exp(+i w t): a harmonic signal is y(t) = Re(Y exp(i w t)),
/// so Y = a - i b for y = a cos(w t) + b sin(w t).  SI units, w in rad/s.
///
/// - harmonic_fit: amplitude and phase of a periodic signal at a known frequency (eq. 8.1-8.3), by
///   linear least squares on a mean, the fundamental and its harmonics over whole periods (the
///   last ones, after the transient), with the distortion (largest harmonic / fundamental) and
///   the rms misfit reported.
/// - frequency_response: the transfer function H(w) = Y(w) / Q(w) from transient signals that
///   start at rest and settle (a step in the motion, eq. 8.5-8.6), through the Fourier transforms
///   of the derivatives, F{y'}(w) = i w F{y - y_inf}(w) + y_inf - y(0) (eq. 8.5), integrated
///   exactly for the piecewise-linear interpolant of the samples:
///   F{y'} = sum_k (y_k+1 - y_k) exp(-i w (t_k + t_k+1)/2) sinc(w (t_k+1 - t_k)/2).
/// - work_per_cycle: the work of a load on a motion per period, the integral of y dq over whole
///   periods divided by their number (positive: energy into the motion).
/// - step_motion: the step with the cosine ramp of eq. 8.6 that avoids Gibbs oscillations.

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

namespace turboflutter::identification {

/// Result of harmonic_fit.
struct HarmonicFit {
    std::complex<double> amplitude;  ///< Y of the fundamental, y ~ Re(Y exp(i w t))
    double mean = 0.0;               ///< the constant term
    std::vector<std::complex<double>> harmonics;  ///< Y_n for n = 2 .. n_harmonics (index n - 2)
    double distortion = 0.0;  ///< max |Y_n| / |Y| over the harmonics (0 without harmonics)
    double residual = 0.0;    ///< rms misfit / rms of (y - mean) over the fitted samples
    int periods = 0;          ///< whole periods fitted
    int samples = 0;          ///< samples fitted
};

/// Fits y(t) over the last `periods` whole periods of frequency w (0: every whole period in the
/// record) with a mean, the fundamental and harmonics 2 .. n_harmonics.  t strictly increasing,
/// finite; w > 0; n_harmonics >= 1; at least 2 n_harmonics + 2 samples in the window.
HarmonicFit harmonic_fit(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& y,
                         double omega, int periods = 0, int n_harmonics = 3);

/// H(w_k) = F{y'}(w_k) / F{q'}(w_k) for transient signals q(t) (the motion) and y(t) (the load)
/// sampled at the same increasing times, both at rest at t[0] and settled at the end (their last
/// values are taken as q_inf, y_inf).  The accuracy is limited by the sampling (w dt << 1) and by
/// the motion's spectrum (F{q'} must not vanish at w_k: use a ramp shorter than 1 / w_max).
Eigen::VectorXcd frequency_response(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& y,
                                    const Eigen::Ref<const Eigen::VectorXd>& omega);

/// Work per period of the load y on the motion q over the last `periods` whole periods of w
/// (0: all): (1 / periods) * integral y dq, exact for the piecewise-linear interpolants of the
/// samples (relative error about (w dt)^2 / 12 for harmonic signals).  For q = Re(Q e^{iwt}) and
/// y = Re(C Q e^{iwt}) it is pi |Q|^2 Im C.
double work_per_cycle(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& y, double omega, int periods = 0);

/// Eq. 8.6: 0 before t0, (A/2)(1 - cos(pi (t - t0) / tau)) on [t0, t0 + tau], A after.
double step_motion(double t, double amplitude, double t0, double tau);

}  // namespace turboflutter::identification
