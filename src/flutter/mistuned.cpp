#include "turboflutter/flutter/mistuned.hpp"

#include "turboflutter/cascade/linsub.hpp"
#include "core/constants.hpp"
#include "turboflutter/core/error.hpp"
#include "flutter/common.hpp"
#include "turboflutter/flutter/tracking.hpp"
#include "turboflutter/rotor/influence.hpp"
#include "turboflutter/rotor/mistuning.hpp"

#include "fixed_points.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>

namespace turboflutter::flutter {

using turboflutter::detail::require;
using turboflutter::detail::to_string_prec;

namespace {
using ::turboflutter::detail::kPi;

// Chebyshev nodes of the second kind per table interval, and the accuracy asked of the interpolant
// of the 5 even nodes at the 4 odd ones (relative to the block's size): the 9-node interpolant's
// error is then of the order of its square (docs/flutter.md, "Mistuned rotors")
constexpr int kTableNodes = 9;
constexpr double kTableCheck = 1e-5;
// a (strip, wave) pair with acoustic resonances inside the interval is tabulated piecewise between
// them, in phi with w = a + (b - a) sin^2 phi (which removes the square-root branch points at the
// pieces' ends): kPieceNodes Chebyshev nodes of the first kind in phi (none at a resonance),
// checked against exact solves at kPieceChecks points to kPieceCheck (relative to the block's
// size); a failed piece is halved at most kPieceDepth times, then the pair is evaluated exactly
constexpr int kPieceNodes = 16;
constexpr int kPieceChecks = 2;
constexpr double kPieceCheck = 3e-7;
constexpr int kPieceDepth = 6;
// a (strip, wave) pair whose table is not trusted (resonance inside the interval, failed check) is
// still interpolated for a root whose energy fraction in that wave is below kContentCut (the
// eigenvalue's first-order sensitivity to A_n is proportional to that fraction); the fixed-point
// scan looks at the resonances of the waves holding at least kScanContent of the root's energy
constexpr double kContentCut = 1e-6;
constexpr double kScanContent = 1e-3;

struct RotorMatrices {
    Eigen::MatrixXd m, k, c;
};

RotorMatrices assemble(const MistunedRotor& r) {
    const int n = r.n_blades(), p = r.blades[0].n_modes();
    RotorMatrices a{Eigen::MatrixXd::Zero(n * p, n * p), Eigen::MatrixXd::Zero(n * p, n * p),
                    Eigen::MatrixXd::Zero(n * p, n * p)};
    for (int j = 0; j < n; ++j) {
        a.m.block(j * p, j * p, p, p) = r.blades[static_cast<size_t>(j)].mass;
        a.k.block(j * p, j * p, p, p) = r.blades[static_cast<size_t>(j)].stiffness;
        a.c.block(j * p, j * p, p, p) = r.blades[static_cast<size_t>(j)].damping_or_zero();
    }
    return a;
}

std::vector<double> wave_ibpas(int nb) {
    std::vector<double> s(static_cast<size_t>(nb));
    for (int n = 0; n < nb; ++n) s[static_cast<size_t>(n)] = 2.0 * kPi * n / nb;
    return s;
}

// The travelling-wave generalized forces A_n(w) of N blades sharing `strips`, from Chebyshev
// tables of the LINSUB blocks per (interval, strip, wave) with exact evaluation where a table is
// not trusted (resonance inside the interval, failed check) and outside the intervals.
class RotorAero {
public:
    RotorAero(const std::vector<Strip>& strips, int nb, int p, const AeroProvider& aero, bool linsub_default,
              std::vector<std::pair<double, double>> intervals, int threads)
        : strips_(strips), nb_(nb), p_(p), aero_(aero), sigma_(wave_ibpas(nb)) {
        // span u_i^T u_j per strip (rows i, j of the 2 x P mode shape): A_n = sum_m sum_ij q_ij G_ij
        for (const Strip& s : strips_)
            for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j)
                    outer_.push_back(s.span * s.mode_shape.row(i).transpose() * s.mode_shape.row(j));
        // merge overlapping intervals
        std::sort(intervals.begin(), intervals.end());
        for (const auto& iv : intervals) {
            if (!iv_.empty() && iv.first <= iv_.back().hi) {
                iv_.back().hi = std::max(iv_.back().hi, iv.second);
            } else {
                Interval x;
                x.lo = iv.first, x.hi = iv.second;
                iv_.push_back(x);
            }
        }
        const size_t ns = strips.size(), nn = kTableNodes, nw = static_cast<size_t>(nb);
        for (Interval& x : iv_) {
            x.nodes.resize(nn);
            for (size_t j = 0; j < nn; ++j)
                x.nodes[j] = 0.5 * (x.lo + x.hi) + 0.5 * (x.hi - x.lo) * std::cos(kPi * double(j) / double(nn - 1));
            x.values.assign(ns * nw * nn, Eigen::Matrix2cd::Zero());
            x.exact.assign(ns * nw, 0);
            wave_res_.assign(nw, {});
        }
        // one IBPA sweep per (interval, node, strip)
        const size_t n_tasks = iv_.size() * nn * ns;
        std::vector<char> failed(n_tasks, 0);
        detail::parallel_for(n_tasks, threads, [&](size_t t) {
            Interval& x = iv_[t / (nn * ns)];
            const size_t j = (t / ns) % nn, m = t % ns;
            const Strip& s = strips_[m];
            const double lambda = x.nodes[j] * s.chord / s.velocity;
            try {
                if (linsub_default) {
                    cascade::CascadeParams cp;
                    cp.gap_chord = s.gap_chord, cp.stagger = s.stagger, cp.mach = s.mach;
                    cp.reduced_frequency = lambda, cp.pitch_axis = s.pitch_axis;
                    cp.series_tol = LinsubAeroOptions().series_tol;
                    const auto r = cascade::linsub_ibpa_sweep(cp, sigma_, 1);
                    for (size_t n = 0; n < nw; ++n)
                        x.values[(m * nw + n) * nn + j] = r[n].coefficients.topLeftCorner<2, 2>();
                } else {
                    for (size_t n = 0; n < nw; ++n)
                        x.values[(m * nw + n) * nn + j] = aero_(s, static_cast<int>(m), lambda, sigma_[n]);
                }
            } catch (const std::exception&) {
                failed[t] = 1;
            }
        });
        std::vector<std::pair<size_t, size_t>> piecewise;  // (interval, pair)
        for (size_t i = 0; i < iv_.size(); ++i) {
            Interval& x = iv_[i];
            x.pieces.assign(ns * nw, {});
            for (size_t m = 0; m < ns; ++m)
                for (size_t n = 0; n < nw; ++n) {
                    char& ex = x.exact[m * nw + n];
                    for (size_t j = 0; j < nn; ++j)
                        if (failed[(i * nn + j) * ns + m] || !x.values[(m * nw + n) * nn + j].allFinite()) ex = 2;
                    const auto res = detail::resonance_frequencies(strips_[m], sigma_[n], x.lo, x.hi);
                    if (!res.empty()) {
                        ex = std::max<char>(ex, 1);
                        wave_res_[n].insert(wave_res_[n].end(), res.begin(), res.end());
                        if (ex == 1) piecewise.push_back({i, m * nw + n});
                    }
                    if (ex) continue;
                    // the 5-node interpolant (even nodes) checked at the odd nodes
                    double err = 0.0, size = 0.0;
                    for (size_t j = 0; j < nn; ++j) size = std::max(size, x.values[(m * nw + n) * nn + j].cwiseAbs().maxCoeff());
                    for (size_t j = 1; j < nn; j += 2) {
                        const Eigen::Matrix2cd c = interpolate(x, m * nw + n, x.nodes[j], 2);
                        err = std::max(err, (c - x.values[(m * nw + n) * nn + j]).cwiseAbs().maxCoeff());
                    }
                    if (!(err <= kTableCheck * size)) {
                        ex = 1;
                        piecewise.push_back({i, m * nw + n});
                    }
                }
        }
        // the pairs with resonances inside their interval: piecewise tables between the resonances
        detail::parallel_for(piecewise.size(), threads, [&](size_t t) {
            Interval& x = iv_[piecewise[t].first];
            const size_t pair = piecewise[t].second, m = pair / nw, n = pair % nw;
            std::vector<double> ends{x.lo};
            for (double r : detail::resonance_frequencies(strips_[m], sigma_[n], x.lo, x.hi))
                if (r - ends.back() > 1e-12 * r) ends.push_back(r);
            if (x.hi - ends.back() > 1e-12 * x.hi) ends.push_back(x.hi);
            else ends.back() = x.hi;
            std::vector<Piece> pieces;
            bool ok = true;
            for (size_t q = 0; q + 1 < ends.size() && ok; ++q) ok = build_pieces(m, n, ends[q], ends[q + 1], 0, pieces);
            if (ok) {
                x.pieces[pair] = std::move(pieces);
                x.exact[pair] = 3;
            }
        });
        for (auto& r : wave_res_) std::sort(r.begin(), r.end());
    }

    // stacked travelling-wave forces (N P x P): block n = A_n(w); throws on a provider failure.
    // content (N, optional): the root's energy fraction per wave (see kContentCut)
    Eigen::MatrixXcd forces(double w, const Eigen::VectorXd* content = nullptr) const {
        const Interval* x = nullptr;
        for (const Interval& i : iv_)
            if (w >= i.lo && w <= i.hi) x = &i;
        const size_t nw = static_cast<size_t>(nb_);
        Eigen::MatrixXcd f = Eigen::MatrixXcd::Zero(nb_ * p_, p_);
        for (size_t m = 0; m < strips_.size(); ++m) {
            const Strip& s = strips_[m];
            const double lambda = w * s.chord / s.velocity;
            const Eigen::MatrixXd* g = &outer_[4 * m];
            for (size_t n = 0; n < nw; ++n) {
                const char ex = x ? x->exact[m * nw + n] : 2;
                const bool table = ex == 0 || (ex == 1 && content && (*content)(static_cast<Eigen::Index>(n)) < kContentCut);
                const Eigen::Matrix2cd cb = ex == 3 ? interpolate_pieces(x->pieces[m * nw + n], w)
                                            : table ? interpolate(*x, m * nw + n, w, 1)
                                                    : Eigen::Matrix2cd(aero_(s, static_cast<int>(m), lambda, sigma_[n]));
                if (!cb.allFinite())
                    throw std::runtime_error("aerodynamic provider returned non-finite coefficients for strip " +
                                             std::to_string(m) + " at lambda = " + to_string_prec(lambda));
                const Eigen::Matrix2cd q = strip_force_matrix(s, cb, lambda);
                const Eigen::Index r0 = static_cast<Eigen::Index>(n) * p_;
                for (Eigen::Index c = 0; c < p_; ++c)
                    for (Eigen::Index r = 0; r < p_; ++r)
                        f(r0 + r, c) += q(0, 0) * g[0](r, c) + q(0, 1) * g[1](r, c) + q(1, 0) * g[2](r, c) +
                                        q(1, 1) * g[3](r, c);
            }
        }
        return f;
    }

    // resonance frequencies [rad/s] of wave n's strips inside the tables, sorted
    const std::vector<double>& resonances(size_t n) const { return wave_res_[n]; }
    const std::vector<double>& ibpa() const { return sigma_; }

private:
    // one piece [a, b] of a piecewise table: values at the kPieceNodes nodes in phi
    struct Piece {
        double a = 0, b = 0;
        std::vector<Eigen::Matrix2cd> values;
    };
    struct Interval {
        double lo = 0, hi = 0;
        std::vector<double> nodes;
        std::vector<Eigen::Matrix2cd> values;  // ((m * N + n) * nodes + j)
        std::vector<char> exact;  // (m * N + n): 0 trusted, 1 not trusted, 2 not usable, 3 piecewise
        std::vector<std::vector<Piece>> pieces;  // (m * N + n): the pieces of a piecewise pair, by a
    };
    // x in [-1, 1] of w in [a, b] (phi = asin sqrt((w - a) / (b - a)) in [0, pi / 2] mapped to x)
    static double piece_x(double a, double b, double w) {
        const double t = std::min(1.0, std::max(0.0, (w - a) / (b - a)));
        return 4.0 / kPi * std::asin(std::sqrt(t)) - 1.0;
    }
    // first-kind nodes x_j = cos((2 j + 1) pi / (2 n)) and barycentric weights (-1)^j sin(...)
    struct PieceNodes {
        double x[kPieceNodes], wt[kPieceNodes];
        PieceNodes() {
            for (int j = 0; j < kPieceNodes; ++j) {
                const double a = kPi * (2.0 * j + 1.0) / (2.0 * kPieceNodes);
                x[j] = std::cos(a);
                wt[j] = ((j % 2 == 0) ? 1.0 : -1.0) * std::sin(a);
            }
        }
    };
    static const PieceNodes& piece_nodes() {
        static const PieceNodes nodes;
        return nodes;
    }
    static double piece_node(int j) { return piece_nodes().x[j]; }
    static double piece_w(double a, double b, double xv) {
        const double sp = std::sin(0.25 * kPi * (xv + 1.0));
        return a + (b - a) * sp * sp;
    }
    // barycentric interpolation on the first-kind nodes of one piece
    static Eigen::Matrix2cd interpolate_piece(const Piece& pc, double w) {
        const double xv = piece_x(pc.a, pc.b, w);
        Eigen::Matrix2cd num = Eigen::Matrix2cd::Zero();
        double den = 0.0;
        const PieceNodes& nd = piece_nodes();
        for (int j = 0; j < kPieceNodes; ++j) {
            const double d = xv - nd.x[j];
            if (d == 0.0) return pc.values[static_cast<size_t>(j)];
            const double wt = nd.wt[j] / d;
            num += wt * pc.values[static_cast<size_t>(j)];
            den += wt;
        }
        return num / den;
    }
    static Eigen::Matrix2cd interpolate_pieces(const std::vector<Piece>& pcs, double w) {
        size_t q = 0;
        while (q + 1 < pcs.size() && w > pcs[q].b) ++q;
        return interpolate_piece(pcs[q], w);
    }
    // pieces of pair (m, n) over [a, b] (appended by a): checked, halved on failure up to kPieceDepth;
    // false when the provider fails or the depth is exhausted
    bool build_pieces(size_t m, size_t n, double a, double b, int depth, std::vector<Piece>& out) const {
        const Strip& s = strips_[m];
        auto exact = [&](double w, Eigen::Matrix2cd& v) {
            try {
                v = aero_(s, static_cast<int>(m), w * s.chord / s.velocity, sigma_[n]);
            } catch (const std::exception&) {
                return false;
            }
            return v.allFinite();
        };
        Piece pc;
        pc.a = a, pc.b = b;
        pc.values.resize(kPieceNodes);
        double size = 0.0;
        for (int j = 0; j < kPieceNodes; ++j) {
            if (!exact(piece_w(a, b, piece_node(j)), pc.values[static_cast<size_t>(j)])) return false;
            size = std::max(size, pc.values[static_cast<size_t>(j)].cwiseAbs().maxCoeff());
        }
        double err = 0.0;
        for (int c = 0; c < kPieceChecks; ++c) {
            // between the nodes: x = +-0.5 (never a first-kind node of an even count)
            const double xc = c % 2 == 0 ? -0.5 : 0.5, wc = piece_w(a, b, xc);
            Eigen::Matrix2cd v;
            if (!exact(wc, v)) return false;
            size = std::max(size, v.cwiseAbs().maxCoeff());
            err = std::max(err, (interpolate_piece(pc, wc) - v).cwiseAbs().maxCoeff());
        }
        if (err <= kPieceCheck * size) {
            out.push_back(std::move(pc));
            return true;
        }
        if (depth >= kPieceDepth) return false;
        const double mid = 0.5 * (a + b);
        return build_pieces(m, n, a, mid, depth + 1, out) && build_pieces(m, n, mid, b, depth + 1, out);
    }
    // barycentric Chebyshev (second kind) interpolation over every `step`-th node
    static Eigen::Matrix2cd interpolate(const Interval& x, size_t pair, double w, size_t step) {
        const size_t nn = x.nodes.size();
        Eigen::Matrix2cd num = Eigen::Matrix2cd::Zero();
        double den = 0.0;
        for (size_t j = 0, q = 0; j < nn; j += step, ++q) {
            const double d = w - x.nodes[j];
            if (d == 0.0) return x.values[pair * nn + j];
            double wt = (q % 2 == 0) ? 1.0 : -1.0;
            if (j == 0 || j == nn - 1) wt *= 0.5;
            num += (wt / d) * x.values[pair * nn + j];
            den += wt / d;
        }
        return num / den;
    }

    std::vector<Strip> strips_;
    std::vector<Eigen::MatrixXd> outer_;  // (4 m + 2 i + j): span u_i^T u_j of strip m (P x P)
    int nb_, p_;
    AeroProvider aero_;
    std::vector<double> sigma_;
    std::vector<Interval> iv_;
    std::vector<std::vector<double>> wave_res_;
};

// the tuned reference shared by mistuned_pk and the Monte Carlo: pk of the mean blade at the N
// IBPAs, each branch's start (w, s, x) and the aerodynamic tables
struct Reference {
    PkResult tuned;
    std::vector<double> w0;            // branch b = n P + k
    std::vector<cdouble> s0;
    std::vector<Eigen::VectorXcd> x0;  // N P travelling-wave vectors
    std::unique_ptr<RotorAero> table;
    StructuralModel blade;             // the reference blade (start of the mistuning continuation)
};

std::unique_ptr<Reference> make_reference(const BladeModel& mean, int nb, const PkOptions& options,
                                          const AeroProvider& aero_in, const AeroProvider& aero,
                                          double spread_lo, double spread_hi) {
    auto ref = std::make_unique<Reference>();
    const int p = mean.n_modes();
    PkOptions o = options;
    o.track = false;
    o.selection = RootSelection::Frequency;
    const std::vector<double> sig = wave_ibpas(nb);
    ref->tuned = pk(mean, sig, o, aero_in);
    ref->blade = mean.structure;
    Eigen::VectorXcd sv;
    Eigen::MatrixXcd vv;
    structural_roots(mean.structure, sv, vv);
    const Strip& st0 = mean.strips[0];
    std::vector<std::pair<double, double>> iv(static_cast<size_t>(p), {INFINITY, -INFINITY});
    for (int n = 0; n < nb; ++n)
        for (int k = 0; k < p; ++k) {
            const PkRoot& r = ref->tuned.root(n, k);
            double w = sv(k).imag();
            cdouble s(0.0, w);
            Eigen::VectorXcd q = vv.col(k);
            if (r.converged) {
                w = r.reduced_frequency(0) * st0.velocity / st0.chord;
                s = r.eigenvalue;
                q = r.eigenvector;
            }
            Eigen::VectorXcd x(nb * p);
            for (int j = 0; j < nb; ++j) x.segment(j * p, p) = q * std::exp(cdouble(0.0, j * sig[static_cast<size_t>(n)])) / std::sqrt(double(nb));
            ref->w0.push_back(w);
            ref->s0.push_back(s);
            ref->x0.push_back(x);
            auto& I = iv[static_cast<size_t>(k)];
            I.first = std::min({I.first, w, s.imag(), sv(k).imag()});
            I.second = std::max({I.second, w, s.imag(), sv(k).imag()});
        }
    // intervals: the tuned family's range times the blades' frequency spread, widened by 1% and
    // by the scan bracket
    const double widen = 0.01 + options.scan_width;
    for (auto& I : iv) {
        I.first *= spread_lo * (1.0 - widen);
        I.second *= spread_hi * (1.0 + widen);
    }
    ref->table = std::make_unique<RotorAero>(mean.strips, nb, p, aero, !aero_in, iv, options.threads);
    return ref;
}

// the state followed along a branch: eigenvalue and vector (N P, unit 2-norm)
// A factorization kept along a branch for residual inverse iteration: the LU of T(sigma) at an
// earlier point of the branch, its normalisation vector v and y = T(sigma)^-H v.
struct ShiftLU {
    Eigen::PartialPivLU<Eigen::MatrixXcd> lu;
    Eigen::VectorXcd v, y;
};

struct Pair {
    cdouble s;
    Eigen::VectorXcd x;
    std::shared_ptr<const ShiftLU> shift;  // null until a Newton solve along the branch left one
};

// Newton's (nonlinear inverse) iteration on T(s) = s^2 M + s C_w + K_w from `e`: at most 30 steps,
// until |ds| <= tol |s| or the error left by a step of quadratic convergence is below tol |s| / 10;
// one LU of T (N P x N P) per step.  On success e.shift is the LU of the last
// step (for follow_cached).
bool follow(const RotorMatrices& r, const Eigen::MatrixXcd& kw, const Eigen::MatrixXcd& cw, Pair& e, double tol) {
    Eigen::VectorXcd v = e.x / e.x.norm();
    Eigen::VectorXcd x = v;
    cdouble s = e.s;
    double prev = 0.0;
    Eigen::MatrixXcd t(kw.rows(), kw.cols());
    for (int it = 0; it < 30; ++it) {
        const cdouble s2 = s * s;
        t = kw + s * cw;
        t.real() += s2.real() * r.m;  // + s^2 M with M real
        t.imag() += s2.imag() * r.m;
        const Eigen::VectorXcd rhs = 2.0 * s * (r.m * x) + cw * x;
        Eigen::PartialPivLU<Eigen::MatrixXcd> lu(t);
        const Eigen::VectorXcd u = lu.solve(rhs);
        const cdouble den = v.dot(u);
        if (!(std::abs(den) > 0) || !u.allFinite()) return false;
        const cdouble ds = v.dot(x) / den;
        s -= ds;
        x = u / den;
        if (!std::isfinite(s.real()) || !std::isfinite(s.imag())) return false;
        // converged: this step below tol, or (quadratic convergence, e_k+1 ~ e_k^2 / e_k-1 with the
        // steps as errors) the error left after it, |ds|^3 / prev^2, below tol / 10
        const double d = std::abs(ds);
        const bool quadratic = prev > 0 && d <= 1e-2 * prev && d * d * d <= 0.1 * tol * std::abs(s) * prev * prev;
        prev = d;
        if (d <= tol * std::abs(s) || quadratic) {
            e.s = s;
            e.x = detail::normalise(x);
            auto c = std::make_shared<ShiftLU>();
            c->v = e.x;
            c->y = lu.adjoint().solve(c->v);
            c->lu = std::move(lu);
            e.shift = c->y.allFinite() ? std::move(c) : nullptr;
            return true;
        }
    }
    return false;
}

// The eigenpair of T(s) = s^2 M + s C_w + K_w next to `e` (tolerance as follow, on s): Neumaier's
// residual inverse iteration with e.shift (s from y^H T(s) x = 0, x <- x - T(sigma)^-1 T(s) x,
// O((N P)^2) a step) while |ds| shrinks by at least 2 a step, within 8 steps; then once more with
// a new factorization at its last iterate (which becomes e.shift); otherwise Newton (follow),
// which renews e.shift.
namespace {
// the root s of y^H (s^2 M + s C + K) x = 0 nearest `near` from mx = M x, cx = C x, kx = K x (the
// stable pair of formulas for the quadratic); false when it degenerates
bool functional_root(const Eigen::VectorXcd& y, const Eigen::VectorXcd& mx, const Eigen::VectorXcd& cx,
                     const Eigen::VectorXcd& kx, cdouble near, cdouble& s) {
    const cdouble a = y.dot(mx), b = y.dot(cx), q0 = y.dot(kx);
    const cdouble disc = std::sqrt(b * b - 4.0 * a * q0);
    const cdouble qp = -0.5 * (b + (std::real(std::conj(b) * disc) >= 0 ? disc : -disc));
    if (!(std::abs(a) > 0) || !(std::abs(qp) > 0)) return false;
    const cdouble r1 = qp / a, r2 = q0 / qp;
    s = std::abs(r1 - near) <= std::abs(r2 - near) ? r1 : r2;
    return std::isfinite(s.real()) && std::isfinite(s.imag());
}

// residual inverse iteration with `c` from (s, x) (see follow_cached); true when |ds| <= tol |s|;
// s and x hold the last iterate either way
bool residual_iteration(const RotorMatrices& r, const Eigen::MatrixXcd& kw, const Eigen::MatrixXcd& cw,
                        const ShiftLU& c, cdouble& s, Eigen::VectorXcd& x, double tol) {
    const cdouble vx = c.v.dot(x);
    if (!(std::abs(vx) > 0.5 * x.norm())) return false;
    x /= vx;  // v^H x = 1
    double prev = INFINITY;
    for (int it = 0; it < 8; ++it) {
        const Eigen::VectorXcd mx = r.m * x, cx = cw * x, kx = kw * x;
        cdouble sn;
        if (!functional_root(c.y, mx, cx, kx, s, sn)) return false;
        const Eigen::VectorXcd d = c.lu.solve(sn * sn * mx + sn * cx + kx);
        if (!d.allFinite() || !std::isfinite(sn.real()) || !std::isfinite(sn.imag())) return false;
        const Eigen::VectorXcd xn = x - d;
        const cdouble nx = c.v.dot(xn);
        if (!(std::abs(nx) > 0)) return false;
        x = xn / nx;
        const double ds = std::abs(sn - s);
        s = sn;
        if (ds <= tol * std::abs(s)) return true;
        if (it > 0 && ds > 0.5 * prev) return false;  // contracting too slowly
        prev = ds;
    }
    return false;
}

// the factorization of T(sigma) with v = x / |x| and y = T(sigma)^-H v; null if not finite
std::shared_ptr<const ShiftLU> shift_at(const RotorMatrices& r, const Eigen::MatrixXcd& kw, const Eigen::MatrixXcd& cw,
                                        cdouble sigma, const Eigen::VectorXcd& x) {
    Eigen::MatrixXcd t = kw + sigma * cw;
    const cdouble s2 = sigma * sigma;
    t.real() += s2.real() * r.m;
    t.imag() += s2.imag() * r.m;
    auto c = std::make_shared<ShiftLU>();
    c->lu.compute(t);
    c->v = x / x.norm();
    c->y = c->lu.adjoint().solve(c->v);
    if (!c->y.allFinite()) return nullptr;
    return c;
}
}  // namespace

bool follow_cached(const RotorMatrices& r, const Eigen::MatrixXcd& kw, const Eigen::MatrixXcd& cw, Pair& e,
                   double tol) {
    if (e.shift) {
        cdouble s = e.s;
        Eigen::VectorXcd x = e.x;
        bool ok = residual_iteration(r, kw, cw, *e.shift, s, x, tol);
        if (!ok && x.allFinite() && std::isfinite(s.real()) && std::isfinite(s.imag())) {
            // one new factorization at the last iterate (a shift near the root: fast contraction)
            if (auto c = shift_at(r, kw, cw, s, x)) {
                cdouble s2 = s;
                Eigen::VectorXcd x2 = x;
                if (residual_iteration(r, kw, cw, *c, s2, x2, tol)) {
                    e.shift = std::move(c);
                    s = s2, x = x2, ok = true;
                }
            }
        }
        if (ok) {
            e.s = s;
            e.x = detail::normalise(x);
            return true;
        }
    }
    return follow(r, kw, cw, e, tol);
}

// The scan's cheap step: from the previous point's pair e (with e.shift), s of y^H T(s) x = 0 for
// x = e.x (the first step of follow_cached, O((N P)^2)) and the first-order bound
// |ds| <~ |y| |T(s) x| / |y^H T'(s) x| of its error.  True (s set, e.x improved by that step)
// when |Im s - w| exceeds 10 times that bound plus `margin`: the sign of the residual is then
// decided without a factorization.
bool decisive_estimate(const RotorMatrices& r, const Eigen::MatrixXcd& kw, const Eigen::MatrixXcd& cw, Pair& e,
                       double w, double margin, cdouble& s) {
    if (!e.shift) return false;
    const ShiftLU& c = *e.shift;
    const Eigen::VectorXcd mx = r.m * e.x, cx = cw * e.x, kx = kw * e.x;
    if (!functional_root(c.y, mx, cx, kx, e.s, s)) return false;
    const double den = std::abs(c.y.dot(2.0 * s * mx + cx));
    if (!(den > 0) || !std::isfinite(s.real()) || !std::isfinite(s.imag())) return false;
    const Eigen::VectorXcd res = s * s * mx + s * cx + kx;
    const double bound = c.y.norm() * res.norm() / (den * e.x.norm());
    if (!(std::isfinite(bound) && std::abs(s.imag() - w) > 10.0 * bound + margin)) return false;
    // decided: the vector takes one residual inverse iteration step (O((N P)^2)) when it is small
    const Eigen::VectorXcd d = c.lu.solve(res);
    if (d.allFinite() && d.norm() < 0.5 * e.x.norm()) e.x = detail::normalise(e.x - d);
    return true;
}

// energy fraction of the blade-major vector v (N P) per travelling wave n (sigma_n = 2 pi n / N):
// sum_p |sum_j v_{j p} exp(-i j sigma_n)|^2 / (N |v|^2); O(N^2 P)
Eigen::VectorXd wave_content(const Eigen::VectorXcd& v, int nb, int p) {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(nb);
    const double tot = v.squaredNorm();
    if (!(tot > 0)) return out;
    thread_local std::vector<cdouble> twiddle;  // exp(-2 pi i k / N), k = 0 .. N - 1
    if (twiddle.size() != static_cast<size_t>(nb)) {
        twiddle.resize(static_cast<size_t>(nb));
        for (int k = 0; k < nb; ++k) twiddle[static_cast<size_t>(k)] = std::polar(1.0, -2.0 * kPi * k / nb);
    }
    for (int w = 0; w < nb; ++w) {
        double e = 0;
        for (int q = 0; q < p; ++q) {
            cdouble acc = 0;
            for (int j = 0; j < nb; ++j) acc += v(j * p + q) * twiddle[static_cast<size_t>((long(j) * w) % nb)];
            e += std::norm(acc);
        }
        out(w) = e / (nb * tot);
    }
    return out;
}

// the frozen matrices K_w = K - L[Re A], C_w = C - L[Im A] / w at w
void frozen_matrices(const RotorMatrices& r, const RotorAero& aero, double w, Eigen::MatrixXcd& kw,
                     Eigen::MatrixXcd& cw, const Eigen::VectorXd* content = nullptr) {
    const Eigen::MatrixXcd f = aero.forces(w, content);
    kw = r.k.cast<cdouble>() - rotor::influence_coefficients(f.real().cast<cdouble>());
    cw = r.c.cast<cdouble>() - rotor::influence_coefficients(f.imag().cast<cdouble>()) / w;
}

// all oscillatory roots of the rotor at w (dense, the collision fallback), sorted by frequency
void dense_roots(const RotorMatrices& r, const Eigen::MatrixXcd& kw, const Eigen::MatrixXcd& cw,
                 std::vector<Pair>& out) {
    const Eigen::Index n = r.m.rows();
    const Eigen::MatrixXd lower = Eigen::LLT<Eigen::MatrixXd>(r.m).matrixL();
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(detail::balanced_state_matrix(lower, kw, cw), true);
    if (es.info() != Eigen::Success) throw std::runtime_error("complex eigenvalue solver failed");
    out.clear();
    for (Eigen::Index j = 0; j < 2 * n; ++j) {
        const cdouble s = es.eigenvalues()(j);
        if (s.imag() > 1e-12 * std::abs(s))
            out.push_back(Pair{s, detail::modal_from_balanced(lower, es.eigenvectors().col(j).head(n)), nullptr});
    }
    std::sort(out.begin(), out.end(), [](const Pair& a, const Pair& b) { return a.s.imag() < b.s.imag(); });
}

struct Branch {
    PkRoot root;
    double w = NAN;  // frequency of the last solve
    Pair e;
};

// MAC below which a branch's eigenvector is taken to have jumped to another root between two
// frequencies of its iteration
constexpr double kJumpMac = 0.8;

// the p-k iteration of one branch from (w, e), at most max_iter solves
Branch iterate_branch(const RotorMatrices& r, const RotorAero& aero, const std::vector<Strip>& strips,
                      const PkOptions& options, double w, Pair e, int max_iter) {
    Branch b;
    PkRoot& root = b.root;
    detail::FrequencyIteration step(options.secant);
    Eigen::MatrixXcd kw, cw;
    const int nb = static_cast<int>(aero.ibpa().size()), p = static_cast<int>(e.x.size()) / nb;
    std::string failure;
    // the branch's eigenpair at frozen wq from x by Newton (the residual iteration on a kept
    // factorization can slide to a neighbouring root where close roots veer): 0 found,
    // 1 aerodynamics failed, 2 lost
    auto at = [&](double wq, Pair& x) {
        try {
            const Eigen::VectorXd content = wave_content(x.x, nb, p);
            frozen_matrices(r, aero, wq, kw, cw, &content);
        } catch (const std::exception& ex) {
            failure = ex.what();
            return 1;
        }
        return follow(r, kw, cw, x, 1e-13) && x.s.imag() > 0 ? 0 : 2;
    };
    double w_prev = w;
    for (int it = 1; it <= max_iter; ++it) {
        root.iterations = it;
        Pair trial = e;
        const int st = at(w, trial);
        if (st == 1) {
            root.message = std::string("aerodynamics failed at iteration ") + std::to_string(it) + " (w = " +
                           to_string_prec(w) + " rad/s): " + failure;
            return b;
        }
        if (st == 2) {
            root.message = "inverse iteration lost the branch's eigenvalue at iteration " + std::to_string(it) +
                           " (w = " + to_string_prec(w) + " rad/s)";
            return b;
        }
        // a jump to a neighbouring root of a cluster (the vector changed, MAC < kJumpMac): the step
        // from w_prev to w again in 2, 4, 8 substeps, each keeping MAC >= kJumpMac; if none does,
        // the jumped pair is kept (a collision it causes is handled by the restarts)
        if (w != w_prev && mac(trial.x, e.x) < kJumpMac)
            for (int d = 1; d <= 3; ++d) {
                const int m = 1 << d;
                Pair q = e;
                bool ok = true;
                for (int j = 1; j <= m && ok; ++j) {
                    Pair q2 = q;
                    ok = at(w_prev + (w - w_prev) * j / m, q2) == 0 && mac(q2.x, q.x) >= kJumpMac;
                    if (ok) q = std::move(q2);
                }
                if (ok) {
                    trial = std::move(q);
                    break;
                }
            }
        e = std::move(trial);
        w_prev = w;
        const double g = e.s.imag(), res_w = g - w;
        root.eigenvalue = e.s;
        root.damping_ratio = -e.s.real() / std::abs(e.s);
        root.frequency_hz = g / (2.0 * kPi);
        root.eigenvector = e.x;
        root.reduced_frequency.resize(static_cast<Eigen::Index>(strips.size()));
        for (size_t m = 0; m < strips.size(); ++m)
            root.reduced_frequency(static_cast<Eigen::Index>(m)) = w * strips[m].chord / strips[m].velocity;
        root.residual = std::abs(res_w) / w;
        b.w = w;
        b.e = e;
        if (std::abs(res_w) <= options.tol * w) {
            root.converged = true;
            root.message.clear();
            return b;
        }
        w = step.next(w, g);
    }
    root.message = "p-k iteration not converged after max_iter = " + std::to_string(options.max_iter) +
                   " eigen-solves (relative frequency residual " + to_string_prec(root.residual) + ")";
    return b;
}

bool same_root(const Branch& a, const Branch& b) {
    return a.root.converged && b.root.converged && std::abs(a.e.s - b.e.s) <= 1e-7 * std::abs(a.e.s) &&
           mac(a.e.x, b.e.x) > 0.9;
}

// branches not converged or on an earlier branch's root
std::vector<size_t> problems(const std::vector<Branch>& br) {
    std::vector<size_t> out;
    for (size_t b = 0; b < br.size(); ++b) {
        bool bad = !br[b].root.converged;
        for (size_t a = 0; a < b && !bad; ++a) bad = same_root(br[a], br[b]);
        if (bad) out.push_back(b);
    }
    return out;
}
int n_problems(const std::vector<Branch>& br) { return static_cast<int>(problems(br).size()); }

// a restart takes the dense roots computed for another branch of the same pass within this relative
// distance of its frequency (they are starts only: the branch then iterates at its own frequency)
constexpr double kDenseReuse = 1e-2;

// restart of the problem branches (two passes): branch b takes, of the dense roots at its frequency,
// those not nearest to another converged branch's eigenvalue (assigned greedily by distance), the one
// with the best MAC with its start vector (starts[b]) less its relative distance from its start eigenvalue, and
// iterates from there.  Returns the number of restarts.
int restart_collisions(std::vector<Branch>& br, const RotorMatrices& mats, const RotorAero& aero,
                       const std::vector<Strip>& strips, const PkOptions& options, const Reference& ref,
                       const std::vector<Pair>& starts) {
    int count = 0;
    for (int pass = 0; pass < 2; ++pass) {
        const std::vector<size_t> bad = problems(br);
        if (bad.empty()) break;
        std::vector<char> is_bad(br.size(), 0);
        for (size_t b : bad) is_bad[b] = 1;
        std::vector<std::pair<double, std::vector<Pair>>> solved;  // dense roots by frequency, this pass
        for (size_t b : bad) {
            if (!std::isfinite(br[b].w)) br[b].w = ref.w0[b];
            const std::vector<Pair>* found = nullptr;
            for (const auto& d : solved)
                if (std::abs(d.first - br[b].w) <= kDenseReuse * d.first) found = &d.second;
            if (!found) {
                std::vector<Pair> d;
                Eigen::MatrixXcd kw, cw;
                try {
                    frozen_matrices(mats, aero, br[b].w, kw, cw);
                    dense_roots(mats, kw, cw, d);
                } catch (const std::exception&) {
                    continue;
                }
                solved.push_back({br[b].w, std::move(d)});
                found = &solved.back().second;
            }
            const std::vector<Pair> dense = *found;
            std::vector<char> used(dense.size(), 0);
            std::vector<std::pair<double, size_t>> others;  // (distance to nearest dense root, branch)
            for (size_t a = 0; a < br.size(); ++a)
                if (a != b && !is_bad[a] && br[a].root.converged) others.push_back({0.0, a});
            for (size_t i = 0; i < others.size(); ++i) {
                size_t best = dense.size();
                double dmin = INFINITY;
                for (size_t c = 0; c < dense.size(); ++c) {
                    const double d = std::abs(dense[c].s - br[others[i].second].e.s);
                    if (!used[c] && d < dmin) dmin = d, best = c;
                }
                if (best < dense.size()) used[best] = 1;
            }
            int best = -1;
            double qbest = -INFINITY;
            for (size_t c = 0; c < dense.size(); ++c) {
                if (used[c]) continue;
                const double q = mac(starts[b].x, dense[c].x) - std::abs(dense[c].s - starts[b].s) / std::abs(starts[b].s);
                if (q > qbest) qbest = q, best = static_cast<int>(c);
            }
            if (best < 0) continue;
            ++count;
            const int its = br[b].root.iterations;
            Branch nb2 = iterate_branch(mats, aero, strips, options, br[b].w, dense[static_cast<size_t>(best)],
                                        options.max_iter);
            nb2.root.iterations += its;
            nb2.root.start_mode = br[b].root.start_mode;
            br[b] = std::move(nb2);
            is_bad[b] = !br[b].root.converged;
        }
    }
    return count;
}

bool is_tuned(const MistunedRotor& r) {
    for (const auto& b : r.blades)
        if (b.mass != r.blades[0].mass || b.stiffness != r.blades[0].stiffness ||
            b.damping_or_zero() != r.blades[0].damping_or_zero())
            return false;
    return true;
}

// Starts of a mistuned rotor's branches: per mode family k, the dense roots of the rotor at the
// family's mean tuned frequency, N of them assigned one-to-one to the family's branches (MAC with
// the tuned start vector less ten times the relative distance from its eigenvalue).  A branch
// whose family's dense solve fails keeps its tuned start.
void dense_starts(const RotorMatrices& mats, const RotorAero& aero, const Reference& ref, int nb, int p,
                  std::vector<double>& w, std::vector<Pair>& e) {
    for (int k = 0; k < p; ++k) {
        double wk = 0.0;
        for (int q = 0; q < nb; ++q) wk += ref.w0[static_cast<size_t>(q * p + k)] / nb;
        std::vector<Pair> dense;
        try {
            Eigen::MatrixXcd kw, cw;
            frozen_matrices(mats, aero, wk, kw, cw);
            dense_roots(mats, kw, cw, dense);
        } catch (const std::exception&) {
            continue;
        }
        const int nc = static_cast<int>(dense.size());
        if (nc < nb) continue;
        Eigen::MatrixXd score = Eigen::MatrixXd::Constant(nc, nc, -1e3);  // rows past nb: no branch
        for (int q = 0; q < nb; ++q) {
            const size_t b = static_cast<size_t>(q * p + k);
            for (int c = 0; c < nc; ++c)
                score(q, c) = mac(ref.x0[b], dense[static_cast<size_t>(c)].x) -
                              10.0 * std::abs(dense[static_cast<size_t>(c)].s - ref.s0[b]) / std::abs(ref.s0[b]);
        }
        score.bottomRows(nc - nb).setZero();
        const std::vector<int> perm = assign_max(score);
        for (int q = 0; q < nb; ++q) {
            const size_t b = static_cast<size_t>(q * p + k);
            w[b] = wk;
            e[b] = dense[static_cast<size_t>(perm[static_cast<size_t>(q)])];
        }
    }
}

// every branch's p-k iteration on the rotor `r` from (w[b], e[b])
std::vector<Branch> run_branches(const RotorMatrices& r, const RotorAero& aero, const std::vector<Strip>& strips,
                                 const PkOptions& options, int threads, const std::vector<double>& w,
                                 const std::vector<Pair>& e, int p) {
    std::vector<Branch> br(w.size());
    detail::parallel_for(w.size(), threads, [&](size_t b) {
        br[b] = iterate_branch(r, aero, strips, options, w[b], e[b], options.max_iter);
        br[b].root.start_mode = static_cast<int>(b) % p;
    });
    return br;
}

// the mistuned p-k of `rotor` from the reference (threads over branches)
MistunedPkResult solve(const MistunedRotor& rotor, const Reference& ref, const PkOptions& options, int threads) {
    const int nb = rotor.n_blades(), p = rotor.blades[0].n_modes(), n = nb * p;
    const RotorMatrices mats = assemble(rotor);
    const RotorAero& aero = *ref.table;
    std::vector<Pair> e0(static_cast<size_t>(n));
    for (size_t b = 0; b < e0.size(); ++b) e0[b] = Pair{ref.s0[b], ref.x0[b], nullptr};
    std::vector<double> w_start = ref.w0;
    std::vector<Pair> e_start = e0;
    const bool tuned = is_tuned(rotor);
    if (!tuned) dense_starts(mats, aero, ref, nb, p, w_start, e_start);
    std::vector<Branch> br = run_branches(mats, aero, rotor.strips, options, threads, w_start, e_start, p);
    MistunedPkResult res;
    res.collisions = restart_collisions(br, mats, aero, rotor.strips, options, ref, e_start);
    // a mistuned rotor's branches still lost or sharing a root: all again from the tuned starts
    // (and their restarts), kept if that leaves fewer problems
    if (n_problems(br) > 0 && !tuned) {
        std::vector<Branch> h = run_branches(mats, aero, rotor.strips, options, threads, ref.w0, e0, p);
        const int c = restart_collisions(h, mats, aero, rotor.strips, options, ref, e0);
        if (n_problems(h) < n_problems(br)) {
            for (size_t b = 0; b < h.size(); ++b) h[b].root.iterations += br[b].root.iterations;
            br = std::move(h);
            res.collisions += c;
        }
    }
    // still a branch lost or two on one root: continuation in the mistuning, M, K, C = R0 + t (R - R0)
    // from the tuned reference R0 (t = 0) to the rotor (t = 1) in 4 equal steps, each step's roots the
    // next step's starts, then the restarts again; kept if it leaves fewer problems (docs/flutter.md, "Mistuned rotors")
    if (n_problems(br) > 0) {
        const RotorMatrices m0 = assemble(tuned_rotor(BladeModel{ref.blade, rotor.strips}, nb));
        const int steps = 4;
        std::vector<double> w = ref.w0;
        std::vector<Pair> e = e0;
        std::vector<Branch> h;
        std::vector<int> its(static_cast<size_t>(n), 0);
        for (int i = 1; i <= steps; ++i) {
            const double t = double(i) / steps;
            const RotorMatrices mt{m0.m + t * (mats.m - m0.m), m0.k + t * (mats.k - m0.k), m0.c + t * (mats.c - m0.c)};
            h = run_branches(mt, aero, rotor.strips, options, threads, w, e, p);
            for (size_t b = 0; b < h.size(); ++b) {
                its[b] += h[b].root.iterations;
                if (h[b].root.converged) w[b] = h[b].w, e[b] = h[b].e;
            }
        }
        for (size_t b = 0; b < h.size(); ++b) h[b].root.iterations = its[b] + br[b].root.iterations;
        const int c = restart_collisions(h, mats, aero, rotor.strips, options, ref, e0);
        if (n_problems(h) < n_problems(br)) {
            br = std::move(h);
            res.collisions += c;
            res.continuation_steps = steps;
        }
    }
    // report what is left: a lost branch keeps its message; one on another's root names it
    for (size_t b = 0; b < br.size(); ++b)
        for (size_t a = 0; a < b; ++a)
            if (same_root(br[a], br[b])) {
                br[b].root.converged = false;
                br[b].root.message = "converged to the root of branch (wave " + std::to_string(a / p) + ", mode " +
                                     std::to_string(a % p) + ") after a restart";
                break;
            }
    // fixed-point scan of each branch (continuation of its eigenpair)
    if (options.scan != FixedPointScan::Off)
        detail::parallel_for(br.size(), threads, [&](size_t b) {
            Branch& x = br[b];
            if (!x.root.converged) return;
            const double lo = x.w * (1 - options.scan_width), hi = x.w * (1 + options.scan_width);
            std::vector<double> breaks;
            const Eigen::VectorXd content = wave_content(x.e.x, nb, p);
            for (int q = 0; q < nb; ++q)
                if (content(q) >= kScanContent)
                    for (double w : aero.resonances(static_cast<size_t>(q)))
                        if (w > lo && w < hi) breaks.push_back(w);
            std::sort(breaks.begin(), breaks.end());
            x.root.scanned = options.scan == FixedPointScan::Always || !breaks.empty();
            if (!x.root.scanned) return;
            auto eval = [&](double w, Pair& e, double& g) {
                Eigen::MatrixXcd kw, cw;
                try {
                    const Eigen::VectorXd c = wave_content(e.x, nb, p);
                    frozen_matrices(mats, aero, w, kw, cw, &c);
                } catch (const std::exception&) {
                    return false;
                }
                // far from a fixed point the sign of Im s - w is decided by the estimate (which
                // improves e's vector by one step); else the residual iteration, whose s is good to
                // about 1e-8 of |s| in a cluster of roots; Newton near a fixed point
                cdouble se;
                if (decisive_estimate(mats, kw, cw, e, w, 1e2 * options.tol * w, se) && se.imag() > 0) {
                    e.s = se;
                    g = se.imag();
                    return true;
                }
                if (!follow_cached(mats, kw, cw, e, 1e-10) || !(e.s.imag() > 0)) return false;
                if (std::abs(e.s.imag() - w) <= 1e2 * options.tol * w && !follow(mats, kw, cw, e, 1e-13)) return false;
                g = e.s.imag();
                return true;
            };
            const auto fps = detail::scan_fixed_points(eval, x.w, x.e, lo, hi, breaks, options.tol);
            if (fps.size() < 2) return;
            x.root.multiplicity = static_cast<int>(fps.size());
            size_t least = 0;
            double zmin = INFINITY;
            for (size_t j = 0; j < fps.size(); ++j) {
                x.root.fixed_points.push_back(fps[j].second.s);
                const double z = -fps[j].second.s.real() / std::abs(fps[j].second.s);
                if (z < zmin) zmin = z, least = j;
            }
            if (fps[least].first == x.w) return;
            Branch alt = iterate_branch(mats, aero, rotor.strips, options, fps[least].first, fps[least].second, 3);
            if (!alt.root.converged) return;
            alt.root.iterations += x.root.iterations;
            alt.root.start_mode = x.root.start_mode;
            alt.root.scanned = true;
            alt.root.multiplicity = x.root.multiplicity;
            alt.root.fixed_points = x.root.fixed_points;
            x = std::move(alt);
        });

    // sort by frequency; contents and summary
    std::vector<size_t> order(br.size());
    for (size_t b = 0; b < order.size(); ++b) order[b] = b;
    auto key = [&](size_t b) { return br[b].root.converged ? br[b].e.s.imag() : ref.s0[b].imag(); };
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
    res.n_blades = nb;
    res.n_modes = p;
    res.n_strips = static_cast<int>(rotor.strips.size());
    res.ibpa_content = Eigen::MatrixXd::Zero(n, nb);
    res.converged = true;
    std::ostringstream msg;
    int bad = 0;
    double zmin = INFINITY;
    for (size_t i = 0; i < order.size(); ++i) {
        Branch& x = br[order[i]];
        res.wave.push_back(static_cast<int>(order[i]) / p);
        const Eigen::VectorXcd& v = x.root.eigenvector.size() == n ? x.root.eigenvector : ref.x0[order[i]];
        res.ibpa_content.row(static_cast<Eigen::Index>(i)) = wave_content(v, nb, p).transpose();
        const PkRoot& q = x.root;
        res.iterations = std::max(res.iterations, q.iterations);
        if (std::isfinite(q.residual)) res.residual = std::max(res.residual, q.residual);
        if (q.multiplicity > 1) res.non_unique = true;
        if (q.converged && q.damping_ratio < zmin) zmin = q.damping_ratio, res.least_stable = static_cast<int>(i);
        if (!q.converged) {
            res.converged = false;
            if (bad++ < 5)
                msg << (bad > 1 ? "; " : "") << "branch (wave " << order[i] / p << ", mode " << order[i] % p
                    << "): " << q.message;
        }
        res.roots.push_back(std::move(x.root));
    }
    if (bad > 5) msg << "; ... (" << bad << " roots not converged)";
    res.message = msg.str();
    res.tuned = ref.tuned;
    return res;
}

BladeModel mean_blade(const MistunedRotor& rotor) {
    BladeModel b{rotor.blades[0], rotor.strips};
    const double nb = rotor.n_blades();
    b.structure.mass.setZero();
    b.structure.stiffness.setZero();
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(b.structure.mass.rows(), b.structure.mass.cols());
    bool damped = false;
    for (const auto& s : rotor.blades) {
        b.structure.mass += s.mass / nb;
        b.structure.stiffness += s.stiffness / nb;
        c += s.damping_or_zero() / nb;
        damped = damped || s.damping.size() != 0;
    }
    b.structure.damping = damped ? c : Eigen::MatrixXd();
    return b;
}

// range of the blades' structural frequencies relative to the mean blade's, over the modes
void frequency_spread(const MistunedRotor& rotor, const BladeModel& mean, double& lo, double& hi) {
    Eigen::VectorXcd s0, sj;
    Eigen::MatrixXcd v;
    structural_roots(mean.structure, s0, v);
    lo = 1.0, hi = 1.0;
    for (const auto& b : rotor.blades) {
        structural_roots(b, sj, v);
        for (int k = 0; k < s0.size(); ++k) {
            const double q = sj(k).imag() / s0(k).imag();
            lo = std::min(lo, q), hi = std::max(hi, q);
        }
    }
}

}  // namespace

void MistunedRotor::validate() const {
    require(!blades.empty(), "blades.size", ">= 1", 0.0);
    for (size_t j = 0; j < blades.size(); ++j) {
        try {
            blades[j].validate();
        } catch (const InvalidArgument& e) {
            throw InvalidArgument("blades[" + std::to_string(j) + "]: " + e.what());
        }
        if (blades[j].n_modes() != blades[0].n_modes())
            throw InvalidArgument("blades[" + std::to_string(j) + "] must have P = " +
                                  std::to_string(blades[0].n_modes()) + " modes as blades[0], got " +
                                  std::to_string(blades[j].n_modes()));
    }
    require(!strips.empty(), "strips.size", ">= 1", 0.0);
    for (size_t m = 0; m < strips.size(); ++m) strips[m].validate(static_cast<int>(m), blades[0].n_modes());
}

MistunedRotor tuned_rotor(const BladeModel& blade, int n_blades) {
    blade.validate();
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    return MistunedRotor{std::vector<StructuralModel>(static_cast<size_t>(n_blades), blade.structure), blade.strips};
}

MistunedRotor stiffness_mistuned_rotor(const BladeModel& blade, const std::vector<double>& epsilon) {
    blade.validate();
    require(!epsilon.empty(), "epsilon.size", ">= 1 (one entry per blade)", 0.0);
    MistunedRotor r;
    r.strips = blade.strips;
    for (size_t j = 0; j < epsilon.size(); ++j) {
        require(std::isfinite(epsilon[j]) && epsilon[j] > -1, "epsilon[" + std::to_string(j) + "]", "> -1",
                epsilon[j]);
        StructuralModel s = blade.structure;
        s.stiffness *= 1.0 + epsilon[j];
        r.blades.push_back(s);
    }
    return r;
}

double frequency_to_stiffness_mistuning(double delta) {
    require(std::isfinite(delta) && delta > -1, "delta", "> -1 (relative blade-frequency deviation)", delta);
    return (1.0 + delta) * (1.0 + delta) - 1.0;
}

MistunedRotor frequency_mistuned_rotor(const BladeModel& blade, const std::vector<double>& delta) {
    require(!delta.empty(), "delta.size", ">= 1 (one entry per blade)", 0.0);
    std::vector<double> eps(delta.size());
    for (size_t j = 0; j < delta.size(); ++j) {
        require(std::isfinite(delta[j]) && delta[j] > -1, "delta[" + std::to_string(j) + "]", "> -1", delta[j]);
        eps[j] = frequency_to_stiffness_mistuning(delta[j]);
    }
    return stiffness_mistuned_rotor(blade, eps);
}

std::vector<double> measured_frequency_mistuning(const BladeModel& blade, const std::vector<double>& f_hz,
                                                 int frequency_mode) {
    blade.validate();
    require(frequency_mode >= 0 && frequency_mode < blade.n_modes(), "frequency_mode", "in [0, P - 1]",
            frequency_mode);
    require(!f_hz.empty(), "blade_frequency_hz.size", ">= 1 (one entry per blade)", 0.0);
    Eigen::VectorXcd s0;
    Eigen::MatrixXcd v;
    structural_roots(blade.structure, s0, v);
    const double f0 = s0(frequency_mode).imag() / (2.0 * kPi);
    std::vector<double> delta(f_hz.size());
    for (size_t j = 0; j < f_hz.size(); ++j) {
        require(std::isfinite(f_hz[j]) && f_hz[j] > 0, "blade_frequency_hz[" + std::to_string(j) + "]", "> 0 [Hz]",
                f_hz[j]);
        delta[j] = f_hz[j] / f0 - 1.0;
    }
    return delta;
}

MistunedRotor measured_frequency_rotor(const BladeModel& blade, const std::vector<double>& f_hz, int frequency_mode) {
    return frequency_mistuned_rotor(blade, measured_frequency_mistuning(blade, f_hz, frequency_mode));
}

MistunedPkResult mistuned_pk(const MistunedRotor& rotor, const PkOptions& options, const AeroProvider& aero_in) {
    rotor.validate();
    options.validate();
    const AeroProvider aero = aero_in ? aero_in : linsub_aero();
    const BladeModel mean = mean_blade(rotor);
    double lo = 1, hi = 1;
    frequency_spread(rotor, mean, lo, hi);
    const auto ref = make_reference(mean, rotor.n_blades(), options, aero_in, aero, lo, hi);
    return solve(rotor, *ref, options, options.threads);
}

Eigen::MatrixXcd rotor_aero_matrix(const BladeModel& blade, int n_blades, double omega, const AeroProvider& aero_in,
                                   int threads) {
    blade.validate();
    require(n_blades >= 1, "n_blades", ">= 1", n_blades);
    require(std::isfinite(omega) && omega > 0, "omega", "> 0 [rad/s]", omega);
    require(threads >= 1, "threads", ">= 1", threads);
    const AeroProvider aero = aero_in ? aero_in : linsub_aero();
    const int p = blade.n_modes();
    const std::vector<double> sig = wave_ibpas(n_blades);
    Eigen::MatrixXcd l(n_blades * p, p);
    detail::parallel_for(static_cast<size_t>(n_blades), threads, [&](size_t n) {
        l.middleRows(static_cast<Eigen::Index>(n) * p, p) = generalized_aero_force(blade, omega, sig[n], aero);
    });
    return rotor::influence_coefficients(l);
}

void MistunedMonteCarloParams::validate() const {
    blade.validate();
    require(n_blades >= 2, "n_blades", ">= 2", n_blades);
    require(std::isfinite(frequency_std) && frequency_std >= 0 && frequency_std <= 0.2, "frequency_std",
            "in [0, 0.2]", frequency_std);
    require(std::isfinite(stiffness_std) && stiffness_std >= 0 && stiffness_std <= 0.4, "stiffness_std",
            "in [0, 0.4]", stiffness_std);
    require(samples >= 1, "samples", ">= 1", samples);
    require(threads >= 1, "threads", ">= 1", threads);
    if (stiffness_mistuning.size() != 0) {
        require(stiffness_mistuning.cols() == n_blades, "stiffness_mistuning.cols", "= n_blades",
                static_cast<double>(stiffness_mistuning.cols()));
        for (Eigen::Index i = 0; i < stiffness_mistuning.rows(); ++i)
            for (Eigen::Index j = 0; j < stiffness_mistuning.cols(); ++j) {
                const double e = stiffness_mistuning(i, j);
                require(std::isfinite(e) && e > -1,
                        "stiffness_mistuning[" + std::to_string(i) + ", " + std::to_string(j) + "]", "> -1", e);
            }
    }
    options.validate();
}

MistunedMonteCarloResult mistuned_monte_carlo(const MistunedMonteCarloParams& prm, const AeroProvider& aero_in) {
    prm.validate();
    const AeroProvider aero = aero_in ? aero_in : linsub_aero();
    const int nb = prm.n_blades;
    // the frequency factor's spread: 5 standard deviations of (1 + delta) sqrt(1 + epsilon)
    const bool given = prm.stiffness_mistuning.size() != 0;
    const double sd = std::sqrt(prm.frequency_std * prm.frequency_std + 0.25 * prm.stiffness_std * prm.stiffness_std);
    double lo = std::max(0.2, 1.0 - 5.0 * sd), hi = 1.0 + 5.0 * sd;
    if (given) {  // the patterns' own frequency factors sqrt(1 + epsilon)
        lo = std::sqrt(1.0 + prm.stiffness_mistuning.minCoeff());
        hi = std::sqrt(1.0 + prm.stiffness_mistuning.maxCoeff());
        lo = std::min(lo, 1.0), hi = std::max(hi, 1.0);
    }
    PkOptions o = prm.options;
    o.threads = prm.threads;
    const auto ref = make_reference(prm.blade, nb, o, aero_in, aero, lo, hi);
    o.threads = 1;
    MistunedMonteCarloResult out;
    const int ns = given ? static_cast<int>(prm.stiffness_mistuning.rows()) : prm.samples;
    out.least_damping_ratio = Eigen::VectorXd::Constant(ns, NAN);
    out.mode = Eigen::VectorXi::Constant(ns, -1);
    out.ibpa_content = Eigen::MatrixXd::Zero(ns, nb);
    out.eigenvalue = Eigen::VectorXcd::Constant(ns, cdouble(NAN, NAN));
    out.eigenvector = Eigen::MatrixXcd::Constant(ns, nb * prm.blade.n_modes(), cdouble(NAN, NAN));
    out.stiffness_mistuning = Eigen::MatrixXd::Zero(ns, nb);
    out.converged.assign(static_cast<size_t>(ns), 0);
    out.messages.assign(static_cast<size_t>(ns), std::string());
    if (prm.keep_roots) out.roots.resize(static_cast<size_t>(ns));
    out.threads_used = std::min(prm.threads, ns);
    detail::parallel_for(static_cast<size_t>(ns), prm.threads, [&](size_t s) {
        const auto u = static_cast<std::uint64_t>(s);
        std::vector<double> eps(static_cast<size_t>(nb));
        if (given) {
            for (int j = 0; j < nb; ++j) {
                eps[static_cast<size_t>(j)] = prm.stiffness_mistuning(static_cast<Eigen::Index>(s), j);
                out.stiffness_mistuning(static_cast<Eigen::Index>(s), j) = eps[static_cast<size_t>(j)];
            }
        } else {
            const Eigen::VectorXd d = rotor::random_mistuning(nb, prm.frequency_std, rotor::sample_seed(prm.seed, 2 * u));
            const Eigen::VectorXd e = rotor::random_mistuning(nb, prm.stiffness_std, rotor::sample_seed(prm.seed, 2 * u + 1));
            for (int j = 0; j < nb; ++j) {
                eps[static_cast<size_t>(j)] = (1.0 + d(j)) * (1.0 + d(j)) * (1.0 + e(j)) - 1.0;
                out.stiffness_mistuning(static_cast<Eigen::Index>(s), j) = eps[static_cast<size_t>(j)];
            }
        }
        try {
            MistunedPkResult r = solve(stiffness_mistuned_rotor(prm.blade, eps), *ref, o, 1);
            out.converged[s] = r.converged;
            out.messages[s] = r.message;
            if (r.least_stable >= 0) {
                const size_t i = static_cast<size_t>(r.least_stable);
                out.least_damping_ratio(static_cast<Eigen::Index>(s)) = r.roots[i].damping_ratio;
                out.mode(static_cast<Eigen::Index>(s)) = r.roots[i].start_mode;
                out.eigenvalue(static_cast<Eigen::Index>(s)) = r.roots[i].eigenvalue;
                if (r.roots[i].eigenvector.size() == out.eigenvector.cols())
                    out.eigenvector.row(static_cast<Eigen::Index>(s)) = r.roots[i].eigenvector.transpose();
                out.ibpa_content.row(static_cast<Eigen::Index>(s)) = r.ibpa_content.row(static_cast<Eigen::Index>(i));
            }
            if (prm.keep_roots) {
                r.tuned = PkResult();
                out.roots[s] = std::move(r);
            }
        } catch (const std::exception& ex) {
            out.messages[s] = ex.what();
        }
    });
    // the tuned rotor's least stable root, from the reference
    double zmin = INFINITY;
    for (int k = 0; k < prm.blade.n_modes(); ++k)
        for (int n = 0; n < nb; ++n) {
            const PkRoot& r = ref->tuned.root(n, k);
            if (r.converged && r.damping_ratio < zmin) zmin = r.damping_ratio, out.tuned_mode = k;
        }
    out.tuned_least_damping_ratio = std::isfinite(zmin) ? zmin : NAN;
    return out;
}

}  // namespace turboflutter::flutter
