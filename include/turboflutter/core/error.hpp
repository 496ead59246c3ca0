#pragma once
/// \file error.hpp
/// Input validation helpers shared by every module.
///
/// Every public function of turboflutter validates its inputs and throws
/// turboflutter::InvalidArgument (derived from std::invalid_argument, which the
/// Python bindings translate to ValueError) with a message that names the
/// parameter and the allowed range.  No function returns NaN for bad input.

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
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

/// Unit of an InvalidArgument's value where the Python layer takes the parameter in other units:
/// Angle: radians in C++, degrees in Python (named `<name>_deg` there; the requirement text is
/// stated in degrees); AngularFrequency: rad/s in C++, Hz in Python (`<name>_hz`; the
/// requirement text is free of units, e.g. "> 0").
enum class ArgumentUnit { None, Angle, AngularFrequency };

/// Thrown for any invalid input; the message names the parameter and the allowed range.
///
/// parameter(): the parameter's name as C++ spells it (`stagger`, `strips[2].stagger`,
/// `ibpa[3]`), taken from the leading name of the message when not given; requirement() and
/// value(): the structured form "<parameter> must be <requirement>, got <value>" (empty and NaN
/// for a free-text message); unit(): Angle when value() is in radians and the requirement is
/// stated in degrees, which lets the Python translator restate the message as
/// "stagger_deg must be in (-90, 90) deg, got 91.7".
class InvalidArgument : public std::invalid_argument {
public:
    explicit InvalidArgument(const std::string& what)
        : std::invalid_argument(what), parameter_(leading_name(what)) {}
    InvalidArgument(const std::string& parameter, const std::string& requirement, double value,
                    ArgumentUnit unit = ArgumentUnit::None)
        : std::invalid_argument(compose(parameter, requirement, value, unit)),
          parameter_(parameter),
          requirement_(requirement),
          value_(value),
          unit_(unit),
          structured_(true) {}
    /// `inner` in a context: what() = prefix + inner.what() + suffix, the rest kept
    /// ("model builder at parameter = 2: " + "strips[0].mach must be ...").
    InvalidArgument(const InvalidArgument& inner, const std::string& prefix, const std::string& suffix = {})
        : std::invalid_argument(prefix + inner.what() + suffix),
          parameter_(inner.parameter_),
          requirement_(inner.requirement_),
          value_(inner.value_),
          unit_(inner.unit_),
          structured_(inner.structured_),
          prefix_(prefix + inner.prefix_),
          suffix_(inner.suffix_ + suffix) {}

    const std::string& parameter() const noexcept { return parameter_; }
    const std::string& requirement() const noexcept { return requirement_; }
    double value() const noexcept { return value_; }
    ArgumentUnit unit() const noexcept { return unit_; }
    /// True when built from (parameter, requirement, value).
    bool structured() const noexcept { return structured_; }
    /// The context around the structured message (empty unless built in a context).
    const std::string& prefix() const noexcept { return prefix_; }
    const std::string& suffix() const noexcept { return suffix_; }

    /// The leading name of a message ("strips[0].chord must be ..." -> "strips[0].chord"): letters,
    /// digits, '_', '.', and bracketed indices, followed by the end, ':', ',', " must", " and ",
    /// " of " or " as "; empty when the message does not start with one.
    static std::string leading_name(const std::string& what) {
        std::size_t i = 0;
        while (i < what.size()) {
            const char c = what[i];
            if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.') {
                ++i;
            } else if (c == '[') {
                const std::size_t j = what.find(']', i);
                if (j == std::string::npos) break;
                i = j + 1;
            } else {
                break;
            }
        }
        while (i > 0 && what[i - 1] == '.') --i;
        const std::string rest = what.substr(i);
        const bool named = rest.empty() || rest[0] == ':' || rest[0] == ',' || rest.rfind(" must", 0) == 0 ||
                           rest.rfind(" and ", 0) == 0 || rest.rfind(" of ", 0) == 0 || rest.rfind(" as ", 0) == 0;
        return named ? what.substr(0, i) : std::string();
    }

private:
    static std::string compose(const std::string& parameter, const std::string& requirement, double value,
                               ArgumentUnit unit);

    std::string parameter_;
    std::string requirement_;
    double value_ = std::numeric_limits<double>::quiet_NaN();
    ArgumentUnit unit_ = ArgumentUnit::None;
    bool structured_ = false;
    std::string prefix_, suffix_;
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
    if (!ok) throw InvalidArgument(name, range, value);
}

/// require() for an angle: `value` in radians, `range_deg` stated in degrees ("in (-90, 90) deg");
/// the message gives the value in both units and Python names the parameter `<name>_deg`.
inline void require_angle(bool ok, const std::string& name, const std::string& range_deg, double value) {
    if (!ok) throw InvalidArgument(name, range_deg, value, ArgumentUnit::Angle);
}

/// require() for an angular frequency: `value` in rad/s; Python names the parameter `<name>_hz`.
inline void require_angular_frequency(bool ok, const std::string& name, const std::string& range, double value) {
    if (!ok) throw InvalidArgument(name, range, value, ArgumentUnit::AngularFrequency);
}

inline void require_finite(double value, const std::string& name) {
    require(std::isfinite(value), name, "finite", value);
}

}  // namespace detail
inline std::string InvalidArgument::compose(const std::string& parameter, const std::string& requirement,
                                           double value, ArgumentUnit unit) {
    std::string out = parameter + " must be " + requirement + ", got " + detail::to_string_prec(value);
    if (unit == ArgumentUnit::Angle)
        out += " rad (" + detail::to_string_prec(value * 57.29577951308232) + " deg)";
    if (unit == ArgumentUnit::AngularFrequency)
        out += " rad/s (" + detail::to_string_prec(value / 6.283185307179586) + " Hz)";
    return out;
}

}  // namespace turboflutter
