// Number formatting for the engine's error messages (private to core/engine).
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace triaxcal::engine::detail {

/// A number with `precision` significant digits; NaN prints as "NaN", whatever its sign bit.
inline std::string format_number(double v, int precision = 6) {
    if (std::isnan(v)) {
        return "NaN";
    }
    std::ostringstream os;
    os.precision(precision);
    os << v;
    return os.str();
}

/// One number through a printf format such as "%.3g".
inline std::string format_printf(const char* format, double value) {
    std::array<char, 64> buf{};
    std::snprintf(buf.data(), buf.size(), format, value);
    return buf.data();
}

} // namespace triaxcal::engine::detail
