// Convex hull properties (against brute force on integer grids, with duplicates and collinear
// points) and the hull containment check of every family (Catmull-Rom leaves its hull).
#include "core/hull.h"

#include "analysis_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace curvedit::core {
namespace {
using testing::curveSize;
using testing::denseParameters;
using testing::mustMake;
using testing::randomCurvesOfEveryFamily;
using testing::randomSpec;

double signedArea(const std::vector<Vec2>& h) {
    double a = 0.0;
    for (std::size_t i = 0; i < h.size(); ++i) a += cross(h[i], h[(i + 1) % h.size()]);
    return 0.5 * a;
}

// Exact for small integer coordinates: is p inside or on triangle (a, b, c) (possibly flat)?
bool inTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
    const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
    const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
    if (neg && pos) return false;
    if (cross(b - a, c - a) != 0) return true;
    // Flat triangle: p must lie on one of its sides.
    const auto onSeg = [&](Vec2 x, Vec2 y) {
        return cross(y - x, p - x) == 0 && glm::dot(p - x, p - y) <= 0;
    };
    return onSeg(a, b) || onSeg(b, c) || onSeg(a, c);
}

// Brute force: the distinct points that lie in no triangle of the other points (Carathéodory).
std::vector<Vec2> extremePoints(std::vector<Vec2> pts) {
    std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        bool covered = false;
        for (std::size_t a = 0; a < pts.size() && !covered; ++a)
            for (std::size_t b = a; b < pts.size() && !covered; ++b)
                for (std::size_t c = b; c < pts.size() && !covered; ++c)
                    if (a != i && b != i && c != i) covered = inTriangle(pts[i], pts[a], pts[b], pts[c]);
        if (!covered) out.push_back(pts[i]);
    }
    return out;
}

void expectConvexCcw(const std::vector<Vec2>& h) {
    if (h.size() < 3) return;
    EXPECT_GT(signedArea(h), 0.0);
    for (std::size_t i = 0; i < h.size(); ++i) {
        const Vec2 a = h[i], b = h[(i + 1) % h.size()], c = h[(i + 2) % h.size()];
        EXPECT_GT(cross(b - a, c - b), 0.0) << "vertex " << (i + 1) % h.size() << " is not a strict left turn";
        EXPECT_NE(a, b);
    }
}

TEST(ConvexHull, MatchesBruteForceOnGridsWithDuplicatesAndCollinearPoints) {
    std::mt19937 rng(42);
    for (int trial = 0; trial < 150; ++trial) {
        std::uniform_int_distribution<int> coord(-4, 4);  // a small grid: many repeats, many collinear
        std::vector<Vec2> pts(1 + trial % 25);
        for (Vec2& p : pts) p = Vec2(coord(rng), coord(rng));
        const std::vector<Vec2> hull = convexHull(pts);
        expectConvexCcw(hull);
        std::vector<Vec2> a = hull, b = extremePoints(pts);
        const auto lex = [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); };
        std::sort(a.begin(), a.end(), lex);
        std::sort(b.begin(), b.end(), lex);
        EXPECT_EQ(a, b) << "trial " << trial;
        for (Vec2 p : pts) EXPECT_EQ(distanceToHull(hull, p), 0.0) << "trial " << trial;
        // Starts at the lowest-x, then lowest-y point.
        EXPECT_EQ(hull.front(), *std::min_element(pts.begin(), pts.end(), lex));
    }
}

TEST(ConvexHull, RandomRealPointsAreAllInsideOrOn) {
    std::mt19937 rng(43);
    for (int trial = 0; trial < 40; ++trial) {
        const std::vector<Vec2> pts = testing::randomPoints(rng, 3 + trial * 5);
        const std::vector<Vec2> hull = convexHull(pts);
        expectConvexCcw(hull);
        for (Vec2 p : pts) EXPECT_LE(distanceToHull(hull, p), 1e-12);
        for (Vec2 v : hull) EXPECT_NE(std::find(pts.begin(), pts.end(), v), pts.end());
    }
}

TEST(ConvexHull, DegenerateInputs) {
    EXPECT_TRUE(convexHull(std::vector<Vec2>{}).empty());
    EXPECT_EQ(convexHull(std::vector<Vec2>{{2, 3}, {2, 3}, {2, 3}}), (std::vector<Vec2>{{2, 3}}));
    EXPECT_EQ(convexHull(std::vector<Vec2>{{1, 1}, {5, 5}, {1, 1}, {5, 5}}), (std::vector<Vec2>{{1, 1}, {5, 5}}));
    // Collinear, unordered, with repeats: the two extremes.
    std::vector<Vec2> line;
    for (int k : {3, -2, 7, 0, 7, 1, -2}) line.push_back(Vec2(k, 2.0 * k + 1.0));
    EXPECT_EQ(convexHull(line), (std::vector<Vec2>{{-2, -3}, {7, 15}}));
    // Collinear real points off the grid (0.1 steps are not exact in binary).
    std::vector<Vec2> real;
    for (int k = 0; k <= 30; ++k) real.push_back(Vec2(0.1 * k, 0.3 * k));
    EXPECT_EQ(convexHull(real).size(), 2u);
    // A square with points on its sides and inside: exactly its 4 corners, CCW.
    std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0}, {2, 1}, {1, 2}, {0, 1}, {1, 1}, {0, 0}};
    EXPECT_EQ(convexHull(square), (std::vector<Vec2>{{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
    // Non-finite points are ignored.
    EXPECT_EQ(convexHull(std::vector<Vec2>{{0, 0}, {NAN, 1}, {1, INFINITY}, {1, 0}}).size(), 2u);
}

TEST(ConvexHull, DistanceToHull) {
    const std::vector<Vec2> sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    EXPECT_EQ(distanceToHull(sq, Vec2(1, 1)), 0.0);
    EXPECT_DOUBLE_EQ(distanceToHull(sq, Vec2(1, -3)), 3.0);
    EXPECT_DOUBLE_EQ(distanceToHull(sq, Vec2(5, 6)), 5.0);  // to the corner (2, 2)
    EXPECT_DOUBLE_EQ(distanceToHull(std::vector<Vec2>{{0, 0}, {4, 0}}, Vec2(6, 0)), 2.0);
    EXPECT_DOUBLE_EQ(distanceToHull(std::vector<Vec2>{{0, 0}, {4, 0}}, Vec2(1, -1)), 1.0);
    EXPECT_DOUBLE_EQ(distanceToHull(std::vector<Vec2>{{1, 1}}, Vec2(4, 5)), 5.0);
}

TEST(ConvexHull, ClosestPointIsTheNearestOfTheWholeBoundary) {
    // Against 4000 samples of the boundary, from points all round a pentagon, a segment and a point.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coord(-300.0, 300.0);
    const std::vector<std::vector<Vec2>> hulls = {
        convexHull(std::vector<Vec2>{{0, 0}, {100, -20}, {160, 80}, {60, 150}, {-40, 90}}),
        {{0, 0}, {100, 50}},
        {{20, 30}}};
    for (const std::vector<Vec2>& hull : hulls) {
        for (int i = 0; i < 200; ++i) {
            const Vec2 p(coord(rng), coord(rng));
            const Vec2 q = closestPointOfHull(hull, p);
            double sampled = HUGE_VAL;
            const std::size_t edges = hull.size() <= 2 ? 1 : hull.size();
            for (std::size_t e = 0; e < edges; ++e)
                for (int k = 0; k <= 4000; ++k)
                    sampled = std::min(sampled, glm::length(p - glm::mix(hull[e], hull[(e + 1) % hull.size()], k / 4000.0)));
            if (distanceToHull(hull, p) == 0.0) {
                EXPECT_EQ(q, p) << "inside: the point itself";
                continue;
            }
            EXPECT_NEAR(glm::length(p - q), distanceToHull(hull, p), 1e-9);
            EXPECT_LE(glm::length(p - q), sampled + 1e-12) << "no boundary sample is nearer";
            EXPECT_GE(glm::length(p - q), sampled - 0.1) << "and it is on the boundary";
        }
    }
    EXPECT_EQ(closestPointOfHull({}, Vec2(3, 4)), Vec2(3, 4));
}

TEST(HullContainment, FamiliesWithNonNegativeBasesStayInside) {
    std::mt19937 rng(44);
    for (int trial = 0; trial < 6; ++trial) {
        for (const Curve& c : randomCurvesOfEveryFamily(rng, 7 + trial)) {
            if (c.type() == CurveType::CatmullRom || c.type() == CurveType::Hermite) continue;
            const double size = curveSize(c);
            const HullContainment h = checkCurveInHull(c, 1e-9 * size);
            EXPECT_TRUE(h.inside) << toString(c.type()) << " closed=" << c.closed() << " degree " << c.degree();
            EXPECT_LE(h.maxOutsideDistance, 1e-9 * size);
            EXPECT_FALSE(h.firstExitT.has_value());
            for (Vec2 p : testing::densePoints(c, 50)) EXPECT_LE(distanceToHull(h.hull, p), 1e-9 * size);
        }
    }
}

TEST(HullContainment, CatmullRomAroundACornerLeavesItsHull) {
    // Through (0,0), (1,0), (1,1) with extrapolated ends. Segment 0 is
    // y(t) = 0.5 (t^3 - t^2): below the edge y = 0 for all t in (0, 1), deepest at t = 2/3 by 2/27;
    // segment 1 mirrors it beyond x = 1 at t = 4/3.
    CurveSpec s;
    s.type = CurveType::CatmullRom;
    s.points = {{0, 0}, {1, 0}, {1, 1}};
    const Curve c = mustMake(s);
    const double tol = 1e-9;
    const HullContainment h = checkCurveInHull(c, tol);
    EXPECT_FALSE(h.inside);
    EXPECT_NEAR(h.maxOutsideDistance, 2.0 / 27.0, 1e-13);
    // Two equal maxima (rounding picks one): t = 2/3 and t = 4/3.
    EXPECT_NEAR(std::min(std::abs(h.maxOutsideT - 2.0 / 3.0), std::abs(h.maxOutsideT - 4.0 / 3.0)), 0.0, 1e-9);
    ASSERT_TRUE(h.firstExitT.has_value());
    // The exit is where 0.5 t^2 (1 - t) = tol: t ~ sqrt(2 tol).
    const double te = *h.firstExitT;
    EXPECT_NEAR(0.5 * te * te * (1.0 - te), tol, 1e-15);
    EXPECT_NEAR(distanceToHull(h.hull, c.point(te)), tol, 1e-15);
    // With a tolerance above the overshoot it counts as inside (but the figure is still there).
    const HullContainment loose = checkCurveInHull(c, 0.1);
    EXPECT_TRUE(loose.inside);
    EXPECT_NEAR(loose.maxOutsideDistance, 2.0 / 27.0, 1e-13);
}

TEST(HullContainment, MatchesDenseSamplingOnRandomCatmullRom) {
    std::mt19937 rng(45);
    int outside = 0;
    for (int trial = 0; trial < 20; ++trial) {
        const Curve c = mustMake(randomSpec(rng, CurveType::CatmullRom, 6 + trial % 4, 3, trial % 2 == 1));
        const double size = curveSize(c);
        const double tol = 1e-9 * size;
        const HullContainment h = checkCurveInHull(c, tol);
        double sampledMax = 0.0;
        std::optional<double> sampledExit;
        const std::vector<double> ts = denseParameters(c, 4000);
        const std::vector<Vec2> ps = testing::densePoints(c, 4000);
        for (std::size_t i = 0; i < ts.size(); ++i) {
            const double t = ts[i];
            const double d = distanceToHull(h.hull, ps[i]);
            sampledMax = std::max(sampledMax, d);
            if (d > tol && !sampledExit) sampledExit = t;
        }
        // Sampling can only find less; the exact maximum is found by sampling to ~1e-6 relative.
        EXPECT_LE(sampledMax, h.maxOutsideDistance + 1e-12 * size);
        EXPECT_GE(sampledMax, h.maxOutsideDistance - 1e-6 * size);
        EXPECT_NEAR(distanceToHull(h.hull, c.point(h.maxOutsideT)), h.maxOutsideDistance, 1e-12 * size);
        EXPECT_EQ(h.inside, !sampledExit.has_value());
        if (sampledExit) {
            ++outside;
            ASSERT_TRUE(h.firstExitT.has_value());
            EXPECT_LE(*h.firstExitT, *sampledExit + 1e-12);
            EXPECT_GE(*h.firstExitT, *sampledExit - 1.0 / 4000);
        }
    }
    EXPECT_GT(outside, 0);  // the random draws must exercise the outside case
}

TEST(HullContainment, DegenerateHulls) {
    // All points equal: a single point, the curve stays on it.
    CurveSpec s = testing::bezierSpec({{1, 2}, {1, 2}, {1, 2}, {1, 2}}, 3);
    EXPECT_TRUE(checkCurveInHull(mustMake(s), 0.0).inside);
    // Collinear Catmull-Rom going back and forth overshoots the ends of its segment hull.
    CurveSpec cr;
    cr.type = CurveType::CatmullRom;
    cr.points = {{0, 0}, {3, 0}, {1, 0}, {2, 0}};
    const HullContainment h = checkCurveInHull(mustMake(cr), 1e-9);
    EXPECT_EQ(h.hull.size(), 2u);
    EXPECT_FALSE(h.inside);
    // Segment 1 leaves (3, 0) moving right at speed 0.5: the exit is at t ~ 1 + tol / 0.5.
    ASSERT_TRUE(h.firstExitT.has_value());
    EXPECT_NEAR(*h.firstExitT, 1.0 + 2e-9, 1e-12);
    EXPECT_GT(h.maxOutsideDistance, 0.009);
}

TEST(SegmentHulls, ControlAndInfluenceHullsContainTheirSegments) {
    std::mt19937 rng(46);
    CurveSpec s = randomSpec(rng, CurveType::BSpline, 8, 3);
    s.knotKind = KnotKind::Uniform;
    const Curve c = mustMake(s);
    const auto control = segmentControlHulls(c);
    const auto influence = segmentInfluenceHulls(c);
    ASSERT_EQ(control.size(), c.segmentCount());
    ASSERT_EQ(influence.size(), c.segmentCount());
    for (std::size_t k = 0; k < c.segmentCount(); ++k) {
        // Uniform cubic: segment k depends on points k..k+3.
        const std::vector<Vec2> four(c.points().begin() + k, c.points().begin() + k + 4);
        EXPECT_EQ(influence[k], convexHull(four)) << "segment " << k;
        const Interval iv = c.segmentInterval(k);
        for (int i = 0; i <= 100; ++i) {
            const Vec2 p = c.point(iv.t0 + iv.length() * i / 100.0);
            EXPECT_LE(distanceToHull(control[k], p), 1e-10);
            EXPECT_LE(distanceToHull(influence[k], p), 1e-10);
        }
    }
}

}  // namespace
}  // namespace curvedit::core
