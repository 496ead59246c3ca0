#pragma once
/// \file tracking.hpp
/// Mode tracking by eigenvector correlation (MAC) with a one-to-one assignment.
///
/// MAC(a, b) = |a^H b|^2 / ((a^H a)(b^H b)) in [0, 1] (mac(), mac_matrix(): of the vectors as
/// given).  track_ibpa, track_sweep, p-k's MAC selection and the flutter boundary's refinement
/// compare modal vectors by the mass-weighted MAC, the MAC of L^T a and L^T b with M = L L^T
/// (PkResult::mass_factor), which does not depend on how the modal coordinates are scaled.
/// The assignment maximises the summed MAC over all one-to-one pairings (Hungarian algorithm),
/// so two curves can never be given the same mode.

#include "turboflutter/flutter/pk.hpp"

#include <Eigen/Core>
#include <vector>

namespace turboflutter::flutter {

/// Modal assurance criterion of two complex vectors of equal length (0 if either is zero).
double mac(const Eigen::Ref<const Eigen::VectorXcd>& a, const Eigen::Ref<const Eigen::VectorXcd>& b);

/// MAC matrix: entry (i, j) = mac(reference.col(i), candidates.col(j)).
Eigen::MatrixXd mac_matrix(const Eigen::Ref<const Eigen::MatrixXcd>& reference,
                           const Eigen::Ref<const Eigen::MatrixXcd>& candidates);

/// One-to-one assignment maximising sum_i score(i, perm[i]) (square n x n score, n >= 1).
/// perm[i] is the column assigned to row i.
std::vector<int> assign_max(const Eigen::Ref<const Eigen::MatrixXd>& score);

/// Relabel the roots of each IBPA of `result` so that, walking the IBPAs in increasing order,
/// mode k at each IBPA is the root whose eigenvector best matches mode k at the previous IBPA
/// (the first IBPA is matched to `reference` columns, e.g. the structural modes).
/// Independent of the order in which the IBPAs were requested.  The MAC is mass-weighted when
/// result.mass_factor is set (PkResult::mass_factor; `reference` in the same modal coordinates).
void track_ibpa(PkResult& result, const Eigen::Ref<const Eigen::MatrixXcd>& reference);

/// Relabel a sweep (one PkResult per parameter value, same IBPA list and P): for every IBPA,
/// mode k at point j+1 is the root best matching mode k at point j (one-to-one), each point's
/// vectors weighted by its own mass_factor (so a mass that changes along the sweep is allowed).
void track_sweep(std::vector<PkResult>& sweep);

}  // namespace turboflutter::flutter
