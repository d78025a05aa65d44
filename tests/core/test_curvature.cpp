// Signed curvature: circle 1/r (both directions), parabola closed form, lines, halting points,
// finite differences on every family, and the curvature comb.
#include "core/curvature.h"

#include "analysis_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace curvedit::core {
namespace {
using testing::bezierSpec;
using testing::curveSize;
using testing::mustMake;
using testing::nurbsCircleSpec;
using testing::randomCurvesOfEveryFamily;

TEST(Curvature, CircleIsOneOverRadiusWithTheSignOfTheTurn) {
    const double r = 2.5;
    CurveSpec s = nurbsCircleSpec(r, Vec2(3, 4));
    const Curve ccw = mustMake(s);
    std::reverse(s.points.begin(), s.points.end());
    std::reverse(s.weights.begin(), s.weights.end());
    const Curve cw = mustMake(s);
    for (int i = 0; i <= 40; ++i) {
        const double t = 4.0 * i / 40.0;
        EXPECT_NEAR(curvature(ccw, t), 1.0 / r, 1e-12) << "t=" << t;
        EXPECT_NEAR(curvature(cw, t), -1.0 / r, 1e-12) << "t=" << t;
    }
}

TEST(Curvature, ParabolaAndLine) {
    // y = x^2, x = 5u - 2: kappa = 2 / (1 + 4x^2)^(3/2).
    const Curve c = mustMake(bezierSpec({{-2, 4}, {0.5, -6}, {3, 9}}, 2));
    for (int i = 0; i <= 20; ++i) {
        const double u = i / 20.0, x = 5 * u - 2;
        EXPECT_NEAR(curvature(c, u), 2.0 / std::pow(1 + 4 * x * x, 1.5), 1e-13) << "x=" << x;
    }
    const Curve line = mustMake(bezierSpec({{0, 0}, {1, 1}, {3, 3}, {4, 4}}, 3));
    for (double t : {0.0, 0.3, 1.0}) EXPECT_EQ(curvature(line, t), 0.0);
}

TEST(Curvature, ZeroWhereTheCurveHaltsNeverNan) {
    // Doubled first control: p'(0) = 0.
    const Curve halt = mustMake(bezierSpec({{0, 0}, {0, 0}, {1, 2}, {3, 0}}, 3));
    EXPECT_EQ(curvature(halt, 0.0), 0.0);
    EXPECT_TRUE(std::isfinite(curvature(halt, 1e-9)));
    // The cusp (v^2, v^3) at t = 1/2.
    CurveSpec h;
    h.type = CurveType::Hermite;
    h.points = {{1, -1}, {1, 1}};
    h.tangents = {{-4, 6}, {4, 6}};
    const Curve cusp = mustMake(h);
    EXPECT_EQ(curvature(cusp, 0.5), 0.0);
    // A curve collapsed to one point.
    EXPECT_EQ(curvature(mustMake(bezierSpec({{1, 1}, {1, 1}, {1, 1}}, 2)), 0.5), 0.0);
    // Out-of-domain t is clamped, like Curve::point.
    EXPECT_EQ(curvature(halt, -5.0), curvature(halt, 0.0));
}

TEST(Curvature, MatchesFiniteDifferencesOfPositions) {
    std::mt19937 rng(61);
    for (const Curve& c : randomCurvesOfEveryFamily(rng, 7)) {
        for (std::size_t k = 0; k < c.segmentCount(); ++k) {
            const Interval iv = c.segmentInterval(k);
            for (double f : {0.25, 0.5, 0.75}) {
                const double t = iv.t0 + f * iv.length(), h = 1e-4 * iv.length();
                const Vec2 a = c.point(t - h), b = c.point(t), d = c.point(t + h);
                const Vec2 d1 = (d - a) / (2 * h), d2 = (d - 2.0 * b + a) / (h * h);
                const double fd = cross(d1, d2) / std::pow(glm::length(d1), 3);
                const double kappa = curvature(c, t);
                EXPECT_NEAR(kappa, fd, 1e-5 * std::max(1.0, std::abs(fd)) + 1e-6 / curveSize(c))
                    << toString(c.type()) << " t=" << t;
            }
        }
    }
}

TEST(Curvature, CombOnACircle) {
    const double r = 2.0, scale = 3.0;
    const Curve c = mustMake(nurbsCircleSpec(r));
    const std::vector<CombTooth> teeth = curvatureComb(c, 8, scale);
    ASSERT_EQ(teeth.size(), c.segmentCount() * 9);
    for (const CombTooth& tooth : teeth) {
        EXPECT_NEAR(glm::length(tooth.base), r, 1e-12);
        // Outward, of length scale / r.
        EXPECT_NEAR(glm::length(tooth.tip), r + scale / r, 1e-12);
        EXPECT_NEAR(tooth.curvature, 1.0 / r, 1e-12);
    }
    // Halting teeth have zero length; silly arguments are clamped.
    const Curve halt = mustMake(bezierSpec({{0, 0}, {0, 0}, {1, 2}, {3, 0}}, 3));
    const std::vector<CombTooth> h = curvatureComb(halt, 0, NAN);
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[0].tip, h[0].base);
    EXPECT_EQ(h[1].tip, h[1].base);  // scale NaN taken as 0
}

}  // namespace
}  // namespace curvedit::core
