#include "turboflutter/flutter/boundary.hpp"

#include "turboflutter/core/error.hpp"
#include "flutter/common.hpp"
#include "turboflutter/flutter/tracking.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

namespace turboflutter::flutter {

using turboflutter::detail::require;
using turboflutter::detail::to_string_prec;

BladeModel RotorBlade::model() const {
    BladeModel m;
    m.strips = rotor_strips(strips);
    m.structure = structure.at(strips.rpm);
    m.validate();
    return m;
}

SweepParameter parse_sweep_parameter(const std::string& name) {
    if (name == "velocity_scale") return SweepParameter::VelocityScale;
    if (name == "density_scale") return SweepParameter::DensityScale;
    if (name == "rpm") return SweepParameter::Rpm;
    if (name == "inflow_mach") return SweepParameter::InflowMach;
    if (name == "density") return SweepParameter::Density;
    throw InvalidArgument("parameter must be one of 'velocity_scale', 'density_scale', 'rpm', 'inflow_mach', "
                          "'density', got '" + name + "'");
}

ModelBuilder sweep_builder(const BladeModel& base, SweepParameter parameter) {
    if (parameter != SweepParameter::VelocityScale && parameter != SweepParameter::DensityScale)
        throw InvalidArgument("parameter must be 'velocity_scale' or 'density_scale' for a BladeModel sweep "
                              "('rpm', 'inflow_mach', 'density' need a RotorBlade)");
    base.validate();
    return [base, parameter](double p) {
        require(std::isfinite(p) && p > 0, "parameter", "finite and > 0 (a scale factor)", p);
        BladeModel m = base;
        for (auto& s : m.strips) {
            if (parameter == SweepParameter::VelocityScale) {
                s.velocity *= p;
                s.mach *= p;
            } else {
                s.density *= p;
            }
        }
        m.validate();
        return m;
    };
}

ModelBuilder sweep_builder(const RotorBlade& base, SweepParameter parameter) {
    if (parameter != SweepParameter::Rpm && parameter != SweepParameter::InflowMach &&
        parameter != SweepParameter::Density)
        throw InvalidArgument("parameter must be 'rpm', 'inflow_mach' or 'density' for a RotorBlade sweep");
    base.strips.validate();
    base.structure.validate();
    return [base, parameter](double p) {
        RotorBlade b = base;
        if (parameter == SweepParameter::Rpm) b.strips.rpm = p;
        if (parameter == SweepParameter::InflowMach) b.strips.inflow_mach = p;
        if (parameter == SweepParameter::Density) b.strips.density = p;
        return b.model();
    };
}

void BoundaryOptions::validate() const {
    pk.validate();
    require(std::isfinite(xtol) && xtol > 0 && xtol < 1, "xtol", "in (0, 1)", xtol);
    require(max_refine >= 1, "max_refine", ">= 1", max_refine);
    require(threads >= 1 && threads <= 1024, "threads", "in [1, 1024]", threads);
}

double BoundaryResult::critical_parameter() const {
    double best = NAN;
    for (const auto& c : crossings)
        if (c.direction > 0 && (std::isnan(best) || c.parameter < best)) best = c.parameter;
    return best;
}

namespace {

using detail::parallel_for;

// flutter_boundary: continuation chains of min(kMaxChain, n / kMinChains) (at least 1)
// consecutive sweep points, so that a sweep of n >= kMinChains points has at least kMinChains
// chains for the threads
constexpr size_t kMaxChain = 8;
constexpr size_t kMinChains = 8;

BladeModel build_at(const ModelBuilder& builder, double p) {
    try {
        return builder(p);
    } catch (const InvalidArgument& e) {
        throw InvalidArgument(e, "model builder at parameter = " + to_string_prec(p) + ": ");
    }
}

// Start frequencies [rad/s] at sweep point j from the points j0..j-1 of its chain: per IBPA and
// branch b (the root with start_mode b), the Lagrange extrapolation through the converged roots
// at up to three of the latest points (NaN where the latest one did not converge).
Eigen::MatrixXd continuation_start(const std::vector<PkResult>& sweep, const std::vector<double>& values, size_t j0,
                                   size_t j, size_t n_ibpa, int pm) {
    Eigen::MatrixXd start = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(n_ibpa), pm, NAN);
    for (int i = 0; i < static_cast<int>(n_ibpa); ++i)
        for (int b = 0; b < pm; ++b) {
            double xs[3], ws[3];
            int nq = 0;
            for (size_t q = j; q-- > j0 && nq < 3;) {
                const PkResult& prev = sweep[q];
                if (prev.n_modes != pm) break;
                const PkRoot* r = nullptr;
                for (int c = 0; c < pm; ++c)
                    if (prev.root(i, c).start_mode == b) r = &prev.root(i, c);
                if (r == nullptr || !r->converged) break;
                xs[nq] = values[q];
                ws[nq] = r->eigenvalue.imag();
                ++nq;
            }
            if (nq == 0) continue;
            double w = 0.0;
            for (int a = 0; a < nq; ++a) {
                double l = 1.0;
                for (int e = 0; e < nq; ++e)
                    if (e != a) l *= (values[j] - xs[e]) / (xs[a] - xs[e]);
                w += l * ws[a];
            }
            start(i, b) = (std::isfinite(w) && w > 0) ? w : ws[0];
        }
    return start;
}

struct Task {
    int ibpa_index, mode;
    size_t j;  // crossing between sweep points j and j+1
};

}  // namespace

BoundaryResult flutter_boundary(const ModelBuilder& builder, const std::vector<double>& values,
                                const std::vector<double>& ibpa, const BoundaryOptions& options_in,
                                const AeroProvider& aero_in) {
    options_in.validate();
    if (!builder) throw InvalidArgument("builder must be a callable (parameter -> BladeModel)");
    require(values.size() >= 2, "values.size", ">= 2", static_cast<double>(values.size()));
    for (size_t j = 0; j < values.size(); ++j)
        require(std::isfinite(values[j]), "values[" + std::to_string(j) + "]", "finite", values[j]);
    const double dir = values[1] > values[0] ? 1.0 : -1.0;
    for (size_t j = 1; j < values.size(); ++j)
        require(dir * (values[j] - values[j - 1]) > 0, "values[" + std::to_string(j) + "]",
                "strictly monotone (the sweep direction set by values[0], values[1])", values[j]);
    require(!ibpa.empty(), "ibpa.size", ">= 1", 0.0);
    const AeroProvider aero = aero_in ? aero_in : linsub_aero();
    PkOptions pko = options_in.pk;
    pko.threads = 1;
    pko.track = true;

    BoundaryResult res;
    res.parameter = values;
    res.sweep.resize(values.size());
    // Continuation along the sweep: chains of consecutive points (a layout fixed by the number of
    // points, so the results do not depend on the thread count) run in parallel; the
    // first point of a chain is solved with pk's own starting rule, each later one starts every
    // branch from the polynomial extrapolation (in the parameter) of the same branch's converged
    // frequencies at up to three earlier points of its chain.
    const size_t n_pts = values.size();
    const size_t chain_len = std::max<size_t>(1, std::min(kMaxChain, n_pts / kMinChains));
    const size_t n_chains = (n_pts + chain_len - 1) / chain_len;
    parallel_for(n_chains, options_in.threads, [&](size_t chain) {
        const size_t j0 = chain * chain_len, j1 = std::min(n_pts, j0 + chain_len);
        for (size_t j = j0; j < j1; ++j) {
            const BladeModel m = build_at(builder, values[j]);
            const int pm = m.n_modes();
            if (j == j0 || res.sweep[j - 1].n_modes != pm) {
                res.sweep[j] = pk(m, ibpa, pko, aero);
                continue;
            }
            const Eigen::MatrixXd start = continuation_start(res.sweep, values, j0, j, ibpa.size(), pm);
            PkResult r = pk(m, ibpa, pko, aero, start);
            if (!r.converged) {
                // a start that used up max_iter is not retried inside pk: solve the point again
                // with pk's own starts and keep the result with more converged roots
                PkResult own = pk(m, ibpa, pko, aero);
                const auto n_conv = [](const PkResult& x) {
                    return std::count_if(x.roots.begin(), x.roots.end(), [](const PkRoot& q) { return q.converged; });
                };
                if (n_conv(own) > n_conv(r)) r = std::move(own);
            }
            res.sweep[j] = std::move(r);
        }
    });
    track_sweep(res.sweep);
    const int p = res.sweep[0].n_modes;

    std::vector<Task> tasks;
    for (int i = 0; i < static_cast<int>(ibpa.size()); ++i)
        for (int k = 0; k < p; ++k)
            for (size_t j = 0; j + 1 < values.size(); ++j) {
                const PkRoot& a = res.sweep[j].root(i, k);
                const PkRoot& b = res.sweep[j + 1].root(i, k);
                if (!a.converged || !b.converged) continue;
                const double fa = a.eigenvalue.real(), fb = b.eigenvalue.real();
                if ((fa < 0 && fb >= 0) || (fa > 0 && fb <= 0)) tasks.push_back({i, k, j});
            }

    res.crossings.resize(tasks.size());
    parallel_for(tasks.size(), options_in.threads, [&](size_t t) {
        const Task& tk = tasks[t];
        Crossing c;
        c.ibpa_index = tk.ibpa_index;
        c.ibpa = ibpa[static_cast<size_t>(tk.ibpa_index)];
        c.mode = tk.mode;
        const PkRoot& ra = res.sweep[tk.j].root(tk.ibpa_index, tk.mode);
        const PkRoot& rb = res.sweep[tk.j + 1].root(tk.ibpa_index, tk.mode);
        double a = values[tk.j], b = values[tk.j + 1];
        double fa = ra.eigenvalue.real(), fb = rb.eigenvalue.real();
        c.direction = ((fb - fa) * (b - a) > 0) ? 1 : -1;
        const double width0 = std::abs(b - a);
        // reference eigenvectors: all P modes at the latest evaluated point
        Eigen::MatrixXcd ref(p, p);
        for (int k = 0; k < p; ++k) ref.col(k) = res.sweep[tk.j].root(tk.ibpa_index, k).eigenvector;
        // mass-weighted MAC (PkResult::mass_factor): compare L^T v
        Eigen::MatrixXcd ref_w = detail::mac_coordinates(res.sweep[tk.j].mass_factor, ref);
        PkRoot best = std::abs(fa) < std::abs(fb) ? ra : rb;
        double xbest = std::abs(fa) < std::abs(fb) ? a : b;
        int side = 0;
        c.converged = false;
        if (fb == 0.0) {
            best = rb;
            xbest = b;
            c.converged = true;
        }
        for (int it = 1; it <= options_in.max_refine && !c.converged; ++it) {
            double x = b - fb * (b - a) / (fb - fa);
            if (!std::isfinite(x) || (x - a) * (x - b) >= 0) x = 0.5 * (a + b);
            PkResult r = pk(build_at(builder, x), {c.ibpa}, pko, aero);
            c.iterations = it;
            const std::vector<int> perm = [&]() {
                Eigen::MatrixXcd cand(p, p);
                for (int k = 0; k < p; ++k) {
                    const auto& e = r.root(0, k).eigenvector;
                    cand.col(k) = (e.size() == p && e.allFinite()) ? Eigen::VectorXcd(e) : Eigen::VectorXcd::Zero(p);
                }
                return assign_max(mac_matrix(ref_w, detail::mac_coordinates(r.mass_factor, cand)));
            }();
            const PkRoot& rx = r.root(0, perm[static_cast<size_t>(tk.mode)]);
            if (!rx.converged) {
                c.message = "p-k not converged at parameter = " + to_string_prec(x) + ": " + rx.message;
                break;
            }
            for (int k = 0; k < p; ++k) ref.col(k) = r.root(0, perm[static_cast<size_t>(k)]).eigenvector;
            ref_w = detail::mac_coordinates(r.mass_factor, ref);
            const double fx = rx.eigenvalue.real();
            best = rx;
            xbest = x;
            if (fx == 0.0) {
                a = b = x;
                c.converged = true;
                break;
            }
            if ((fx > 0) == (fb > 0)) {  // x replaces b; a retained (Illinois: halve fa if retained twice)
                if (side == -1) fa *= 0.5;
                side = -1;
            } else {
                a = b;
                fa = fb;
                side = +1;
            }
            b = x;
            fb = fx;
            if (std::abs(b - a) <= options_in.xtol * width0 ||
                std::abs(fx) <= 1e-12 * std::abs(rx.eigenvalue)) {
                c.converged = true;
            }
        }
        if (!c.converged && c.message.empty())
            c.message = "bracket not reduced to xtol within max_refine = " + std::to_string(options_in.max_refine) +
                        " p-k solves";
        c.parameter = xbest;
        c.eigenvalue = best.eigenvalue;
        c.frequency_hz = best.frequency_hz;
        c.bracket_low = std::min(a, b);
        c.bracket_high = std::max(a, b);
        res.crossings[t] = c;
    });
    std::stable_sort(res.crossings.begin(), res.crossings.end(),
                     [](const Crossing& x, const Crossing& y) { return x.parameter < y.parameter; });

    res.converged = true;
    std::ostringstream msg;
    for (size_t j = 0; j < res.sweep.size(); ++j)
        if (!res.sweep[j].converged) {
            res.converged = false;
            msg << "sweep point " << j << " (parameter " << to_string_prec(values[j]) << "): " << res.sweep[j].message
                << "; ";
        }
    for (const auto& c : res.crossings)
        if (!c.converged) {
            res.converged = false;
            msg << "crossing ibpa " << to_string_prec(c.ibpa) << " mode " << c.mode << ": " << c.message << "; ";
        }
    res.message = msg.str();
    return res;
}

}  // namespace turboflutter::flutter
