// Smith kernel: the reference fill - window harmonics as separable terms, term by term.
#include "cascade/smith_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "cascade/dispatch.hpp"
#include "cascade/special.hpp"
#include "turboflutter/core/error.hpp"
#include "core/constants.hpp"
#include "cascade/smith_common.hpp"

namespace turboflutter::cascade::detail {

using namespace smith_common;

void SmithKernel::add_separable(double beta, int wave, const Eigen::Ref<const Eigen::VectorXd>& xp,
                                const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::MatrixXi& mask,
                                int mask_value, Eigen::MatrixXcd& K) const {
    const Term tm = term(beta, q_physical(beta), wave);
    const Eigen::Index nm = xp.size(), nl = x.size();
    if (std::abs(tm.kappa.real()) > 1200.0) {  // the split below would overflow: direct exponentials
        for (Eigen::Index l = 0; l < nl; ++l)
            for (Eigen::Index m = 0; m < nm; ++m)
                if (mask(m, l) == mask_value) K(m, l) += tm.amp * std::exp(tm.kappa * (xp[m] - x[l]));
        return;
    }
    // exp(kappa (xp - x)) = exp(kappa (xp - 1/2)) exp(-kappa (x - 1/2))
    Eigen::VectorXcd e(nm), f(nl);
    for (Eigen::Index m = 0; m < nm; ++m) e[m] = tm.amp * std::exp(tm.kappa * (xp[m] - 0.5));
    for (Eigen::Index l = 0; l < nl; ++l) f[l] = std::exp(-tm.kappa * (x[l] - 0.5));
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m)
            if (mask(m, l) == mask_value) K(m, l) += e[m] * f[l];
}

namespace {
// exp(e) for the small exponent corrections of the recurrences
inline cdouble exp_small(cdouble e) {
    if (std::abs(e.real()) + std::abs(e.imag()) > 1e-3) return std::exp(e);
    return 1.0 + e * (1.0 + e * (0.5 + e * (1.0 / 6.0 + e * (1.0 / 24.0 + e / 120.0))));
}
}  // namespace

void SmithKernel::fill(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::MatrixXcd& K, Eigen::MatrixXcd& D, KernelStats& stats) const {
    ensure_tails();
    const Eigen::Index nm = xp.size(), nl = x.size();
    K.setZero(nm, nl);
    Eigen::MatrixXi side(nm, nl);
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            const double z = xp[m] - x[l];
            if (z == 0.0) throw InvalidArgument("kernel: collocation point coincides with a vortex");
            side(m, l) = z > 0 ? 2 : 1;
        }
    const double tau_abs = (kTwoPi / s_) / std::sqrt(1.0 - mx2_);
    const double decay_rate = (kTwoPi / s_) * B_ * cos_ / (1.0 - mx2_);  // Re kappa per unit |rho| / (2pi/s)
    long terms = 0;
    double err = 0.0;
    std::vector<std::pair<int, int>> direct;  // entries summed term by term
    // entries close to the diagonal: both lattices' tails from the merged Hurwitz series
    {
        std::vector<double> zs;
        std::vector<Eigen::Index> at;
        for (Eigen::Index l = 0; l < nl; ++l)
            for (Eigen::Index m = 0; m < nm; ++m) {
                const double z = xp[m] - x[l];
                if (std::abs(z) < zh_min_) {
                    zs.push_back(z);
                    at.push_back(l * nm + m);
                }
            }
        std::vector<cdouble> near(zs.size(), 0.0);
        near_tail(zs.data(), static_cast<int>(zs.size()), near.data());
        for (std::size_t i = 0; i < zs.size(); ++i) K.data()[at[i]] += near[i];
    }
    err = series_error();
    for (int li = 0; li < 2; ++li) {
        const Lattice& L = lat_[li];
        // window: exact terms, every entry on its side
        for (int j = 0; j < L.window; ++j) {
            const double beta = beta_r(L.r0 - L.g * j);
            for (int wave = 1; wave <= 2; ++wave) add_separable(beta, wave, xp, x, side, wave, K);
            terms += 2;
        }
        const double zh = L.t_h / tau_abs;
        for (int wave = 1; wave <= 2; ++wave) {
            const int wi = wave - 1;
            direct.clear();
            double zmin = 1e300;
            for (Eigen::Index l = 0; l < nl; ++l)
                for (Eigen::Index m = 0; m < nm; ++m) {
                    if (side(m, l) != wave) continue;
                    const double z = xp[m] - x[l];
                    if (std::abs(z) < zh_min_) continue;  // done above
                    if (std::abs(z) < zh) {
                        K(m, l) += tail_hurwitz(L, wave, z);
                    } else {
                        direct.emplace_back(static_cast<int>(m), static_cast<int>(l));
                        zmin = std::min(zmin, std::abs(z));
                    }
                }
            if (direct.empty()) continue;
            // Exact terms j >= window for the entries with |z| >= zh, until exp(-Re kappa |z|) < e^-35.
            // Exponentials by recurrence: kappa_j = kappa_lin |rho_j| + kappa_0 + kappa_c(u_j) with
            // |rho_j| = (2 pi/s)(j + a); the step is kappa_lin 2pi/s plus a small correction.
            const double re_first = decay_rate * L.a_tail * zmin;
            const long n_extra = std::min<long>(2000000, static_cast<long>(std::ceil(std::max(0.0, 35.0 - series_slack_ - re_first) / (decay_rate * zmin))) + 1);
            const cdouble step = L.kappa_lin[wi] * (kTwoPi / s_);
            const double sw = wave == 1 ? -1.0 : 1.0;
            auto kappa_c = [&](double u) {  // -sw B cos (sqrt(1 - d^2 u^2) - 1)/u / (1 - Mx^2), no cancellation
                return sw * B_ * cos_ * delta_ * delta_ * u / ((1.0 + std::sqrt(1.0 - delta_ * delta_ * u * u)) * (1.0 - mx2_));
            };
            Eigen::VectorXcd e(nm), f(nl), es(nm), fs(nl);
            const long j0 = L.window;
            const double rho0 = (kTwoPi / s_) * (L.a + j0);
            const cdouble k0 = L.kappa_lin[wi] * rho0 + kappa0_ + kappa_c(1.0 / rho0);
            if (std::abs(k0.real()) + std::abs(step.real()) * n_extra > 1400.0) {
                // very long sums (extreme stagger or gap): plain per-entry exponentials
                for (long j = j0; j < j0 + n_extra; ++j) {
                    const double beta = beta_r(L.r0 - L.g * j);
                    const Term tm = term(beta, q_physical(beta), wave);
                    for (const auto& ml : direct) K(ml.first, ml.second) += tm.amp * std::exp(tm.kappa * (xp[ml.first] - x[ml.second]));
                    ++terms;
                }
                continue;
            }
            for (Eigen::Index m = 0; m < nm; ++m) {
                e[m] = std::exp(k0 * (xp[m] - 0.5));
                es[m] = std::exp(step * (xp[m] - 0.5));
            }
            for (Eigen::Index l = 0; l < nl; ++l) {
                f[l] = std::exp(-k0 * (x[l] - 0.5));
                fs[l] = std::exp(-step * (x[l] - 0.5));
            }
            cdouble kcv_prev = kappa_c(1.0 / rho0);
            for (long j = j0; j < j0 + n_extra; ++j) {
                if (j > j0) {
                    const double rho = (kTwoPi / s_) * (L.a + j);
                    const cdouble kcv = kappa_c(1.0 / rho);
                    const cdouble dk = kcv - kcv_prev;
                    kcv_prev = kcv;
                    for (Eigen::Index m = 0; m < nm; ++m) e[m] *= es[m] * exp_small(dk * (xp[m] - 0.5));
                    for (Eigen::Index l = 0; l < nl; ++l) f[l] *= fs[l] * exp_small(-dk * (x[l] - 0.5));
                }
                const double beta = beta_r(L.r0 - L.g * j);
                const cdouble amp = term(beta, q_physical(beta), wave).amp;
                for (const auto& ml : direct) K(ml.first, ml.second) += amp * e[ml.first] * f[ml.second];
                ++terms;
            }
        }
    }
    // shed vorticity wave
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) K(m, l) += wake(xp[m] - x[l]);
    double derr = 0.0;
    fill_log(xp, x, D, derr);
    stats.terms += terms;
    stats.truncation_error = std::max(stats.truncation_error, std::max(err, derr));
}

}  // namespace turboflutter::cascade::detail
