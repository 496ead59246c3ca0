#pragma once
/// \file smith_kernel.hpp
/// Smith's compressible cascade kernel (internal), summed to machine precision.
///
/// The kernel K(z), z = (x' - x)/c, is the upwash at x' on blade 0 induced by a row of bound
/// vortices of unit circulation (blade m's vortex exp(i m sigma)) at chordwise position x on every
/// blade, together with their shed wakes: v_y(x') = (1/c) int K((x'-x)/c) gamma(x) dx.
/// Smith's wave representation is a sum over circumferential harmonics r of acoustic waves
/// (upstream for z < 0, downstream for z > 0) plus the shed-vorticity wave in closed form (z > 0).
///
/// Summation: a window of harmonics around the acoustic centre is summed exactly; the tail is
/// expanded in inverse powers of the circumferential wavenumber (the expansion is exact to machine
/// precision beyond the window) and summed analytically (Hurwitz-zeta/Lerch representation) where
/// the exponential decay is slow, or exactly term by term where it is fast.  The logarithmic
/// singularity D(z) log|z| of the kernel is returned separately, computed independently from the
/// branch-cut integral of the wave terms, so that the collocation can integrate it exactly.
///
/// Collocation matrices (`fill_interpolated`): K(z) = C/z + D(z) log|z| + R(z) on each side of
/// z = 0 with R analytic on the closed half-interval; R and D are summed at Chebyshev nodes only
/// and interpolated to the n^2 entries (node count from the Bernstein ellipse of the neighbouring
/// blades' image singularities, checked by the coefficient tail).  The IBPA-independent parts
/// (asymptotic coefficients, log-coefficient quadrature) and the interpolation matrices are kept
/// in small per-thread caches; results do not depend on the cache state.
///
/// Sources (src/cascade/):
/// - smith_kernel.cpp: construction (scalars, lattice offsets, window), the wave term of one
///   harmonic, the shed wake, single-point values, brute-force partial sums;
/// - smith_hurwitz.cpp: asymptotic series of the tails and their lambda = 1 cache, the Hurwitz
///   power series of each lattice's tail, the merged near-field tails;
/// - smith_direct.cpp: per-point sums (window harmonics, direct term-by-term tails);
/// - smith_log.cpp: the log coefficient D(z) (branch-cut quadrature, cache, Chebyshev series);
/// - smith_sweep_table.cpp: the IBPA-sweep tables of the tails;
/// - smith_interp.cpp: Chebyshev-node plans, interpolation to the entries, fill_direct;
/// - smith_window.cpp: the reference fill (separable window harmonics, term by term);
/// - smith_common.hpp: constants and helpers shared by these files.

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "turboflutter/cascade/linsub.hpp"  // kDefaultSeriesTol, kMaxSeriesTol

namespace turboflutter::cascade::detail {

using cdouble = std::complex<double>;

/// Counters of one kernel evaluation.
struct KernelStats {
    long terms = 0;                 ///< exact series terms evaluated (window + direct tail)
    double truncation_error = 0.0;  ///< estimated relative truncation error of the entries
};

/// The IBPA-independent part of the kernel for a sweep over IBPA at fixed geometry, Mach number
/// and reduced frequency, at a fixed list of points z (interpolation nodes or matrix entries).
/// Beyond the window of exact harmonics each lattice's tail T_g(z; a') depends on the IBPA only
/// through its offset a' in [a_lo, a_lo + 1]: F_g(z; a') = exp(tau_g z a') T_g(z; a') (its leading
/// exponential taken out) is tabulated as a Chebyshev series in a', degree raised until the last
/// coefficients are below 1e-13 of the entry scale (C/|z|).  Built by SmithKernel::build_sweep_table
/// (deterministic: the results do not depend on which thread built it or when).
struct SweepTable {
    double s = 0.0, theta = 0.0, mach = -1.0, lambda = -1.0;
    std::vector<double> z;                // the points
    double a_lo = 0.0;                    // a' in [a_lo, a_lo + 1]
    int n_cheb = 0;                       // Chebyshev terms in a'
    std::vector<double> cr[2], ci[2];     // per lattice (0: g = +1, 1: g = -1): [k * n + i]
    std::vector<double> er[2], ei[2];     // -tau_g z_i: T_g = exp(-tau_g z_i a') F_g
    double err = 0.0;                     // series truncation of the builds and the a' interpolation
    std::vector<double> dr, di;           // log coefficient D at the points
    std::vector<double> der, dei;         // D at the entries (column-major) when the points are nodes
    std::vector<double> logabs;           // log|z| at the points
    std::vector<cdouble> kbase;           // C/z + D log|z| at the entries (when the points are nodes)
    bool matches_geometry(double s_, double th_, double M_, double lam_) const {
        return s == s_ && theta == th_ && mach == M_ && lambda == lam_;
    }
    bool matches_points(const double* zz, int n) const;
};

class SmithKernel {
public:
    /// Angles in radians; sigma is used as given (wrap before).  Throws InvalidArgument at an
    /// exact acoustic resonance (a harmonic with a vanishing axial wavenumber discriminant) and
    /// for M = 0 with sigma = 0 (where the r = 0 harmonic is singular).
    /// `series_tol` in [kDefaultSeriesTol, kMaxSeriesTol]: relative summation target of the
    /// series tails (asymptotic order, Hurwitz terms, direct-tail cut-off and its Taylor steps,
    /// interpolation check: each exponent of the default is lowered by log(series_tol / 1e-13);
    /// the Chebyshev node count's by 0.9 times that); the log coefficient keeps its full accuracy.
    SmithKernel(double gap_chord, double stagger, double mach, double reduced_frequency, double sigma,
                double series_tol = kDefaultSeriesTol);
    /// The same kernel with the tails taken from a sweep table of the same geometry and lambda
    /// (at the table's points; elsewhere they are set up on demand).  The table must outlive the
    /// kernel.
    SmithKernel(double gap_chord, double stagger, double mach, double reduced_frequency, double sigma,
                const SweepTable* table, double series_tol = kDefaultSeriesTol);
    /// Sweep table for the collocation point sets xp, x: the tails at the points `sweep_points`
    /// returns, and the log coefficient there and at the entries.
    static SweepTable build_sweep_table(double gap_chord, double stagger, double mach, double reduced_frequency,
                                        const Eigen::Ref<const Eigen::VectorXd>& xp,
                                        const Eigen::Ref<const Eigen::VectorXd>& x);
    /// The tail part of a sweep table at the points z.
    static SweepTable build_sweep_tails(double gap_chord, double stagger, double mach, double reduced_frequency,
                                        const std::vector<double>& z);
    /// The points at which fill_interpolated (first attempt) or else fill_direct evaluates the
    /// kernel for these point sets (independent of sigma).
    static std::vector<double> sweep_points(double gap_chord, double stagger, double mach, double reduced_frequency,
                                            const Eigen::Ref<const Eigen::VectorXd>& xp,
                                            const Eigen::Ref<const Eigen::VectorXd>& x);

    /// One wave term: amp * exp(kappa z) (amplitude already divided by s/c).
    struct Term {
        cdouble amp;
        cdouble kappa;
    };
    /// Term of wave `wave` (1 upstream, 2 downstream) at circumferential wavenumber beta (per chord)
    /// with the discriminant root q = i sqrt(E) given explicitly.
    Term term(cdouble beta, cdouble q, int wave) const;
    /// The physical (causal) root q for a real wavenumber: E >= 0 -> i sqrt(E); E < 0 ->
    /// -sign(W) sqrt(-E) (the wave carries energy away from the row).
    cdouble q_physical(double beta) const;
    /// beta_r = (sigma - 2 pi r) / (s/c).
    double beta_r(long r) const;
    /// term(beta, q_physical(beta), wave).amp in real arithmetic (a cut-off harmonic, E > 0).
    cdouble tail_amplitude(double beta, int wave) const;

    /// Kernel matrix K[m,l] = K(xp[m] - x[l]) and log-coefficient matrix D[m,l] = D(xp[m] - x[l]).
    /// No z may be 0.
    void fill(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
              Eigen::MatrixXcd& K, Eigen::MatrixXcd& D, KernelStats& stats) const;

    /// Same matrices as `fill`, but the regular part R(z) = K(z) - C/z - D(z) log|z| of each side
    /// (z < 0 and z > 0, analytic on the closed half-interval) is evaluated at Chebyshev nodes
    /// and interpolated: the nearest singularities of R are the neighbouring blades' images at
    /// z = n s sin(theta) +- i n B s cos(theta), so the node count follows from their Bernstein
    /// ellipse and is verified by the decay of the Chebyshev coefficients (their tail is added
    /// to the truncation error).  Returns false, leaving K and D untouched, when interpolation
    /// would need more nodes than it saves (tight, highly staggered cascades); use `fill` then.
    bool fill_interpolated(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::MatrixXcd& K, Eigen::MatrixXcd& D, KernelStats& stats) const;

    /// Same matrices as `fill`, every entry summed by the per-point evaluator of the Chebyshev
    /// nodes (window harmonics, Hurwitz and direct tails vectorised over the entries): the
    /// choice when interpolation would not save work (few collocation points, or tight, highly
    /// staggered cascades).
    void fill_direct(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                     Eigen::MatrixXcd& K, Eigen::MatrixXcd& D, KernelStats& stats) const;

    /// Kernel at one point (same algorithm as fill).
    cdouble value(double z) const;
    /// Coefficient D(z) of log|z| in K(z), as an analytic function of z (branch-cut integral).
    cdouble log_coefficient(double z) const;
    /// D(z) from the Borel sum of the asymptotic tail coefficients (independent route; only
    /// well conditioned for moderate lambda |z| / B^2).
    cdouble log_coefficient_series(double z) const;
    /// Coefficient of 1/z (= sqrt(1 - M^2) / (2 pi)).
    double cauchy_coefficient() const;
    /// Plain partial sum over |r - r_c| <= n_half of the series (for brute-force checks).
    cdouble partial_sum(double z, long n_half) const;

private:
    /// with_lattices = false: the scalar parameters only (no resonance checks, no tails), for the
    /// reduced-frequency-independent series evaluated at lambda = 1 (see `asymptotic_series`).
    SmithKernel(double gap_chord, double stagger, double mach, double reduced_frequency, double sigma,
                bool with_lattices, double series_tol = kDefaultSeriesTol);
    struct Lattice {
        int g = 1;          // side: rho = beta - beta_c has sign g
        double a = 0.0;     // offset: |rho_j| = (2 pi / s) (j + a), j >= 0
        long r0 = 0;        // harmonic index of j = 0 (r = r0 - g j)
        int window = 1;     // j < window summed exactly
        double a_tail = 1;  // a + window
        int n_asym = 0;     // asymptotic order
        double asym_error = 0.0;
        // per wave (index 0: wave 1, 1: wave 2)
        cdouble kappa_lin[2];
        cdouble P0[2];              // leading asymptotic coefficient A_0 per wave
        std::vector<cdouble> c[2];  // regular power series in z of the Hurwitz tail
        std::vector<cdouble> d[2];  // log power series
        double t_h = 1.0;           // |t| below which the Hurwitz series is used
        double hurwitz_error = 0.0;
    };
    /// Offset a, harmonic r0 and window of the lattice on side g (from sigma).
    void lattice_offsets(Lattice& L, int g) const;
    /// Asymptotic order and Hurwitz series of the tail j >= window (from L.g and L.a_tail).
    void setup_tail(Lattice& L) const;
    /// Both lattices' tails and the merged near series (skipped when a sweep table serves).
    void ensure_tails() const;
    /// Lower end a_lo of the tail offsets a' = a + window, in [a_lo, a_lo + 1].
    double tail_start() const;
    /// out[i] += the tail j >= window of lattice L at z[i], for |z[i]| >= skip_below.
    void add_lattice_tail(const Lattice& L, const double* z, int n, cdouble* out, long& terms, double skip_below) const;
    /// out[i] += both lattices' tails from the sweep table (z = its points).
    void table_tails(const double* z, int n, cdouble* out) const;
    /// Node plan of fill_interpolated for `attempt` (0: rho^-N ~ 1e-13, 1: 1e-16): false when
    /// interpolation does not pay.
    bool plan_nodes(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                    int attempt, double zlen[2], long count[2], int nc[2], std::vector<double>& zn) const;
    /// Estimated relative truncation of the asymptotic tails (both lattices' series and Hurwitz sums).
    double series_error() const;
    /// P[wave][n (na+1) + p] = [u^n z^p] A(u) exp(kappa_c(u) z) on the side g (independent of sigma).
    /// The wave terms are homogeneous in (beta, lambda) (amplitude of degree 0, exponent of degree
    /// 1), so P[n][p](lambda) = lambda^(n+p) P[n][p](1): `unit_asymptotic_series` keeps the
    /// lambda = 1 series per geometry and scales them.
    void asymptotic_series(int g, int na, std::vector<cdouble> P[2]) const;
    /// The lambda = 1 series of asymptotic_series to an order Lh - 1 >= na (index n Lh + p), from
    /// a per-thread cache (valid until the next call on this thread).
    const std::vector<cdouble>* unit_asymptotic_series(int g, int na, int& Lh) const;
    cdouble wake(double z) const;
    cdouble tail_hurwitz(const Lattice& L, int wave, double z) const;
    void add_separable(double beta, int wave, const Eigen::Ref<const Eigen::VectorXd>& xp,
                       const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::MatrixXi& mask,
                       int mask_value, Eigen::MatrixXcd& K) const;
    void fill_log(const Eigen::Ref<const Eigen::VectorXd>& xp, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::MatrixXcd& D, double& err) const;
    /// D(z) = sum_i w_i exp(k_i z) (branch-cut quadrature converged for |z| <= zext, plus the
    /// pole residues); `cheb` holds its Chebyshev series on [-cheb_half, cheb_half].
    struct LogRep {
        std::vector<cdouble> w, k, cheb;
        double cheb_half = 0.0;
        double err = 0.0;
    };
    /// Cached per thread (independent of sigma).  By the same homogeneity D(z; lambda) =
    /// lambda Dhat(lambda z): the lambda = 1 representation for |z| <= zhat >= lambda zext is kept
    /// per geometry and scaled (weights and exponents by lambda).
    LogRep log_rep(double zext) const;
    LogRep log_rep_uncached(double zext) const;
    /// D(z[i]) from a representation (its Chebyshev series; zero at lambda = 0), split into re, im.
    void log_values(const LogRep& rep, const double* z, std::size_t n, double* re, double* im) const;
    /// Kernel K(z) (without D(z) log|z| removed) at n points z[i] != 0, term by term per point.
    void values(const double* z, int n, cdouble* out, long& terms) const;

    double s_, theta_, mach_, lambda_, sigma_;
    double series_slack_ = 0.0;  // log(series_tol / kDefaultSeriesTol) >= 0
    double window_radii_ = 16.0;  // the window of exact harmonics, in acoustic radii
    double sin_, cos_, B_, mx2_, beta_c_, delta_, r_sing_;
    cdouble kappa0_;
    double wake_factor_ = 0.0;
    mutable Lattice lat_[2];  // g = +1, g = -1 (tails set up by ensure_tails)
    // both lattices' Hurwitz tails merged, per wave, for |z| < min(z_h): regular and log|z| series
    mutable std::vector<cdouble> merged_c_[2], merged_d_[2];
    mutable double zh_min_ = 0.0;
    mutable bool tails_ready_ = false;
    const SweepTable* table_ = nullptr;
    mutable bool table_used_ = false;  // table_tails ran (its error then counts)
    /// out[i] += both lattices' merged Hurwitz tails at z[i] (on its side) for every
    /// |z[i]| < zh_min (vectorised).
    void near_tail(const double* z, int n, cdouble* out) const;
};

}  // namespace turboflutter::cascade::detail
