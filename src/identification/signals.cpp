#include "turboflutter/identification/signals.hpp"

#include "turboflutter/core/error.hpp"
#include "core/constants.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace turboflutter::identification {

using turboflutter::detail::require;
using turboflutter::detail::require_finite;
using cdouble = std::complex<double>;

namespace {

using ::turboflutter::detail::kPi;

void check_signal(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& y,
                  const std::string& yname) {
    require(t.size() >= 2, "t.size", ">= 2", static_cast<double>(t.size()));
    require(y.size() == t.size(), yname + ".size", "t.size() = " + std::to_string(t.size()), static_cast<double>(y.size()));
    for (Eigen::Index i = 0; i < t.size(); ++i) {
        require_finite(t(i), "t[" + std::to_string(i) + "]");
        require_finite(y(i), yname + "[" + std::to_string(i) + "]");
        if (i > 0) require(t(i) > t(i - 1), "t[" + std::to_string(i) + "]", "> t[i - 1] (strictly increasing)", t(i));
    }
}

// first sample of the window of `periods` whole periods ending at the last sample
Eigen::Index window_start(const Eigen::Ref<const Eigen::VectorXd>& t, double omega, int& periods) {
    require(std::isfinite(omega) && omega > 0.0, "omega", "> 0 [rad/s]", omega);
    require(periods >= 0, "periods", ">= 0 (0: every whole period)", periods);
    const double T = 2.0 * kPi / omega, span = t(t.size() - 1) - t(0);
    const int available = static_cast<int>(std::floor(span / T * (1.0 + 1e-12)));
    require(available >= 1, "t", "a record of at least one period 2 pi / omega = " + detail::to_string_prec(T) + " s", span);
    if (periods == 0) periods = available;
    require(periods <= available, "periods", "<= " + std::to_string(available) + " (whole periods in the record)", periods);
    const double t_start = t(t.size() - 1) - periods * T;
    Eigen::Index i0 = 0;
    while (i0 < t.size() && t(i0) < t_start - 1e-9 * T) ++i0;
    return i0;
}

}  // namespace

HarmonicFit harmonic_fit(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& y,
                         double omega, int periods, int n_harmonics) {
    check_signal(t, y, "y");
    require(n_harmonics >= 1 && n_harmonics <= 50, "n_harmonics", "in [1, 50]", n_harmonics);
    HarmonicFit fit;
    const Eigen::Index i0 = window_start(t, omega, periods);
    const Eigen::Index n = t.size() - i0;
    const int cols = 1 + 2 * n_harmonics;
    require(n >= cols + 1, "t", "at least 2 n_harmonics + 2 = " + std::to_string(cols + 1) + " samples in the fitted window",
            static_cast<double>(n));
    Eigen::MatrixXd B(n, cols);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double tau = t(i0 + i);  // phase referred to t = 0
        B(i, 0) = 1.0;
        for (int h = 1; h <= n_harmonics; ++h) {
            B(i, 2 * h - 1) = std::cos(h * omega * tau);
            B(i, 2 * h) = std::sin(h * omega * tau);
        }
    }
    const Eigen::VectorXd yy = y.segment(i0, n);
    const Eigen::VectorXd x = B.colPivHouseholderQr().solve(yy);
    fit.mean = x(0);
    fit.amplitude = cdouble(x(1), -x(2));
    for (int h = 2; h <= n_harmonics; ++h) {
        const cdouble yh(x(2 * h - 1), -x(2 * h));
        fit.harmonics.push_back(yh);
        if (std::abs(fit.amplitude) > 0.0) fit.distortion = std::max(fit.distortion, std::abs(yh) / std::abs(fit.amplitude));
    }
    const Eigen::VectorXd misfit = yy - B * x;
    const double ref = (yy.array() - fit.mean).matrix().norm();
    fit.residual = ref > 0.0 ? misfit.norm() / ref : misfit.norm();
    fit.periods = periods;
    fit.samples = static_cast<int>(n);
    return fit;
}

Eigen::VectorXcd frequency_response(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& y,
                                    const Eigen::Ref<const Eigen::VectorXd>& omega) {
    check_signal(t, q, "q");
    check_signal(t, y, "y");
    Eigen::VectorXcd h(omega.size());
    for (Eigen::Index k = 0; k < omega.size(); ++k) {
        const double w = omega(k);
        require(std::isfinite(w) && w > 0.0, "omega[" + std::to_string(k) + "]", "> 0 [rad/s]", w);
        cdouble fq = 0.0, fy = 0.0;
        for (Eigen::Index i = 0; i + 1 < t.size(); ++i) {
            const double dt = t(i + 1) - t(i), x = 0.5 * w * dt;
            const double sinc = x < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x;
            const cdouble e = std::polar(sinc, -0.5 * w * (t(i) + t(i + 1)));
            fq += (q(i + 1) - q(i)) * e;
            fy += (y(i + 1) - y(i)) * e;
        }
        require(std::abs(fq) > 1e-300, "q", "a motion whose spectrum does not vanish at omega[" + std::to_string(k) + "]",
                std::abs(fq));
        h(k) = fy / fq;
    }
    return h;
}

double work_per_cycle(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& y, double omega, int periods) {
    check_signal(t, q, "q");
    check_signal(t, y, "y");
    const Eigen::Index i0 = window_start(t, omega, periods);
    double w = 0.0;
    for (Eigen::Index i = i0; i + 1 < t.size(); ++i) w += 0.5 * (y(i) + y(i + 1)) * (q(i + 1) - q(i));
    return w / periods;
}

double step_motion(double t, double amplitude, double t0, double tau) {
    require_finite(t, "t");
    require_finite(amplitude, "amplitude");
    require_finite(t0, "t0");
    require(std::isfinite(tau) && tau > 0.0, "tau", "> 0", tau);
    if (t <= t0) return 0.0;
    if (t >= t0 + tau) return amplitude;
    return 0.5 * amplitude * (1.0 - std::cos(kPi * (t - t0) / tau));
}

}  // namespace turboflutter::identification
