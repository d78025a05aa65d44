// Grid spacing that adapts to the zoom: steps of 1, 2 or 5 times a power of ten, never closer
// than a minimum on screen. Pure math: the renderer draws it, the ui snaps to it.
#pragma once
#include <cmath>
#include <initializer_list>

namespace curvedit::render {

struct GridSpacing {
    double minor = 1.0;  ///< document units between minor lines
    double major = 5.0;  ///< document units between major lines (a multiple of minor)
};

/// The smallest step in {1, 2, 5} x 10^k whose lines are at least `minMinorPixels` apart at
/// `zoom` pixels per unit. Major lines fall on round numbers: 1 -> 5, 2 -> 10, 5 -> 50.
inline GridSpacing gridSpacing(double zoom, double minMinorPixels = 12.0) {
    const double wanted = minMinorPixels / zoom;  // smallest acceptable step, document units
    double decade = std::pow(10.0, std::floor(std::log10(wanted)));
    for (int guard = 0; guard < 4; ++guard, decade *= 10.0) {
        // Compare with a hair of slack so that an exact 10^k is not skipped by rounding.
        for (double mantissa : {1.0, 2.0, 5.0}) {
            if (mantissa * decade >= wanted * (1.0 - 1e-12)) {
                const double majorFactor = mantissa == 5.0 ? 10.0 : 5.0;
                return {mantissa * decade, mantissa * decade * majorFactor};
            }
        }
    }
    return {decade, 5.0 * decade};  // not reached for finite positive zoom
}

/// `value` rounded to the nearest multiple of `step` (grid snapping).
inline double snapToStep(double value, double step) { return std::round(value / step) * step; }

}  // namespace curvedit::render
