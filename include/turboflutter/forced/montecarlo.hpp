#pragma once
/// \file montecarlo.hpp
/// Monte Carlo of the forced-response amplification factor over random stiffness mistuning.
///
/// Sample j of every standard deviation uses the pattern rotor::random_mistuning(N, std_dev,
/// rotor::sample_seed(seed, j), distribution) (common random numbers: the same normalised pattern
/// scaled by each std_dev, so the curves against std_dev are smooth).  The aerodynamics of the
/// sweep (sweep_aero) do not depend on the mistuning and are computed once; each sample then
/// assembles and factorises its own system.  Samples are spread over `threads` threads; the
/// result does not depend on the thread count.

#include "turboflutter/forced/response.hpp"
#include "turboflutter/rotor/mistuning.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace turboflutter::forced {

struct MonteCarloOptions {
    std::vector<double> std_dev;     ///< standard deviations of the stiffness mistuning, each in [0, 1)
    int n_samples = 100;             ///< per standard deviation, >= 1
    std::uint64_t seed = 0;
    rotor::Distribution distribution = rotor::Distribution::Normal;
    int threads = 1;                 ///< worker threads over the samples, >= 1
    ForcedOptions forced;            ///< solver, coupling, cascade options (its threads: the shared aerodynamics)
    void validate() const;
};

struct MonteCarloResult {
    std::vector<double> std_dev;
    int n_samples = 0;
    int n_blades = 0;
    Eigen::MatrixXd amplification;   ///< n_std x n_samples: amplification_factor of each sample
    Eigen::MatrixXd mistuning;       ///< (n_std n_samples) x N: row i_std * n_samples + j, the pattern used
    Eigen::VectorXd mean, std, max;  ///< per std_dev over the samples (std 0 for one sample)
    double whitehead_bound = 0.0;    ///< (1 + sqrt N) / 2
    ForcedResult tuned;              ///< the tuned response (the reference)
    std::string solver_used;
    double residual = 0.0;           ///< largest relative residual over all samples
};

/// Amplification factor of `problem` (its `blades` are ignored: the tuned blade is mistuned) over
/// random stiffness mistuning.  Throws InvalidArgument for bad input (and when the tuned system is
/// unstable at the forcing IBPA, with options.forced.check_stability).
MonteCarloResult amplification_monte_carlo(const ForcedProblem& problem, const std::vector<double>& frequency_hz,
                                           const MonteCarloOptions& options);

}  // namespace turboflutter::forced
