// Smith kernel: the log-singularity coefficient D(z) (branch-cut quadrature, its per-thread
// cache, Chebyshev evaluation) and its independent asymptotic route.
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

SmithKernel::LogRep SmithKernel::log_rep(double zext) const {
    // independent of sigma, and D(z; lambda) = lambda Dhat(lambda z): the lambda = 1
    // representation for |z| <= zc, zc = lambda zext rounded up to a power of 2^(1/4) (so that the
    // result does not depend on the cache state), is cached per thread and geometry, then scaled
    LogRep rep;
    if (lambda_ == 0.0) return rep;
    const double zhat = lambda_ * std::max(zext, 1e-3);  // (a single point at z = 0: any interval)
    const double zc = std::exp2(std::ceil(4.0 * std::log2(zhat)) / 4.0);
    struct Entry {
        double s = 0, th = 0, M = -1, zc = -1;
        LogRep rep;
    };
    thread_local Entry cache[32];
    thread_local int next = 0;
    const Entry* hit = &cache_lookup(
        cache, next, [&](const Entry& e) { return e.zc == zc && e.s == s_ && e.th == theta_ && e.M == mach_; },
        [&](Entry& e) {
            const SmithKernel unit(s_, theta_, mach_, 1.0, 1.0, false);
            e.zc = zc;
            e.rep = unit.log_rep_uncached(std::max(zc, zhat));
            e.s = s_;
            e.th = theta_;
            e.M = mach_;
        });
    const LogRep& u = hit->rep;
    rep.err = u.err;
    rep.w.resize(u.w.size());
    rep.k.resize(u.k.size());
    for (std::size_t i = 0; i < u.w.size(); ++i) {
        rep.w[i] = lambda_ * u.w[i];
        rep.k[i] = lambda_ * u.k[i];
    }
    rep.cheb.resize(u.cheb.size());
    for (std::size_t k = 0; k < u.cheb.size(); ++k) rep.cheb[k] = lambda_ * u.cheb[k];
    rep.cheb_half = u.cheb_half / lambda_;
    return rep;
}

SmithKernel::LogRep SmithKernel::log_rep_uncached(double zext) const {
    LogRep rep;
    if (lambda_ == 0.0) return rep;
    // D(z) = (1/(i pi)) (s/2pi) int_cut [T(q=-Bw) - T(q=+Bw)] dbeta - (s/2pi) sum_poles Res[T(S+) - T(-S+)]
    const double pref = s_ / kTwoPi;
    auto add_cut = [&](int nphi, LogRep& out) {
        out.w.clear();
        out.k.clear();
        if (delta_ > 0.0) {
            for (int i = 0; i < nphi; ++i) {
                const double phi = (i + 0.5) * kPi / nphi;
                const double beta = beta_c_ + delta_ * std::cos(phi);
                const double w = delta_ * std::sin(phi);
                // (1/(i pi)) pref * (midpoint weight pi/nphi) * (dbeta/dphi = delta sin phi)
                const cdouble wt = cdouble(0.0, -1.0) * (pref * delta_ * std::sin(phi) / nphi);
                const Term a = term(beta, cdouble(-B_ * w, 0.0), 2);
                const Term b = term(beta, cdouble(B_ * w, 0.0), 2);
                out.w.push_back(a.amp * wt);
                out.k.push_back(a.kappa);
                out.w.push_back(-b.amp * wt);
                out.k.push_back(b.kappa);
            }
        }
        // poles of 1/N at beta_p = -lambda sin +- i lambda cos; of the four (pole, branch) pairs
        // two have residues that vanish analytically: their rounding-level weights (~1e-17) are
        // dropped, since their exponents can grow like exp(2.2 lambda |z|) (at stagger 30 deg,
        // M = 0.9) and would swamp D(z) at large lambda |z|
        const std::size_t first_pole = out.w.size();
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            const cdouble bp(-lambda_ * sin_, sgn * lambda_ * cos_);
            const cdouble rho = bp - beta_c_;
            const cdouble Sp = B_ * rho * std::sqrt(1.0 - delta_ * delta_ / (rho * rho));
            const cdouble dN = 2.0 * (bp + lambda_ * sin_);
            for (int br = -1; br <= 1; br += 2) {
                const cdouble q = kI * (double(br) * Sp);
                // residue of T at the pole: (T * N)(bp) / N'(bp); T*N = c*N*(...)/s
                const double sw = 1.0;
                const cdouble W = lambda_ + bp * sin_;
                const cdouble alpha = (mach_ * mach_ * cos_ * W + sw * q) / (1.0 - mx2_);
                const cdouble cN = (sw * (bp + lambda_ * sin_) - bp * lambda_ * cos_ / q) / 2.0;
                const cdouble amp = cN * (bp * cos_ - alpha * sin_) / s_ / dN;
                out.w.push_back(-pref * double(br) * amp);
                out.k.push_back(kI * (alpha * cos_ + bp * sin_));
            }
        }
        double wmax = 0.0;
        for (std::size_t i = first_pole; i < out.w.size(); ++i) wmax = std::max(wmax, std::abs(out.w[i]));
        std::size_t kept = first_pole;
        for (std::size_t i = first_pole; i < out.w.size(); ++i)
            if (std::abs(out.w[i]) > 1e-12 * wmax) {
                out.w[kept] = out.w[i];
                out.k[kept] = out.k[i];
                ++kept;
            }
        out.w.resize(kept);
        out.k.resize(kept);
    };
    std::vector<double> xr, xi, er, ei;
    auto eval = [&](const LogRep& ex, double z) {
        const std::size_t m = ex.w.size();
        xr.resize(m);
        xi.resize(m);
        er.resize(m);
        ei.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            xr[i] = ex.k[i].real() * z;
            xi[i] = ex.k[i].imag() * z;
        }
        cexp_many(xr.data(), xi.data(), m, er.data(), ei.data());
        cdouble acc = 0.0;
        for (std::size_t i = 0; i < m; ++i) acc += ex.w[i] * cdouble(er[i], ei[i]);
        return acc;
    };
    // choose the cut resolution by doubling (from 16 nodes) until the extreme |z| agree
    int nphi = 16;
    LogRep ex2;
    add_cut(nphi, rep);
    double diff = 0.0;
    const double zs[4] = {zext, -zext, 0.5 * zext, -0.5 * zext};
    cdouble v1[4], v2[4];
    for (int i = 0; i < 4; ++i) v1[i] = eval(rep, zs[i]);
    for (int it = 0; it < 12; ++it) {
        add_cut(2 * nphi, ex2);
        diff = 0.0;
        double mag = 1e-300;
        for (int i = 0; i < 4; ++i) {
            v2[i] = eval(ex2, zs[i]);
            diff = std::max(diff, std::abs(v1[i] - v2[i]));
            mag = std::max(mag, std::abs(v2[i]));
            v1[i] = v2[i];
        }
        nphi *= 2;
        std::swap(rep.w, ex2.w);
        std::swap(rep.k, ex2.k);
        // the midpoint rule on the smooth periodic integrand converges geometrically (observed:
        // differences 1e-5, 1e-9, 4e-15, 1e-17 at 4/8, 8/16, 16/32, 32/64 points), so when the
        // coarser rule agrees to 1e-9 the finer one is accurate to about the square of that
        if (diff <= 1e-9 * mag || delta_ == 0.0) {
            diff = std::max(1e-16, 1e3 * (diff / mag) * (diff / mag));
            break;
        }
    }
    rep.err = diff;
    // D is entire (a finite sum of exponentials): its Chebyshev series on [-zext, zext] is the
    // cheapest evaluation at many points; degree doubled until the coefficients reach the rounding
    // level of the exponential sums (about 1e-14 of the largest), the trailing ones below 1e-15
    // dropped (and counted in the error)
    double kmax = 0.0;
    for (const auto& k : rep.k) kmax = std::max(kmax, std::abs(k));
    int N = std::max(16, static_cast<int>(std::ceil(1.5 * kmax * zext)) + 16);
    for (int attempt = 0; attempt < 5; ++attempt, N *= 2) {
        const auto& ct = chebyshev_cos(N);
        std::vector<cdouble> f(static_cast<std::size_t>(N));
        for (int j = 0; j < N; ++j) f[static_cast<std::size_t>(j)] = eval(rep, zext * ct[static_cast<std::size_t>(N + j)]);
        std::vector<cdouble> c(static_cast<std::size_t>(N), 0.0);
        double cmax = 0.0;
        for (int k = 0; k < N; ++k) {
            cdouble acc = 0.0;
            for (int j = 0; j < N; ++j) acc += f[static_cast<std::size_t>(j)] * ct[static_cast<std::size_t>(k * N + j)];
            c[static_cast<std::size_t>(k)] = acc * ((k == 0 ? 1.0 : 2.0) / N);
            cmax = std::max(cmax, std::abs(c[static_cast<std::size_t>(k)]));
        }
        const double tail = std::max(std::abs(c[static_cast<std::size_t>(N - 1)]), std::abs(c[static_cast<std::size_t>(N - 2)]));
        if (tail <= 1e-13 * cmax || attempt == 4) {
            std::size_t keep = c.size();
            double dropped = 0.0;
            while (keep > 1 && std::abs(c[keep - 1]) <= 1e-15 * cmax) dropped += std::abs(c[--keep]);
            c.resize(keep);
            rep.cheb = std::move(c);
            rep.cheb_half = zext;
            rep.err = std::max(rep.err, (dropped + (keep == static_cast<std::size_t>(N) ? tail : 0.0)) / cmax);
            break;
        }
    }
    return rep;
}

namespace {
// re + i im = sum_k c[k] T_k(z[i] / half) (Clenshaw), vectorisable over i; |z[i]| <= half
void clenshaw_many(const std::vector<cdouble>& c, double half, const double* z, std::size_t n, double* re, double* im) {
    thread_local std::vector<double> x, b2r, b2i;  // per-thread scratch
    x.resize(n);
    b2r.assign(n, 0.0);
    b2i.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = z[i] / half;
        re[i] = 0.0;  // b1
        im[i] = 0.0;
    }
    for (std::size_t k = c.size(); k-- > 1;) {
        const double cr = c[k].real(), ci = c[k].imag();
        for (std::size_t i = 0; i < n; ++i) {
            const double br = 2.0 * x[i] * re[i] - b2r[i] + cr, bi = 2.0 * x[i] * im[i] - b2i[i] + ci;
            b2r[i] = re[i];
            b2i[i] = im[i];
            re[i] = br;
            im[i] = bi;
        }
    }
    const double cr = c[0].real(), ci = c[0].imag();
    for (std::size_t i = 0; i < n; ++i) {
        re[i] = x[i] * re[i] - b2r[i] + cr;
        im[i] = x[i] * im[i] - b2i[i] + ci;
    }
}
}  // namespace

void SmithKernel::log_values(const LogRep& rep, const double* z, std::size_t n, double* re, double* im) const {
    for (std::size_t i = 0; i < n; ++i) re[i] = im[i] = 0.0;
    if (lambda_ == 0.0) return;
    // (log_rep gives every lambda > 0 its Chebyshev series)
    if (!rep.cheb.empty()) clenshaw_many(rep.cheb, rep.cheb_half, z, n, re, im);
}

void SmithKernel::fill_log(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::MatrixXcd& D, double& err) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    D.setZero(nm, nl);
    if (lambda_ == 0.0) return;
    double zext = 0.0;
    for (Eigen::Index m = 0; m < nm; ++m)
        for (Eigen::Index l = 0; l < nl; ++l) zext = std::max(zext, std::abs(xp[m] - x[l]));
    const LogRep rep = log_rep(zext);
    err = std::max(err, rep.err);
    const std::size_t ne = static_cast<std::size_t>(nm * nl);
    std::vector<double> z(ne), re(ne), im(ne);
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) z[static_cast<std::size_t>(l * nm + m)] = xp[m] - x[l];
    log_values(rep, z.data(), ne, re.data(), im.data());
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            const std::size_t i = static_cast<std::size_t>(l * nm + m);
            D(m, l) = cdouble(re[i], im[i]);
        }
}

cdouble SmithKernel::log_coefficient(double z) const {
    Eigen::VectorXd xp(1), x(1);
    xp[0] = z;
    x[0] = 0.0;
    Eigen::MatrixXcd D;
    double err = 0.0;
    fill_log(xp, x, D, err);
    return D(0, 0);
}

cdouble SmithKernel::log_coefficient_series(double z) const {
    // D(z) = -(s/2pi) exp(z kappa0) sum_g sum_{n>=1} P_n(z) (z kappa_lin)^(n-1) / (n-1)!, with
    // its own 40 orders of the asymptotic series (independent of the kernel's truncation)
    ensure_tails();  // (kappa_lin)
    cdouble acc = 0.0;
    const int na = 40, Ls = na + 1;
    for (const Lattice& L : lat_) {
        std::vector<cdouble> P[2];
        asymptotic_series(L.g, na, P);
        const cdouble y = z * L.kappa_lin[1];
        cdouble yp = 1.0;  // y^(n-1)/(n-1)!
        for (int n = 1; n < Ls; ++n) {
            cdouble Pn = 0.0, zp = 1.0;
            for (int p = 0; p <= n; ++p) {
                Pn += P[1][static_cast<std::size_t>(n * Ls + p)] * zp;
                zp *= z;
            }
            acc += Pn * yp;
            yp *= y / static_cast<double>(n);
        }
    }
    return -(s_ / kTwoPi) * std::exp(z * kappa0_) * acc;
}

}  // namespace turboflutter::cascade::detail
