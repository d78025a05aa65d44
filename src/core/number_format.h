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
/// A computed value for a person to read: 4 significant digits ("143.3", "0.001235"), whole
/// numbers from 10,000 up to 1e15 ("16900"), else exponent form. Not for values a user typed,
/// which messages quote back exactly (formatNumber).
std::string formatReadable(double value);
/// "(x, y)" in formatReadable form.
std::string formatReadablePoint(Vec2 p);
/// A coordinate shown in an edit field: 7 significant digits with the whole part always in
/// full ("412.3457", "1234.5", "-1234400", "12345"), no trailing zeros, no "-0"; exponent form
/// only below 1e-4 and from 1e15. A typed value of up to 7 significant digits reads back as
/// typed; the field edits the exact value (formatNumber).
std::string formatFieldValue(double value);
/// A matrix entry as the lecture writes it: a fraction of denominator at most 12 and numerator
/// at most 10^4 where the value is one to rounding (1e-12: "-1/6", "2/3", "4", "0"), else six
/// significant digits ("1.00004", "123457").
std::string formatFraction(double value);
/// "1 segment", "0 segments", "3 segments": n and the noun, with an s unless n is 1 (regular
/// nouns only).
std::string counted(std::size_t n, std::string_view noun);

}  // namespace curvedit::core
