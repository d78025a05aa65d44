#include "core/rounding_noise.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace curvedit::core {

double withoutRoundingNoise(double x) {
    if (!std::isfinite(x) || x == 0.0) return x;
    // 12 significant digits: what people type and read, and coarse enough (about 1e-12 of the
    // value, thousands of ulps) that a value that just happens to lie within a few ulps of such
    // a decimal is rare. At 15 digits sqrt(0.5) itself was within 4 ulps of 0.707106781186548.
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", kNoiseDigits, x);
    const double decimal = std::strtod(text, nullptr);
    // The step below |x| (finite even at the largest double; half the one above at a power of 2).
    const double ulp = std::abs(x) - std::nextafter(std::abs(x), 0.0);
    return std::isfinite(decimal) && std::abs(decimal - x) <= kNoiseUlps * ulp ? decimal : x;
}

}  // namespace curvedit::core
