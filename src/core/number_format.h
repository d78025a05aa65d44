// Shortest round-trip text for doubles, used in error messages ("knots[5] = 2.5").
#pragma once
#include "core/vec.h"

#include <string>

namespace curvedit::core {

/// The shortest decimal text that reads back as the same double ("nan", "inf", "-inf" too).
std::string formatNumber(double value);
/// "(x, y)" with both coordinates in formatNumber form.
std::string formatPoint(Vec2 p);

}  // namespace curvedit::core
