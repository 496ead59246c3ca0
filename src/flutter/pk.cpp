#include "turboflutter/flutter/pk.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/core/interrupt.hpp"
#include "flutter/common.hpp"
#include "turboflutter/flutter/tracking.hpp"
#include "core/constants.hpp"
#include "fixed_points.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <sstream>
#include <thread>

namespace turboflutter::flutter {

using turboflutter::detail::require;
using turboflutter::detail::to_string_prec;

namespace {

using ::turboflutter::detail::kPi;
// pk(): the first pass solves every kSeedStride-th of the sorted IBPAs from the structural roots
// (a power of 2; each later pass halves the spacing)
constexpr size_t kSeedStride = 4;


}  // namespace

void PkOptions::validate() const {
    require(std::isfinite(tol) && tol > 0 && tol < 1, "tol", "in (0, 1)", tol);
    require(max_iter >= 1, "max_iter", ">= 1", max_iter);
    require(threads >= 1 && threads <= 1024, "threads", "in [1, 1024]", threads);
    require(std::isfinite(scan_width) && scan_width > 0 && scan_width < 0.5, "scan_width", "in (0, 0.5)", scan_width);
}

Eigen::MatrixXcd PkResult::eigenvalues() const {
    Eigen::MatrixXcd e(static_cast<Eigen::Index>(ibpa.size()), n_modes);
    for (size_t i = 0; i < ibpa.size(); ++i)
        for (int k = 0; k < n_modes; ++k) e(static_cast<Eigen::Index>(i), k) = root(static_cast<int>(i), k).eigenvalue;
    return e;
}

void frozen_roots(const StructuralModel& structure, const Eigen::MatrixXcd& aero_force, double omega,
                  Eigen::VectorXcd& eigenvalues, Eigen::MatrixXcd& eigenvectors) {
    const Eigen::Index p = structure.mass.rows();
    Eigen::MatrixXd k_ae = structure.stiffness;
    Eigen::MatrixXd c_ae = structure.damping_or_zero();
    if (aero_force.size() != 0) {
        k_ae -= aero_force.real();
        c_ae -= aero_force.imag() / omega;
    }
    // balanced first-order form (detail::balanced_state_matrix): the same eigenvalues as
    // [[0, I], [-M^-1 K, -M^-1 C]] (K and C here include the aerodynamic parts), to near machine
    // precision also for kHz modes with disparate modal masses
    const Eigen::MatrixXd lower = Eigen::LLT<Eigen::MatrixXd>(structure.mass).matrixL();
    const Eigen::MatrixXd state = detail::balanced_state_matrix(lower, k_ae, c_ae);
    // overflowed products (e.g. a stiffness of 1e300 over a mass of 1e-10) never reach the solver
    if (!state.allFinite() || !(state.cwiseAbs().maxCoeff() <= 1e300))
        throw std::runtime_error("the state matrix M^-1 (K - Re A), M^-1 (C - Im A / w) overflows (entries beyond "
                                 "1e300 or non-finite at w = " + to_string_prec(omega) + " rad/s): rescale the model");
    Eigen::EigenSolver<Eigen::MatrixXd> es(state, true);
    if (es.info() != Eigen::Success) throw std::runtime_error("eigenvalue solver of the state matrix failed");
    eigenvalues = es.eigenvalues();
    eigenvectors.resize(p, 2 * p);
    for (Eigen::Index j = 0; j < 2 * p; ++j)
        eigenvectors.col(j) = detail::modal_from_balanced(lower, es.eigenvectors().col(j).head(p));
}

void structural_roots(const StructuralModel& structure, Eigen::VectorXcd& eigenvalues,
                      Eigen::MatrixXcd& eigenvectors) {
    structure.validate();
    const int p = structure.n_modes();
    Eigen::VectorXcd ev;
    Eigen::MatrixXcd vec;
    try {
        frozen_roots(structure, Eigen::MatrixXcd(), 1.0, ev, vec);
    } catch (const std::runtime_error&) {
        throw InvalidArgument("structure: mass^-1 stiffness (and mass^-1 damping) must stay within 1e300 (the "
                              "squared structural frequencies overflow): rescale mass, stiffness and damping");
    }
    std::vector<int> idx;
    for (int j = 0; j < ev.size(); ++j)
        if (ev(j).imag() > 1e-12 * std::abs(ev(j))) idx.push_back(j);
    if (static_cast<int>(idx.size()) < p)
        throw InvalidArgument("structure must have P = " + std::to_string(p) +
                              " oscillatory (under-damped) modes with the aerodynamics off, found " +
                              std::to_string(idx.size()) + " (check that stiffness is positive definite)");
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return ev(a).imag() < ev(b).imag(); });
    eigenvalues.resize(p);
    eigenvectors.resize(p, p);
    for (int k = 0; k < p; ++k) {
        eigenvalues(k) = ev(idx[static_cast<size_t>(k)]);
        eigenvectors.col(k) = vec.col(idx[static_cast<size_t>(k)]);
    }
}

Eigen::MatrixXcd generalized_aero_force(const BladeModel& model, double omega, double ibpa, const AeroProvider& aero) {
    const Eigen::Index p = model.n_modes();
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(p, p);
    for (int m = 0; m < model.n_strips(); ++m) {
        const Strip& s = model.strips[static_cast<size_t>(m)];
        const double lambda = omega * s.chord / s.velocity;
        const Eigen::Matrix2cd cb = aero(s, m, lambda, ibpa);
        if (!cb.allFinite())
            throw std::runtime_error("aerodynamic provider returned non-finite coefficients for strip " +
                                     std::to_string(m) + " at lambda = " + to_string_prec(lambda));
        const Eigen::Matrix2cd q = strip_force_matrix(s, cb, lambda);
        const Eigen::MatrixXcd u = s.mode_shape.cast<cdouble>();
        a.noalias() += s.span * (u.transpose() * q * u);
    }
    return a;
}

namespace {

void check_branch(const BladeModel& model, int branch, const Eigen::VectorXcd& s0, const Eigen::MatrixXcd& v0) {
    const int p = model.n_modes();
    if (branch < 0 || branch >= p || s0.size() != p || v0.rows() != p || v0.cols() != p)
        throw InvalidArgument("pk_root: branch must be in [0, P) and the structural roots must have P entries");
}

// iterate_root without the last step: an unconverged root still holds its last iterate
PkRoot iterate_root_last(const BladeModel& model, double ibpa, int branch, const Eigen::MatrixXcd& v0,
                         const PkOptions& options, const AeroProvider& aero, double start_omega, int max_iter,
                         double* omega_out, const AeroProvider* start_aero) {
    const int p = model.n_modes();
    if (omega_out) *omega_out = NAN;
    PkRoot root;
    const int n_strips = model.n_strips();
    auto lambdas = [&](double w) {
        Eigen::VectorXd l(n_strips);
        for (int m = 0; m < n_strips; ++m)
            l(m) = w * model.strips[static_cast<size_t>(m)].chord / model.strips[static_cast<size_t>(m)].velocity;
        return l;
    };
    double omega = start_omega;
    if (!(omega > 0) || !std::isfinite(omega)) {
        root.message = "starting frequency is not positive and finite (w = " + to_string_prec(omega) + ")";
        return root;
    }
    detail::FrequencyIteration step(options.secant);
    Eigen::VectorXcd ev;
    Eigen::MatrixXcd vec;
    // coordinates of the mass-weighted MAC (PkResult::mass_factor): L^T q
    const Eigen::MatrixXd wf = detail::mass_factor(model.structure.mass);
    const Eigen::MatrixXcd v0w = detail::mac_coordinates(wf, v0);
    // the first solve from a rough start with the coarse start provider (PkOptions::start_aero);
    // when it fails (an error, or no root for this branch) that solve is redone with `aero`
    bool use_start = start_aero != nullptr && *start_aero;
    for (int it = 1; it <= max_iter; ++it) {
        check_interrupt();
        const bool coarse = it == 1 && use_start;
        try {
            const Eigen::MatrixXcd a = generalized_aero_force(model, omega, ibpa, coarse ? *start_aero : aero);
            frozen_roots(model.structure, a, omega, ev, vec);
        } catch (const std::exception& e) {
            if (coarse) {
                use_start = false;
                --it;
                continue;
            }
            root.iterations = it;
            root.converged = false;
            root.message = std::string("aerodynamics/eigen-solve failed at iteration ") + std::to_string(it) +
                           " (w = " + to_string_prec(omega) + " rad/s): " + e.what();
            return root;
        }
        std::vector<int> osc;
        for (int j = 0; j < ev.size(); ++j)
            if (ev(j).imag() > 1e-12 * std::abs(ev(j))) osc.push_back(j);
        std::stable_sort(osc.begin(), osc.end(), [&](int a, int b) { return ev(a).imag() < ev(b).imag(); });
        int best = -1;
        const int n_osc = static_cast<int>(osc.size());
        if (n_osc == p && options.selection == RootSelection::Frequency) {
            best = osc[static_cast<size_t>(branch)];
        } else if (n_osc > 0) {
            // one-to-one MAC assignment of the oscillatory roots to the structural modes; when
            // some roots are not oscillatory (a pair went real, e.g. beyond a flutter point), the
            // branches assigned to the zero columns have no root and fail below
            Eigen::MatrixXcd cand = Eigen::MatrixXcd::Zero(p, p);
            for (int k = 0; k < std::min(n_osc, p); ++k) cand.col(k) = vec.col(osc[static_cast<size_t>(k)]);
            const int col = assign_max(mac_matrix(v0w, detail::mac_coordinates(wf, cand)))[static_cast<size_t>(branch)];
            best = col < n_osc ? osc[static_cast<size_t>(col)] : -1;
        }
        if (best < 0 && coarse) {
            use_start = false;
            --it;
            continue;
        }
        root.iterations = it;
        if (best < 0) {
            root.converged = false;
            root.message = "only " + std::to_string(osc.size()) + " of P = " + std::to_string(p) +
                           " roots are oscillatory (Im s > 0) at iteration " + std::to_string(it) + " (w = " +
                           to_string_prec(omega) + " rad/s), none of them matching this branch (MAC)";
            return root;
        }
        const std::complex<double> s = ev(best);
        const double g = s.imag();
        const double r = g - omega;
        root.eigenvalue = s;
        root.damping_ratio = -s.real() / std::abs(s);
        root.frequency_hz = g / (2.0 * kPi);
        root.reduced_frequency = lambdas(omega);
        root.eigenvector = vec.col(best);
        root.residual = std::abs(r) / omega;
        if (std::abs(r) <= options.tol * omega && !coarse) {
            root.converged = true;
            root.message.clear();
            if (omega_out) *omega_out = omega;
            return root;
        }
        omega = step.next(omega, g, !coarse);
    }
    root.converged = false;
    root.message = "p-k iteration not converged after max_iter = " + std::to_string(options.max_iter) +
                   " eigen-solves (relative frequency residual " + to_string_prec(root.residual) + ", tol " +
                   to_string_prec(options.tol) + ")";
    return root;
}

// The p-k iteration of branch `branch` from the frequency `start_omega`, at most `max_iter`
// eigen-solves; *omega_out receives the frequency of the last solve when it converged (else NAN).
// A root that does not converge has NaN values and no vectors (PkRoot); its message keeps the
// last iterate.
PkRoot iterate_root(const BladeModel& model, double ibpa, int branch, const Eigen::MatrixXcd& v0,
                    const PkOptions& options, const AeroProvider& aero, double start_omega, int max_iter,
                    double* omega_out, const AeroProvider* start_aero = nullptr) {
    PkRoot root = iterate_root_last(model, ibpa, branch, v0, options, aero, start_omega, max_iter, omega_out,
                                    start_aero);
    if (root.converged || std::isnan(root.eigenvalue.real())) return root;
    root.message += " (last iterate s = " + to_string_prec(root.eigenvalue.real()) + " + " +
                    to_string_prec(root.eigenvalue.imag()) + "i 1/s, not returned)";
    root.eigenvalue = {NAN, NAN};
    root.damping_ratio = root.frequency_hz = NAN;
    root.reduced_frequency.resize(0);
    root.eigenvector.resize(0);
    return root;
}

// Branch `branch` from `start_omega` (the structural frequency when NAN); a seeded start that does
// not converge within its budget falls back to the structural start with the eigen-solves left.
PkRoot solve_root(const BladeModel& model, double ibpa, int branch, const Eigen::VectorXcd& s0,
                  const Eigen::MatrixXcd& v0, const PkOptions& options, const AeroProvider& aero,
                  double start_omega, double* omega_out, const AeroProvider* start_aero) {
    const double w_struct = s0(branch).imag();
    if (!(w_struct > 0) || !std::isfinite(w_struct)) {
        if (omega_out) *omega_out = NAN;
        PkRoot root;
        root.message = "starting root is not oscillatory (Im s = " + to_string_prec(w_struct) + ")";
        return root;
    }
    if (std::isnan(start_omega))
        return iterate_root(model, ibpa, branch, v0, options, aero, w_struct, options.max_iter, omega_out, start_aero);
    PkRoot seeded =
        iterate_root(model, ibpa, branch, v0, options, aero, start_omega, options.max_iter, omega_out, start_aero);
    if (seeded.converged || seeded.iterations >= options.max_iter) return seeded;
    PkRoot root = iterate_root(model, ibpa, branch, v0, options, aero, w_struct,
                               options.max_iter - seeded.iterations, omega_out, start_aero);
    root.iterations += seeded.iterations;
    if (!root.converged)
        root.message = "started from the structural root after the start at w = " + to_string_prec(start_omega) +
                       " rad/s (from the neighbouring IBPAs, or given) failed (" + seeded.message + "): " +
                       root.message;
    return root;
}

}  // namespace

PkRoot pk_root(const BladeModel& model, double ibpa, int branch, const Eigen::VectorXcd& s0,
               const Eigen::MatrixXcd& v0, const PkOptions& options, const AeroProvider& aero) {
    check_branch(model, branch, s0, v0);
    return solve_root(model, ibpa, branch, s0, v0, options, aero, NAN, nullptr,
                      options.start_aero ? &options.start_aero : nullptr);
}

PkRoot pk_root(const BladeModel& model, double ibpa, int branch, const Eigen::VectorXcd& s0,
               const Eigen::MatrixXcd& v0, const PkOptions& options, const AeroProvider& aero,
               double start_frequency) {
    check_branch(model, branch, s0, v0);
    return iterate_root(model, ibpa, branch, v0, options, aero, start_frequency, options.max_iter, nullptr);
}

namespace {

PkResult pk_impl(const BladeModel& model, const std::vector<double>& ibpa, const PkOptions& options,
                 const AeroProvider& aero_in, const Eigen::MatrixXd* start) {
    model.validate();
    options.validate();
    require(!ibpa.empty(), "ibpa.size", ">= 1", 0.0);
    for (size_t i = 0; i < ibpa.size(); ++i)
        turboflutter::detail::require_angle(std::isfinite(ibpa[i]), "ibpa[" + std::to_string(i) + "]", "finite",
                                            ibpa[i]);
    if (start != nullptr) {
        if (start->rows() != static_cast<Eigen::Index>(ibpa.size()) || start->cols() != model.n_modes())
            throw InvalidArgument("start_frequency must have shape (n_ibpa, P) = (" + std::to_string(ibpa.size()) +
                                  ", " + std::to_string(model.n_modes()) + "), got (" +
                                  std::to_string(start->rows()) + ", " + std::to_string(start->cols()) + ")");
        for (Eigen::Index i = 0; i < start->rows(); ++i)
            for (Eigen::Index k = 0; k < start->cols(); ++k) {
                const double w = (*start)(i, k);
                if (!std::isnan(w))
                    turboflutter::detail::require_angular_frequency(
                        std::isfinite(w) && w > 0, "start_frequency[" + std::to_string(i) + ", " + std::to_string(k) + "]",
                        "> 0 and finite, or NaN for the default start", w);
            }
    }
    const AeroProvider aero = aero_in ? aero_in : linsub_aero();
    // the first solve of a root from the structural or the neighbours' start (PkOptions::start_aero)
    const AeroProvider start_aero = options.start_aero ? options.start_aero : aero_in ? AeroProvider() : linsub_start_aero();
    Eigen::VectorXcd s0;
    Eigen::MatrixXcd v0;
    structural_roots(model.structure, s0, v0);

    PkResult res;
    res.ibpa = ibpa;
    res.mass_factor = detail::mass_factor(model.structure.mass);
    res.n_modes = model.n_modes();
    res.n_strips = model.n_strips();
    const int p = res.n_modes;
    const size_t n_tasks = ibpa.size() * static_cast<size_t>(p);
    res.roots.resize(n_tasks);

    // The distinct IBPAs sorted by their value wrapped to [-pi, pi] (ties: by the value, then the
    // sign of a zero) form a circle of n positions.  The first pass solves every `stride`-th
    // position from the structural roots, each later pass the positions halfway between those of
    // the passes before, started by interpolation between the nearest positions of earlier passes
    // on either side (pk.hpp).  The passes depend on the IBPA values only, not on the order of the
    // request or the thread count, and a repeated IBPA is solved once.
    const auto wrapped = [](double x) { return std::remainder(x, 2.0 * kPi); };
    const auto before = [&](double a, double b) {
        const double wa = wrapped(a), wb = wrapped(b);
        if (wa != wb) return wa < wb;
        if (a != b) return a < b;
        return std::signbit(a) && !std::signbit(b);
    };
    std::vector<double> uniq(ibpa);
    std::sort(uniq.begin(), uniq.end(), before);
    const auto same = [&](double a, double b) { return !before(a, b) && !before(b, a); };
    uniq.erase(std::unique(uniq.begin(), uniq.end(), same), uniq.end());
    const size_t n = uniq.size();
    size_t stride = 1;
    while (stride < kSeedStride && 2 * stride <= n) stride *= 2;
    std::vector<int> pass_of(n, 0);
    int n_pass = 1;
    for (size_t h = stride; h > 1; h /= 2) ++n_pass;
    for (size_t i = 0; i < n; ++i)
        for (size_t h = stride; i % h != 0; h /= 2) ++pass_of[i];
    const size_t up = static_cast<size_t>(p);
    std::vector<PkRoot> solved(n * up);
    std::vector<double> omega(n * up, NAN);  // converged frequencies (NAN: not converged)

    // start of position i, branch k after the first pass: linear interpolation in the wrapped IBPA
    // between the nearest earlier-pass positions on either side when both converged, the one that
    // converged otherwise, else NAN (the structural start)
    auto seed = [&](size_t i, int k) {
        double w[2], d[2];
        for (int side = 0; side < 2; ++side) {
            w[side] = NAN, d[side] = 0.0;
            for (size_t step = 1; step < n; ++step) {
                const size_t j = side == 0 ? (i + n - step) % n : (i + step) % n;
                if (pass_of[j] >= pass_of[i]) continue;
                w[side] = omega[j * up + static_cast<size_t>(k)];
                double dist = side == 0 ? wrapped(uniq[i]) - wrapped(uniq[j]) : wrapped(uniq[j]) - wrapped(uniq[i]);
                if (side == 0 ? j > i : j < i) dist += 2.0 * kPi;  // across the wrap
                d[side] = std::max(dist, 0.0);
                break;
            }
        }
        if (std::isnan(w[0])) return w[1];
        if (std::isnan(w[1])) return w[0];
        const double a = d[0] + d[1] > 0 ? d[1] / (d[0] + d[1]) : 0.5;  // weight of the lower side
        return a * w[0] + (1.0 - a) * w[1];
    };
    // given starts (the first requested occurrence of each distinct IBPA): solved in the first
    // pass; the others follow the passes above
    std::vector<double> given(n * up, NAN);
    if (start != nullptr)
        for (size_t r = ibpa.size(); r-- > 0;) {
            const size_t u = static_cast<size_t>(std::lower_bound(uniq.begin(), uniq.end(), ibpa[r], before) - uniq.begin());
            for (size_t k = 0; k < up; ++k) given[u * up + k] = (*start)(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k));
        }
    for (int pass = 0; pass < n_pass; ++pass) {
        std::vector<size_t> tasks;
        for (size_t i = 0; i < n; ++i)
            for (size_t k = 0; k < up; ++k) {
                const bool has_start = !std::isnan(given[i * up + k]);
                if ((has_start ? 0 : pass_of[i]) == pass) tasks.push_back(i * up + k);
            }
        detail::parallel_for(tasks.size(), options.threads, [&](size_t q) {
            const size_t t = tasks[q];
            const size_t i = t / up;
            const int k = static_cast<int>(t % up);
            const bool is_given = !std::isnan(given[t]);
            const double w0 = is_given ? given[t] : pass == 0 ? NAN : seed(i, k);
            PkRoot r = solve_root(model, uniq[i], k, s0, v0, options, aero, w0, &omega[t],
                                  !is_given && start_aero ? &start_aero : nullptr);
            r.start_mode = k;
            solved[t] = std::move(r);
        });
    }
    // several fixed points of a branch (docs/flutter.md, "Non-unique p-k roots"): the least stable one, all listed
    detail::scan_pk_branches(model, uniq, solved, s0, v0, options, aero);
    for (size_t i = 0; i < ibpa.size(); ++i) {
        const auto it = std::lower_bound(uniq.begin(), uniq.end(), ibpa[i], before);
        const size_t u = static_cast<size_t>(it - uniq.begin());
        for (size_t k = 0; k < up; ++k) res.roots[i * up + k] = solved[u * up + k];
    }

    if (options.track) track_ibpa(res, v0);

    // flag branches that converged onto the same root
    for (size_t i = 0; i < ibpa.size(); ++i)
        for (int a = 0; a < p; ++a)
            for (int b = a + 1; b < p; ++b) {
                PkRoot& ra = res.root(static_cast<int>(i), a);
                PkRoot& rb = res.root(static_cast<int>(i), b);
                if (ra.converged && rb.converged &&
                    std::abs(ra.eigenvalue - rb.eigenvalue) <= 1e-6 * std::abs(ra.eigenvalue)) {
                    const std::string note = "branches started from structural modes " +
                                             std::to_string(ra.start_mode) + " and " + std::to_string(rb.start_mode) +
                                             " converged to the same root";
                    ra.message = note;
                    rb.message = note;
                }
            }

    res.converged = true;
    std::ostringstream msg;
    int n_bad = 0;
    for (size_t i = 0; i < ibpa.size(); ++i)
        for (int k = 0; k < p; ++k) {
            const PkRoot& r = res.root(static_cast<int>(i), k);
            res.iterations = std::max(res.iterations, r.iterations);
            if (std::isfinite(r.residual)) res.residual = std::max(res.residual, r.residual);
            if (r.multiplicity > 1) res.non_unique = true;
            if (!r.converged) {
                res.converged = false;
                if (n_bad < 5)
                    msg << (n_bad ? "; " : "") << "ibpa[" << i << "] mode " << k << ": " << r.message;
                ++n_bad;
            }
        }
    if (n_bad > 5) msg << "; ... (" << n_bad << " roots not converged)";
    res.message = msg.str();
    return res;
}

}  // namespace

PkResult pk(const BladeModel& model, const std::vector<double>& ibpa, const PkOptions& options,
            const AeroProvider& aero) {
    return pk_impl(model, ibpa, options, aero, nullptr);
}

PkResult pk(const BladeModel& model, const std::vector<double>& ibpa, const PkOptions& options,
            const AeroProvider& aero, const Eigen::Ref<const Eigen::MatrixXd>& start_frequency) {
    const Eigen::MatrixXd start = start_frequency;
    return pk_impl(model, ibpa, options, aero, &start);
}

}  // namespace turboflutter::flutter
