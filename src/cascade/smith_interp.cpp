// Smith kernel: the collocation fills - Chebyshev-node plans, barycentric interpolation of the
// regular part to the entries (fill_interpolated) and the all-entries fill (fill_direct).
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

namespace {
// Bernstein-ellipse parameter of the point w (complex) for the interval [-1, 1]
double bernstein_rho(cdouble w) {
    const cdouble r = std::sqrt(w - 1.0) * std::sqrt(w + 1.0);
    return std::max(std::abs(w + r), std::abs(w - r));
}

// cos(pi k (j + 1/2) / N), k, j < N (row k), cached per thread
}  // namespace

namespace {
// Barycentric interpolation from the first-kind Chebyshev nodes of each side to the entries of a
// collocation matrix, with log|z| and 1/z of the entries; cached per thread (the collocation
// point sets and node counts repeat from solve to solve; see interp_plan for the bounds).
struct InterpPlan {
    Eigen::Index nm = 0, nl = 0;
    Eigen::VectorXd xp, x;  // the point sets (compared exactly on lookup)
    int nc[2] = {0, 0};
    double zlen[2] = {0.0, 0.0};
    std::uint64_t hash = 0;
    std::vector<std::uint32_t> idx[2];  // entry index l * nm + m of the entries of each side
    std::vector<double> M[2];           // M[si][j * n_side + k]: weight of node j at entry k
    std::vector<double> logabs, invz;   // per entry
};

std::uint64_t hash_points(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](double v) {
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        h = (h ^ b) * 1099511628211ull;
    };
    for (Eigen::Index i = 0; i < xp.size(); ++i) mix(xp[i]);
    for (Eigen::Index i = 0; i < x.size(); ++i) mix(x[i]);
    return h;
}

const InterpPlan& interp_plan(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                              const int nc[2], const double zlen[2]) {
    thread_local std::vector<InterpPlan> cache;  // oldest first
    const std::uint64_t h = hash_points(xp, x);
    for (const InterpPlan& p : cache)
        if (p.hash == h && p.nm == xp.size() && p.nl == x.size() && p.nc[0] == nc[0] && p.nc[1] == nc[1] &&
            p.zlen[0] == zlen[0] && p.zlen[1] == zlen[1] && p.xp == xp && p.x == x)
            return p;
    InterpPlan p;
    p.nm = xp.size();
    p.nl = x.size();
    p.xp = xp;
    p.x = x;
    p.hash = h;
    const std::size_t ne = static_cast<std::size_t>(p.nm * p.nl);
    p.logabs.resize(ne);
    p.invz.resize(ne);
    for (int si = 0; si < 2; ++si) {
        p.nc[si] = nc[si];
        p.zlen[si] = zlen[si];
    }
    for (Eigen::Index l = 0; l < p.nl; ++l)
        for (Eigen::Index m = 0; m < p.nm; ++m) {
            const std::size_t i = static_cast<std::size_t>(l * p.nm + m);
            const double z = xp[m] - x[l];
            p.logabs[i] = std::log(std::abs(z));
            p.invz[i] = 1.0 / z;
            p.idx[z > 0 ? 1 : 0].push_back(static_cast<std::uint32_t>(i));
        }
    for (int si = 0; si < 2; ++si) {
        const int N = nc[si];
        const std::size_t n = p.idx[si].size();
        if (N == 0 || n == 0) continue;
        std::vector<double> node(static_cast<std::size_t>(N)), bw(static_cast<std::size_t>(N));
        const double* cosrow = &chebyshev_cos(N)[static_cast<std::size_t>(N)];  // the nodes' own table
        for (int j = 0; j < N; ++j) {
            node[static_cast<std::size_t>(j)] = cosrow[j];
            bw[static_cast<std::size_t>(j)] = (j % 2 == 0 ? 1.0 : -1.0) * std::sin(kPi * (j + 0.5) / N);
        }
        auto& M = p.M[si];
        M.assign(static_cast<std::size_t>(N) * n, 0.0);
        std::vector<double> t(static_cast<std::size_t>(N));
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t i = p.idx[si][k];
            const double z = xp[static_cast<Eigen::Index>(i % p.nm)] - x[static_cast<Eigen::Index>(i / p.nm)];
            const double w = 2.0 * std::abs(z) / zlen[si] - 1.0;
            double sum = 0.0;
            int hit = -1;
            for (int j = 0; j < N; ++j) {
                const double d = w - node[static_cast<std::size_t>(j)];
                if (d == 0.0) {
                    hit = j;
                    break;
                }
                t[static_cast<std::size_t>(j)] = bw[static_cast<std::size_t>(j)] / d;
                sum += t[static_cast<std::size_t>(j)];
            }
            for (int j = 0; j < N; ++j)
                M[static_cast<std::size_t>(j) * n + k] = hit >= 0 ? (j == hit ? 1.0 : 0.0) : t[static_cast<std::size_t>(j)] / sum;
        }
    }
    // at most 16 plans and 512k weights (4 MB) in all are kept, the oldest dropped first (a
    // blade row's strips cycle through a dozen geometries, and so node counts); a larger plan
    // (hundreds of collocation points) lives in one slot that the next large plan overwrites
    constexpr std::size_t kMaxWeights = std::size_t(1) << 19;
    const std::size_t weights = p.M[0].size() + p.M[1].size();
    if (weights > kMaxWeights) {
        thread_local InterpPlan large;
        large = std::move(p);
        return large;
    }
    auto total = [&] {
        std::size_t t = 0;
        for (const InterpPlan& q : cache) t += q.M[0].size() + q.M[1].size();
        return t;
    };
    while (!cache.empty() && (cache.size() >= 16 || total() + weights > kMaxWeights)) cache.erase(cache.begin());
    cache.push_back(std::move(p));
    return cache.back();
}

// y_c[k] = sum_j M[j n + k] v_c[j] for four node vectors at once, vectorised over the entries
// y_c[k] = sum_j M[j n + k] v[C j + c] for the C channels c (sixteen entries at a time for two
// channels, eight for more, the sums in registers; the remaining entries one by one)
template <int C>
TF_KERNEL_INLINE void interp_channels(const double* __restrict M, int N, std::size_t n, const double* __restrict v,
                                      double* const* y) {
    std::size_t k0 = 0;
    if constexpr (C == 2) {
        // sixteen entries per block: each broadcast node value serves four vectors
        for (; k0 + 16 <= n; k0 += 16) {
            v4d a0 = {0, 0, 0, 0}, a1 = a0, a2 = a0, a3 = a0, b0 = a0, b1 = a0, b2 = a0, b3 = a0;
            for (int j = 0; j < N; ++j) {
                const double* row = M + static_cast<std::size_t>(j) * n + k0;
                v4d m0, m1, m2, m3;
                std::memcpy(&m0, row, sizeof m0);
                std::memcpy(&m1, row + 4, sizeof m1);
                std::memcpy(&m2, row + 8, sizeof m2);
                std::memcpy(&m3, row + 12, sizeof m3);
                const double wa = v[2 * j], wb = v[2 * j + 1];
                a0 += m0 * wa;
                a1 += m1 * wa;
                a2 += m2 * wa;
                a3 += m3 * wa;
                b0 += m0 * wb;
                b1 += m1 * wb;
                b2 += m2 * wb;
                b3 += m3 * wb;
            }
            std::memcpy(y[0] + k0, &a0, sizeof a0);
            std::memcpy(y[0] + k0 + 4, &a1, sizeof a1);
            std::memcpy(y[0] + k0 + 8, &a2, sizeof a2);
            std::memcpy(y[0] + k0 + 12, &a3, sizeof a3);
            std::memcpy(y[1] + k0, &b0, sizeof b0);
            std::memcpy(y[1] + k0 + 4, &b1, sizeof b1);
            std::memcpy(y[1] + k0 + 8, &b2, sizeof b2);
            std::memcpy(y[1] + k0 + 12, &b3, sizeof b3);
        }
    }
    for (; k0 + 8 <= n; k0 += 8) {
        v4d a[C], b[C];
        for (int c = 0; c < C; ++c) a[c] = b[c] = v4d{0, 0, 0, 0};
        for (int j = 0; j < N; ++j) {
            const double* row = M + static_cast<std::size_t>(j) * n + k0;
            v4d m0, m1;
            std::memcpy(&m0, row, sizeof m0);
            std::memcpy(&m1, row + 4, sizeof m1);
            for (int c = 0; c < C; ++c) {
                const double w = v[C * j + c];
                a[c] += m0 * w;
                b[c] += m1 * w;
            }
        }
        for (int c = 0; c < C; ++c) {
            std::memcpy(y[c] + k0, &a[c], sizeof a[c]);
            std::memcpy(y[c] + k0 + 4, &b[c], sizeof b[c]);
        }
    }
    for (std::size_t k = k0; k < n; ++k) {
        double acc[C] = {};
        for (int j = 0; j < N; ++j) {
            const double m = M[static_cast<std::size_t>(j) * n + k];
            for (int c = 0; c < C; ++c) acc[c] += m * v[C * j + c];
        }
        for (int c = 0; c < C; ++c) y[c][k] = acc[c];
    }
}
TF_KERNEL_INLINE void interp_apply_body(const double* M, int N, std::size_t n, const double* v, double* y0, double* y1,
                                        double* y2, double* y3) {
    double* const y[4] = {y0, y1, y2, y3};
    interp_channels<4>(M, N, n, v, y);
}
// the same for two channels (y0, y1 from v[2 j], v[2 j + 1])
TF_KERNEL_INLINE void interp_apply2_body(const double* M, int N, std::size_t n, const double* v, double* y0, double* y1) {
    double* const y[2] = {y0, y1};
    interp_channels<2>(M, N, n, v, y);
}
TF_DISPATCH(interp_apply2, (const double* M, int N, std::size_t n, const double* v, double* y0, double* y1), (M, N, n, v, y0, y1))
TF_DISPATCH(interp_apply, (const double* M, int N, std::size_t n, const double* v, double* y0, double* y1, double* y2, double* y3), (M, N, n, v, y0, y1, y2, y3))
}  // namespace

// interpolation pays when a side needs fewer nodes than about 0.9 times its entries (measured:
// a node costs as much as an entry of fill_direct, plus the node-to-entry products)
constexpr double kInterpShare = 0.9;
bool SmithKernel::plan_nodes(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                             int attempt, double zlen[2], long count[2], int nc[2], std::vector<double>& zn) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    zlen[0] = zlen[1] = 0.0;  // [0]: z < 0 side extent, [1]: z > 0
    count[0] = count[1] = 0;
    {
        // extents and counts of the two sides (kept per thread for the last point sets)
        thread_local Eigen::VectorXd last_xp, last_x;
        thread_local double last_zlen[2] = {0, 0};
        thread_local long last_count[2] = {0, 0};
        if (last_xp.size() == nm && last_x.size() == nl && last_xp == xp && last_x == x) {
            zlen[0] = last_zlen[0];
            zlen[1] = last_zlen[1];
            count[0] = last_count[0];
            count[1] = last_count[1];
        } else {
            for (Eigen::Index l = 0; l < nl; ++l)
                for (Eigen::Index m = 0; m < nm; ++m) {
                    const double z = xp[m] - x[l];
                    if (z == 0.0) throw InvalidArgument("kernel: collocation point coincides with a vortex");
                    const int si = z > 0 ? 1 : 0;
                    zlen[si] = std::max(zlen[si], std::abs(z));
                    ++count[si];
                }
            last_xp = xp;
            last_x = x;
            std::copy(zlen, zlen + 2, last_zlen);
            std::copy(count, count + 2, last_count);
        }
    }
    // Bernstein parameter per side of the nearest image singularity z = n s (sin th +- i B cos th):
    // the Chebyshev coefficients of R decay like rho^-k (farther images have larger rho)
    // (a property of the geometry: the last 16 geometries are kept per thread, e.g. a p-k's strips)
    double rho[2] = {0.0, 0.0};
    struct RhoEntry {
        double key[5] = {-1, 0, 0, 0, 0};
        double val[2] = {0, 0};
    };
    thread_local RhoEntry rho_cache[16];
    thread_local int rho_next = 0;
    const double key[5] = {s_, theta_, mach_, zlen[0], zlen[1]};
    const RhoEntry* hit = nullptr;
    for (const RhoEntry& e : rho_cache)
        if (std::equal(key, key + 5, e.key)) {
            hit = &e;
            break;
        }
    if (hit != nullptr) {
        rho[0] = hit->val[0];
        rho[1] = hit->val[1];
    } else {
        for (int si = 0; si < 2; ++si) {
            if (count[si] == 0) continue;
            const double sg = si == 1 ? 1.0 : -1.0;
            rho[si] = 1e300;
            for (int k = -2; k <= 2; ++k) {
                if (k == 0) continue;
                const cdouble zs(k * s_ * sin_, k * s_ * B_ * std::abs(cos_));
                rho[si] = std::min(rho[si], bernstein_rho(2.0 * sg * zs / zlen[si] - 1.0));
            }
        }
        RhoEntry& e = rho_cache[rho_next];
        rho_next = (rho_next + 1) % 16;
        std::copy(key, key + 5, e.key);
        e.val[0] = rho[0];
        e.val[1] = rho[1];
    }
    // attempt 0 aims at rho^-N ~ 1e-13, attempt 1 at 1e-16
    for (int si = 0; si < 2; ++si) {
        nc[si] = 0;
        if (count[si] == 0) continue;
        const double need = (attempt == 0 ? 30.0 - 0.9 * series_slack_ : 37.0) / std::log(rho[si]) + (attempt == 0 ? 3.0 : 6.0);
        if (!(need <= kInterpShare * static_cast<double>(count[si]) && need <= 160.0)) return false;
        nc[si] = std::max(8, static_cast<int>(std::ceil(need)));
    }
    zn.resize(static_cast<std::size_t>(nc[0] + nc[1]));
    for (int si = 0, o = 0; si < 2; o += nc[si], ++si) {
        if (nc[si] == 0) continue;
        const double sg = si == 1 ? 1.0 : -1.0;
        const double* node = &chebyshev_cos(nc[si])[static_cast<std::size_t>(nc[si])];  // row 1: cos(pi (j + 1/2) / N)
        for (int j = 0; j < nc[si]; ++j) zn[static_cast<std::size_t>(o + j)] = sg * 0.5 * zlen[si] * (1.0 + node[j]);
    }
    return true;
}

bool SmithKernel::fill_interpolated(const Eigen::Ref<const Eigen::VectorXd>& xp,
                                    const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::MatrixXcd& K,
                                    Eigen::MatrixXcd& D, KernelStats& stats) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    double zlen[2];
    long count[2];
    int nc[2] = {0, 0};
    const double C = cauchy_coefficient();
    std::vector<double> nodev[2];  // per node: R re, R im, D re, D im
    double interp_err = 0.0;
    // the entries are summed to 10 series_tol (1e-12 by default)
    const double interp_tol = 1e-12 * std::exp(series_slack_);
    long terms = 0;
    LogRep rep;
    bool have_rep = false, tabled = false;
    for (int attempt = 0; attempt < 2; ++attempt) {
        thread_local std::vector<double> zn;  // per-thread scratch
        if (!plan_nodes(xp, x, attempt, zlen, count, nc, zn)) return false;
        const int ntot = nc[0] + nc[1];
        tabled = table_ != nullptr && table_->matches_points(zn.data(), ntot) && !table_->der.empty();
        if (!tabled && !have_rep) {
            rep = log_rep(std::max(zlen[0], zlen[1]));
            have_rep = true;
        }
        thread_local std::vector<cdouble> Kn;
        Kn.resize(static_cast<std::size_t>(ntot));
        values(zn.data(), ntot, Kn.data(), terms);
        // log coefficient at the nodes (the sweep table's, or from the representation)
        thread_local std::vector<double> dnr, dni;
        dnr.resize(static_cast<std::size_t>(ntot));
        dni.resize(static_cast<std::size_t>(ntot));
        if (tabled) {
            std::copy(table_->dr.begin(), table_->dr.end(), dnr.begin());
            std::copy(table_->di.begin(), table_->di.end(), dni.begin());
        } else {
            log_values(rep, zn.data(), zn.size(), dnr.data(), dni.data());
        }
        interp_err = 0.0;
        for (int si = 0, o = 0; si < 2; o += nc[si], ++si) {
            const int N = nc[si];
            if (N == 0) continue;
            auto& v = nodev[si];
            v.assign(static_cast<std::size_t>(4 * N), 0.0);
            double rmax = 0.0, dmax = 0.0;
            for (int j = 0; j < N; ++j) {
                const double z = zn[static_cast<std::size_t>(o + j)];
                const cdouble d(dnr[static_cast<std::size_t>(o + j)], dni[static_cast<std::size_t>(o + j)]);
                const double lz = tabled ? table_->logabs[static_cast<std::size_t>(o + j)] : std::log(std::abs(z));
                const cdouble r = Kn[static_cast<std::size_t>(o + j)] - C / z - d * lz;
                v[static_cast<std::size_t>(4 * j)] = r.real();
                v[static_cast<std::size_t>(4 * j + 1)] = r.imag();
                v[static_cast<std::size_t>(4 * j + 2)] = d.real();
                v[static_cast<std::size_t>(4 * j + 3)] = d.imag();
                rmax = std::max(rmax, std::norm(r));
                dmax = std::max(dmax, std::norm(d));
            }
            // the last three Chebyshev coefficients of R and of D measure the interpolation error;
            // entries are of the size of C/z
            const auto& ct = chebyshev_cos(N);
            double rtail = 0.0, dtail = 0.0;
            for (int k = N - 3; k < N; ++k) {
                cdouble ar = 0.0, ad = 0.0;
                const double* row = &ct[static_cast<std::size_t>(k) * N];
                if (tabled) {  // D at the entries comes from the table (evaluated there, not interpolated)
                    for (int j = 0; j < N; ++j)
                        ar += cdouble(v[static_cast<std::size_t>(4 * j)], v[static_cast<std::size_t>(4 * j + 1)]) * row[j];
                } else {
                    for (int j = 0; j < N; ++j) {
                        ar += cdouble(v[static_cast<std::size_t>(4 * j)], v[static_cast<std::size_t>(4 * j + 1)]) * row[j];
                        ad += cdouble(v[static_cast<std::size_t>(4 * j + 2)], v[static_cast<std::size_t>(4 * j + 3)]) * row[j];
                    }
                }
                rtail += std::abs(ar) * (2.0 / N);
                dtail += std::abs(ad) * (2.0 / N);
            }
            const double scale = std::max(std::sqrt(rmax), C / zlen[si]);
            interp_err = std::max(interp_err, rtail / scale);
            if (dmax > 0.0) interp_err = std::max(interp_err, dtail / std::sqrt(dmax));
        }
        if (interp_err <= interp_tol) break;
    }
    if (interp_err > interp_tol) return false;
    // K = C/z + D log|z| + R at every entry
    const InterpPlan& plan = interp_plan(xp, x, nc, zlen);
    K.resize(nm, nl);
    D.resize(nm, nl);
    cdouble* Kd = K.data();
    cdouble* Dd = D.data();
    thread_local std::vector<double> y;
    y.resize(4 * static_cast<std::size_t>(std::max(plan.idx[0].size(), plan.idx[1].size())));
    for (int si = 0; si < 2; ++si) {
        const std::size_t n = plan.idx[si].size();
        if (n == 0) continue;
        double *y0 = y.data(), *y1 = y0 + n, *y2 = y1 + n, *y3 = y2 + n;
        if (tabled) {
            // D at the entries from the sweep table: only R is interpolated
            thread_local std::vector<double> v2;
            v2.resize(2 * static_cast<std::size_t>(nc[si]));
            for (int j = 0; j < nc[si]; ++j) {
                v2[static_cast<std::size_t>(2 * j)] = nodev[si][static_cast<std::size_t>(4 * j)];
                v2[static_cast<std::size_t>(2 * j + 1)] = nodev[si][static_cast<std::size_t>(4 * j + 1)];
            }
            interp_apply2(plan.M[si].data(), nc[si], n, v2.data(), y0, y1);
            for (std::size_t k = 0; k < n; ++k) {
                const std::uint32_t i = plan.idx[si][k];
                Dd[i] = cdouble(table_->der[i], table_->dei[i]);
                Kd[i] = table_->kbase[i] + cdouble(y0[k], y1[k]);
            }
            continue;
        }
        interp_apply(plan.M[si].data(), nc[si], n, nodev[si].data(), y0, y1, y2, y3);
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t i = plan.idx[si][k];
            const cdouble d(y2[k], y3[k]);
            Dd[i] = d;
            Kd[i] = C * plan.invz[i] + d * plan.logabs[i] + cdouble(y0[k], y1[k]);
        }
    }
    stats.terms += terms;
    stats.truncation_error = std::max(stats.truncation_error, std::max({rep.err, interp_err, series_error()}));
    return true;
}

void SmithKernel::fill_direct(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                              Eigen::MatrixXcd& K, Eigen::MatrixXcd& D, KernelStats& stats) const {
    const Eigen::Index nm = xp.size(), nl = x.size();
    const std::size_t ne = static_cast<std::size_t>(nm * nl);
    thread_local std::vector<double> zs, dr, di;  // per-thread scratch, column-major entries
    zs.resize(ne);
    dr.resize(ne);
    di.resize(ne);
    double zext = 0.0;
    for (Eigen::Index l = 0; l < nl; ++l)
        for (Eigen::Index m = 0; m < nm; ++m) {
            const double z = xp[m] - x[l];
            zs[static_cast<std::size_t>(l * nm + m)] = z;
            zext = std::max(zext, std::abs(z));
        }
    K.resize(nm, nl);
    D.resize(nm, nl);
    long terms = 0;
    values(zs.data(), static_cast<int>(ne), K.data(), terms);
    if (table_ != nullptr && table_->der.empty() && table_->matches_points(zs.data(), static_cast<int>(ne))) {
        for (std::size_t i = 0; i < ne; ++i) D.data()[i] = cdouble(table_->dr[i], table_->di[i]);  // (its error is in series_error)
        stats.terms += terms;
        stats.truncation_error = std::max(stats.truncation_error, series_error());
        return;
    }
    const LogRep rep = log_rep(zext);
    log_values(rep, zs.data(), ne, dr.data(), di.data());
    for (std::size_t i = 0; i < ne; ++i) D.data()[i] = cdouble(dr[i], di[i]);
    stats.terms += terms;
    stats.truncation_error = std::max(stats.truncation_error, std::max(rep.err, series_error()));
}

}  // namespace turboflutter::cascade::detail
