// Text for numbers in messages: shortest round-trip doubles ("knots[5] = 2.5") and counts with
// their noun ("1 segment", "3 segments").
#pragma once
#include "core/vec.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace curvedit::core {

/// The shortest decimal text that reads back as the same double ("nan", "inf", "-inf" too).
std::string formatNumber(double value);
/// "(x, y)" with both coordinates in formatNumber form.
std::string formatPoint(Vec2 p);
/// "1 segment", "0 segments", "3 segments": n and the noun, with an s unless n is 1 (regular
/// nouns only).
std::string counted(std::size_t n, std::string_view noun);

}  // namespace curvedit::core
