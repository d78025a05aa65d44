// Shortest round-trip formatting via std::to_chars.
#include "core/number_format.h"

#include <algorithm>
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

std::string formatFieldValue(double value) {
    if (!std::isfinite(value)) return formatNumber(value);
    constexpr int kSignificant = 7;
    const double a = std::abs(value);
    char buffer[64];
    if (a == 0.0) return "0";  // and not "-0"
    if (a < 1e-4 || a >= 1e15) {
        std::snprintf(buffer, sizeof buffer, "%.*g", kSignificant, value);
        return buffer;
    }
    const int whole = static_cast<int>(std::floor(std::log10(a))) + 1;  // digits before the point
    std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, kSignificant - whole), value);
    std::string text = buffer;
    if (text.find('.') != std::string::npos) {
        text.erase(text.find_last_not_of('0') + 1);
        if (text.back() == '.') text.pop_back();
    }
    return text;
}

std::string formatReadablePoint(Vec2 p) { return "(" + formatReadable(p.x) + ", " + formatReadable(p.y) + ")"; }

std::string formatFraction(double value) {
    if (!std::isfinite(value)) return formatNumber(value);
    // Small fractions only, to rounding: 0.99999 is no 1, 123456.7 no 1234567/10.
    for (int q = 1; q <= 12; ++q) {
        const double p = std::round(value * q);
        if (std::abs(p) > 1e4 || std::abs(value * q - p) > 1e-12 * std::max(1.0, std::abs(p))) continue;
        const long long n = static_cast<long long>(p);
        if (n == 0) return "0";
        return q == 1 ? std::to_string(n) : std::to_string(n) + "/" + std::to_string(q);
    }
    // Six digits: a value that is no small fraction must not read as one ("1" for 1.00004).
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string counted(std::size_t n, std::string_view noun) {
    return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

}  // namespace curvedit::core
