// Tight bounding boxes against closed forms and against dense sampling refined to the extremes.
#include "core/bounds.h"

#include "analysis_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace curvedit::core {
namespace {
using testing::bezierSpec;
using testing::curveSize;
using testing::denseParameters;
using testing::mustMake;
using testing::nurbsCircleSpec;
using testing::randomCurvesOfEveryFamily;

// Largest f(p(t)) on [a, b] by golden-section search (f(p(t)) unimodal near a sampled maximum).
double refineMax(const Curve& c, const std::function<double(Vec2)>& f, double a, double b) {
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = f(c.point(x1)), f2 = f(c.point(x2));
    for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
        if (f1 < f2) {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(c.point(x2));
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(c.point(x1));
        }
    }
    return std::max({f1, f2, f(c.point(a)), f(c.point(b))});
}

TEST(Bounds, ClosedForms) {
    // Quadratic arch (0,0), (1,2), (2,0): y = 4u(1-u) peaks at 1.
    const BoundingBox arch = boundingBox(mustMake(bezierSpec({{0, 0}, {1, 2}, {2, 0}}, 2)));
    EXPECT_EQ(arch.min, Vec2(0, 0));
    EXPECT_NEAR(arch.max.x, 2.0, 1e-15);
    EXPECT_NEAR(arch.max.y, 1.0, 1e-15);
    // The NURBS circle of radius 3 about (1, -2): exactly [-2, 4] x [-5, 1].
    const BoundingBox circle = boundingBox(mustMake(nurbsCircleSpec(3.0, Vec2(1, -2))));
    EXPECT_NEAR(circle.min.x, -2.0, 1e-12);
    EXPECT_NEAR(circle.min.y, -5.0, 1e-12);
    EXPECT_NEAR(circle.max.x, 4.0, 1e-12);
    EXPECT_NEAR(circle.max.y, 1.0, 1e-12);
    // A cubic S whose extremes are inside the segment: x(u) = u, y = u^3 - u on controls below.
    // y'(u) = 3u^2 - 1 = 0 at u = 1/sqrt(3): y = -2/(3 sqrt 3).
    const BoundingBox s = boundingBox(mustMake(bezierSpec({{0, 0}, {1.0 / 3, -1.0 / 3}, {2.0 / 3, -2.0 / 3}, {1, 0}}, 3)));
    EXPECT_NEAR(s.min.y, -2.0 / (3.0 * std::sqrt(3.0)), 1e-15);
    EXPECT_NEAR(s.max.y, 0.0, 1e-15);
    // The control box is looser.
    const BoundingBox cb = controlBox(std::vector<Vec2>{{0, 0}, {1, 2}, {2, 0}});
    EXPECT_EQ(cb.max, Vec2(2, 2));
}

TEST(Bounds, TightAgainstRefinedSamplingForEveryFamily) {
    std::mt19937 rng(21);
    for (int trial = 0; trial < 4; ++trial) {
        for (const Curve& c : randomCurvesOfEveryFamily(rng, 6 + trial)) {
            const BoundingBox box = boundingBox(c);
            const double size = curveSize(c);
            const std::vector<double> ts = denseParameters(c, 200);
            const std::vector<Vec2> ps = testing::densePoints(c, 200);
            // Every sample inside (contains).
            for (std::size_t i = 0; i < ts.size(); ++i)
                ASSERT_LE(box.distanceTo(ps[i]), 1e-12 * size) << toString(c.type()) << " t=" << ts[i];
            // Every side reached (tight): refine the best sample of each side to its extreme.
            const std::function<double(Vec2)> sides[4] = {[](Vec2 p) { return p.x; }, [](Vec2 p) { return p.y; },
                                                          [](Vec2 p) { return -p.x; }, [](Vec2 p) { return -p.y; }};
            const double expected[4] = {box.max.x, box.max.y, -box.min.x, -box.min.y};
            for (int side = 0; side < 4; ++side) {
                std::size_t best = 0;
                for (std::size_t i = 0; i < ts.size(); ++i)
                    if (sides[side](ps[i]) > sides[side](ps[best])) best = i;
                const Interval d = c.domain();
                const double step = c.segmentInterval(best / 201).length() / 200.0;
                const double a = std::max(d.t0, ts[best] - step), b = std::min(d.t1, ts[best] + step);
                // A segment's extreme can sit at a joint with a kink: try both sides' pieces.
                const double reached = refineMax(c, sides[side], a, b);
                EXPECT_NEAR(reached, expected[side], 1e-10 * size)
                    << toString(c.type()) << " closed=" << c.closed() << " side " << side;
            }
        }
    }
}

TEST(Bounds, HighDegreeAndStronglyRationalCurves) {
    std::mt19937 rng(22);
    CurveSpec high = testing::randomSpec(rng, CurveType::Bezier, 31, 30);  // degree 30
    CurveSpec heavy = testing::randomSpec(rng, CurveType::Nurbs, 9, 4);
    std::uniform_real_distribution<double> logw(-4.0, 4.0);
    for (double& w : heavy.weights) w = std::exp(logw(rng));
    for (const CurveSpec& s : {high, heavy}) {
        const Curve c = mustMake(s);
        const BoundingBox box = boundingBox(c);
        BoundingBox sampled = BoundingBox::of(c.point(c.domain().t0));
        for (Vec2 p : testing::densePoints(c, 100000)) sampled.include(p);
        const double size = curveSize(c);
        // Contains every sample, and the samples reach it to within the sampling step.
        EXPECT_LE(box.min.x, sampled.min.x + 1e-12 * size);
        EXPECT_LE(box.min.y, sampled.min.y + 1e-12 * size);
        EXPECT_GE(box.max.x, sampled.max.x - 1e-12 * size);
        EXPECT_GE(box.max.y, sampled.max.y - 1e-12 * size);
        EXPECT_NEAR(glm::length(box.min - sampled.min) + glm::length(box.max - sampled.max), 0.0, 1e-6 * size)
            << toString(c.type()) << " degree " << c.degree();
    }
}

TEST(Bounds, RationalSegmentsAgreeWithTheirPolynomialReparameterisation) {
    // The same straight quadratic with and without weights has the same box (the ends).
    BezierSegment s;
    s.points = {{0, 0}, {5, 5}, {1, 1}};  // doubles back: the box reaches beyond the end point
    const BoundingBox poly = boundingBox(s);
    s.weights = {1.0, 4.0, 0.5};
    const BoundingBox rat = boundingBox(s);
    EXPECT_GT(poly.max.x, 1.0);
    EXPECT_GT(rat.max.x, poly.max.x);  // heavier middle weight pulls further towards (5, 5)
    EXPECT_LE(rat.max.x, 5.0);
    // Dense check of the rational one.
    double mx = 0.0;
    for (int i = 0; i <= 100000; ++i) mx = std::max(mx, evaluate(s, i / 100000.0).x);
    EXPECT_NEAR(rat.max.x, mx, 1e-8);
    EXPECT_GE(rat.max.x, mx);
}

}  // namespace
}  // namespace curvedit::core
