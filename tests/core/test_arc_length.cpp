// Arc length against closed forms (a parabola at accuracies 1e-1 .. 1e-11, straight lines, the
// NURBS circle), against fine chord sums, and its inverse and error values.
#include "core/arc_length.h"

#include "analysis_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace curvedit::core {
namespace {
using testing::bezierSpec;
using testing::curveSize;
using testing::mustMake;
using testing::nurbsCircleSpec;
using testing::randomCurvesOfEveryFamily;

// Antiderivative of sqrt(1 + 4x^2): the length of y = x^2 from 0 to x.
double parabolaLength(double x) { return 0.5 * x * std::sqrt(1 + 4 * x * x) + 0.25 * std::asinh(2 * x); }

TEST(ArcLength, ParabolaAtEveryAccuracy) {
    // y = x^2 for x in [-2, 3] as a quadratic Bézier: ends on the parabola, middle control at the
    // tangents' crossing (0.5, -6).
    const Curve c = mustMake(bezierSpec({{-2, 4}, {0.5, -6}, {3, 9}}, 2));
    ASSERT_NEAR(c.point(0.5).y, 0.25, 1e-15);  // x = 0.5 on the parabola
    const double exact = parabolaLength(3.0) - parabolaLength(-2.0);
    for (int e = 1; e <= 11; ++e) {
        const double accuracy = std::pow(10.0, -e);
        const Result<double> len = arcLength(c, accuracy);
        ASSERT_TRUE(len.ok());
        EXPECT_LE(std::abs(*len - exact), accuracy) << "accuracy 1e-" << e << ": " << *len << " vs " << exact;
    }
    // A sub-range: x from 0 to 3 is u from 0.4 to 1.
    const Result<double> part = arcLength(c, Interval{0.4, 1.0}, 1e-12);
    EXPECT_NEAR(*part, parabolaLength(3.0), 1e-12);
}

TEST(ArcLength, StraightLines) {
    CurveSpec poly;
    poly.type = CurveType::Polyline;
    poly.points = {{0, 0}, {3, 4}, {3, 10}, {-5, 10}};
    EXPECT_NEAR(*arcLength(mustMake(poly), 1e-12), 5.0 + 6.0 + 8.0, 1e-12);
    EXPECT_NEAR(*arcLength(mustMake(poly), Interval{0.5, 1.5}, 1e-12), 2.5 + 3.0, 1e-12);
    // A cubic on a line with uneven speed: still the chord.
    EXPECT_NEAR(*arcLength(mustMake(bezierSpec({{0, 0}, {4, 3}, {4.4, 3.3}, {8, 6}}, 3)), 1e-12), 10.0, 1e-12);
    // A line that halts in the middle (doubled inner controls: speed 0 at u = 1/2).
    EXPECT_NEAR(*arcLength(mustMake(bezierSpec({{0, 0}, {1, 1}, {1, 1}, {2, 2}}, 3)), 1e-10), 2 * std::sqrt(2.0), 1e-10);
}

TEST(ArcLength, NurbsCircle) {
    const double r = 3.0;
    const Curve c = mustMake(nurbsCircleSpec(r, Vec2(5, -1)));
    EXPECT_NEAR(*arcLength(c, 1e-11), 2 * std::numbers::pi * r, 1e-11);
    EXPECT_NEAR(*arcLength(c, Interval{0.0, 1.0}, 1e-12), std::numbers::pi * r / 2, 1e-12);  // a quarter
    EXPECT_NEAR(*arcLength(c, Interval{1.0, 3.0}, 1e-12), std::numbers::pi * r, 1e-12);
}

TEST(ArcLength, MatchesFineChordSumsOnEveryFamily) {
    std::mt19937 rng(51);
    for (const Curve& c : randomCurvesOfEveryFamily(rng, 7)) {
        const double len = *arcLength(c, 1e-9);
        double chords = 0.0;
        const std::vector<Vec2> ps = testing::densePoints(c, 20000);  // joints twice: a zero chord
        for (std::size_t i = 0; i + 1 < ps.size(); ++i) chords += glm::length(ps[i + 1] - ps[i]);
        // Chords are shorter by about L h^2 kappa^2 / 24: well below 1e-6 relative here.
        EXPECT_LE(chords, len + 1e-9) << toString(c.type());
        EXPECT_NEAR(chords, len, 1e-6 * len) << toString(c.type()) << " closed=" << c.closed();
    }
}

TEST(ArcLength, ParameterAtLengthInvertsTheLength) {
    std::mt19937 rng(52);
    const Curve circle = mustMake(nurbsCircleSpec(2.0));
    const Result<double> quarter = parameterAtLength(circle, std::numbers::pi, 1e-12);  // a quarter of 4 pi
    ASSERT_TRUE(quarter.ok());
    EXPECT_NEAR(*quarter, 1.0, 1e-10);
    for (const Curve& c : randomCurvesOfEveryFamily(rng, 6)) {
        const double total = *arcLength(c, 1e-10);
        for (double f : {0.0, 0.13, 0.5, 0.77, 1.0}) {
            const Result<double> t = parameterAtLength(c, f * total, 1e-8);
            ASSERT_TRUE(t.ok()) << t.error().message;
            EXPECT_NEAR(*arcLength(c, Interval{c.domain().t0, *t}, 1e-10), f * total, 2e-8) << toString(c.type());
        }
        EXPECT_FALSE(parameterAtLength(c, total * 1.01 + 1.0, 1e-8).ok());
        EXPECT_FALSE(parameterAtLength(c, -1.0, 1e-8).ok());
    }
}

TEST(ArcLength, ErrorsAreValues) {
    const Curve c = mustMake(bezierSpec({{0, 0}, {1, 2}, {3, 2}, {4, 0}}, 3));
    for (double bad : {0.0, -1e-3, double(NAN), double(INFINITY)}) {
        const Result<double> r = arcLength(c, bad);
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().message.find("accuracy"), std::string::npos) << r.error().message;
    }
    const Result<double> outside = arcLength(c, Interval{-0.5, 0.5}, 1e-6);
    ASSERT_FALSE(outside.ok());
    EXPECT_NE(outside.error().message.find("outside the domain"), std::string::npos) << outside.error().message;
    EXPECT_FALSE(arcLength(c, Interval{0.5, NAN}, 1e-6).ok());
    const Result<double> reversed = arcLength(c, Interval{0.8, 0.2}, 1e-6);
    ASSERT_FALSE(reversed.ok());
    EXPECT_NE(reversed.error().message.find("reversed"), std::string::npos);
    EXPECT_EQ(*arcLength(c, Interval{0.3, 0.3}, 1e-6), 0.0);
    // A curve collapsed to a point has length 0 at any accuracy.
    EXPECT_EQ(*arcLength(mustMake(bezierSpec({{1, 1}, {1, 1}, {1, 1}}, 2)), 1e-12), 0.0);
}

}  // namespace
}  // namespace curvedit::core
