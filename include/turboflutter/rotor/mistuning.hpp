#pragma once
/// \file mistuning.hpp
/// Mistuning tools (theory, section 2.3, eq. 2.74-2.86): mistuning patterns, mistuned blade
/// matrices, the eigenvalue centroid and its first-order prediction from the single-blade term L_0,
/// and Monte Carlo over random mistuning.  Conventions: fourier.hpp, eigenvalues.hpp.
///
/// A mistuning pattern is a vector eps of N numbers: blade m's mass (or stiffness) matrix is
/// (1 + eps_m) times the tuned blade's, the same factor for all its G DOFs (eq. 2.74).

#include <Eigen/Core>

#include <complex>
#include <cstdint>
#include <string>

namespace turboflutter::rotor {

/// Which blade property the mistuning pattern scales.
enum class MistuningKind {
    Mass,       ///< M_m = (1 + eps_m) M (eq. 2.74)
    Stiffness,  ///< K_m = (1 + eps_m) K
};

/// Parse "mass" | "stiffness"; throws InvalidArgument otherwise.
MistuningKind parse_mistuning_kind(const std::string& name);

/// Distribution of random mistuning.
enum class Distribution {
    Normal,   ///< Gaussian, mean 0
    Uniform,  ///< uniform on [-sqrt(3) std, sqrt(3) std], mean 0
};

/// Parse "normal" | "uniform"; throws InvalidArgument otherwise.
Distribution parse_distribution(const std::string& name);

/// Alternate mistuning: eps_m = 0 for even m and `amplitude` for odd m (half the blades changed,
/// the pattern of the theory's Fig. 2.13 example), or with zero_mean eps_m = +amplitude for even m
/// and -amplitude for odd m.  For odd N blades 0 and N-1 are both "even" neighbours.
/// Throws InvalidArgument unless n_blades >= 1 and amplitude is finite and > -1 (zero_mean: |amplitude| < 1).
Eigen::VectorXd alternate_mistuning(int n_blades, double amplitude, bool zero_mean = false);

/// Independent random eps_m of standard deviation `std_dev` (>= 0), reproducible from `seed` on any
/// platform (64-bit Mersenne twister, Box-Muller for the normal distribution).  Values below -0.999
/// are clipped to -0.999 so that every factor 1 + eps stays positive (for std_dev <= 0.2 that is
/// beyond 5 std_dev: probability < 3e-7 per blade).  Throws InvalidArgument unless n_blades >= 1
/// and 0 <= std_dev < 1 (finite).
Eigen::VectorXd random_mistuning(int n_blades, double std_dev, std::uint64_t seed,
                                 Distribution distribution = Distribution::Normal);

/// Stacked per-blade matrices ((N*G) x G): block m = (1 + eps_m) * blade (G x G).
/// Throws InvalidArgument for a non-square or non-finite blade, or any eps_m <= -1 or non-finite.
Eigen::MatrixXd mistune(const Eigen::Ref<const Eigen::MatrixXd>& blade, const Eigen::Ref<const Eigen::VectorXd>& eps);

/// Centroid of the roots of each mode family (eq. 2.81): the N*G roots are sorted by Im s and cut
/// into G consecutive groups of N (family k = the N roots nearest the blade's k-th natural
/// frequency; assumes the families do not overlap in frequency).  Returns the G group means.
/// Throws InvalidArgument unless s.size() is a positive multiple of n_blades and s is finite.
Eigen::VectorXcd eigenvalue_centroid(const Eigen::Ref<const Eigen::VectorXcd>& s, int n_blades);

/// First-order prediction of the centroid (eq. 2.81-2.86).
struct CentroidPrediction {
    Eigen::VectorXd tuned_frequency;  ///< w_k of the isolated blade in vacuum (ascending), G values
    Eigen::VectorXcd self_term;       ///< a_k = phi_k^T A_0 phi_k (phi_k mass-normalised blade modes)
    Eigen::VectorXcd shift;           ///< <s~_k>: predicted centroid minus i w_k
    Eigen::VectorXcd centroid;        ///< i w_k + <s~_k>
};

/// Predicted centroids from the tuned blade (mass_blade, stiffness_blade: real symmetric G x G,
/// positive definite), the single-blade aerodynamic stiffness A_0 (`aero_self`, the diagonal block
/// L_0 of the scaled influence matrix, G x G complex) and the mean mistuning <eps> (eq. 2.82):
///   mass mistuning:       2 i w_k <s~_k> = <eps> w_k^2 + (1 - <eps>) a_k          (eq. 2.83)
///   stiffness mistuning:  2 i w_k <s~_k> = -<eps> w_k^2 + a_k
/// so Re <s~_k> = Im(a_k) (1 - <eps>) / (2 w_k) (eq. 2.86): only the self term's imaginary part
/// moves the real part of the centroid.  For G = 1 this is eq. 2.85-2.86 exactly; for G > 1 the
/// theory shares trace(M^{-1} A_0) equally between the modes, here each mode gets its own a_k
/// (their sum is that trace, so the sum over k is eq. 2.83).  Undamped rotors.
CentroidPrediction predict_centroid(const Eigen::Ref<const Eigen::MatrixXd>& mass_blade,
                                    const Eigen::Ref<const Eigen::MatrixXd>& stiffness_blade,
                                    const Eigen::Ref<const Eigen::MatrixXcd>& aero_self, double mean_mistuning,
                                    MistuningKind kind = MistuningKind::Mass);

/// Inputs of monte_carlo().
struct MonteCarloParams {
    Eigen::MatrixXd mass_blade;      ///< tuned blade mass, G x G symmetric positive definite
    Eigen::MatrixXd stiffness_blade; ///< tuned blade stiffness, G x G
    Eigen::MatrixXd damping_blade;   ///< tuned blade damping, G x G, or empty for none
    Eigen::MatrixXcd aero_stiffness; ///< whole-rotor aerodynamic stiffness, N*G x N*G
    int n_blades = 0;                ///< N >= 1 (N*G must match aero_stiffness)
    double std_dev = 0.0;            ///< standard deviation of eps, 0 <= std_dev < 1
    Distribution distribution = Distribution::Normal;
    MistuningKind kind = MistuningKind::Stiffness;
    int n_samples = 100;             ///< in [1, 1e8], and n_samples * n_blades <= 1e8 (the stored patterns)
    std::uint64_t seed = 0;          ///< sample j uses random_mistuning(..., sample_seed(seed, j))
    int threads = 1;                 ///< worker threads >= 1 (the result does not depend on it)

    /// Throws InvalidArgument naming the parameter and the allowed range.
    void validate() const;
};

/// Seed of Monte Carlo sample j (SplitMix64 of seed and j).
std::uint64_t sample_seed(std::uint64_t seed, std::uint64_t sample);

/// Distribution of the least stable root over random mistuning.
struct MonteCarloResult {
    Eigen::VectorXd max_real;        ///< per sample: max Re s over the N*G roots (> 0: flutter)
    Eigen::VectorXcd least_stable;   ///< per sample: the root with that real part
    Eigen::MatrixXd mistuning;       ///< n_samples x N: the pattern eps of each sample
    std::complex<double> tuned_least_stable{0.0, 0.0};  ///< least stable root of the tuned rotor
    double mean_max_real = 0.0;      ///< sample mean of max_real
    double std_max_real = 0.0;       ///< sample standard deviation of max_real (0 for one sample)
    double unstable_fraction = 0.0;  ///< fraction of samples with max_real > 0
    int threads_used = 1;
    bool converged = true;           ///< false if any eigenvalue iteration failed
    std::string message;
};

/// Monte Carlo over random mistuning: n_samples rotors, each the tuned rotor with a random pattern
/// (kind, distribution, std_dev), solved with frozen_eigenvalues(); samples are split over
/// `threads` threads, and the result is identical for any thread count.
MonteCarloResult monte_carlo(const MonteCarloParams& params);

}  // namespace turboflutter::rotor
