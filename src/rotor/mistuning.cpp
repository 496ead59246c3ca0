#include "turboflutter/rotor/mistuning.hpp"

#include "rotor/checks.hpp"
#include "rotor/eigensolve.hpp"
#include "turboflutter/rotor/eigenvalues.hpp"
#include "core/constants.hpp"
#include "core/parallel.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

namespace turboflutter::rotor {

namespace {

using Eigen::Index;
using cdouble = std::complex<double>;
using ::turboflutter::detail::kPi;

std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// Uniform on [0, 1) with 53 random bits (portable, unlike std::uniform_real_distribution).
double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }

void require_std(double std_dev) {
    if (!(std::isfinite(std_dev) && std_dev >= 0.0 && std_dev < 1.0))
        throw InvalidArgument("std_dev must be in [0, 1), got " + turboflutter::detail::to_string_prec(std_dev));
}

void require_pattern(const Eigen::Ref<const Eigen::VectorXd>& eps) {
    for (Index m = 0; m < eps.size(); ++m)
        if (!(std::isfinite(eps(m)) && eps(m) > -1.0))
            throw InvalidArgument("eps must be finite and > -1 (a blade factor 1 + eps > 0), got " +
                                  turboflutter::detail::to_string_prec(eps(m)) + " at blade " + std::to_string(m));
}

}  // namespace

MistuningKind parse_mistuning_kind(const std::string& name) {
    if (name == "mass") return MistuningKind::Mass;
    if (name == "stiffness") return MistuningKind::Stiffness;
    throw InvalidArgument("kind must be 'mass' or 'stiffness', got '" + name + "'");
}

Distribution parse_distribution(const std::string& name) {
    if (name == "normal") return Distribution::Normal;
    if (name == "uniform") return Distribution::Uniform;
    throw InvalidArgument("distribution must be 'normal' or 'uniform', got '" + name + "'");
}

Eigen::VectorXd alternate_mistuning(int n_blades, double amplitude, bool zero_mean) {
    detail::require_n_blades(n_blades);
    const bool ok = std::isfinite(amplitude) && (zero_mean ? std::abs(amplitude) < 1.0 : amplitude > -1.0);
    if (!ok)
        throw InvalidArgument(std::string("amplitude must be finite and ") +
                              (zero_mean ? "in (-1, 1) with zero_mean" : "> -1") + ", got " +
                              turboflutter::detail::to_string_prec(amplitude));
    Eigen::VectorXd eps(n_blades);
    for (int m = 0; m < n_blades; ++m)
        eps(m) = zero_mean ? (m % 2 == 0 ? amplitude : -amplitude) : (m % 2 == 0 ? 0.0 : amplitude);
    return eps;
}

Eigen::VectorXd random_mistuning(int n_blades, double std_dev, std::uint64_t seed, Distribution distribution) {
    detail::require_n_blades(n_blades);
    require_std(std_dev);
    std::mt19937_64 rng(seed);
    Eigen::VectorXd eps(n_blades);
    if (distribution == Distribution::Uniform) {
        const double half = std::sqrt(3.0) * std_dev;
        for (int m = 0; m < n_blades; ++m) eps(m) = half * (2.0 * uniform01(rng) - 1.0);
    } else {
        for (int m = 0; m < n_blades; m += 2) {  // Box-Muller: two normals per pair of uniforms
            const double u1 = 1.0 - uniform01(rng);  // (0, 1]
            const double u2 = uniform01(rng);
            const double r = std::sqrt(-2.0 * std::log(u1));
            eps(m) = std_dev * r * std::cos(2.0 * kPi * u2);
            if (m + 1 < n_blades) eps(m + 1) = std_dev * r * std::sin(2.0 * kPi * u2);
        }
    }
    // A factor 1 + eps must stay positive: clip the far tail (documented in the header).
    for (int m = 0; m < n_blades; ++m) eps(m) = std::max(eps(m), -0.999);
    return eps;
}

Eigen::MatrixXd mistune(const Eigen::Ref<const Eigen::MatrixXd>& blade, const Eigen::Ref<const Eigen::VectorXd>& eps) {
    detail::require_square(blade, "blade");
    detail::require_finite(blade, "blade");
    if (eps.size() < 1) throw InvalidArgument("eps must have N >= 1 entries, got 0");
    require_pattern(eps);
    const Index g = blade.rows();
    Eigen::MatrixXd out(eps.size() * g, g);
    for (Index m = 0; m < eps.size(); ++m) out.middleRows(m * g, g) = (1.0 + eps(m)) * blade;
    return out;
}

Eigen::VectorXcd eigenvalue_centroid(const Eigen::Ref<const Eigen::VectorXcd>& s, int n_blades) {
    const int g = detail::dofs_from_rows(s.size(), n_blades, "s");
    detail::require_finite(s, "s");
    std::vector<cdouble> v(s.data(), s.data() + s.size());
    std::stable_sort(v.begin(), v.end(), [](const cdouble& a, const cdouble& b) { return a.imag() < b.imag(); });
    Eigen::VectorXcd c = Eigen::VectorXcd::Zero(g);
    for (int k = 0; k < g; ++k) {
        for (int m = 0; m < n_blades; ++m) c(k) += v[static_cast<std::size_t>(k) * n_blades + m];
        c(k) /= double(n_blades);
    }
    return c;
}

CentroidPrediction predict_centroid(const Eigen::Ref<const Eigen::MatrixXd>& mass_blade,
                                    const Eigen::Ref<const Eigen::MatrixXd>& stiffness_blade,
                                    const Eigen::Ref<const Eigen::MatrixXcd>& aero_self, double mean_mistuning,
                                    MistuningKind kind) {
    detail::check_structure(mass_blade, stiffness_blade, Eigen::MatrixXd(), "_blade");
    const Index g = mass_blade.rows();
    detail::require_shape(aero_self, g, g, "aero_self",
                          "a square " + std::to_string(g) + " x " + std::to_string(g) + " matrix like mass_blade");
    detail::require_finite(aero_self, "aero_self");
    if (!(std::isfinite(mean_mistuning) && mean_mistuning > -1.0))
        throw InvalidArgument("mean_mistuning must be finite and > -1, got " +
                              turboflutter::detail::to_string_prec(mean_mistuning));
    detail::require_spd(mass_blade, "mass_blade");
    detail::require_spd(stiffness_blade, "stiffness_blade");
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(stiffness_blade, mass_blade);
    const Eigen::MatrixXd& phi = ges.eigenvectors();  // mass-normalised, ascending frequency
    CentroidPrediction out;
    out.tuned_frequency = ges.eigenvalues().cwiseSqrt();
    out.self_term.resize(g);
    out.shift.resize(g);
    out.centroid.resize(g);
    const double e = mean_mistuning;
    const cdouble i1(0.0, 1.0);
    for (Index k = 0; k < g; ++k) {
        const double w = out.tuned_frequency(k);
        const Eigen::VectorXcd p = phi.col(k).cast<cdouble>();
        const cdouble a = p.transpose() * aero_self * p;
        out.self_term(k) = a;
        const cdouble rhs = kind == MistuningKind::Mass ? e * w * w + (1.0 - e) * a : -e * w * w + a;
        out.shift(k) = rhs / (2.0 * i1 * w);
        out.centroid(k) = i1 * w + out.shift(k);
    }
    return out;
}

namespace {
constexpr double kMaxPatternEntries = 1e8;  // largest n_samples * n_blades of monte_carlo
}

void MonteCarloParams::validate() const {
    detail::check_structure(mass_blade, stiffness_blade, damping_blade, "_blade");
    const Index g = mass_blade.rows();
    detail::require_spd(mass_blade, "mass_blade");
    detail::require_n_blades(n_blades);
    const Index n = Index(n_blades) * g;
    detail::require_shape(aero_stiffness, n, n, "aero_stiffness",
                          "N*G x N*G with N = n_blades = " + std::to_string(n_blades) + " and G = " + std::to_string(g));
    detail::require_finite(aero_stiffness, "aero_stiffness");
    require_std(std_dev);
    if (n_samples < 1 || n_samples > 100000000)
        throw InvalidArgument("n_samples must be in [1, 100000000], got " + std::to_string(n_samples));
    if (threads < 1 || threads > 1024)
        throw InvalidArgument("threads must be in [1, 1024], got " + std::to_string(threads));
    // the result stores every sample's pattern (n_samples x N doubles)
    if (double(n_samples) * double(n_blades) > kMaxPatternEntries)
        throw InvalidArgument("n_samples * n_blades must be <= 1e8 (the result holds every sample's mistuning "
                              "pattern, 8 bytes each), got n_samples = " + std::to_string(n_samples) +
                              " with n_blades = " + std::to_string(n_blades) + ": run fewer samples per call");
}

std::uint64_t sample_seed(std::uint64_t seed, std::uint64_t sample) { return splitmix64(seed ^ splitmix64(sample)); }

MonteCarloResult monte_carlo(const MonteCarloParams& p) {
    p.validate();
    const Index g = p.mass_blade.rows();
    const Index n = Index(p.n_blades) * g;
    MonteCarloResult out;
    out.max_real.resize(p.n_samples);
    out.least_stable.resize(p.n_samples);
    out.mistuning.resize(p.n_samples, p.n_blades);
    const Eigen::MatrixXd C =
        p.damping_blade.size() > 0 ? block_diagonal(p.damping_blade, p.n_blades) : Eigen::MatrixXd();
    const Eigen::MatrixXd M_tuned = block_diagonal(p.mass_blade, p.n_blades);
    const Eigen::MatrixXd K_tuned = block_diagonal(p.stiffness_blade, p.n_blades);

    // One rotor: least stable root with the property of blade m scaled by (1 + eps_m).
    auto least_stable = [&](const Eigen::VectorXd& eps, bool& converged) {
        const bool mass = p.kind == MistuningKind::Mass;
        const Eigen::MatrixXd M = mass ? block_diagonal(mistune(p.mass_blade, eps)) : M_tuned;
        const Eigen::MatrixXd K = mass ? K_tuned : block_diagonal(mistune(p.stiffness_blade, eps));
        const Eigen::MatrixXcd F = K.cast<cdouble>() - p.aero_stiffness;
        const detail::QuadraticRoots r = detail::quadratic_roots(M, C, F, false, "mass_blade", "stiffness_blade - aero_stiffness", "damping_blade");
        converged = r.converged;
        Index best = 0;
        for (Index k = 1; k < n; ++k)
            if (r.s(k).real() > r.s(best).real()) best = k;
        return r.s(best);
    };

    bool tuned_ok = true;
    out.tuned_least_stable = least_stable(Eigen::VectorXd::Zero(p.n_blades), tuned_ok);

    // one sample per task (its own seed and result slot: independent of the thread count); the
    // loop checks for an interruption before every sample (core/interrupt.hpp)
    std::atomic<bool> all_converged{tuned_ok};
    const int threads = std::min(p.threads, p.n_samples);
    turboflutter::detail::parallel_for(static_cast<std::size_t>(p.n_samples), threads, [&](std::size_t sample) {
        const int j = static_cast<int>(sample);
        const Eigen::VectorXd eps =
            random_mistuning(p.n_blades, p.std_dev, sample_seed(p.seed, std::uint64_t(j)), p.distribution);
        bool ok = true;
        const cdouble s = least_stable(eps, ok);
        if (!ok) all_converged = false;
        out.mistuning.row(j) = eps.transpose();
        out.least_stable(j) = s;
        out.max_real(j) = s.real();
    });

    out.threads_used = threads;
    out.converged = all_converged;
    if (!out.converged) out.message = "the eigenvalue iteration did not converge for some samples";
    out.mean_max_real = out.max_real.mean();
    if (p.n_samples > 1)
        out.std_max_real = std::sqrt((out.max_real.array() - out.mean_max_real).square().sum() / double(p.n_samples - 1));
    out.unstable_fraction = double((out.max_real.array() > 0.0).count()) / double(p.n_samples);
    return out;
}

}  // namespace turboflutter::rotor
