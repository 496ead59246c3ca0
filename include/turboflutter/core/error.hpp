#pragma once
/// \file error.hpp
/// Input validation helpers shared by every module.
///
/// Every public function of turboflutter validates its inputs and throws
/// turboflutter::InvalidArgument (derived from std::invalid_argument, which the
/// Python bindings translate to ValueError) with a message that names the
/// parameter and the allowed range.  No function returns NaN for bad input.

#include <charconv>
#include <cmath>
#include <sstream>
#if defined(__has_include)
#if __has_include(<version>)
#include <version>  // __cpp_lib_to_chars
#endif
#endif
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>

namespace turboflutter {

/// Thrown for any invalid input; the message names the parameter and the allowed range.
class InvalidArgument : public std::invalid_argument {
public:
    explicit InvalidArgument(const std::string& what) : std::invalid_argument(what) {}
};

namespace detail {

/// The shortest text that reads back as the same value (0.18, not 0.17999999999999999).
template <class T>
std::string to_string_prec(const T& v) {
    if constexpr (std::is_floating_point_v<T>) {
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        if (r.ec == std::errc()) return std::string(buf, r.ptr);
#else
        // (standard libraries without floating-point to_chars) the first of 15..17 significant
        // digits that reads back exactly
        for (int prec = 15; prec <= 17; ++prec) {
            std::ostringstream os;
            os.precision(prec);
            os << v;
            std::istringstream is(os.str());
            T back{};
            if (prec == 17 || ((is >> back) && back == v)) return os.str();
        }
#endif
    }
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

/// Throw InvalidArgument("<name> must be <range>, got <value>") unless ok.
inline void require(bool ok, const std::string& name, const std::string& range, double value) {
    if (!ok) throw InvalidArgument(name + " must be " + range + ", got " + to_string_prec(value));
}

inline void require_finite(double value, const std::string& name) {
    require(std::isfinite(value), name, "finite", value);
}

}  // namespace detail
}  // namespace turboflutter
