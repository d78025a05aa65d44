// Shortest round-trip formatting via std::to_chars.
#include "core/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace curvedit::core {

std::string formatNumber(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string formatPoint(Vec2 p) { return "(" + formatNumber(p.x) + ", " + formatNumber(p.y) + ")"; }

std::string formatReadable(double value) {
    if (!std::isfinite(value)) return formatNumber(value);
    char buffer[64];
    const double a = std::abs(value);
    if (a >= 1e4 && a < 1e15) std::snprintf(buffer, sizeof buffer, "%.0f", value);
    else std::snprintf(buffer, sizeof buffer, "%.4g", value == 0.0 ? 0.0 : value);  // no "-0"
    return buffer;
}

std::string formatReadablePoint(Vec2 p) { return "(" + formatReadable(p.x) + ", " + formatReadable(p.y) + ")"; }

std::string counted(std::size_t n, std::string_view noun) {
    return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

}  // namespace curvedit::core
