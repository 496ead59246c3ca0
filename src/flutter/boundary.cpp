#include "turboflutter/flutter/boundary.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/core/interrupt.hpp"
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

namespace {

// the onset crossing of lowest parameter (nullptr if none)
const Crossing* critical_crossing(const std::vector<Crossing>& crossings) {
    const Crossing* best = nullptr;
    for (const auto& c : crossings)
        if (c.direction > 0 && (best == nullptr || c.parameter < best->parameter)) best = &c;
    return best;
}

}  // namespace

double BoundaryResult::critical_parameter() const {
    const Crossing* c = critical_crossing(crossings);
    return c ? c->parameter : NAN;
}

bool BoundaryResult::critical_converged() const {
    const Crossing* c = critical_crossing(crossings);
    return c != nullptr && c->converged;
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

// The p-k result of a sweep point that failed (model or solver error): every root NaN and not
// converged, with the message.
PkResult failed_point(const std::vector<double>& ibpa, int n_modes, int n_strips, const std::string& message) {
    PkResult r;
    r.ibpa = ibpa;
    r.n_modes = n_modes;
    r.n_strips = n_strips;
    r.roots.resize(ibpa.size() * static_cast<size_t>(n_modes));
    for (size_t q = 0; q < r.roots.size(); ++q) {
        r.roots[q].start_mode = static_cast<int>(q % static_cast<size_t>(n_modes));
        r.roots[q].message = message;
    }
    r.converged = false;
    r.residual = NAN;
    r.message = message;
    return r;
}

// Column k: the eigenvector of root (i, k) of r where it has one of length P (finite), else
// column k of `fallback` (P x P): a root that failed before its first eigen-solve has none.
Eigen::MatrixXcd root_vectors(const PkResult& r, int i, const Eigen::MatrixXcd& fallback) {
    Eigen::MatrixXcd v = fallback;
    for (int k = 0; k < r.n_modes; ++k) {
        const auto& e = r.root(i, k).eigenvector;
        if (e.size() == v.rows() && e.allFinite()) v.col(k) = e;
    }
    return v;
}

// A message of at most kMaxLines lines, one per entry, then the count of the others.
class BoundedLines {
public:
    explicit BoundedLines(std::string what) : what_(std::move(what)) {}
    void add(const std::string& line) {
        if (lines_.size() < kMaxLines) lines_.push_back(line);
        ++count_;
    }
    size_t count() const { return count_; }
    void write(std::ostringstream& out) const {
        for (const auto& l : lines_) out << (out.tellp() > 0 ? "\n" : "") << l;
        if (count_ > lines_.size())
            out << (out.tellp() > 0 ? "\n" : "") << "... and " << count_ - lines_.size() << " more " << what_
                << " (" << count_ << " in all)";
    }

private:
    static constexpr size_t kMaxLines = 10;
    std::string what_;
    std::vector<std::string> lines_;
    size_t count_ = 0;
};

// The message of an exception that stops one sweep point (InvalidArgument, a solver error).
std::string point_error(double p, const std::exception& e) {
    std::string m = e.what();
    std::replace(m.begin(), m.end(), '\n', ' ');
    const std::string prefix = "model builder at parameter = ";
    if (m.compare(0, prefix.size(), prefix) == 0) return m;
    return "parameter = " + to_string_prec(p) + ": " + m;
}

struct Task {
    int ibpa_index, mode;
    size_t ja, jb;  // crossing between sweep points ja < jb (converged roots, none converged between)
};

}  // namespace

BoundaryResult flutter_boundary(const ModelBuilder& builder, const std::vector<double>& values,
                                const std::vector<double>& ibpa, const BoundaryOptions& options_in,
                                const AeroProvider& aero_in) {
    options_in.validate();
    if (!builder) throw InvalidArgument("builder must be a callable (parameter -> BladeModel)");
    require(values.size() >= 2, "values.size", ">= 2", static_cast<double>(values.size()));
    require(values.size() <= kMaxSweepPoints, "values.size", "<= " + std::to_string(kMaxSweepPoints),
            static_cast<double>(values.size()));
    for (size_t j = 0; j < values.size(); ++j)
        require(std::isfinite(values[j]), "values[" + std::to_string(j) + "]", "finite", values[j]);
    const double dir = values[1] > values[0] ? 1.0 : -1.0;
    for (size_t j = 1; j < values.size(); ++j)
        require(dir * (values[j] - values[j - 1]) > 0, "values[" + std::to_string(j) + "]",
                "strictly monotone (the sweep direction set by values[0], values[1])", values[j]);
    require(!ibpa.empty(), "ibpa.size", ">= 1", 0.0);
    for (size_t i = 0; i < ibpa.size(); ++i)
        require(std::isfinite(ibpa[i]), "ibpa[" + std::to_string(i) + "]", "finite (radians)", ibpa[i]);
    const AeroProvider aero = aero_in ? aero_in : linsub_aero();
    PkOptions pko = options_in.pk;
    pko.threads = 1;
    pko.track = true;

    const size_t n_pts = values.size();
    BoundaryResult res;
    res.parameter = values;
    res.sweep.resize(n_pts);
    res.point_failed.assign(n_pts, false);
    res.point_messages.assign(n_pts, std::string());

    // Every model first (before any p-k): a value where the builder refuses (a station at M >= 1,
    // an rpm outside the structural table, ...) is a failed point, recorded with its message;
    // the others are computed.  Every model must have the same number of modes.
    std::vector<BladeModel> models(n_pts);
    int p = -1, n_strips = 0;
    for (size_t j = 0; j < n_pts; ++j) {
        check_interrupt();
        try {
            models[j] = build_at(builder, values[j]);
        } catch (const InvalidArgument& e) {
            res.point_failed[j] = true;
            res.point_messages[j] = point_error(values[j], e);
            continue;
        }
        if (p < 0) {
            p = models[j].n_modes();
            n_strips = models[j].n_strips();
        } else if (models[j].n_modes() != p) {
            throw InvalidArgument("model builder at parameter = " + to_string_prec(values[j]) + ": the model has " +
                                  std::to_string(models[j].n_modes()) + " modes, the one at parameter = " +
                                  to_string_prec(values[0]) + " has " + std::to_string(p) +
                                  " (every sweep point must have the same modes)");
        }
    }
    if (p < 0) {
        std::ostringstream all;
        BoundedLines lines("invalid sweep points");
        for (size_t j = 0; j < n_pts; ++j) lines.add(res.point_messages[j]);
        lines.write(all);
        throw InvalidArgument("the model is invalid at every sweep point:\n" + all.str());
    }

    // Continuation along the sweep: chains of consecutive points (a layout fixed by the number of
    // points, so the results do not depend on the thread count) run in parallel; the
    // first point of a chain is solved with pk's own starting rule, each later one starts every
    // branch from the polynomial extrapolation (in the parameter) of the same branch's converged
    // frequencies at up to three earlier points of its chain.  A point whose p-k throws (a solver
    // error) is recorded as failed and the chain goes on.
    const size_t chain_len = std::max<size_t>(1, std::min(kMaxChain, n_pts / kMinChains));
    const size_t n_chains = (n_pts + chain_len - 1) / chain_len;
    parallel_for(n_chains, options_in.threads, [&](size_t chain) {
        const size_t j0 = chain * chain_len, j1 = std::min(n_pts, j0 + chain_len);
        for (size_t j = j0; j < j1; ++j) {
            if (res.point_failed[j]) {
                res.sweep[j] = failed_point(ibpa, p, n_strips, res.point_messages[j]);
                continue;
            }
            const BladeModel& m = models[j];
            try {
                if (j == j0 || res.point_failed[j - 1]) {
                    res.sweep[j] = pk(m, ibpa, pko, aero);
                    continue;
                }
                const Eigen::MatrixXd start = continuation_start(res.sweep, values, j0, j, ibpa.size(), p);
                PkResult r = pk(m, ibpa, pko, aero, start);
                if (!r.converged) {
                    // a start that used up max_iter is not retried inside pk: solve the point again
                    // with pk's own starts and keep the result with more converged roots
                    PkResult own = pk(m, ibpa, pko, aero);
                    const auto n_conv = [](const PkResult& x) {
                        return std::count_if(x.roots.begin(), x.roots.end(),
                                             [](const PkRoot& q) { return q.converged; });
                    };
                    if (n_conv(own) > n_conv(r)) r = std::move(own);
                }
                res.sweep[j] = std::move(r);
            } catch (const std::exception& e) {
                res.point_failed[j] = true;
                res.point_messages[j] = point_error(values[j], e);
                res.sweep[j] = failed_point(ibpa, p, n_strips, res.point_messages[j]);
            }
        }
    });
    models.clear();
    track_sweep(res.sweep);

    // sign changes of Re s between consecutive converged roots of a tracked mode (a failed or
    // unconverged point in between is skipped: the bracket then spans it)
    std::vector<Task> tasks;
    for (int i = 0; i < static_cast<int>(ibpa.size()); ++i)
        for (int k = 0; k < p; ++k) {
            size_t last = n_pts;  // latest point with a converged root
            for (size_t j = 0; j < n_pts; ++j) {
                const PkRoot& b = res.sweep[j].root(i, k);
                if (!b.converged) continue;
                if (last < n_pts) {
                    const double fa = res.sweep[last].root(i, k).eigenvalue.real(), fb = b.eigenvalue.real();
                    if ((fa < 0 && fb >= 0) || (fa > 0 && fb <= 0)) tasks.push_back({i, k, last, j});
                }
                last = j;
            }
        }

    res.crossings.resize(tasks.size());
    parallel_for(tasks.size(), options_in.threads, [&](size_t t) {
        const Task& tk = tasks[t];
        Crossing c;
        c.ibpa_index = tk.ibpa_index;
        c.ibpa = ibpa[static_cast<size_t>(tk.ibpa_index)];
        c.mode = tk.mode;
        const PkRoot& ra = res.sweep[tk.ja].root(tk.ibpa_index, tk.mode);
        const PkRoot& rb = res.sweep[tk.jb].root(tk.ibpa_index, tk.mode);
        double a = values[tk.ja], b = values[tk.jb];
        double fa = ra.eigenvalue.real(), fb = rb.eigenvalue.real();
        c.direction = ((fb - fa) * (b - a) > 0) ? 1 : -1;
        const double width0 = std::abs(b - a);
        // reference eigenvectors: all P modes at the latest evaluated point (a root without a
        // vector keeps the bracket end's, or the structural-mode axis)
        Eigen::MatrixXcd ref = root_vectors(res.sweep[tk.ja], tk.ibpa_index, Eigen::MatrixXcd::Identity(p, p));
        // mass-weighted MAC (PkResult::mass_factor): compare L^T v
        Eigen::MatrixXd mass_factor = res.sweep[tk.ja].mass_factor;
        Eigen::MatrixXcd ref_w = detail::mac_coordinates(mass_factor, ref);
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
            c.iterations = it;
            PkResult r;
            try {
                r = pk(build_at(builder, x), {c.ibpa}, pko, aero);
            } catch (const std::exception& e) {
                c.message = "refinement stopped: " + point_error(x, e);
                break;
            }
            const std::vector<int> perm = [&]() {
                const Eigen::MatrixXcd cand = root_vectors(r, 0, Eigen::MatrixXcd::Zero(p, p));
                return assign_max(mac_matrix(ref_w, detail::mac_coordinates(r.mass_factor, cand)));
            }();
            const PkRoot& rx = r.root(0, perm[static_cast<size_t>(tk.mode)]);
            if (!rx.converged) {
                c.message = "refinement stopped: p-k not converged at parameter = " + to_string_prec(x) + ": " +
                            rx.message;
                break;
            }
            {
                Eigen::MatrixXcd next = ref;
                for (int k = 0; k < p; ++k) {
                    const auto& e = r.root(0, perm[static_cast<size_t>(k)]).eigenvector;
                    if (e.size() == p && e.allFinite()) next.col(k) = e;
                }
                ref = next;
                mass_factor = r.mass_factor;
                ref_w = detail::mac_coordinates(mass_factor, ref);
            }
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
        const double lo = std::min(a, b), hi = std::max(a, b);
        if (!c.converged && c.message.empty())
            c.message = "bracket not reduced to xtol within max_refine = " + std::to_string(options_in.max_refine) +
                        " p-k solves";
        if (c.converged) {
            c.parameter = xbest;
            c.eigenvalue = best.eigenvalue;
            c.frequency_hz = best.frequency_hz;
        } else {
            // refinement stopped: the crossing lies somewhere in the last bracket, whose ends have
            // Re s of opposite signs; report the linear interpolation of Re s (not a bracket end,
            // where Re s is known not to vanish), flagged as not converged, and no root
            const double x = a - fa * (b - a) / (fb - fa);
            c.parameter = std::isfinite(x) && x >= lo && x <= hi ? x : 0.5 * (lo + hi);
            c.eigenvalue = {NAN, NAN};
            c.frequency_hz = NAN;
            c.message += " (parameter: the linear interpolation of Re s in the bracket [" + to_string_prec(lo) + ", " +
                         to_string_prec(hi) + "])";
        }
        c.bracket_low = lo;
        c.bracket_high = hi;
        res.crossings[t] = c;
    });
    std::stable_sort(res.crossings.begin(), res.crossings.end(),
                     [](const Crossing& x, const Crossing& y) { return x.parameter < y.parameter; });

    res.converged = true;
    BoundedLines failed("failed sweep points"), unconverged("sweep points with unconverged roots"),
        open_crossings("unrefined crossings");
    for (size_t j = 0; j < n_pts; ++j) {
        if (res.point_failed[j]) {
            failed.add("sweep point " + std::to_string(j) + " failed: " + res.point_messages[j]);
        } else if (!res.sweep[j].converged) {
            const std::string first = res.sweep[j].message.substr(0, res.sweep[j].message.find('\n'));
            unconverged.add("sweep point " + std::to_string(j) + " (parameter " + to_string_prec(values[j]) +
                            "): " + first);
        }
    }
    for (const auto& c : res.crossings)
        if (!c.converged)
            open_crossings.add("crossing at ibpa = " + to_string_prec(c.ibpa) + " rad (" +
                               to_string_prec(c.ibpa * 57.29577951308232) + " deg), mode " + std::to_string(c.mode) +
                               ": " + c.message);
    res.converged = failed.count() + unconverged.count() + open_crossings.count() == 0;
    std::ostringstream msg;
    failed.write(msg);
    unconverged.write(msg);
    open_crossings.write(msg);
    res.message = msg.str();
    return res;
}

}  // namespace turboflutter::flutter
