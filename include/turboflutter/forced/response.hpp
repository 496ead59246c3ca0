#pragma once
/// \file response.hpp
/// Forced response of tuned and mistuned blade rows to incoming vorticity waves (wakes) and
/// pressure waves (docs/forced.md).
///
/// Conventions (those of the p-k, flutter/pk.hpp and flutter/strip.hpp; time factor exp(+i w t)):
/// - excitation per strip m, the LINSUB columns 2-4 (cascade/linsub.hpp), given at blade 0:
///   vorticity w_m [m/s]: the gust's velocity normal to the chord (+y) at the blade is
///   w_m exp(-i lambda x/c) (x from the leading edge; LINSUB's upwash column -w exp(-i lambda x/c)
///   is what the bound vortices must induce to cancel it); pressure p_m [Pa]: the incoming
///   pressure wave's amplitude at the leading edge of blade 0, travelling upstream (from the
///   downstream row) or downstream (from the upstream row).  Per unit span:
///     f = rho V c C02 w + c C03 p_up + c C04 p_down,
///     m = rho V c^2 C12 w + c^2 C13 p_up + c^2 C14 p_down,
///   lift along +y, moment anticlockwise about the strip's pitch axis;
/// - blade n sees the excitation of blade 0 times exp(i n sigma) (blade n leads blade 0 by
///   n sigma); an engine order EO of an N-blade rotor gives sigma = 2 pi EO / N (engine_order_ibpa)
///   and w = EO Omega;
/// - generalized force F = sum_m span_m U_m^T [f_m; m_m] (P), equation of motion per frequency
///     (K - w^2 M + i w C - A(w, sigma)) q = F,
///   A the p-k's generalized aerodynamic force (flutter::generalized_aero_force).
/// Mistuned rotors: blade-major coordinates (entry j P + p is mode p of blade j),
///     (blockdiag(K_j - w^2 M_j + i w C_j) - L(w)) q = [F exp(i j sigma)]_j,
/// L = E diag(A_n) E^* the influence-coefficient matrix of the travelling-wave forces A_n at
/// sigma_n = 2 pi n / N (rotor/influence.hpp), optionally truncated to k neighbours on each side.

#include "turboflutter/flutter/pk.hpp"
#include "turboflutter/flutter/strip.hpp"
#include "turboflutter/flutter/structure.hpp"

#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace turboflutter::forced {

using cdouble = std::complex<double>;

/// Incoming waves per strip (each empty = absent, or one value per strip; complex amplitudes).
struct Excitation {
    std::vector<cdouble> vorticity;            ///< w_m [m/s] (gust normal velocity at the LE of blade 0)
    std::vector<cdouble> pressure_upstream;    ///< p_m [Pa], wave travelling upstream (from downstream)
    std::vector<cdouble> pressure_downstream;  ///< p_m [Pa], wave travelling downstream (from upstream)
    bool empty() const { return vorticity.empty() && pressure_upstream.empty() && pressure_downstream.empty(); }
    /// Throws InvalidArgument (naming the field) unless at least one is given, each is empty or
    /// has n_strips finite entries.
    void validate(int n_strips) const;
};

/// IBPA of engine order `engine_order` (EO >= 1, a pattern fixed in a neighbouring stationary row)
/// on an N-blade rotor turning towards `rotation` * eta (+1 or -1; eta the LINSUB circumferential
/// axis along which blade n sits n s from blade 0): sigma = rotation * 2 pi EO / N wrapped to
/// (-pi, pi], at w = EO Omega (docs/forced.md).  Throws InvalidArgument unless N >= 1, EO >= 1
/// and rotation is +-1.
double engine_order_ibpa(int engine_order, int n_blades, int rotation);

/// Direction of rotation implied by the strips: the blades move against the circumferential
/// component of the relative flow, which runs along the chord (cos theta, sin theta) in (xi, eta),
/// so rotation = -sign(stagger) (+1 for zero stagger).  Throws InvalidArgument when the strips'
/// staggers differ in sign.
int rotation_direction(const flutter::BladeModel& blade);

/// How the mistuned N P x N P system is factorised at each frequency.
enum class Solver {
    Auto,    ///< sparse when coupling_neighbours truncates (2k+1 < N) and SuiteSparse is available, else dense
    Dense,   ///< Eigen partial-pivoting LU of the dense matrix
    Sparse,  ///< UMFPACK (SuiteSparse, through Eigen's UmfPackSupport) of the sparse matrix
};
/// "auto" | "dense" | "sparse"; throws InvalidArgument naming `solver` otherwise.
Solver parse_solver(const std::string& name);
std::string solver_name(Solver s);
/// True when this build can factorise sparse (SuiteSparse UMFPACK).
bool sparse_available();

/// Options of a forced-response sweep.
struct ForcedOptions {
    /// Blade-to-blade aerodynamic coupling kept: -1 = all; k >= 0 keeps the influence blocks
    /// L_K with min(K, N - K) <= k (k neighbours on each side).
    int coupling_neighbours = -1;
    Solver solver = Solver::Auto;
    int threads = 1;              ///< worker threads (over aerodynamic samples and frequencies), >= 1
    /// Verify with a p-k at the forcing IBPA that the tuned system is stable (throws otherwise).
    bool check_stability = true;
    /// Cascade solves: collocation points (0 = default), kernel, summation target.
    int n_points = 0;
    std::string kernel = "auto";
    double series_tol = 1e-13;
    /// Frequency samples of the aerodynamic coefficients per strip and IBPA: 0 = every frequency
    /// of the sweep exactly; otherwise Chebyshev nodes per piece of the band and barycentric
    /// interpolation, checked against exact solves at three points; a piece that fails the check
    /// (relative error > interpolation_tol) is halved, down to pieces of at most n + 3
    /// frequencies, solved exactly.  A band containing the r = 0 acoustic cut-on is split there
    /// and interpolated in sqrt(|w - w_cut-on|) on either side (docs/forced.md).
    /// -1 (default): 0 for sweeps of up to 32 frequencies, 16 otherwise; explicit counts in [4, 256].
    int aero_samples = -1;
    double interpolation_tol = 1e-9;
    void validate() const;
};

/// A forced-response problem: the blade (strips and tuned structure), the rotor and the forcing.
struct ForcedProblem {
    flutter::BladeModel blade;
    int n_blades = 0;           ///< N >= 1
    double ibpa = 0.0;          ///< forcing IBPA sigma [rad]; N sigma must be a multiple of 2 pi (1e-9)
    Excitation excitation;
    /// Individual blade structures (N, each P x P), blade coordinates; empty: tuned.
    std::vector<flutter::StructuralModel> blades;
    void validate() const;
};

/// Blade structures with K_j = (1 + stiffness_eps_j) K, M_j = (1 + mass_eps_j) M,
/// C_j = (1 + damping_eps_j) C (each vector empty = none, else N entries > -1).
std::vector<flutter::StructuralModel> mistuned_blades(const flutter::StructuralModel& tuned, int n_blades,
                                                      const std::vector<double>& stiffness_eps,
                                                      const std::vector<double>& mass_eps = {},
                                                      const std::vector<double>& damping_eps = {});

/// Aerodynamics of a sweep, independent of the blade structures: per frequency the generalized
/// excitation force F (P) and the travelling-wave forces A_n (P x P) for the forcing IBPA (tuned)
/// or every sigma_n = 2 pi n / N (mistuned), plus how they were obtained.
struct SweepAero {
    std::vector<double> frequency_hz;
    std::vector<double> ibpa;                 ///< the IBPAs of `aero` [rad]
    std::vector<Eigen::VectorXcd> force;      ///< per frequency, F at the forcing IBPA (blade 0)
    std::vector<std::vector<Eigen::MatrixXcd>> aero;  ///< [frequency][ibpa] A (P x P)
    int samples = 0;                          ///< aerodynamic frequency samples used (0 = exact)
    double interpolation_error = 0.0;         ///< checked relative interpolation error
    long cascade_solves = 0;
};

/// The aerodynamics of `problem` over the sweep; `all_ibpas` selects the N travelling waves
/// (mistuned) instead of the forcing IBPA only.  Throws InvalidArgument for bad input.
SweepAero sweep_aero(const ForcedProblem& problem, const std::vector<double>& frequency_hz, bool all_ibpas,
                     const ForcedOptions& options = {});

/// Result of a forced-response sweep.
struct ForcedResult {
    std::vector<double> frequency_hz;
    int n_blades = 0, n_modes = 0, n_strips = 0;
    double ibpa = 0.0;                    ///< forcing IBPA [rad]
    bool mistuned = false;
    Eigen::MatrixXcd modal_amplitude;     ///< n_f x (N P): column j P + p = mode p of blade j
    Eigen::MatrixXcd force;               ///< n_f x P: generalized excitation force of blade 0
    Eigen::MatrixXd peak_amplitude;       ///< N x P: max |q| over the sweep
    Eigen::MatrixXd peak_frequency_hz;    ///< N x P: frequency of that maximum
    Eigen::MatrixXcd peak_value;          ///< N x P: q at that frequency (phase = arg)
    std::string solver_used;              ///< "tuned", "dense" or "sparse"
    int coupling_neighbours = -1;         ///< as used (-1 = all)
    double coupling_dropped = 0.0;        ///< max over the sweep of ||L - L_k||_F / ||L||_F
    double residual = 0.0;                ///< max over the sweep of ||Z q - F|| / ||F||
    int aero_samples = 0;                 ///< largest node count of an interpolated piece (0: all exact)
    double aero_interpolation_error = 0.0;
    long cascade_solves = 0;
    /// Tuned p-k at the forcing IBPA (check_stability): per mode eigenvalue s [1/s] and damping ratio.
    Eigen::VectorXcd tuned_eigenvalues;
    Eigen::VectorXd tuned_damping_ratio;
    std::string message;
    cdouble amplitude(int i_f, int blade, int mode) const {
        return modal_amplitude(i_f, static_cast<Eigen::Index>(blade) * n_modes + mode);
    }
};

/// Forced response over `frequency_hz` (> 0, finite, at least one): tuned when problem.blades is
/// empty, mistuned otherwise.  Throws InvalidArgument naming the parameter for bad input,
/// (options.check_stability) when the tuned system is unstable at the forcing IBPA, naming
/// `excitation` when the response overflows double precision, and naming frequency_hz[i] when
/// the system is singular there (an undamped resonance).
ForcedResult response(const ForcedProblem& problem, const std::vector<double>& frequency_hz,
                      const ForcedOptions& options = {});

/// The same from precomputed aerodynamics (sweep_aero with all_ibpas for a mistuned problem);
/// no stability check.  For Monte Carlo and benchmarks.
ForcedResult response(const ForcedProblem& problem, const SweepAero& aero, const ForcedOptions& options = {});

/// Largest blade amplitude over the sweep over the tuned rotor's: max_{f,n,p} |q| / max_{f,n,p} |q_t|.
double amplification_factor(const ForcedResult& mistuned, const ForcedResult& tuned);
/// Per mode p: max_{f,n} |q_p| / max_{f,n} |q_t,p| (P entries).
Eigen::VectorXd amplification_factor_per_mode(const ForcedResult& mistuned, const ForcedResult& tuned);

/// Whitehead's bound of the amplification factor of an N-blade rotor, (1 + sqrt N) / 2.
double whitehead_bound(int n_blades);

}  // namespace turboflutter::forced
