#pragma once
/// \file model.hpp
/// State-space aeroelastic model of a blade (theory eq. 7.1-7.8): the modal structure of
/// flutter::BladeModel, each strip's aerodynamics replaced by a Roger fit (roger.hpp) of its
/// non-dimensional transfer matrix
///     H_m(lambda) = [[i lambda C00, C01], [i lambda C10, C11]]  (C: the LINSUB 2 x 2 block),
/// so that [f / (rho V^2 c); m / (rho V^2 c^2)] = H_m [h / c; alpha] (flutter/aero.hpp conventions:
/// h normal to the chord [m], alpha anticlockwise about the strip's pitch axis [rad], time factor
/// exp(s t)).  With d = diag(1/c, 1) and i lambda = s c / V:
///     M_AE = M - sum Dr rho c^4   U^T d D2 d U,
///     C_AE = C - sum Dr rho V c^3 U^T d D1 d U,
///     K_AE = K - sum Dr rho V^2 c^2 U^T d D0 d U,
/// and per strip and lag an aerodynamic state x (2 entries) with
///     x' = (V / c) (A_j d U q - p_j x),   force on q: sum Dr rho V^2 c^2 U^T d x.
/// State vector [q; q'; x (strip-major, then lag)], z' = A z (eq. 7.8).
///
/// The real-coefficient fit represents travelling waves whose coefficients satisfy
/// H(-lambda) = conj H(lambda): IBPA 0 and 180 deg (as in the theory's example); at other IBPAs
/// the fit's residual says how far that holds.

#include "turboflutter/flutter/aero.hpp"
#include "turboflutter/flutter/strip.hpp"
#include "turboflutter/statespace/roger.hpp"

#include <Eigen/Core>
#include <vector>

namespace turboflutter::statespace {

/// H_m(lambda) of the file comment from a LINSUB 2 x 2 block at reduced frequency lambda.
Eigen::Matrix2cd strip_transfer(const Eigen::Matrix2cd& linsub_block, double reduced_frequency);

/// Roger fits of every strip's H_m at IBPA sigma [rad], sampled at the given reduced frequencies
/// with the aerodynamic provider (default: the cascade solver, flutter::linsub_aero()); checks for
/// an interruption before each sample (core/interrupt.hpp).
std::vector<RogerFit> fit_strips(const flutter::BladeModel& model, double ibpa,
                                 const Eigen::Ref<const Eigen::VectorXd>& reduced_frequency,
                                 const RogerOptions& options = {}, const flutter::AeroProvider& aero = {});

/// The assembled state-space model.
struct StateSpaceModel {
    Eigen::MatrixXd A;               ///< state matrix, n_states x n_states (file comment)
    Eigen::MatrixXd M_ae, C_ae, K_ae;  ///< P x P (file comment)
    int n_modes = 0;                 ///< P
    int n_aero_states = 0;           ///< 2 n_lags per strip, summed
    Eigen::VectorXcd structural_eigenvalues;  ///< the P roots with the aerodynamics off (Im > 0)
    Eigen::MatrixXcd structural_modes;        ///< P x P, their modal vectors
    int n_states() const { return static_cast<int>(A.rows()); }
};

/// Builds the model from the blade and one fit per strip (same order as model.strips; every fit
/// 2 x 2).  Throws InvalidArgument on mismatched sizes or a singular M_AE.
StateSpaceModel state_space(const flutter::BladeModel& model, const std::vector<RogerFit>& fits);

/// Eigenvalues of a state-space model.  The P aeroelastic roots are the oscillatory eigenvalues
/// assigned one-to-one to the structural roots (aerodynamics off) by the score
/// MAC(structural mode, q-part of the eigenvector) / (1 + |s - s_structural| / |s_structural|),
/// so that heavily damped roots of the aerodynamic lag states are not taken for modes.
struct StateSpaceRoots {
    Eigen::VectorXcd eigenvalues;    ///< all n_states eigenvalues [1/s]
    Eigen::VectorXcd aeroelastic;    ///< the P oscillatory roots with Im s > 0, increasing frequency
    Eigen::VectorXd damping_ratio;   ///< -Re s / |s| of those
    Eigen::VectorXd frequency_hz;    ///< Im s / (2 pi) of those
    Eigen::MatrixXcd modal_vectors;  ///< P x P: q-part of each root's eigenvector (unit 2-norm)
    bool complete = false;           ///< P oscillatory roots found
    std::string message;             ///< why not complete (empty otherwise)
};
StateSpaceRoots state_space_roots(const StateSpaceModel& model);

/// Free response from the initial state z0 (n_states) at the given times [s] (finite, >= 0):
/// returns the P x n_times modal coordinates q(t) = [I 0 0] exp(A t) z0.  Cost: one matrix
/// exponential per time (checks for an interruption before each, core/interrupt.hpp).  Throws
/// InvalidArgument naming the first time at which the response overflows (an unstable model).
Eigen::MatrixXd free_response(const StateSpaceModel& model, const Eigen::Ref<const Eigen::VectorXd>& z0,
                              const Eigen::Ref<const Eigen::VectorXd>& times);

}  // namespace turboflutter::statespace
