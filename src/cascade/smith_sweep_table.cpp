// Smith kernel: IBPA-sweep tables (the IBPA-independent tails tabulated in the lattice offset).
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

bool SweepTable::matches_points(const double* zz, int n) const {
    return n == static_cast<int>(z.size()) && std::equal(z.begin(), z.end(), zz);
}

std::vector<double> SmithKernel::sweep_points(double gap_chord, double stagger, double mach, double reduced_frequency,
                                              const Eigen::Ref<const Eigen::VectorXd>& xp,
                                              const Eigen::Ref<const Eigen::VectorXd>& x) {
    const SmithKernel k(gap_chord, stagger, mach, reduced_frequency, 1.0, false);
    double zlen[2];
    long count[2];
    int nc[2];
    std::vector<double> zn;
    if (k.plan_nodes(xp, x, 0, zlen, count, nc, zn)) return zn;
    // fill_direct: every entry, column-major
    const Eigen::Index nm = xp.size(), nl = x.size();
    zn.resize(static_cast<std::size_t>(nm * nl));
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) zn[static_cast<std::size_t>(l * nm + m)] = xp[m] - x[l];
    return zn;
}

SweepTable SmithKernel::build_sweep_table(double gap_chord, double stagger, double mach, double reduced_frequency,
                                          const Eigen::Ref<const Eigen::VectorXd>& xp,
                                          const Eigen::Ref<const Eigen::VectorXd>& x) {
    SweepTable t = build_sweep_tails(gap_chord, stagger, mach, reduced_frequency,
                                     sweep_points(gap_chord, stagger, mach, reduced_frequency, xp, x));
    if (t.z.empty()) return t;
    // the log coefficient (independent of sigma) at the points and, for nodes, at the entries,
    // from the representation the fills use (converged for |z| <= the largest entry)
    const SmithKernel k(gap_chord, stagger, mach, reduced_frequency, 1.0, false);
    const Eigen::Index nm = xp.size(), nl = x.size();
    std::vector<double> ze(static_cast<std::size_t>(nm * nl));
    double zext = 0.0;
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            ze[static_cast<std::size_t>(l * nm + m)] = xp[m] - x[l];
            zext = std::max(zext, std::abs(xp[m] - x[l]));
        }
    const LogRep rep = k.log_rep(zext);
    t.err = std::max(t.err, rep.err);
    t.dr.resize(t.z.size());
    t.di.resize(t.z.size());
    k.log_values(rep, t.z.data(), t.z.size(), t.dr.data(), t.di.data());
    t.logabs.resize(t.z.size());
    for (std::size_t i = 0; i < t.z.size(); ++i) t.logabs[i] = std::log(std::abs(t.z[i]));
    if (t.z != ze) {
        t.der.resize(ze.size());
        t.dei.resize(ze.size());
        k.log_values(rep, ze.data(), ze.size(), t.der.data(), t.dei.data());
        t.kbase.resize(ze.size());
        const double C = k.cauchy_coefficient();
        for (std::size_t i = 0; i < ze.size(); ++i)
            t.kbase[i] = C / ze[i] + cdouble(t.der[i], t.dei[i]) * std::log(std::abs(ze[i]));
    }
    return t;
}

SweepTable SmithKernel::build_sweep_tails(double gap_chord, double stagger, double mach, double reduced_frequency,
                                          const std::vector<double>& z) {
    const SmithKernel k(gap_chord, stagger, mach, reduced_frequency, 1.0, false);  // scalars; sigma unused
    SweepTable t;
    t.s = gap_chord;
    t.theta = stagger;
    t.mach = mach;
    t.lambda = reduced_frequency;
    t.z = z;
    t.a_lo = k.tail_start();
    const std::size_t n = z.size();
    const double C = k.cauchy_coefficient();
    for (int li = 0; li < 2; ++li) {
        const int g = li == 0 ? 1 : -1;
        t.er[li].resize(n);
        t.ei[li].resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (z[i] == 0.0) throw InvalidArgument("kernel: collocation point coincides with a vortex");
            const double sw = z[i] > 0 ? 1.0 : -1.0;  // wave 2 at z > 0, wave 1 at z < 0
            const cdouble kl = (kI * (g * k.sin_) - sw * k.B_ * k.cos_) / (1.0 - k.mx2_);
            const cdouble e = kl * (kTwoPi / k.s_) * z[i];  // T_g ~ exp(e a') (Re e < 0)
            t.er[li][i] = e.real();
            t.ei[li][i] = e.imag();
        }
    }
    // F_g(z_i; a') at the Chebyshev nodes of [a_lo, a_lo + 1]; its nearest singularities are
    // those of the asymptotic series at a' = 0, so the degree starts from that Bernstein ellipse
    // (1e-14) and grows by half until the coefficient tail is below 1e-13 of C/|z| (the entries
    // are summed to 1e-12)
    const double w0 = 2.0 * t.a_lo + 1.0;  // a' = 0 mapped to [-1, 1] (at -w0)
    const int N0 = static_cast<int>(std::ceil(32.2 / std::log(w0 + std::sqrt(w0 * w0 - 1.0)))) + 2;
    std::vector<cdouble> F, T(n);
    for (int N = std::max(8, N0);; N += N / 2) {
        double err = 0.0, series = 0.0;
        for (int li = 0; li < 2; ++li) {
            const auto& ct = chebyshev_cos(N);
            F.assign(static_cast<std::size_t>(N) * n, 0.0);
            for (int kk = 0; kk < N; ++kk) {
                Lattice L;
                L.g = li == 0 ? 1 : -1;
                L.a = t.a_lo + 0.5 * (1.0 + ct[static_cast<std::size_t>(N + kk)]);
                L.window = 0;
                L.a_tail = L.a;
                k.setup_tail(L);
                series = std::max(series, std::max(L.asym_error, L.hurwitz_error));
                std::fill(T.begin(), T.end(), cdouble(0.0));
                long terms = 0;
                k.add_lattice_tail(L, z.data(), static_cast<int>(n), T.data(), terms, 0.0);
                for (std::size_t i = 0; i < n; ++i)
                    F[static_cast<std::size_t>(kk) * n + i] = std::exp(-cdouble(t.er[li][i], t.ei[li][i]) * L.a) * T[i];
            }
            t.cr[li].assign(static_cast<std::size_t>(N) * n, 0.0);
            t.ci[li].assign(static_cast<std::size_t>(N) * n, 0.0);
            for (int m = 0; m < N; ++m) {
                const double* row = &ct[static_cast<std::size_t>(m) * N];
                const double f = (m == 0 ? 1.0 : 2.0) / N;
                for (std::size_t i = 0; i < n; ++i) {
                    cdouble acc = 0.0;
                    for (int kk = 0; kk < N; ++kk) acc += F[static_cast<std::size_t>(kk) * n + i] * row[kk];
                    t.cr[li][static_cast<std::size_t>(m) * n + i] = (f * acc).real();
                    t.ci[li][static_cast<std::size_t>(m) * n + i] = (f * acc).imag();
                }
            }
            // error of T_g = exp(e a') F_g from the last two coefficients, relative to C/|z|
            for (std::size_t i = 0; i < n; ++i) {
                double tail = 0.0;
                for (int m = N - 2; m < N; ++m)
                    tail += std::hypot(t.cr[li][static_cast<std::size_t>(m) * n + i], t.ci[li][static_cast<std::size_t>(m) * n + i]);
                const double e_i = tail * std::exp(t.er[li][i] * t.a_lo) * std::abs(z[i]) / C;
                if (!(e_i <= err)) err = e_i;  // (a NaN propagates)
            }
        }
        t.n_cheb = N;
        t.err = std::max(series, err);
        if (!std::isfinite(err)) break;  // exp(-e a') overflowed (lambda ~ 40 and more): no table
        if (err <= 1e-13 || N >= 96) break;
    }
    bool finite = std::isfinite(t.err);
    for (int li = 0; li < 2 && finite; ++li)
        for (std::size_t k = 0; k < t.cr[li].size() && finite; ++k) finite = std::isfinite(t.cr[li][k]) && std::isfinite(t.ci[li][k]);
    if (!finite || t.err > 1e-11) {  // unusable: matches no point list, the solves sum the tails
        t.z.clear();
        t.err = 0.0;
    }
    return t;
}

namespace {
// ar[i] += sum_m tk[m] cr[m n + i], ai likewise (split arrays, vectorised over i)
TF_KERNEL_INLINE void cheb_sum_body(int N, std::size_t n, const double* __restrict tk, const double* __restrict cr,
                                    const double* __restrict ci, double* __restrict ar, double* __restrict ai) {
    for (int m = 0; m < N; ++m) {
        const double w = tk[m];
        const double* __restrict rr = cr + static_cast<std::size_t>(m) * n;
        const double* __restrict ri = ci + static_cast<std::size_t>(m) * n;
        for (std::size_t i = 0; i < n; ++i) {
            ar[i] += w * rr[i];
            ai[i] += w * ri[i];
        }
    }
}
TF_DISPATCH(cheb_sum, (int N, std::size_t n, const double* tk, const double* cr, const double* ci, double* ar, double* ai),
            (N, n, tk, cr, ci, ar, ai))
}  // namespace

void SmithKernel::table_tails(const double* z, int n, cdouble* out) const {
    (void)z;  // the table's own points (matches_points)
    const std::size_t nn = static_cast<std::size_t>(n);
    const int N = table_->n_cheb;
    thread_local std::vector<double> tk, xr, xi, pr, pi, ar, ai;  // per-thread scratch
    tk.resize(static_cast<std::size_t>(N));
    for (auto* v : {&xr, &xi, &pr, &pi, &ar, &ai}) v->resize(nn);
    for (int li = 0; li < 2; ++li) {
        const double ap = lat_[li].a_tail;
        const double x = std::min(1.0, std::max(-1.0, 2.0 * (ap - table_->a_lo) - 1.0));
        tk[0] = 1.0;
        if (N > 1) tk[1] = x;
        for (int m = 2; m < N; ++m) tk[static_cast<std::size_t>(m)] = 2.0 * x * tk[static_cast<std::size_t>(m - 1)] - tk[static_cast<std::size_t>(m - 2)];
        const double* cr = table_->cr[li].data();
        const double* ci = table_->ci[li].data();
        for (std::size_t i = 0; i < nn; ++i) {
            ar[i] = 0.0;
            ai[i] = 0.0;
            xr[i] = table_->er[li][i] * ap;
            xi[i] = table_->ei[li][i] * ap;
        }
        cheb_sum(N, nn, tk.data(), cr, ci, ar.data(), ai.data());
        cexp_many(xr.data(), xi.data(), nn, pr.data(), pi.data());
        for (std::size_t i = 0; i < nn; ++i) out[i] += cdouble(pr[i], pi[i]) * cdouble(ar[i], ai[i]);
    }
}

}  // namespace turboflutter::cascade::detail
