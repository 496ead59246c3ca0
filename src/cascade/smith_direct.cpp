// Smith kernel: per-point sums - window harmonics and the direct (term-by-term) tails,
// vectorised over the points.
#include "cascade/smith_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "cascade/dispatch.hpp"
#include "cascade/special.hpp"
#include "turboflutter/core/error.hpp"
#include "turboflutter/core/interrupt.hpp"
#include "core/constants.hpp"
#include "cascade/smith_common.hpp"

namespace turboflutter::cascade::detail {

using namespace smith_common;

namespace {
// e *= es exp(dk z) with the Taylor series of exp(dk z) to order O (a constant: the Horner loop
// unrolls and the loop over the points vectorises)
template <int O>
TF_KERNEL_INLINE void taylor_step(std::size_t n, double dkr, double dki, const double* __restrict z, double* __restrict er,
                                  double* __restrict ei, const double* __restrict esr, const double* __restrict esi) {
    for (std::size_t k = 0; k < n; ++k) {
        const double wr = dkr * z[k], wi = dki * z[k];
        // p = 1 + w (1 + w/2 (1 + ... (1 + w/O)))
        double pr = 1.0 + wr * (1.0 / O), pi = wi * (1.0 / O);
        for (int m = O - 1; m >= 1; --m) {
            const double inv = 1.0 / m;
            const double tr = (wr * pr - wi * pi) * inv, ti = (wr * pi + wi * pr) * inv;
            pr = 1.0 + tr;
            pi = ti;
        }
        const double fr = esr[k] * pr - esi[k] * pi, fi = esr[k] * pi + esi[k] * pr;
        const double nr = er[k] * fr - ei[k] * fi, ni = er[k] * fi + ei[k] * fr;
        er[k] = nr;
        ei[k] = ni;
    }
}
// One term of the direct tail sum for n points: e *= es (mode 1) or e *= es exp(dk z) (mode 2:
// the Taylor series of exp(dk z) to `order` (1..6) terms, chosen by the caller so that the
// remainder |dk z|^(order+1) / (order+1)! is below 2e-18 times series_tol / 1e-13; |dk z| < 1e-2
// needs at most the sixth order), then acc += amp e.  Split real/imaginary arrays, vectorised.
TF_KERNEL_INLINE void direct_step_body(std::size_t n, int mode, int order, double dkr, double dki, double ampr, double ampi, const double* __restrict z,
                 double* __restrict er, double* __restrict ei, const double* __restrict esr, const double* __restrict esi,
                 double* __restrict ar, double* __restrict ai) {
    if (mode == 2) {
        switch (order) {
            case 1: taylor_step<1>(n, dkr, dki, z, er, ei, esr, esi); break;
            case 2: taylor_step<2>(n, dkr, dki, z, er, ei, esr, esi); break;
            case 3: taylor_step<3>(n, dkr, dki, z, er, ei, esr, esi); break;
            case 4: taylor_step<4>(n, dkr, dki, z, er, ei, esr, esi); break;
            case 5: taylor_step<5>(n, dkr, dki, z, er, ei, esr, esi); break;
            default: taylor_step<6>(n, dkr, dki, z, er, ei, esr, esi); break;
        }
    } else if (mode == 1) {
        for (std::size_t k = 0; k < n; ++k) {
            const double nr = er[k] * esr[k] - ei[k] * esi[k], ni = er[k] * esi[k] + ei[k] * esr[k];
            er[k] = nr;
            ei[k] = ni;
        }
    }
    for (std::size_t k = 0; k < n; ++k) {
        ar[k] += ampr * er[k] - ampi * ei[k];
        ai[k] += ampr * ei[k] + ampi * er[k];
    }
}
TF_DISPATCH(direct_step, (std::size_t n, int mode, int order, double dkr, double dki, double ampr, double ampi, const double* z, double* er, double* ei, const double* esr, const double* esi, double* ar, double* ai), (n, mode, order, dkr, dki, ampr, ampi, z, er, ei, esr, esi, ar, ai))
}  // namespace

void SmithKernel::values(const double* z, int n, cdouble* out, long& terms) const {
    const std::size_t nn = static_cast<std::size_t>(n);
    thread_local std::vector<double> wr, wi_, vr, vi;  // exponents and exponentials, split (scratch)
    wr.resize(nn);
    wi_.resize(nn);
    vr.resize(nn);
    vi.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) {
        if (z[i] == 0.0) throw InvalidArgument("kernel: collocation point coincides with a vortex");
        // shed vorticity wave (z > 0): wake_factor exp(-i lambda z)
        wr[i] = 0.0;
        wi_[i] = z[i] > 0.0 ? -lambda_ * z[i] : 0.0;
    }
    cexp_many(wr.data(), wi_.data(), nn, vr.data(), vi.data());
    for (std::size_t i = 0; i < nn; ++i)
        out[i] = z[i] > 0.0 && wake_factor_ != 0.0 ? wake_factor_ * cdouble(vr[i], vi[i]) : cdouble(0.0);
    for (const Lattice& L : lat_) {
        for (int j = 0; j < L.window; ++j) {
            if ((j & 15) == 15) check_interrupt();  // (Ctrl-C: core/interrupt.hpp)
            const double beta = beta_r(L.r0 - L.g * j);
            const cdouble q = q_physical(beta);
            const Term t1 = term(beta, q, 1), t2 = term(beta, q, 2);
            for (std::size_t i = 0; i < nn; ++i) {
                const cdouble x = (z[i] > 0 ? t2.kappa : t1.kappa) * z[i];
                wr[i] = x.real();
                wi_[i] = x.imag();
            }
            cexp_many(wr.data(), wi_.data(), nn, vr.data(), vi.data());
            for (std::size_t i = 0; i < nn; ++i) out[i] += (z[i] > 0 ? t2.amp : t1.amp) * cdouble(vr[i], vi[i]);
            terms += 2;
        }
    }
    if (table_ != nullptr && table_->matches_points(z, n)) {
        table_used_ = true;
        table_tails(z, n, out);
        return;
    }
    ensure_tails();
    near_tail(z, n, out);
    for (const Lattice& L : lat_) add_lattice_tail(L, z, n, out, terms, zh_min_);
}

void SmithKernel::add_lattice_tail(const Lattice& L, const double* z, int n, cdouble* out, long& terms,
                                   double skip_below) const {
    const double decay_rate = (kTwoPi / s_) * B_ * cos_ / (1.0 - mx2_);
    const double tau_abs = (kTwoPi / s_) / std::sqrt(1.0 - mx2_);
    thread_local std::vector<int> direct;  // per-thread scratch
    thread_local std::vector<double> buf;
    {
        const double zh = L.t_h / tau_abs;
        for (int wave = 1; wave <= 2; ++wave) {
            const int wi = wave - 1;
            const double sw = wave == 1 ? -1.0 : 1.0;
            direct.clear();
            for (int i = 0; i < n; ++i) {
                if ((z[i] > 0) != (wave == 2)) continue;
                const double az = std::abs(z[i]);
                if (az < skip_below) continue;  // (near_tail)
                if (az < zh)
                    out[i] += tail_hurwitz(L, wave, z[i]);
                else
                    direct.push_back(i);
            }
            if (direct.empty()) continue;
            // exact terms j >= window per point until exp(-Re kappa |z|) < e^-35; points in order of
            // increasing |z| need decreasing numbers of terms
            std::sort(direct.begin(), direct.end(), [&](int a, int b) { return std::abs(z[a]) < std::abs(z[b]); });
            const std::size_t nd = direct.size();
            thread_local std::vector<long> jend;
            jend.resize(nd);
            const long j0 = L.window;
            for (std::size_t k = 0; k < nd; ++k) {
                const double az = std::abs(z[direct[k]]);
                const double re_first = decay_rate * L.a_tail * az;
                jend[k] = j0 + std::min<long>(2000000, static_cast<long>(std::ceil(std::max(0.0, 35.0 - series_slack_ - re_first) / (decay_rate * az))) + 1);
            }
            auto kappa_c = [&](double u) {  // -sw B cos (sqrt(1 - d^2 u^2) - 1)/u / (1 - Mx^2), no cancellation
                return sw * B_ * cos_ * delta_ * delta_ * u / ((1.0 + std::sqrt(1.0 - delta_ * delta_ * u * u)) * (1.0 - mx2_));
            };
            const cdouble step = L.kappa_lin[wi] * (kTwoPi / s_);
            const double rho0 = (kTwoPi / s_) * (L.a + j0);
            const cdouble k0 = L.kappa_lin[wi] * rho0 + kappa0_ + kappa_c(1.0 / rho0);
            // split real/imaginary arrays: [z | e_re | e_im | es_re | es_im | acc_re | acc_im]
            buf.resize(7 * nd);  // every array is written before it is read
            double* zd = buf.data();
            double *er = zd + nd, *ei = er + nd, *esr = ei + nd, *esi = esr + nd, *ar = esi + nd, *ai = ar + nd;
            double zmax = 0.0;
            for (std::size_t k = 0; k < nd; ++k) {
                zd[k] = z[direct[k]];
                zmax = std::max(zmax, std::abs(zd[k]));
                ar[k] = (k0 * zd[k]).real();  // exponents (ar, ai are zeroed again below)
                ai[k] = (k0 * zd[k]).imag();
            }
            cexp_many(ar, ai, nd, er, ei);
            for (std::size_t k = 0; k < nd; ++k) {
                ar[k] = step.real() * zd[k];
                ai[k] = step.imag() * zd[k];
            }
            cexp_many(ar, ai, nd, esr, esi);
            for (std::size_t k = 0; k < nd; ++k) ar[k] = ai[k] = 0.0;
            cdouble kcv_prev = kappa_c(1.0 / rho0);
            std::size_t active = nd;
            // remainder bound of the Taylor step (direct_step) for this series_tol
            const double taylor_bound = 2e-18 * std::exp(series_slack_);
            for (long j = j0; active > 0; ++j) {
                while (active > 0 && jend[active - 1] <= j) --active;
                if (active == 0) break;
                if (((j - j0) & 255) == 255) check_interrupt();
                cdouble dk = 0.0;
                int mode = j > j0 ? 2 : 0;  // 0: e as is, 1: e *= es, 2: e *= es exp(dk z)
                int order = 6;
                if (j > j0) {
                    const double rho = (kTwoPi / s_) * (L.a + j);
                    const cdouble kcv = kappa_c(1.0 / rho);
                    dk = kcv - kcv_prev;
                    kcv_prev = kcv;
                    if ((std::abs(dk.real()) + std::abs(dk.imag())) * zmax > 1e-2) {  // rare: exact step
                        for (std::size_t k = 0; k < active; ++k) {
                            const cdouble v = cdouble(er[k], ei[k]) * cdouble(esr[k], esi[k]) * std::exp(dk * zd[k]);
                            er[k] = v.real();
                            ei[k] = v.imag();
                        }
                        mode = 0;
                    } else if (dk == 0.0) {
                        mode = 1;
                    } else {
                        // the active points are those of smallest |z| (sorted)
                        const double x = (std::abs(dk.real()) + std::abs(dk.imag())) * std::abs(zd[active - 1]);
                        double rem = x;  // x^(m+1) / (m+1)!
                        for (order = 1; order < 6; ++order) {
                            rem *= x / (order + 1);
                            if (rem <= taylor_bound) break;
                        }
                    }
                }
                const double beta = beta_c_ + L.g * (kTwoPi / s_) * (L.a + static_cast<double>(j));  // = beta_r(r0 - g j)
                const cdouble amp = tail_amplitude(beta, wave);
                direct_step(active, mode, order, dk.real(), dk.imag(), amp.real(), amp.imag(), zd, er, ei, esr, esi, ar, ai);
                ++terms;
            }
            for (std::size_t k = 0; k < nd; ++k) out[direct[k]] += cdouble(ar[k], ai[k]);
        }
    }
}

}  // namespace turboflutter::cascade::detail
