#pragma once
/// \file constants.hpp
/// Mathematical constants shared by the library sources (internal).

namespace turboflutter::detail {

/// pi, rounded to double.
inline constexpr double kPi = 3.14159265358979323846;
/// 2 pi (the doubling is exact: the double nearest to 2 pi).
inline constexpr double kTwoPi = 2.0 * kPi;

}  // namespace turboflutter::detail
