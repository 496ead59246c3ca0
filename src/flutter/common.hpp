#pragma once
/// \file common.hpp
/// Helpers shared by the flutter sources (internal).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/parallel.hpp"

namespace turboflutter::flutter::detail {

/// The library's worker-thread loop (src/core/parallel.hpp).
using turboflutter::detail::parallel_for;

/// Unit 2-norm eigenvector whose largest component is real and positive.
inline Eigen::VectorXcd normalise(const Eigen::VectorXcd& v) {
    Eigen::Index imax = 0;
    v.cwiseAbs().maxCoeff(&imax);
    const double a = std::abs(v(imax));
    if (!(a > 0)) return v;
    Eigen::VectorXcd out = v * (std::conj(v(imax)) / a);
    return out / out.norm();
}

/// Upper Cholesky factor L^T of a modal mass M = L L^T (PkResult::mass_factor).
inline Eigen::MatrixXd mass_factor(const Eigen::MatrixXd& mass) {
    return Eigen::MatrixXd(Eigen::LLT<Eigen::MatrixXd>(mass).matrixU());
}

/// Modal vectors (columns) in the coordinates of the mass-weighted MAC: L^T v with L^T =
/// `factor` (PkResult::mass_factor), or v as it is when the factor is empty or of another size.
inline Eigen::MatrixXcd mac_coordinates(const Eigen::MatrixXd& factor, const Eigen::MatrixXcd& v) {
    if (factor.rows() == v.rows() && factor.cols() == v.rows()) return factor.cast<std::complex<double>>() * v;
    return v;
}

/// Balanced first-order state matrix of M q'' + C q' + K q = 0 (real or complex K, C), given
/// the lower Cholesky factor L of M = L L^T: with y = L^T q, y'' + L^-1 C L^-T y' + L^-1 K L^-T y
/// = 0, and the state (y, y' / w_r), w_r^2 the mean |diagonal| of L^-1 K L^-T (1 if that is zero).
/// Its eigenvalues are those of the textbook matrix [[0, I], [-M^-1 K, -M^-1 C]], but its entries
/// are all of the size of the frequencies (not of their squares, nor scaled by disparate modal
/// masses), so they come out with a relative error near machine precision.  The modal part of an
/// eigenvector is q = L^-T y (modal_from_balanced).
template <class Matrix>
Matrix balanced_state_matrix(const Eigen::MatrixXd& lower, const Matrix& k, const Matrix& c) {
    using Scalar = typename Matrix::Scalar;
    const Matrix l = lower.cast<Scalar>();
    const auto congruence = [&](const Matrix& x) -> Matrix {
        const Matrix y = l.template triangularView<Eigen::Lower>().solve(x);           // L^-1 X
        return l.template triangularView<Eigen::Lower>().solve(y.transpose()).transpose();  // L^-1 X L^-T
    };
    const Matrix kt = congruence(k), ct = congruence(c);
    double wr = std::sqrt(kt.diagonal().cwiseAbs().mean());
    if (!(wr > 0) || !std::isfinite(wr)) wr = 1.0;
    const Eigen::Index n = k.rows();
    Matrix a = Matrix::Zero(2 * n, 2 * n);
    a.topRightCorner(n, n) = wr * Matrix::Identity(n, n);
    a.bottomLeftCorner(n, n) = -kt / wr;
    a.bottomRightCorner(n, n) = -ct;
    return a;
}

/// Modal vector q = L^-T y from the head y (length P) of an eigenvector of
/// balanced_state_matrix, normalised (normalise()).
inline Eigen::VectorXcd modal_from_balanced(const Eigen::MatrixXd& lower, const Eigen::VectorXcd& y) {
    const Eigen::MatrixXcd lt = lower.transpose().cast<std::complex<double>>();
    return normalise(lt.triangularView<Eigen::Upper>().solve(y));
}

/// Step rule of the p-k frequency iteration (eq. 6.12) on the residual r(w) = Im s(w) - w:
/// the fixed point w <- Im s; with `secant`, a secant step on r after the second solve, from the
/// third solve on the inverse quadratic interpolation of the last three (w, r) when it lands inside
/// the bracket below (r is curved near an acoustic resonance: the secant alone then creeps), and, once
/// two solves bracket the root of r (opposite signs), the Illinois regula falsi step whenever
/// the other step leaves the bracket or does not halve |r| (near an acoustic resonance the
/// coefficients vary like a square root of lambda and the plain steps can cycle).
class FrequencyIteration {
public:
    explicit FrequencyIteration(bool secant) : secant_(secant) {}

    /// The next frequency after a solve at w gave Im s = g (w > 0).  `bracket` = false (a solve
    /// with a coarser provider, PkOptions::start_aero): the point serves the secant step but not
    /// the bracket, which must hold points of the same function r.
    double next(double w, double g, bool bracket = true) {
        const double r = g - w;
        // the bracket: the latest points with r > 0 and with r < 0 (Illinois: the value of an
        // end kept twice in a row is halved)
        if (!bracket) {
        } else if (r > 0) {
            if (neg_kept_ >= 1 && have_neg_) r_neg_ *= 0.5;
            w_pos_ = w, r_pos_ = r, have_pos_ = true;
            ++neg_kept_;
            pos_kept_ = 0;
        } else {
            if (pos_kept_ >= 1 && have_pos_) r_pos_ *= 0.5;
            w_neg_ = w, r_neg_ = r, have_neg_ = true;
            ++pos_kept_;
            neg_kept_ = 0;
        }
        double w_next = g;
        if (secant_ && n_ >= 1 && r != r_old_) {
            const double w_sec = w - r * (w - w_old_) / (r - r_old_);
            if (std::isfinite(w_sec) && w_sec > 0.5 * w && w_sec < 2.0 * w) w_next = w_sec;
        }
        if (secant_ && n_ >= 2 && r != r_old_ && r != r_old2_ && r_old_ != r_old2_) {
            // w as the quadratic in r through the last three points, at r = 0
            const double w_iqi = w * r_old_ * r_old2_ / ((r - r_old_) * (r - r_old2_)) +
                                 w_old_ * r * r_old2_ / ((r_old_ - r) * (r_old_ - r_old2_)) +
                                 w_old2_ * r * r_old_ / ((r_old2_ - r) * (r_old2_ - r_old_));
            const double lo = std::min(w_pos_, w_neg_), hi = std::max(w_pos_, w_neg_);
            if (have_pos_ && have_neg_ && w_iqi > lo && w_iqi < hi) w_next = w_iqi;
        }
        if (secant_ && have_pos_ && have_neg_) {
            const double lo = std::min(w_pos_, w_neg_), hi = std::max(w_pos_, w_neg_);
            const bool stalled = n_ >= 1 && std::abs(r) > 0.5 * std::abs(r_old_);
            if (!(w_next > lo && w_next < hi) || stalled) {
                w_next = w_pos_ - r_pos_ * (w_neg_ - w_pos_) / (r_neg_ - r_pos_);
                if (!(w_next > lo && w_next < hi)) w_next = 0.5 * (lo + hi);
            }
        }
        w_old2_ = w_old_;
        r_old2_ = r_old_;
        w_old_ = w;
        r_old_ = r;
        ++n_;
        return w_next;
    }

private:
    bool secant_;
    int n_ = 0;  // solves so far
    double w_old_ = NAN, r_old_ = NAN, w_old2_ = NAN, r_old2_ = NAN;
    double w_pos_ = NAN, r_pos_ = NAN, w_neg_ = NAN, r_neg_ = NAN;
    bool have_pos_ = false, have_neg_ = false;
    int pos_kept_ = 0, neg_kept_ = 0;
};

}  // namespace turboflutter::flutter::detail
