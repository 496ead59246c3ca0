// Dense quadratic eigenproblem det(s^2 M + s C + K - A) = 0 of the rotor formulations.
#include "rotor/eigensolve.hpp"

#include "rotor/checks.hpp"
#include "turboflutter/rotor/eigenvalues.hpp"
#include "turboflutter/core/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#ifdef TURBOFLUTTER_HAVE_LAPACK
extern "C" void zgeev_(const char* jobvl, const char* jobvr, const int* n, std::complex<double>* a, const int* lda,
                       std::complex<double>* w, std::complex<double>* vl, const int* ldvl, std::complex<double>* vr,
                       const int* ldvr, std::complex<double>* work, const int* lwork, double* rwork, int* info);
#endif

namespace turboflutter::rotor {

std::string eigensolver_backend() {
#ifdef TURBOFLUTTER_HAVE_LAPACK
    return "lapack-zgeev";
#else
    return "eigen";
#endif
}

}  // namespace turboflutter::rotor

namespace turboflutter::rotor::detail {

namespace {

using cdouble = std::complex<double>;

// balance(): largest scaling factor 2^400 (the entries of a matrix accepted by check_scaled stay
// within the double range)
constexpr double kMaxBalance = 0x1p400;
// range of max |entry| of the scaled matrices M^-1 F, M^-1 C handed to the eigensolver
constexpr double kMaxScaled = 1e300, kMinScaled = 1e-290;

// Diagonal similarity B -> D^{-1} B D with powers of two (Parlett-Reinsch balancing): returns D.
Eigen::VectorXd balance(Eigen::MatrixXcd& b) {
    const Eigen::Index n = b.rows();
    Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
    bool done = false;
    for (int sweep = 0; sweep < 50 && !done; ++sweep) {
        done = true;
        for (Eigen::Index i = 0; i < n; ++i) {
            double c = 0.0, r = 0.0;
            for (Eigen::Index j = 0; j < n; ++j)
                if (j != i) {
                    c += std::abs(b(j, i));
                    r += std::abs(b(i, j));
                }
            if (c == 0.0 || r == 0.0 || !std::isfinite(c + r)) continue;
            double f = 1.0;
            const double s = c + r;
            // factors bounded to 2^+-kMaxBalanceExp (LAPACK's zgebal bounds them by its safe minimum)
            while (c < r / 2.0 && f < kMaxBalance) {
                c *= 2.0;
                r /= 2.0;
                f *= 2.0;
            }
            while (c >= r * 2.0 && f > 1.0 / kMaxBalance) {
                c /= 2.0;
                r *= 2.0;
                f /= 2.0;
            }
            if (c + r < 0.95 * s) {
                done = false;
                d(i) *= f;
                b.row(i) /= f;
                b.col(i) *= f;
            }
        }
    }
    return d;
}

// Eigenvalues (and right eigenvectors) of a general complex matrix.
bool complex_eig(Eigen::MatrixXcd b, bool vectors, Eigen::VectorXcd& values, Eigen::MatrixXcd& vecs) {
    const Eigen::VectorXd d = balance(b);
#ifdef TURBOFLUTTER_HAVE_LAPACK
    const int n = static_cast<int>(b.rows());
    values.resize(n);
    if (vectors) vecs.resize(n, n);
    const char jobvl = 'N', jobvr = vectors ? 'V' : 'N';
    const int one = 1, ldvr = vectors ? n : 1;
    int lwork = -1, info = 0;
    cdouble query;
    Eigen::VectorXd rwork(2 * n);
    cdouble dummy;
    zgeev_(&jobvl, &jobvr, &n, b.data(), &n, values.data(), &dummy, &one, vectors ? vecs.data() : &dummy, &ldvr,
           &query, &lwork, rwork.data(), &info);
    lwork = std::max(1, static_cast<int>(query.real()));
    Eigen::VectorXcd work(lwork);
    zgeev_(&jobvl, &jobvr, &n, b.data(), &n, values.data(), &dummy, &one, vectors ? vecs.data() : &dummy, &ldvr,
           work.data(), &lwork, rwork.data(), &info);
    const bool ok = info == 0;
#else
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(b, vectors);
    const bool ok = es.info() == Eigen::Success;
    values = es.eigenvalues();
    if (vectors) vecs = es.eigenvectors();
#endif
    if (vectors) vecs = d.asDiagonal() * vecs;
    return ok;
}

// Unit 2-norm, largest-magnitude entry real and positive.
void normalise_columns(Eigen::MatrixXcd& v) {
    for (Eigen::Index j = 0; j < v.cols(); ++j) {
        auto col = v.col(j);
        const double nrm = col.norm();
        if (nrm == 0.0) continue;
        Eigen::Index imax = 0;
        col.cwiseAbs().maxCoeff(&imax);
        const cdouble phase = std::abs(col(imax)) > 0.0 ? std::conj(col(imax)) / std::abs(col(imax)) : cdouble(1.0);
        col *= phase / nrm;
    }
}

// Cholesky factor of M after checking that M is symmetric positive definite.
Eigen::LLT<Eigen::MatrixXd> checked_cholesky(const Eigen::Ref<const Eigen::MatrixXd>& M, const std::string& name) {
    const double scale = M.cwiseAbs().maxCoeff();
    if (!((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-10 * scale))
        throw InvalidArgument(name + " must be symmetric (|M - M^T| <= 1e-10 max|M|)");
    Eigen::LLT<Eigen::MatrixXd> llt(M);
    if (scale == 0.0 || llt.info() != Eigen::Success)
        throw InvalidArgument(name + " must be positive definite (Cholesky factorisation failed)");
    return llt;
}

// max |entry| over the real and imaginary parts, and whether every entry is finite
double max_entry(const Eigen::Ref<const Eigen::MatrixXcd>& a, bool& finite) {
    double amax = 0.0;
    finite = true;
    for (Eigen::Index j = 0; j < a.cols(); ++j)
        for (Eigen::Index i = 0; i < a.rows(); ++i) {
            const cdouble v = a(i, j);
            if (!std::isfinite(v.real()) || !std::isfinite(v.imag()))
                finite = false;
            else
                amax = std::max(amax, std::max(std::abs(v.real()), std::abs(v.imag())));
        }
    return amax;
}

bool in_range(double amax, bool finite) { return finite && amax <= kMaxScaled && (amax == 0.0 || amax >= kMinScaled); }

// Throws InvalidArgument unless every entry of the scaled matrix `scaled` (M^-1 X) is finite and
// max |entry| is 0 or within [kMinScaled, kMaxScaled]: beyond, the balancing and the eigensolver
// (LAPACK's xerbla exits the process on a NaN) would overflow or lose every digit to underflow.
// The message leads with the inputs to blame: those of X (`x_names`, e.g. "stiffness_blade,
// aero_coefficients") when X itself is out of range, else the mass; `what` names the product.
void check_scaled(const Eigen::MatrixXcd& scaled, const Eigen::MatrixXcd& x, const std::string& what,
                  const std::string& mass_name, const std::string& x_names) {
    bool finite = true;
    const double amax = max_entry(scaled, finite);
    if (in_range(amax, finite)) return;
    bool x_finite = true;
    const double xmax = max_entry(x, x_finite);
    const std::string lead = in_range(xmax, x_finite) ? mass_name + " and " + x_names : x_names + " and " + mass_name;
    const std::string got = finite ? "an entry of magnitude " + turboflutter::detail::to_string_prec(amax)
                                   : "a non-finite entry (overflow)";
    throw InvalidArgument(lead + " must be rescaled (other units): " + what + " has " + got +
                          ", outside the range [1e-290, 1e300] (or 0) that the eigensolver handles");
}

// "stiffness_blade - aero_coefficients" -> "stiffness_blade, aero_coefficients"
std::string name_list(std::string names) {
    const std::string minus = " - ";
    for (std::size_t at = names.find(minus); at != std::string::npos; at = names.find(minus, at))
        names.replace(at, minus.size(), ", ");
    return names;
}

}  // namespace

void require_spd(const Eigen::Ref<const Eigen::MatrixXd>& M, const std::string& name) { checked_cholesky(M, name); }

QuadraticRoots quadratic_roots(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::MatrixXd>& C,
                               const Eigen::Ref<const Eigen::MatrixXcd>& F, bool compute_vectors,
                               const std::string& mass_name, const std::string& force_name,
                               const std::string& damping_name) {
    const Eigen::Index n = M.rows();
    const Eigen::LLT<Eigen::MatrixXd> llt = checked_cholesky(M, mass_name);
    // B = M^{-1} F, real and imaginary parts separately (real Cholesky factor).
    Eigen::MatrixXcd B(n, n);
    {
        const Eigen::MatrixXd re = llt.solve(Eigen::MatrixXd(F.real()));
        const Eigen::MatrixXd im = llt.solve(Eigen::MatrixXd(F.imag()));
        B.real() = re;
        B.imag() = im;
    }
    const bool damped = C.size() > 0 && !C.isZero(0.0);
    check_scaled(B, F, mass_name + "^-1 (" + force_name + ")", mass_name, name_list(force_name));
    QuadraticRoots out;
    Eigen::VectorXcd values;
    Eigen::MatrixXcd vecs;
    if (!damped) {
        out.converged = complex_eig(B, compute_vectors, values, vecs);
        out.s.resize(n);
        const cdouble i1(0.0, 1.0);
        for (Eigen::Index k = 0; k < n; ++k) {
            cdouble s = i1 * std::sqrt(values(k));
            if (std::abs(s.imag()) <= 1e-13 * std::abs(s) && s.real() < 0.0) s = -s;  // divergence pair
            out.s(k) = s;
        }
        if (compute_vectors) out.vectors = vecs;
    } else {
        Eigen::MatrixXcd Z = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
        Z.topRightCorner(n, n).setIdentity();
        Z.bottomLeftCorner(n, n) = -B;
        Z.bottomRightCorner(n, n) = -llt.solve(Eigen::MatrixXd(C)).cast<cdouble>();
        check_scaled(Z.bottomRightCorner(n, n), C.cast<cdouble>(), mass_name + "^-1 " + damping_name, mass_name,
                     damping_name);
        out.converged = complex_eig(Z, compute_vectors, values, vecs);
        std::vector<Eigen::Index> idx(static_cast<std::size_t>(2 * n));
        std::iota(idx.begin(), idx.end(), Eigen::Index(0));
        // Largest Im s first; a zero frequency (|Im s| <= 1e-13 |s|) counts as Im s = 0 and ties go to the
        // larger Re s (the less stable root, as for an undamped divergence pair).
        auto freq = [&](Eigen::Index a) {
            return std::abs(values(a).imag()) <= 1e-13 * std::abs(values(a)) ? 0.0 : values(a).imag();
        };
        std::stable_sort(idx.begin(), idx.end(), [&](Eigen::Index a, Eigen::Index b) {
            return freq(a) > freq(b) || (freq(a) == freq(b) && values(a).real() > values(b).real());
        });
        out.s.resize(n);
        if (compute_vectors) out.vectors.resize(n, n);
        for (Eigen::Index k = 0; k < n; ++k) {
            out.s(k) = values(idx[static_cast<std::size_t>(k)]);
            if (compute_vectors) out.vectors.col(k) = vecs.col(idx[static_cast<std::size_t>(k)]).head(n);
        }
        if (out.converged && n > 0 && !(freq(idx[static_cast<std::size_t>(n - 1)]) > 0.0)) {
            out.message = "fewer than " + std::to_string(n) +
                          " roots have Im s > 0 (overdamped or divergent modes): returned the " + std::to_string(n) +
                          " roots of largest Im s";
        }
    }
    if (!out.converged) out.message = "the eigenvalue iteration did not converge";
    if (out.converged && !out.s.allFinite()) {
        out.converged = false;
        out.message = "the eigensolver returned non-finite roots";
    }
    // Sort by ascending Im s, then Re s.
    std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), Eigen::Index(0));
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
        const cdouble x = out.s(a), y = out.s(b);
        return x.imag() < y.imag() || (x.imag() == y.imag() && x.real() < y.real());
    });
    Eigen::VectorXcd s_sorted(n);
    Eigen::MatrixXcd v_sorted(compute_vectors ? n : 0, compute_vectors ? n : 0);
    for (Eigen::Index k = 0; k < n; ++k) {
        s_sorted(k) = out.s(order[static_cast<std::size_t>(k)]);
        if (compute_vectors) v_sorted.col(k) = out.vectors.col(order[static_cast<std::size_t>(k)]);
    }
    out.s = s_sorted;
    if (compute_vectors) {
        normalise_columns(v_sorted);
        out.vectors = v_sorted;
    }
    return out;
}

}  // namespace turboflutter::rotor::detail
