// Numbers in messages: the shortest text that reads back as the same double, and counts with
// their noun.
#include "core/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace curvedit::core {
namespace {

TEST(FormatNumber, IsTheShortestTextThatReadsBackExactly) {
    EXPECT_EQ(formatNumber(2.5), "2.5");
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(formatNumber(-0.0), "-0");
    EXPECT_EQ(formatNumber(1e21), "1e+21");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> exponent(-300.0, 300.0), mantissa(-1.0, 1.0);
    for (int i = 0; i < 2000; ++i) {
        const double x = mantissa(rng) * std::pow(10.0, exponent(rng));
        EXPECT_EQ(std::stod(formatNumber(x)), x) << formatNumber(x);
    }
}

TEST(FormatNumber, NonFiniteValuesHaveNames) {
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(formatNumber(HUGE_VAL), "inf");
    EXPECT_EQ(formatNumber(-HUGE_VAL), "-inf");
    EXPECT_EQ(formatPoint(Vec2(1.5, -2.0)), "(1.5, -2)");
}

TEST(FormatFraction, MatrixEntriesAsTheLectureWritesThem) {
    EXPECT_EQ(formatFraction(-1.0 / 6.0), "-1/6");
    EXPECT_EQ(formatFraction(4.0 / 6.0), "2/3") << "lowest terms";
    EXPECT_EQ(formatFraction(0.5 + 1e-16), "1/2") << "rounding of an inverse";
    EXPECT_EQ(formatFraction(-3.0), "-3");
    EXPECT_EQ(formatFraction(-0.0), "0");
    EXPECT_EQ(formatFraction(7.0 / 12.0), "7/12");
    EXPECT_EQ(formatFraction(1.0 / 13.0), "0.0769231") << "no denominator up to 12: decimals";
    EXPECT_EQ(formatFraction(std::nan("")), "nan");
    EXPECT_EQ(formatFraction(123456.7), "123457") << "not 1234567/10";
    EXPECT_EQ(formatFraction(1.00004), "1.00004") << "no rounding to a whole number";
}

TEST(FormatReadable, FourDigitsOrTheWholeNumber) {
    EXPECT_EQ(formatReadable(143.33333333333331), "143.3");
    EXPECT_EQ(formatReadable(-93.333333333333258), "-93.33");
    EXPECT_EQ(formatReadable(0.0012345678), "0.001235");
    EXPECT_EQ(formatReadable(3771.4), "3771");
    EXPECT_EQ(formatReadable(16904.7), "16905");
    EXPECT_EQ(formatReadable(2.5e17), "2.5e+17");
    EXPECT_EQ(formatReadable(-0.0), "0");
    EXPECT_EQ(formatReadable(HUGE_VAL), "inf");
    EXPECT_EQ(formatReadablePoint(Vec2(135.27777777777774, -41.111111111111086)), "(135.3, -41.11)");
}

// What an edit field shows: enough to read a typed value back (the issue: "%.4g" showed a typed
// 1234.5 as 1234 and 12345 as 1.234e+04), the whole part never in exponent form.
TEST(FormatFieldValue, SevenDigitsAndTheWholePartInFull) {
    EXPECT_EQ(formatFieldValue(1234.5), "1234.5");
    EXPECT_EQ(formatFieldValue(12345.0), "12345");
    EXPECT_EQ(formatFieldValue(-1234400.0), "-1234400");
    EXPECT_EQ(formatFieldValue(-1234400.125), "-1234400");
    EXPECT_EQ(formatFieldValue(412.34567890123), "412.3457");
    EXPECT_EQ(formatFieldValue(100.30000000000001), "100.3");
    EXPECT_EQ(formatFieldValue(999.99996), "1000");
    EXPECT_EQ(formatFieldValue(0.00012345), "0.00012345");
    EXPECT_EQ(formatFieldValue(1.0 / 3.0), "0.3333333");
    EXPECT_EQ(formatFieldValue(2.5e-7), "2.5e-07");
    EXPECT_EQ(formatFieldValue(3e15), "3e+15");
    EXPECT_EQ(formatFieldValue(-0.0), "0");
    EXPECT_EQ(formatFieldValue(-4e-8), "-4e-08");
    EXPECT_EQ(formatFieldValue(HUGE_VAL), "inf");
}

TEST(Counted, OneIsSingularAndEveryOtherCountPlural) {
    EXPECT_EQ(counted(0, "segment"), "0 segments");
    EXPECT_EQ(counted(1, "segment"), "1 segment");
    EXPECT_EQ(counted(2, "point"), "2 points");
    EXPECT_EQ(counted(1000000, "chord"), "1000000 chords");
}

}  // namespace
}  // namespace curvedit::core
