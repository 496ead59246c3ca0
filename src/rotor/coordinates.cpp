#include "turboflutter/rotor/coordinates.hpp"

#include "rotor/checks.hpp"
#include "rotor/fft.hpp"
#include "turboflutter/rotor/fourier.hpp"

#include <cmath>

namespace turboflutter::rotor {

namespace {

int check(const Eigen::Ref<const Eigen::MatrixXcd>& q, int n_blades, const char* name) {
    const int g = detail::dofs_from_rows(q.rows(), n_blades, name);
    detail::require_finite(q, name);
    return g;
}

}  // namespace

Eigen::MatrixXcd blade_from_travelling(const Eigen::Ref<const Eigen::MatrixXcd>& q_travelling, int n_blades) {
    check(q_travelling, n_blades, "q_travelling");
    return detail::dft_blocks(q_travelling, n_blades, +1) / std::sqrt(double(n_blades));
}

Eigen::MatrixXcd travelling_from_blade(const Eigen::Ref<const Eigen::MatrixXcd>& q_blade, int n_blades) {
    check(q_blade, n_blades, "q_blade");
    return detail::dft_blocks(q_blade, n_blades, -1) / std::sqrt(double(n_blades));
}

Eigen::MatrixXcd travelling_from_standing(const Eigen::Ref<const Eigen::MatrixXcd>& q_standing, int n_blades) {
    const int g = check(q_standing, n_blades, "q_standing");
    const auto cols = standing_wave_columns(n_blades);
    const double root_n = std::sqrt(double(n_blades));
    const cdouble i1(0.0, 1.0);
    Eigen::MatrixXcd q = Eigen::MatrixXcd::Zero(q_standing.rows(), q_standing.cols());
    for (int j = 0; j < n_blades; ++j) {
        const auto& col = cols[static_cast<std::size_t>(j)];
        const int r = col.harmonic;
        const auto src = q_standing.middleRows(Eigen::Index(j) * g, g);
        if (r == 0 || 2 * r == n_blades) {  // c_0, c_{N/2}: a single wave, sqrt(N) c_r
            q.middleRows(Eigen::Index(r) * g, g) += root_n * src;
        } else if (!col.sine) {              // c_r = (e_r + e_{N-r}) / 2 in units of sqrt(N) E
            q.middleRows(Eigen::Index(r) * g, g) += 0.5 * root_n * src;
            q.middleRows(Eigen::Index(n_blades - r) * g, g) += 0.5 * root_n * src;
        } else {                             // s_r = (e_r - e_{N-r}) / (2 i)
            q.middleRows(Eigen::Index(r) * g, g) += (-0.5 * root_n) * i1 * src;
            q.middleRows(Eigen::Index(n_blades - r) * g, g) += (0.5 * root_n) * i1 * src;
        }
    }
    return q;
}

Eigen::MatrixXcd standing_from_travelling(const Eigen::Ref<const Eigen::MatrixXcd>& q_travelling, int n_blades) {
    const int g = check(q_travelling, n_blades, "q_travelling");
    const auto cols = standing_wave_columns(n_blades);
    const double root_n = std::sqrt(double(n_blades));
    const cdouble i1(0.0, 1.0);
    Eigen::MatrixXcd q(q_travelling.rows(), q_travelling.cols());
    for (int j = 0; j < n_blades; ++j) {
        const auto& col = cols[static_cast<std::size_t>(j)];
        const int r = col.harmonic;
        auto dst = q.middleRows(Eigen::Index(j) * g, g);
        const auto plus = q_travelling.middleRows(Eigen::Index(r) * g, g);
        if (r == 0 || 2 * r == n_blades) {
            dst = plus / root_n;
        } else {
            const auto minus = q_travelling.middleRows(Eigen::Index(n_blades - r) * g, g);
            if (!col.sine)
                dst = (plus + minus) / root_n;
            else
                dst = i1 * (plus - minus) / root_n;
        }
    }
    return q;
}

Eigen::MatrixXcd blade_from_standing(const Eigen::Ref<const Eigen::MatrixXcd>& q_standing, int n_blades) {
    return blade_from_travelling(travelling_from_standing(q_standing, n_blades), n_blades);
}

Eigen::MatrixXcd standing_from_blade(const Eigen::Ref<const Eigen::MatrixXcd>& q_blade, int n_blades) {
    return standing_from_travelling(travelling_from_blade(q_blade, n_blades), n_blades);
}

}  // namespace turboflutter::rotor
