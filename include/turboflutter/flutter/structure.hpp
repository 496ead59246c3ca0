#pragma once
/// \file structure.hpp
/// Structural model of one blade in P modal coordinates q (eq. 6.1, generalised).
///
/// Equation of motion (time factor exp(s t), s = -zeta |s| + i w):
///     M q'' + C q' + K q = F_aero(q)
/// M (mass) must be symmetric positive definite; K (stiffness) symmetric; C (damping) any real
/// P x P matrix (a skew-symmetric part models gyroscopic/Coriolis coupling).  The matrices are
/// full: the model need not be mass-normalised or diagonal.
///
/// A rotating blade is described by a StructuralTable: M, K, C tabulated at several rotational
/// speeds (a Campbell diagram from a pre-stressed FE modal analysis) and interpolated entry by
/// entry with a natural cubic spline in Omega^2 (so the classical law K = K0 + Omega^2 K1 is
/// reproduced exactly, already from two speeds).  The mode shapes are assumed not to change with
/// speed (as in chapter 6 of the theory).

#include <Eigen/Core>
#include <vector>

namespace turboflutter::flutter {

/// Modal mass, stiffness and damping matrices (P x P).
struct StructuralModel {
    Eigen::MatrixXd mass;       ///< M [kg-like modal units], symmetric positive definite
    Eigen::MatrixXd stiffness;  ///< K [N/m-like modal units], symmetric
    Eigen::MatrixXd damping;    ///< C, any real P x P; an empty (0 x 0) matrix means C = 0

    /// Number of modes P.
    int n_modes() const { return static_cast<int>(mass.rows()); }
    /// Damping matrix, zero-filled when `damping` is empty.
    Eigen::MatrixXd damping_or_zero() const;

    /// Throws InvalidArgument naming the matrix and the violated condition: square shapes that
    /// agree, finite entries, M symmetric positive definite, K symmetric (relative tolerance
    /// 1e-10 of the largest entry).
    void validate() const;
};

/// Diagonal model with modal masses m_p and natural frequencies f_p [Hz]: K = diag(m_p (2 pi f_p)^2),
/// optional modal damping ratios zeta_p: C = diag(2 zeta_p m_p 2 pi f_p) (empty = undamped).
StructuralModel modal_structure(const Eigen::Ref<const Eigen::VectorXd>& modal_mass,
                                const Eigen::Ref<const Eigen::VectorXd>& frequency_hz,
                                const Eigen::Ref<const Eigen::VectorXd>& damping_ratio = Eigen::VectorXd());

/// Structural matrices tabulated against rotational speed.
struct StructuralTable {
    std::vector<double> rpm;                 ///< strictly increasing, >= 0, at least one entry
    std::vector<StructuralModel> models;     ///< one model per rpm, all of the same size P

    /// Throws InvalidArgument (rpm order/sign, sizes, every model valid).
    void validate() const;
    /// Interpolated model at `rpm_value` (natural cubic spline in Omega^2 per entry; two entries give
    /// a straight line in Omega^2).  A single entry is a speed-independent structure, returned for
    /// any rpm >= 0.  Otherwise throws InvalidArgument outside [rpm.front(), rpm.back()] (no
    /// extrapolation) and if the interpolated mass is not SPD.
    StructuralModel at(double rpm_value) const;
};

/// First bending mode of a uniform clamped-free beam, normalised to 1 at the free end.
/// xi = (r - r_root) / L in [0, 1].
double cantilever_bending_shape(double xi);
/// First torsion mode of a uniform clamped-free shaft: sin(pi xi / 2).
double cantilever_torsion_shape(double xi);

}  // namespace turboflutter::flutter
