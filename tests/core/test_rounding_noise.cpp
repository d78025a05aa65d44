// Rounding noise: values a few ulps off a short decimal go back to it; others stay exactly.
#include "core/rounding_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace curvedit::core {
namespace {

TEST(RoundingNoise, AFewUlpsOffAShortDecimalIsThatDecimal) {
    EXPECT_EQ(withoutRoundingNoise(400.00000000000006), 400.0);  // one ulp above
    EXPECT_EQ(withoutRoundingNoise(249.99999999999997), 250.0);  // one below
    EXPECT_EQ(withoutRoundingNoise(0.1 + 0.2), 0.3);
    EXPECT_EQ(withoutRoundingNoise(-219.99999999999997), -220.0);
    EXPECT_EQ(withoutRoundingNoise(std::nextafter(std::nextafter(1e-7, 1.0), 1.0)), 1e-7);
    // Four ulps is the most: five away is a value of its own.
    double five = 300.0;
    for (int i = 0; i < 5; ++i) five = std::nextafter(five, 1e9);
    EXPECT_EQ(withoutRoundingNoise(five), five);
    double four = 300.0;
    for (int i = 0; i < 4; ++i) four = std::nextafter(four, 1e9);
    EXPECT_EQ(withoutRoundingNoise(four), 300.0);
}

TEST(RoundingNoise, ValuesFarFromEveryShortDecimalStay) {
    for (const double x : {1.0 / 3.0, 400.0 / 3.0, M_PI, std::sqrt(0.5), 1e300 / 7.0, 5e-324, -2.0 / 3.0})
        EXPECT_EQ(withoutRoundingNoise(x), x) << x;
    EXPECT_EQ(withoutRoundingNoise(0.0), 0.0);
    EXPECT_TRUE(std::signbit(withoutRoundingNoise(-0.0)));
    EXPECT_EQ(withoutRoundingNoise(HUGE_VAL), HUGE_VAL);
    EXPECT_TRUE(std::isnan(withoutRoundingNoise(std::numeric_limits<double>::quiet_NaN())));
    EXPECT_EQ(withoutRoundingNoise(std::numeric_limits<double>::max()), std::numeric_limits<double>::max());
}

}  // namespace
}  // namespace curvedit::core
