#pragma once
/// \file solve_cost.hpp
/// The cascade solve-time estimate and its up-front check (internal; linsub_cost_estimate is
/// public in turboflutter/cascade/linsub.hpp).

#include "turboflutter/cascade/linsub.hpp"

namespace turboflutter::cascade::detail {

/// Distance of the nearest neighbouring-blade singularity from the chord [chords] (linsub.cpp).
double neighbour_distance(const CascadeParams& p);
/// True inside the calibrated range of the default collocation (linsub.cpp).
bool default_calibrated(const CascadeParams& p);
/// Exact acoustic harmonics summed per kernel point (both lattices' windows).
double window_harmonics(const CascadeParams& p);
/// Largest number of term-by-term tail terms of one point (both lattices and waves; 0 when the
/// Hurwitz series serves every point).
double direct_tail_terms(const CascadeParams& p);
/// Throws InvalidArgument (naming allow_slow) when linsub_cost_estimate(p) > kSolveTimeBound.
void require_bounded_cost(const CascadeParams& p);

}  // namespace turboflutter::cascade::detail
