// Nearest point on a curve: against brute-force dense sampling for every family, on loops and
// cusps, on the circle's centre (every point is nearest), and the picking variant.
#include "core/nearest.h"
#include "core/convert.h"
#include "core/knot_insertion.h"
#include "core/split_curve.h"

#include "analysis_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace curvedit::core {
namespace {
using testing::bezierSpec;
using testing::curveSize;
using testing::densePoints;
using testing::mustMake;
using testing::nurbsCircleSpec;
using testing::randomCurvesOfEveryFamily;
using testing::randomSpec;

double bruteForce(const std::vector<Vec2>& samples, Vec2 p) {
    double best = INFINITY;
    for (Vec2 q : samples) best = std::min(best, glm::length(q - p));
    return best;
}

TEST(Nearest, NeverWorseThanDenseSamplingOnEveryFamily) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> q(-150.0, 150.0);
    for (int trial = 0; trial < 3; ++trial) {
        for (const Curve& c : randomCurvesOfEveryFamily(rng, 6 + trial)) {
            const double size = curveSize(c);
            const std::vector<Vec2> samples = densePoints(c, 2000);
            for (int k = 0; k < 8; ++k) {
                const Vec2 p(q(rng), q(rng));
                const Result<NearestPoint> n = nearestPoint(c, p);
                ASSERT_TRUE(n.ok());
                const double brute = bruteForce(samples, p);
                EXPECT_LE(n->distance, brute + 1e-12 * size) << toString(c.type()) << " closed=" << c.closed();
                // The reported point is the curve's point at t, at the reported distance.
                const Vec2 at = c.point(n->t);
                EXPECT_NEAR(glm::length(at - n->point), 0.0, 1e-11 * size);
                EXPECT_NEAR(glm::length(n->point - p), n->distance, 1e-12 * size);
                EXPECT_TRUE(c.domain().contains(n->t));
                EXPECT_TRUE(c.segmentInterval(n->segment).contains(n->t));
            }
        }
    }
}

TEST(Nearest, PointsOnTheCurveAreFoundAtDistanceZero) {
    std::mt19937 rng(32);
    for (const Curve& c : randomCurvesOfEveryFamily(rng, 7)) {
        const double size = curveSize(c);
        const Interval d = c.domain();
        for (int k = 1; k < 10; ++k) {
            const double t = d.t0 + d.length() * k / 10.0;
            const Result<NearestPoint> n = nearestPoint(c, c.point(t));
            ASSERT_TRUE(n.ok());
            EXPECT_LE(n->distance, 1e-10 * size) << toString(c.type()) << " t=" << t;
        }
    }
}

TEST(Nearest, CuspAndLoop) {
    // A cusp: p(v) = (v^2, v^3), v = 2t - 1, as a Hermite segment; the cusp at t = 1/2 is (0,0).
    CurveSpec h;
    h.type = CurveType::Hermite;
    h.points = {{1, -1}, {1, 1}};
    h.tangents = {{-4, 6}, {4, 6}};
    const Curve cusp = mustMake(h);
    ASSERT_NEAR(glm::length(cusp.point(0.5)), 0.0, 1e-15);
    for (Vec2 p : {Vec2(-0.1, 0.0), Vec2(-2.0, 0.3), Vec2(-0.5, -0.2)}) {
        const NearestPoint n = *nearestPoint(cusp, p);
        EXPECT_NEAR(n.t, 0.5, 1e-7) << p.x << "," << p.y;
        EXPECT_NEAR(n.distance, glm::length(p), 1e-12);
    }
    // A self-intersecting cubic loop: the crossing and points inside the loop.
    const Curve loop = mustMake(bezierSpec({{0, 0}, {4, 3}, {-3, 3}, {1, 0}}, 3));
    std::mt19937 rng(33);
    std::uniform_real_distribution<double> q(-1.0, 2.0);
    const std::vector<Vec2> loopSamples = densePoints(loop, 20000);
    for (int k = 0; k < 200; ++k) {
        const Vec2 p(q(rng), q(rng));
        EXPECT_LE(nearestPoint(loop, p)->distance, bruteForce(loopSamples, p) + 1e-13);
    }
}

TEST(Nearest, HighDegreeAndStronglyRationalSegments) {
    std::mt19937 rng(34);
    std::uniform_real_distribution<double> q(-120.0, 120.0);
    CurveSpec high = randomSpec(rng, CurveType::Bezier, 26, 25);  // one segment of degree 25
    CurveSpec heavy = randomSpec(rng, CurveType::Nurbs, 9, 4);
    std::uniform_real_distribution<double> logw(-4.0, 4.0);
    for (double& w : heavy.weights) w = std::exp(logw(rng));  // weights from 0.02 to 55
    for (const CurveSpec& s : {high, heavy}) {
        const Curve c = mustMake(s);
        const std::vector<Vec2> samples = densePoints(c, 20000);
        for (int k = 0; k < 20; ++k) {
            const Vec2 p(q(rng), q(rng));
            EXPECT_LE(nearestPoint(c, p)->distance, bruteForce(samples, p) + 1e-11 * curveSize(c))
                << toString(c.type()) << " degree " << c.degree();
        }
    }
}

TEST(Nearest, CentreOfACircleIsAtTheRadius) {
    const Curve c = mustMake(nurbsCircleSpec(2.5, Vec2(1, 1)));
    const NearestPoint n = *nearestPoint(c, Vec2(1, 1));
    EXPECT_NEAR(n.distance, 2.5, 1e-12);
    // Off-centre: the nearest point is on the ray from the centre.
    const NearestPoint m = *nearestPoint(c, Vec2(2, 2));
    EXPECT_NEAR(m.distance, 2.5 - std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(m.point.x, 1 + 2.5 / std::sqrt(2.0), 1e-12);
}

TEST(Nearest, WithinRadiusForPicking) {
    const Curve c = mustMake(bezierSpec({{0, 0}, {1, 2}, {3, 2}, {4, 0}}, 3));
    const Vec2 p(2.0, 3.0);
    const NearestPoint full = *nearestPoint(c, p);
    EXPECT_FALSE(nearestWithin(c, p, full.distance * 0.99).has_value());
    const auto hit = nearestWithin(c, p, full.distance);  // inclusive
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->t, full.t);
    EXPECT_TRUE(nearestWithin(c, p, INFINITY).has_value());
    EXPECT_FALSE(nearestWithin(c, Vec2(1e6, 1e6), 10.0).has_value());
    EXPECT_FALSE(nearestWithin(c, Vec2(NAN, 0), 10.0).has_value());
    EXPECT_FALSE(nearestWithin(c, p, -1.0).has_value());
    EXPECT_FALSE(nearestWithin(c, p, NAN).has_value());
}

TEST(Nearest, NonFiniteQueryIsAnError) {
    const Curve c = mustMake(bezierSpec({{0, 0}, {1, 2}, {3, 2}, {4, 0}}, 3));
    const Result<NearestPoint> r = nearestPoint(c, Vec2(NAN, 1.0));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("finite"), std::string::npos) << r.error().message;
    EXPECT_FALSE(nearestPoint(c, Vec2(0.0, INFINITY)).ok());
}

// ---- followParameter: a marker's t through edits that keep the curve ---------------------------

TEST(FollowParameter, AConversionToBezierMovesTToTheSamePoint) {
    CurveSpec spec;
    spec.type = CurveType::BSpline;
    spec.degree = 3;
    spec.knotKind = KnotKind::Explicit;
    spec.points = {{0, 0}, {100, 200}, {300, 200}, {400, 0}, {520, 120}, {600, -40}};
    spec.knots = {0, 0, 0, 0, 0.7, 2.5, 3, 3, 3, 3};  // uneven spans: Bezier t is not B-spline t
    const Curve before = mustMake(spec);
    auto converted = toCompositeBezier(before);
    ASSERT_TRUE(converted) << converted.error().message;
    const Curve after = mustMake(converted.value());
    for (double t : {0.0, 0.3, 0.7, 1.4886, 2.5, 2.9, 3.0}) {
        const double s = followParameter(before, t, after);
        EXPECT_LT(glm::length(after.point(s) - before.point(t)), 1e-9) << "t = " << t << " -> " << s;
    }
    EXPECT_NE(followParameter(before, 1.4886, after), 1.4886) << "the parameter did change";
}

TEST(FollowParameter, KnotInsertionKeepsTExactly) {
    std::mt19937 rng(7);
    const Curve before = mustMake(randomSpec(rng, CurveType::BSpline, 8, 3));
    auto inserted = insertKnot(before, 0.5 * (before.domain().t0 + before.domain().t1));
    ASSERT_TRUE(inserted);
    const Curve after = mustMake(inserted.value());
    const double t = before.domain().t0 + 0.3 * before.domain().length();
    EXPECT_EQ(followParameter(before, t, after), t);
}

TEST(FollowParameter, TheSplitPointOfAStretchedSegmentIsTheFirstPartsEnd) {
    // Composite Bezier segment 1 on [1, 2] cut at 1.25: the first part's last segment is that
    // quarter stretched over [1, 2], so t = 1.25 now marks the point at 2, its end.
    const Curve before = mustMake(bezierSpec({{0, 0}, {50, 100}, {150, 100}, {200, 0}, {250, -100}, {350, -100}, {400, 0}}, 3));
    auto parts = cutCurve(before, 1.25);
    ASSERT_TRUE(parts);
    const Curve first = mustMake(parts->first);
    EXPECT_DOUBLE_EQ(followParameter(before, 1.25, first), first.domain().t1);
    // A point before the cut: segment 0 did not change, nor its parameter.
    EXPECT_DOUBLE_EQ(followParameter(before, 0.4, first), 0.4);
}

TEST(FollowParameter, ACurveThatChangedKeepsTClampedIntoItsDomain) {
    const Curve before = mustMake(bezierSpec({{0, 0}, {50, 100}, {150, 100}, {200, 0}}, 3));
    const Curve moved = mustMake(bezierSpec({{0, 10}, {50, 110}, {150, 110}, {200, 10}}, 3));
    EXPECT_EQ(followParameter(before, 0.25, moved), 0.25);
    const Curve longer = mustMake(bezierSpec({{0, 10}, {50, 110}, {150, 110}, {200, 10}, {250, 0}, {300, 0}, {400, 9}}, 3));
    EXPECT_EQ(followParameter(longer, 1.75, moved), 1.0) << "clamped to the shorter domain";
}

}  // namespace
}  // namespace curvedit::core
