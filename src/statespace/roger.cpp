#include "turboflutter/statespace/roger.hpp"

#include "turboflutter/core/error.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace turboflutter::statespace {

using turboflutter::detail::require;
using turboflutter::detail::require_finite;
using cdouble = std::complex<double>;

namespace {
constexpr double kSep = 1.5;  // smallest ratio of two neighbouring lags
constexpr double kMaxZeroWeight = 1e6;  // largest RogerOptions::zero_weight
}

void RogerOptions::validate() const {
    require(n_lags >= 0 && n_lags <= 12, "n_lags", "in [0, 12]", n_lags);
    if (!lags.empty()) {
        require(static_cast<int>(lags.size()) == n_lags, "lags.size", "n_lags (or empty)",
                static_cast<double>(lags.size()));
        for (std::size_t j = 0; j < lags.size(); ++j)
            require(std::isfinite(lags[j]) && lags[j] > 0.0, "lags[" + std::to_string(j) + "]", "> 0 and finite",
                    lags[j]);
    }
    // beyond kMaxZeroWeight the weighted rows' squares swamp (or overflow) the least-squares
    // norms: the fit loses every other sample's digits
    require(std::isfinite(zero_weight) && zero_weight >= 1.0 && zero_weight <= kMaxZeroWeight, "zero_weight",
            "in [1, 1e6]", zero_weight);
    require(std::isfinite(tol) && tol > 0.0 && tol < 1.0, "tol", "in (0, 1)", tol);
    require(max_iter >= 1, "max_iter", ">= 1", max_iter);
}

Eigen::MatrixXcd RogerFit::evaluate(double reduced_frequency) const {
    require_finite(reduced_frequency, "reduced_frequency");
    const cdouble s(0.0, reduced_frequency);
    Eigen::MatrixXcd h = D0.cast<cdouble>() + s * D1.cast<cdouble>() + (s * s) * D2.cast<cdouble>();
    for (Eigen::Index j = 0; j < lags.size(); ++j) h += A[static_cast<std::size_t>(j)].cast<cdouble>() / (lags(j) + s);
    return h;
}

namespace {

// The linear part of the fit for fixed lags: rows [Re; Im] of every sample (the imaginary row of a
// lambda = 0 sample, identically zero in every basis function, is left out), columns
// 1, i lambda, (i lambda)^2, 1 / (p_j + i lambda); right-hand sides one per matrix entry.
struct Linear {
    Eigen::MatrixXd X;  // (3 + n_lags) x n_entries
    Eigen::VectorXd r;  // weighted residuals, stacked over the entries
    double norm2 = 0.0;
};

struct Problem {
    Eigen::VectorXd lam;
    Eigen::MatrixXd Y;          // rows x entries (weighted)
    std::vector<int> row_k;     // sample of each row
    std::vector<int> row_imag;  // 0: real part, 1: imaginary part
    std::vector<double> row_w;  // weight of each row

    Eigen::MatrixXd basis(const Eigen::VectorXd& lags) const {
        const Eigen::Index rows = static_cast<Eigen::Index>(row_k.size()), nl = lags.size();
        Eigen::MatrixXd B(rows, 3 + nl);
        for (Eigen::Index i = 0; i < rows; ++i) {
            const double l = lam(row_k[static_cast<std::size_t>(i)]);
            const bool im = row_imag[static_cast<std::size_t>(i)] != 0;
            const double w = row_w[static_cast<std::size_t>(i)];
            const cdouble s(0.0, l);
            const cdouble b[3] = {1.0, s, s * s};
            for (int c = 0; c < 3; ++c) B(i, c) = w * (im ? b[c].imag() : b[c].real());
            for (Eigen::Index j = 0; j < nl; ++j) {
                const cdouble v = 1.0 / (lags(j) + s);
                B(i, 3 + j) = w * (im ? v.imag() : v.real());
            }
        }
        return B;
    }

    Linear solve(const Eigen::VectorXd& lags) const {
        const Eigen::MatrixXd B = basis(lags);
        Linear out;
        out.X = B.colPivHouseholderQr().solve(Y);
        const Eigen::MatrixXd R = Y - B * out.X;
        out.r = Eigen::Map<const Eigen::VectorXd>(R.data(), R.size());
        out.norm2 = out.r.squaredNorm();
        return out;
    }
};

}  // namespace

RogerFit roger_fit(const Eigen::Ref<const Eigen::VectorXd>& reduced_frequency,
                   const std::vector<Eigen::MatrixXcd>& samples, const RogerOptions& options) {
    options.validate();
    const Eigen::Index nk = reduced_frequency.size();
    require(nk >= 1, "reduced_frequency.size", ">= 1", 0.0);
    require(static_cast<Eigen::Index>(samples.size()) == nk, "samples.size", "reduced_frequency.size() = " + std::to_string(nk),
            static_cast<double>(samples.size()));
    const Eigen::Index nh = samples[0].rows();
    require(nh >= 1 && samples[0].cols() == nh, "samples[0]", "a square matrix", static_cast<double>(samples[0].cols()));
    for (Eigen::Index k = 0; k < nk; ++k) {
        const std::string name = "reduced_frequency[" + std::to_string(k) + "]";
        require_finite(reduced_frequency(k), name);
        require(reduced_frequency(k) >= 0.0, name, ">= 0", reduced_frequency(k));
        for (Eigen::Index q = 0; q < k; ++q)
            require(reduced_frequency(q) != reduced_frequency(k), name, "distinct from the other samples",
                    reduced_frequency(k));
        const Eigen::MatrixXcd& h = samples[static_cast<std::size_t>(k)];
        require(h.rows() == nh && h.cols() == nh, "samples[" + std::to_string(k) + "]",
                std::to_string(nh) + " x " + std::to_string(nh), static_cast<double>(h.rows()));
        require(h.allFinite(), "samples[" + std::to_string(k) + "]", "finite entries", NAN);
    }
    const int nl = options.n_lags;

    Problem pb;
    pb.lam = reduced_frequency;
    for (Eigen::Index k = 0; k < nk; ++k) {
        const bool zero = reduced_frequency(k) == 0.0;
        pb.row_k.push_back(static_cast<int>(k));
        pb.row_imag.push_back(0);
        pb.row_w.push_back(zero ? options.zero_weight : 1.0);
        if (!zero) {
            pb.row_k.push_back(static_cast<int>(k));
            pb.row_imag.push_back(1);
            pb.row_w.push_back(1.0);
        }
    }
    const Eigen::Index rows = static_cast<Eigen::Index>(pb.row_k.size()), ne = nh * nh;
    require(rows >= 3 + nl, "reduced_frequency.size",
            "enough samples for 3 + n_lags = " + std::to_string(3 + nl) +
                " real equations per entry (2 per lambda > 0, 1 at lambda = 0)",
            static_cast<double>(nk));
    pb.Y.resize(rows, ne);
    for (Eigen::Index i = 0; i < rows; ++i) {
        const Eigen::MatrixXcd& h = samples[static_cast<std::size_t>(pb.row_k[static_cast<std::size_t>(i)])];
        const bool im = pb.row_imag[static_cast<std::size_t>(i)] != 0;
        for (Eigen::Index e = 0; e < ne; ++e) {
            const cdouble v = h(e % nh, e / nh);
            pb.Y(i, e) = pb.row_w[static_cast<std::size_t>(i)] * (im ? v.imag() : v.real());
        }
    }

    // every entry's residual relative to that entry's size, so that the small entries (the lift
    // due to plunge, which carries the bending mode's aerodynamic damping) weigh as much in the
    // choice of the lags as the large ones; the coefficients of each entry do not depend on it
    Eigen::VectorXd scale(ne);
    for (Eigen::Index e = 0; e < ne; ++e) {
        scale(e) = pb.Y.col(e).cwiseAbs().maxCoeff();
        if (!(scale(e) > 0.0)) scale(e) = 1.0;
        pb.Y.col(e) /= scale(e);
    }
    // starting lags: the given ones, or spread geometrically over the sampled frequencies
    const double lmax = std::max(reduced_frequency.maxCoeff(), 1e-6);
    double lmin = lmax;
    for (Eigen::Index k = 0; k < nk; ++k)
        if (reduced_frequency(k) > 0.0) lmin = std::min(lmin, reduced_frequency(k));
    lmin = std::max(lmin, 1e-3 * lmax);
    Eigen::VectorXd lags(nl);
    for (int j = 0; j < nl; ++j)
        lags(j) = options.lags.empty() ? lmin * std::pow(lmax / lmin, (j + 0.5) / std::max(nl, 1))
                                       : options.lags[static_cast<std::size_t>(j)];

    RogerFit fit;
    Linear lin;
    fit.converged = true;
    if (!options.fit_lags || nl == 0) {
        lin = pb.solve(lags);
    } else {
        // Levenberg-Marquardt on u = log p (variable projection: the coefficients are re-solved
        // for every trial); forward-difference Jacobian of the residual vector
        // lags kept within the sampled band (a lag far outside it is indistinguishable from D0 or
        // D1 there, and the nearly cancelling coefficients make a useless time-domain model)
        const double umin = std::log(0.01 * lmax), umax = std::log(2.0 * lmax);
        // the lags, sorted, stay a factor kSep apart: two coalescing lags would let the linear
        // fit build a derivative from a huge difference of two terms (cancelling coefficients of
        // 1e7 in an otherwise well fitted matrix, useless in the time domain)
        const double lsep = std::log(kSep);
        auto project = [&](Eigen::VectorXd v) {
            std::sort(v.data(), v.data() + v.size());
            for (int j = 0; j < nl; ++j) {
                v(j) = std::min(umax - (nl - 1 - j) * lsep, std::max(umin + j * lsep, v(j)));
                if (j > 0) v(j) = std::max(v(j), v(j - 1) + lsep);
            }
            return v;
        };
        Eigen::VectorXd u = project(lags.array().log().matrix());
        lin = pb.solve(u.array().exp().matrix());
        double mu = 1e-3;
        fit.converged = false;
        for (int it = 1; it <= options.max_iter; ++it) {
            fit.iterations = it;
            Eigen::MatrixXd J(lin.r.size(), nl);
            for (int j = 0; j < nl; ++j) {
                Eigen::VectorXd up = u;
                const double h = 1e-7 * std::max(1.0, std::abs(u(j)));
                up(j) += h;
                J.col(j) = (pb.solve(up.array().exp().matrix()).r - lin.r) / h;
            }
            const Eigen::MatrixXd JtJ = J.transpose() * J;
            const Eigen::VectorXd g = J.transpose() * lin.r;
            bool accepted = false;
            double rel = 0.0;
            for (int tries = 0; tries < 30 && !accepted; ++tries) {
                Eigen::MatrixXd Mm = JtJ;
                for (int j = 0; j < nl; ++j) Mm(j, j) += mu * std::max(JtJ(j, j), 1e-300);
                Eigen::VectorXd un = project(u - Mm.ldlt().solve(g));
                if (!un.allFinite()) {
                    mu *= 10.0;
                    continue;
                }
                const Linear ln = pb.solve(un.array().exp().matrix());
                if (ln.norm2 < lin.norm2) {
                    rel = (lin.norm2 - ln.norm2) / std::max(lin.norm2, 1e-300);
                    u = un;
                    lin = ln;
                    mu = std::max(mu / 3.0, 1e-12);
                    accepted = true;
                } else {
                    mu *= 4.0;
                }
            }
            if (!accepted || rel < options.tol || lin.norm2 <= 1e-30 * std::max(pb.Y.squaredNorm(), 1e-300)) {
                // no decrease left (a minimum to the tolerance of the step) or a relative decrease below tol
                fit.converged = true;
                break;
            }
        }
        lags = u.array().exp().matrix();
        if (!fit.converged)
            fit.message = "lag iteration not converged after max_iter = " + std::to_string(options.max_iter) +
                          " Levenberg-Marquardt steps";
    }

    // unpack, lags increasing
    std::vector<int> order(static_cast<std::size_t>(nl));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return lags(a) < lags(b); });
    auto entry_matrix = [&](Eigen::Index row) {
        Eigen::MatrixXd m(nh, nh);
        for (Eigen::Index e = 0; e < ne; ++e) m(e % nh, e / nh) = lin.X(row, e) * scale(e);
        return m;
    };
    fit.D0 = entry_matrix(0);
    fit.D1 = entry_matrix(1);
    fit.D2 = entry_matrix(2);
    fit.lags.resize(nl);
    for (int j = 0; j < nl; ++j) {
        fit.lags(j) = lags(order[static_cast<std::size_t>(j)]);
        fit.A.push_back(entry_matrix(3 + order[static_cast<std::size_t>(j)]));
    }
    // accuracy on the samples (unweighted)
    double sum2 = 0.0, ref2 = 0.0, emax = 0.0, hmax = 0.0;
    for (Eigen::Index k = 0; k < nk; ++k) {
        const Eigen::MatrixXcd& h = samples[static_cast<std::size_t>(k)];
        const Eigen::MatrixXcd d = h - fit.evaluate(reduced_frequency(k));
        sum2 += d.squaredNorm();
        ref2 += h.squaredNorm();
        emax = std::max(emax, d.cwiseAbs().maxCoeff());
        hmax = std::max(hmax, h.cwiseAbs().maxCoeff());
    }
    fit.residual = ref2 > 0.0 ? std::sqrt(sum2 / ref2) : std::sqrt(sum2);
    fit.max_error = hmax > 0.0 ? emax / hmax : emax;
    // never a non-finite fit flagged converged (e.g. samples whose squares overflow)
    bool finite = std::isfinite(fit.residual) && std::isfinite(fit.max_error) && fit.D0.allFinite() &&
                  fit.D1.allFinite() && fit.D2.allFinite() && fit.lags.allFinite();
    for (const auto& a : fit.A) finite = finite && a.allFinite();
    if (!finite) {
        fit.converged = false;
        fit.message = "the fit is not finite (residual " + turboflutter::detail::to_string_prec(fit.residual) +
                      "): rescale the samples";
    }
    return fit;
}

}  // namespace turboflutter::statespace
