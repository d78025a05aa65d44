// Forward differencing against Horner's rule and de Casteljau: agreement, drift after 65,536
// steps at coordinates offset by 1e4, whole-curve sampling, errors.
#include "core/forward_difference.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <random>

namespace curvedit::core {
namespace {

BezierSegment randomSegment(std::mt19937& rng, int degree, bool rational, Vec2 offset) {
    std::uniform_real_distribution<double> d(-500.0, 500.0), w(0.3, 3.0);
    BezierSegment s;
    for (int i = 0; i <= degree; ++i) {
        s.points.push_back(offset + Vec2(d(rng), d(rng)));
        if (rational) s.weights.push_back(w(rng));
    }
    return s;
}

double maxDistance(std::span<const Vec2> a, std::span<const Vec2> b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, glm::length(a[i] - b[i]));
    return m;
}

TEST(ForwardDifference, PowerFormAgreesWithDeCasteljau) {
    std::mt19937 rng(1);
    for (int degree = 0; degree <= kMaxForwardDifferenceDegree; ++degree) {
        for (bool rational : {false, true}) {
            const BezierSegment s = randomSegment(rng, degree, rational, Vec2(0.0));
            Result<PowerForm> f = powerForm(s);
            ASSERT_TRUE(f.ok()) << f.error().message;
            for (double u : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0})
                EXPECT_LT(glm::length(hornerPoint(*f, u) - evaluate(s, u)), degree <= 7 ? 1e-9 : 1e-7) << degree << " " << rational << " " << u;
        }
    }
}

// The bound: drift below 1% of eps after 65,536 steps at coordinates offset by 1e4.
// With eps = 0.01 that is 1e-4; in double we see 3e-12 to 8e-11, and hold it to 1e-9.
TEST(ForwardDifference, DriftAfter65536StepsAtOffset1e4) {
    std::mt19937 rng(2);
    const std::size_t steps = 65536;
    std::vector<Vec2> fd(steps + 1), horner(steps + 1);
    for (int degree : {1, 2, 3, 5, 7}) {
        for (bool rational : {false, true}) {
            for (int rep = 0; rep < 3; ++rep) {
                const BezierSegment s = randomSegment(rng, degree, rational, Vec2(1e4, -1e4));
                Result<PowerForm> f = powerForm(s);
                ASSERT_TRUE(f.ok());
                ASSERT_TRUE(forwardDifferences(*f, steps, fd).ok());
                ASSERT_TRUE(hornerSamples(*f, steps, horner).ok());
                const double drift = maxDistance(fd, horner);
                EXPECT_LT(drift, 0.01 * 0.01) << degree << " " << rational;
                EXPECT_LT(drift, 1e-9) << degree << " " << rational;
                // And both are the curve: the last sample is the segment's end point.
                EXPECT_LT(glm::length(fd.back() - s.points.back()), 1e-9);
                EXPECT_LT(glm::length(horner[12345] - evaluate(s, 12345.0 / steps)), 1e-9);
            }
        }
    }
}

TEST(ForwardDifference, SampleCurveCoversEverySegmentOnce) {
    std::mt19937 rng(3);
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs, CurveType::CatmullRom, CurveType::Hermite}) {
        const Curve c = testing::mustMake(testing::randomSpec(rng, type, 9, 3));
        Result<std::vector<Vec2>> pts = sampleCurve(c, 16);
        ASSERT_TRUE(pts.ok());
        ASSERT_EQ(pts->size(), c.segmentCount() * 16 + 1);
        for (std::size_t k = 0; k < c.segmentCount(); ++k) {
            const Interval iv = c.segmentInterval(k);
            for (std::size_t j = 0; j < 16; ++j) {
                const double t = iv.t0 + iv.length() * static_cast<double>(j) / 16.0;
                EXPECT_LT(glm::length((*pts)[k * 16 + j] - c.point(t)), 1e-9) << toString(type) << " " << k << " " << j;
            }
        }
        EXPECT_LT(glm::length(pts->back() - c.point(c.domain().t1)), 1e-9);
    }
}

TEST(ForwardDifference, HighDegreeFallsBackToDeCasteljau) {
    std::mt19937 rng(4);
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 20;
    s.points = testing::randomPoints(rng, 21);
    const Curve c = testing::mustMake(s);
    EXPECT_FALSE(powerForm(c.bezierSegment(0)).ok());
    Result<std::vector<Vec2>> pts = sampleCurve(c, 10);
    ASSERT_TRUE(pts.ok());
    for (std::size_t j = 0; j <= 10; ++j) EXPECT_LT(glm::length((*pts)[j] - c.point(j / 10.0)), 1e-9);
}

TEST(ForwardDifference, Errors) {
    BezierSegment s;
    EXPECT_FALSE(powerForm(s).ok());
    s.points = {{0, 0}, {1, std::nan("")}};
    EXPECT_FALSE(powerForm(s).ok());
    s.points = {{0, 0}, {1, 1}};
    Result<PowerForm> f = powerForm(s);
    ASSERT_TRUE(f.ok());
    std::vector<Vec2> out(5);
    EXPECT_FALSE(forwardDifferences(*f, 0, out).ok());
    EXPECT_FALSE(forwardDifferences(*f, 3, out).ok());
    EXPECT_FALSE(hornerSamples(*f, 5, out).ok());
    EXPECT_TRUE(forwardDifferences(*f, 4, out).ok());
    EXPECT_EQ(out[2], Vec2(0.5, 0.5));
    CurveSpec line;
    line.type = CurveType::Polyline;
    line.points = {{0, 0}, {1, 0}};
    EXPECT_FALSE(sampleCurve(testing::mustMake(line), 0).ok());
}

}  // namespace
}  // namespace curvedit::core
