#include "turboflutter/forced/crossings.hpp"

#include "turboflutter/core/error.hpp"
#include "turboflutter/flutter/aero.hpp"
#include "turboflutter/flutter/pk.hpp"

#include <algorithm>
#include <cmath>

namespace turboflutter::forced {

using turboflutter::detail::require;
using turboflutter::detail::to_string_prec;

namespace {
constexpr double kPi = 3.14159265358979323846;

// structural frequencies [Hz] at rpm, ascending
Eigen::VectorXd structural_hz(const flutter::StructuralTable& t, double rpm) {
    Eigen::VectorXcd s;
    Eigen::MatrixXcd v;
    flutter::structural_roots(t.at(rpm), s, v);
    Eigen::VectorXd f(s.size());
    for (Eigen::Index k = 0; k < s.size(); ++k) f(k) = s(k).imag() / (2.0 * kPi);
    std::sort(f.data(), f.data() + f.size());
    return f;
}
}  // namespace

void CrossingOptions::validate() const {
    require(rotation == 0 || rotation == 1 || rotation == -1, "rotation", "0 (from the strips), +1 or -1", rotation);
    require(response_points >= 3, "response_points", ">= 3", response_points);
    require(std::isfinite(min_band) && min_band > 0 && min_band < 0.5, "min_band", "in (0, 0.5)", min_band);
    forced.validate();
}

CampbellResult resonance_crossings(const flutter::RotorBlade& blade, const std::vector<double>& rpm,
                                   const std::vector<int>& engine_orders, const Excitation& excitation,
                                   const CrossingOptions& options) {
    options.validate();
    blade.strips.validate();
    blade.structure.validate();
    if (rpm.size() < 2) throw InvalidArgument("rpm must have at least two speeds, got " + std::to_string(rpm.size()));
    for (std::size_t i = 0; i < rpm.size(); ++i) {
        require(std::isfinite(rpm[i]) && rpm[i] >= 0, "rpm[" + std::to_string(i) + "]", "finite and >= 0", rpm[i]);
        if (i > 0 && !(rpm[i] > rpm[i - 1]))
            throw InvalidArgument("rpm must be strictly increasing (rpm[" + std::to_string(i) + "] = " +
                                  to_string_prec(rpm[i]) + " after " + to_string_prec(rpm[i - 1]) + ")");
    }
    if (engine_orders.empty()) throw InvalidArgument("engine_orders must have at least one engine order");
    for (std::size_t i = 0; i < engine_orders.size(); ++i)
        require(engine_orders[i] >= 1, "engine_orders[" + std::to_string(i) + "]", ">= 1", engine_orders[i]);
    const int N = blade.strips.n_blades;
    CampbellResult out;
    out.rpm = rpm;
    out.engine_orders = engine_orders;
    out.n_blades = N;
    const int P = blade.structure.models.front().n_modes();
    out.frequency_hz = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rpm.size()), P);
    for (std::size_t i = 0; i < rpm.size(); ++i) {
        try {
            out.frequency_hz.row(static_cast<Eigen::Index>(i)) = structural_hz(blade.structure, rpm[i]).transpose();
        } catch (const InvalidArgument& e) {
            throw InvalidArgument("rpm[" + std::to_string(i) + "]: " + e.what());
        }
    }
    {
        const flutter::BladeModel m0 = blade.model();
        out.rotation = options.rotation != 0 ? options.rotation : rotation_direction(m0);
    }
    if (!excitation.empty()) excitation.validate(static_cast<int>(blade.strips.radius.size()));

    for (int eo : engine_orders) {
        for (int k = 0; k < P; ++k) {
            auto g = [&](double r) { return structural_hz(blade.structure, r)(k) - eo * r / 60.0; };
            for (std::size_t i = 0; i + 1 < rpm.size(); ++i) {
                const double g0 = out.frequency_hz(static_cast<Eigen::Index>(i), k) - eo * rpm[i] / 60.0;
                const double g1 = out.frequency_hz(static_cast<Eigen::Index>(i + 1), k) - eo * rpm[i + 1] / 60.0;
                const bool cross = g0 == 0.0 || (g0 < 0 && g1 > 0) || (g0 > 0 && g1 < 0) ||
                                   (g1 == 0.0 && i + 2 == rpm.size());
                if (!cross) continue;
                double a = rpm[i], b = g0 == 0.0 ? rpm[i] : rpm[i + 1], ga = g0;
                if (g1 == 0.0) a = b;
                for (int it = 0; it < 200 && b - a > 1e-12 * std::max(1.0, b); ++it) {
                    const double c = 0.5 * (a + b), gc = g(c);
                    if ((gc > 0) == (ga > 0) && gc != 0.0) {
                        a = c;
                        ga = gc;
                    } else {
                        b = c;
                    }
                }
                Crossing c;
                c.mode = k;
                c.engine_order = eo;
                long nd = eo % N;
                if (2 * nd > N) nd -= N;
                c.nodal_diameter = static_cast<int>(nd);
                c.ibpa = engine_order_ibpa(eo, N, out.rotation);
                c.rpm = 0.5 * (a + b);
                c.frequency_hz = eo * c.rpm / 60.0;
                try {
                    flutter::RotorBlade rb = blade;
                    rb.strips.rpm = c.rpm;
                    const flutter::BladeModel model = rb.model();
                    flutter::PkOptions po;
                    po.threads = options.forced.threads;
                    flutter::LinsubAeroOptions ao;
                    ao.n_points = options.forced.n_points;
                    ao.kernel = options.forced.kernel;
                    ao.series_tol = options.forced.series_tol;
                    const flutter::PkResult pk = flutter::pk(model, {c.ibpa}, po, flutter::linsub_aero(ao));
                    const flutter::PkRoot& root = pk.root(0, k);
                    c.converged = root.converged;
                    c.eigenvalue = root.eigenvalue;
                    c.damping_ratio = root.damping_ratio;
                    if (!root.converged) c.message = "p-k root did not converge: " + root.message;
                    if (!excitation.empty()) {
                        if (root.converged && root.eigenvalue.real() > 0) {
                            c.message = "unstable (flutter) at the crossing: no forced response";
                        } else {
                            const double f0 = root.converged ? root.frequency_hz : c.frequency_hz;
                            const double zeta = root.converged ? std::abs(root.damping_ratio) : 0.0;
                            const double band = std::max(options.min_band, 8.0 * zeta);
                            std::vector<double> f(static_cast<std::size_t>(options.response_points));
                            for (int j = 0; j < options.response_points; ++j)
                                f[static_cast<std::size_t>(j)] = f0 * (1.0 - band + 2.0 * band * j / (options.response_points - 1));
                            ForcedProblem prob;
                            prob.blade = model;
                            prob.n_blades = N;
                            prob.ibpa = c.ibpa;
                            prob.excitation = excitation;
                            ForcedOptions fo = options.forced;
                            fo.check_stability = false;  // the p-k above
                            const ForcedResult r = response(prob, f, fo);
                            c.has_response = true;
                            c.peak_amplitude = r.peak_amplitude(0, k);
                            c.peak_frequency_hz = r.peak_frequency_hz(0, k);
                        }
                    }
                } catch (const std::exception& e) {
                    c.message = std::string("failed at the crossing: ") + e.what();
                }
                out.crossings.push_back(c);
            }
        }
    }
    std::stable_sort(out.crossings.begin(), out.crossings.end(), [](const Crossing& x, const Crossing& y) {
        return x.rpm < y.rpm || (x.rpm == y.rpm && x.mode < y.mode);
    });
    return out;
}

}  // namespace turboflutter::forced
