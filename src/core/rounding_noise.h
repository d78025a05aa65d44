// Rounding noise: a computed value that a short decimal would have been but for the last bits.
//
// Conversions between representations are exact in real arithmetic, yet in double they come
// back as 400.00000000000006 or 249.99999999999997 where the user had 400 and 250: a few units
// in the last place (ulps) of rounding. Such a value is put back on the decimal it is next to,
// which moves it by at most those few ulps (about 1e-16 of its size: nothing a picture or a
// proof can tell). Values that are far from every short decimal (1/3, 133.33333333333334) are
// not noise and stay as they are.
#pragma once

namespace curvedit::core {

/// How far (in ulps of the value) a short decimal may be and still count as the value meant.
inline constexpr double kNoiseUlps = 4.0;
/// Significant digits of a short decimal.
inline constexpr int kNoiseDigits = 12;

/// The decimal of at most kNoiseDigits significant digits nearest x, if it is within kNoiseUlps
/// ulps of x; else x. Zero, infinities and NaN come back as they are.
double withoutRoundingNoise(double x);

}  // namespace curvedit::core
