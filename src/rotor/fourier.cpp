#include "turboflutter/rotor/fourier.hpp"

#include "rotor/checks.hpp"
#include "core/constants.hpp"

#include <cmath>

namespace turboflutter::rotor {

namespace {
using ::turboflutter::detail::kPi;

// cos / sin of 2 pi k l / N with the argument reduced exactly (k l mod N) first.
double angle(long long k, long long l, int n_blades) {
    const long long r = (k * l) % n_blades;
    return 2.0 * kPi * static_cast<double>(r) / static_cast<double>(n_blades);
}
}  // namespace

double ibpa(int n, int n_blades) {
    detail::require_n_blades(n_blades);
    return 2.0 * kPi * static_cast<double>(n) / static_cast<double>(n_blades);
}

Eigen::VectorXd ibpa_values(int n_blades) {
    detail::require_n_blades(n_blades);
    Eigen::VectorXd s(n_blades);
    for (int n = 0; n < n_blades; ++n) s(n) = ibpa(n, n_blades);
    return s;
}

Eigen::MatrixXcd fourier_matrix(int n_blades, int dofs) {
    detail::require_n_blades(n_blades);
    detail::require_dofs(dofs);
    const double scale = 1.0 / std::sqrt(static_cast<double>(n_blades));
    Eigen::MatrixXcd e = Eigen::MatrixXcd::Zero(Eigen::Index(n_blades) * dofs, Eigen::Index(n_blades) * dofs);
    for (int k = 0; k < n_blades; ++k)
        for (int l = 0; l < n_blades; ++l) {
            const double a = angle(k, l, n_blades);
            const cdouble v(scale * std::cos(a), scale * std::sin(a));
            for (int g = 0; g < dofs; ++g) e(Eigen::Index(k) * dofs + g, Eigen::Index(l) * dofs + g) = v;
        }
    return e;
}

std::vector<StandingWaveColumn> standing_wave_columns(int n_blades) {
    detail::require_n_blades(n_blades);
    std::vector<StandingWaveColumn> cols;
    cols.reserve(static_cast<std::size_t>(n_blades));
    cols.push_back({0, false});
    for (int r = 1; static_cast<int>(cols.size()) < n_blades; ++r) {
        cols.push_back({r, false});
        if (static_cast<int>(cols.size()) < n_blades) cols.push_back({r, true});
    }
    return cols;
}

Eigen::MatrixXd standing_wave_matrix(int n_blades, int dofs) {
    detail::require_dofs(dofs);
    const auto cols = standing_wave_columns(n_blades);
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(Eigen::Index(n_blades) * dofs, Eigen::Index(n_blades) * dofs);
    for (int k = 0; k < n_blades; ++k)
        for (int j = 0; j < n_blades; ++j) {
            const double a = angle(k, cols[static_cast<std::size_t>(j)].harmonic, n_blades);
            const double v = cols[static_cast<std::size_t>(j)].sine ? std::sin(a) : std::cos(a);
            for (int g = 0; g < dofs; ++g) p(Eigen::Index(k) * dofs + g, Eigen::Index(j) * dofs + g) = v;
        }
    return p;
}

Eigen::VectorXd standing_wave_scale(int n_blades, int dofs) {
    detail::require_dofs(dofs);
    const auto cols = standing_wave_columns(n_blades);
    Eigen::VectorXd d(Eigen::Index(n_blades) * dofs);
    for (int j = 0; j < n_blades; ++j) {
        const int r = cols[static_cast<std::size_t>(j)].harmonic;
        // c_0 and the last cosine c_{N/2} of an even rotor are constant in magnitude: scale N.
        const bool full = (r == 0) || (2 * r == n_blades);
        for (int g = 0; g < dofs; ++g)
            d(Eigen::Index(j) * dofs + g) = full ? double(n_blades) : 0.5 * double(n_blades);
    }
    return d;
}

Eigen::MatrixXd permutation_matrix(int n_blades, int n_stations, int dofs_per_station) {
    detail::require_n_blades(n_blades);
    detail::require_n_blades(n_stations, "n_stations");
    detail::require_dofs(dofs_per_station, "dofs_per_station");
    const Eigen::Index n = Eigen::Index(n_blades) * n_stations * dofs_per_station;
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, n);
    for (int b = 0; b < n_blades; ++b)
        for (int m = 0; m < n_stations; ++m)
            for (int g = 0; g < dofs_per_station; ++g) {
                const Eigen::Index blade_major = (Eigen::Index(b) * n_stations + m) * dofs_per_station + g;
                const Eigen::Index station_major = (Eigen::Index(m) * n_blades + b) * dofs_per_station + g;
                t(station_major, blade_major) = 1.0;
            }
    return t;
}

}  // namespace turboflutter::rotor
