#pragma once
/// \file axis.hpp
/// Validation of a pitch / moment / coefficient axis position (internal; used by cascade, energy
/// and flutter).

#include <cmath>
#include <string>

#include "turboflutter/cascade/linsub.hpp"
#include "turboflutter/core/error.hpp"

namespace turboflutter::detail {

/// A pitch / moment / coefficient axis [chord fractions from the leading edge]: finite with
/// |x| <= cascade::kMaxAxisChords; throws InvalidArgument naming `name` otherwise.
inline void require_axis(double value, const std::string& name) {
    require(std::isfinite(value) && std::abs(value) <= cascade::kMaxAxisChords, name,
            "finite and in [-1e4, 1e4] (chord fractions from the leading edge)", value);
}

}  // namespace turboflutter::detail
