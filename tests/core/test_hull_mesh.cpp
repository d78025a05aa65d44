// Hull meshes: the fan fills the hull exactly (areas, orientation, containment), the float
// outline is a closed strip, degenerate hulls, and per-segment meshes contain their segments.
#include "core/hull.h"
#include "core/hull_mesh.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <random>

namespace curvedit::core {
namespace {

double signedArea(Vec2 a, Vec2 b, Vec2 c) { return 0.5 * cross(b - a, c - a); }

double polygonArea(const std::vector<Vec2>& p) {
    double a = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) a += 0.5 * cross(p[i], p[(i + 1) % p.size()]);
    return a;
}

bool insideTriangle(Vec2 q, Vec2 a, Vec2 b, Vec2 c, double tol) {
    return signedArea(a, b, q) >= -tol && signedArea(b, c, q) >= -tol && signedArea(c, a, q) >= -tol;
}

TEST(HullMesh, FanFillsTheHullExactly) {
    std::mt19937 rng(31);
    for (int rep = 0; rep < 20; ++rep) {
        const std::vector<Vec2> pts = testing::randomPoints(rng, 5 + static_cast<std::size_t>(rep) * 3);
        const HullMesh m = hullMesh(pts);
        ASSERT_GE(m.outline.size(), 3u);
        ASSERT_EQ(m.triangles.size(), 3 * (m.outline.size() - 2));
        double area = 0.0;
        for (std::size_t t = 0; t < m.triangles.size(); t += 3) {
            for (int j = 0; j < 3; ++j) ASSERT_LT(m.triangles[t + j], m.outline.size());
            const double a = signedArea(m.outline[m.triangles[t]], m.outline[m.triangles[t + 1]], m.outline[m.triangles[t + 2]]);
            EXPECT_GT(a, 0.0);  // counter-clockwise, not degenerate
            area += a;
        }
        EXPECT_NEAR(area, polygonArea(m.outline), 1e-9 * std::abs(area));
        // Every input point is covered by some triangle.
        for (Vec2 q : pts) {
            bool covered = false;
            for (std::size_t t = 0; t < m.triangles.size() && !covered; t += 3)
                covered = insideTriangle(q, m.outline[m.triangles[t]], m.outline[m.triangles[t + 1]],
                                         m.outline[m.triangles[t + 2]], 1e-9);
            EXPECT_TRUE(covered);
        }
        const std::vector<float> strip = m.outlineStrip();
        ASSERT_EQ(strip.size(), 2 * (m.outline.size() + 1));
        EXPECT_EQ(strip[0], strip[strip.size() - 2]);
        EXPECT_EQ(strip[1], strip.back());
        EXPECT_EQ(m.triangleList().size(), 2 * m.triangles.size());
        EXPECT_EQ(m.triangleList()[2], static_cast<float>(m.outline[m.triangles[1]].x));
    }
}

TEST(HullMesh, DegenerateHulls) {
    EXPECT_TRUE(hullMesh(std::vector<Vec2>{}).outline.empty());
    EXPECT_TRUE(hullMesh(std::vector<Vec2>{}).outlineStrip().empty());
    const HullMesh one = hullMesh(std::vector<Vec2>{{1, 2}, {1, 2}});
    EXPECT_EQ(one.outline.size(), 1u);
    EXPECT_TRUE(one.triangles.empty());
    EXPECT_EQ(one.outlineStrip().size(), 2u);
    const HullMesh line = hullMesh(std::vector<Vec2>{{0, 0}, {1, 1}, {2, 2}});
    EXPECT_EQ(line.outline.size(), 2u);
    EXPECT_TRUE(line.triangles.empty());
    EXPECT_EQ(line.outlineStrip().size(), 6u);
}

TEST(HullMesh, SegmentMeshesContainTheirSegments) {
    std::mt19937 rng(32);
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs, CurveType::Bezier}) {
        const Curve c = testing::mustMake(testing::randomSpec(rng, type, 10, 3));
        const std::vector<HullMesh> meshes = segmentHullMeshes(c);
        ASSERT_EQ(meshes.size(), c.segmentCount());
        const std::vector<HullMesh> influence = segmentHullMeshes(c, true);
        ASSERT_EQ(influence.size(), c.segmentCount());
        for (std::size_t k = 0; k < c.segmentCount(); ++k) {
            const Interval iv = c.segmentInterval(k);
            for (int j = 0; j <= 20; ++j) {
                const Vec2 p = c.point(iv.t0 + iv.length() * j / 20.0);
                EXPECT_LT(distanceToHull(meshes[k].outline, p), 1e-9);
                EXPECT_LT(distanceToHull(influence[k].outline, p), 1e-9);
            }
        }
        EXPECT_EQ(controlHullMesh(c).outline, convexHull(c.points()));
    }
}

}  // namespace
}  // namespace curvedit::core
