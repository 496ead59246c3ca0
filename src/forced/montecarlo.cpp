#include "turboflutter/forced/montecarlo.hpp"

#include "core/parallel.hpp"
#include "turboflutter/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace turboflutter::forced {

using turboflutter::detail::require;

void MonteCarloOptions::validate() const {
    if (std_dev.empty()) throw InvalidArgument("std_dev must have at least one standard deviation");
    for (std::size_t i = 0; i < std_dev.size(); ++i)
        require(std::isfinite(std_dev[i]) && std_dev[i] >= 0 && std_dev[i] < 1, "std_dev[" + std::to_string(i) + "]",
                "in [0, 1)", std_dev[i]);
    require(n_samples >= 1, "n_samples", ">= 1", n_samples);
    require(threads >= 1, "threads", ">= 1", threads);
    forced.validate();
}

MonteCarloResult amplification_monte_carlo(const ForcedProblem& problem, const std::vector<double>& frequency_hz,
                                           const MonteCarloOptions& options) {
    options.validate();
    ForcedProblem tuned = problem;
    tuned.blades.clear();
    tuned.validate();
    const int N = tuned.n_blades;
    MonteCarloResult out;
    out.std_dev = options.std_dev;
    out.n_samples = options.n_samples;
    out.n_blades = N;
    out.whitehead_bound = whitehead_bound(N);
    out.tuned = response(tuned, frequency_hz, options.forced);  // stability check, reference peak
    ForcedOptions fo = options.forced;
    const SweepAero aero = sweep_aero(tuned, frequency_hz, true, fo);
    fo.threads = 1;  // one sample per thread
    const std::size_t ns = options.std_dev.size(), nm = static_cast<std::size_t>(options.n_samples);
    out.amplification = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(ns), static_cast<Eigen::Index>(nm));
    out.mistuning = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(ns * nm), N);
    std::vector<double> residual(ns * nm, 0.0);
    std::vector<std::string> solver(ns * nm);
    turboflutter::detail::parallel_for(ns * nm, options.threads, [&](std::size_t t) {
        const std::size_t is = t / nm, j = t % nm;
        const Eigen::VectorXd eps = rotor::random_mistuning(N, options.std_dev[is], rotor::sample_seed(options.seed, j),
                                                            options.distribution);
        ForcedProblem p = tuned;
        p.blades = mistuned_blades(tuned.blade.structure, N, std::vector<double>(eps.data(), eps.data() + N));
        const ForcedResult r = response(p, aero, fo);
        out.amplification(static_cast<Eigen::Index>(is), static_cast<Eigen::Index>(j)) = amplification_factor(r, out.tuned);
        out.mistuning.row(static_cast<Eigen::Index>(t)) = eps.transpose();
        residual[t] = r.residual;
        solver[t] = r.solver_used;
    });
    out.solver_used = solver.empty() ? "" : solver[0];
    out.residual = *std::max_element(residual.begin(), residual.end());
    out.mean = out.amplification.rowwise().mean();
    out.max = out.amplification.rowwise().maxCoeff();
    out.std = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ns));
    if (nm > 1)
        for (std::size_t is = 0; is < ns; ++is) {
            const auto row = out.amplification.row(static_cast<Eigen::Index>(is));
            out.std(static_cast<Eigen::Index>(is)) =
                std::sqrt((row.array() - out.mean(static_cast<Eigen::Index>(is))).square().sum() / static_cast<double>(nm - 1));
        }
    return out;
}

}  // namespace turboflutter::forced
