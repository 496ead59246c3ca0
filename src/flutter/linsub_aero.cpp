#include "turboflutter/cascade/linsub.hpp"

#include <algorithm>

#include "turboflutter/core/error.hpp"
#include "turboflutter/flutter/aero.hpp"

namespace turboflutter::flutter {

void LinsubAeroOptions::validate() const {
    turboflutter::detail::require(n_points == 0 || n_points >= 2, "n_points", "0 (default) or >= 2",
                                  n_points);
    (void)cascade::parse_kernel(kernel);
    // the cascade solver's own range (CascadeParams::validate)
    turboflutter::detail::require(
        series_tol >= cascade::kDefaultSeriesTol && series_tol <= cascade::kMaxSeriesTol,
        "series_tol", "in [1e-13, 1e-6]", series_tol);
}

namespace {
// the cascade inputs of a strip at (lambda, sigma) with n_points = 0 (the default)
cascade::CascadeParams strip_params(const Strip& strip, double lambda, double sigma, cascade::Kernel kernel,
                                    double series_tol) {
    cascade::CascadeParams p;
    p.gap_chord = strip.gap_chord;
    p.stagger = strip.stagger;
    p.mach = strip.mach;
    p.reduced_frequency = lambda;
    p.ibpa = sigma;
    p.pitch_axis = strip.pitch_axis;
    p.kernel = kernel;
    p.series_tol = series_tol;
    return p;
}
}  // namespace

AeroProvider linsub_aero(const LinsubAeroOptions& options) {
    options.validate();
    const cascade::Kernel kernel = cascade::parse_kernel(options.kernel);
    const int n_points = options.n_points;
    const double series_tol = options.series_tol;
    return [kernel, n_points, series_tol](const Strip& strip, int, double lambda, double sigma) -> Eigen::Matrix2cd {
        cascade::CascadeParams p = strip_params(strip, lambda, sigma, kernel, series_tol);
        p.n_points = n_points;
        return cascade::linsub(p).coefficients.topLeftCorner<2, 2>();
    };
}

AeroProvider linsub_start_aero(const LinsubAeroOptions& options) {
    options.validate();
    const cascade::Kernel kernel = cascade::parse_kernel(options.kernel);
    const int n_points = options.n_points;
    const double series_tol = std::max(options.series_tol, cascade::kMaxSeriesTol);  // 1e-6
    return [kernel, n_points, series_tol](const Strip& strip, int, double lambda, double sigma) -> Eigen::Matrix2cd {
        cascade::CascadeParams p = strip_params(strip, lambda, sigma, kernel, series_tol);
        const int n = n_points > 0 ? n_points : cascade::default_n_points_for(p);
        p.n_points = std::max(std::min(n, 8), (n + 1) / 2);  // half the points, at least 8 (or all below 8)
        return cascade::linsub(p).coefficients.topLeftCorner<2, 2>();
    };
}

}  // namespace turboflutter::flutter
