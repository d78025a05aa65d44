// Degree elevation: the elevated curve equals the original at 1000 samples with the same t,
// for Bézier curves (single, composite, closed) and B-splines / NURBS of every knot kind.
#include "core/degree_elevation.h"

#include "core/knot_insertion.h"
#include "core/shape_test_support.h"

namespace curvedit::core {
namespace {

using namespace curvedit::core::testing;

TEST(DegreeElevation, BezierCurvesKeepShapeParameterAndJoints) {
    std::mt19937 rng(401);
    for (int d : {1, 2, 3, 7})
        for (bool closed : {false, true})
            for (std::size_t segments : {1u, 3u}) {
                if (closed && d == 1 && segments == 1) continue;  // needs 2 points at least
                CurveSpec s = randomSpec(rng, CurveType::Bezier, d * segments + 1, d, closed);
                s.joints.assign(closed ? segments : segments - 1, JointMode::Aligned);
                const Curve c = mustMake(s);
                for (int times : {1, 3}) {
                    Result<CurveSpec> r = elevateDegree(c, times);
                    ASSERT_TRUE(r.ok()) << r.error().message;
                    EXPECT_EQ(r->degree, d + times);
                    EXPECT_EQ(r->joints, s.joints);
                    const Curve e = mustMake(*r);
                    EXPECT_EQ(e.segmentCount(), c.segmentCount());
                    EXPECT_LT(maxRelativeDeviation(c, e), 1e-12)
                        << "degree " << d << " +" << times << (closed ? " closed" : "");
                }
            }
}

TEST(DegreeElevation, ElevatedHandlesStayMirrored) {
    // A C1 joint (mirrored handles) stays C1: both handles shrink by d/(d+1).
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 2;
    s.points = {{0, 0}, {1, 2}, {2, 2}, {3, 2}, {4, 0}};
    s.joints = {JointMode::Mirrored};
    Result<CurveSpec> r = elevateDegree(mustMake(s), 1);
    ASSERT_TRUE(r.ok());
    const std::vector<Vec2>& q = r->points;  // 0..3 and 3..6, anchor 3
    EXPECT_LT(glm::length((q[3] - q[2]) - (q[4] - q[3])), 1e-15);
}

TEST(DegreeElevation, SplinesKeepShapeAndParameter) {
    std::mt19937 rng(402);
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs})
        for (int p : {0, 1, 2, 3, 5})
            for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform, KnotKind::Explicit})
                for (int times : {1, 2}) {
                    CurveSpec s = randomSpec(rng, type, 9, p);
                    s.knotKind = kind;
                    if (kind == KnotKind::Explicit) s.knots = randomKnots(rng, 9, p);
                    const Curve c = mustMake(s);
                    Result<CurveSpec> r = elevateDegree(c, times);
                    ASSERT_TRUE(r.ok()) << r.error().message;
                    EXPECT_EQ(r->degree, p + times);
                    for (double w : r->weights) EXPECT_GT(w, 0.0);
                    const Curve e = mustMake(*r);
                    EXPECT_EQ(e.domain(), c.domain());
                    EXPECT_LT(maxRelativeDeviation(c, e), 1e-12)
                        << toString(type) << " p " << p << " " << toString(kind) << " +" << times;
                }
}

TEST(DegreeElevation, ClosedSplinesComeBackOpenButIdentical) {
    std::mt19937 rng(403);
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs}) {
        const Curve c = mustMake(randomSpec(rng, type, 6, 3, true));
        Result<CurveSpec> r = elevateDegree(c);
        ASSERT_TRUE(r.ok());
        EXPECT_FALSE(r->closed);
        EXPECT_LT(maxRelativeDeviation(c, mustMake(*r)), 1e-12) << toString(type);
    }
}

TEST(DegreeElevation, InteriorContinuityIsKept) {
    // A simple interior knot of a cubic (C2) becomes a double knot of the quartic (still C2),
    // and the elevated curve agrees with the knot-insertion Bézier pieces elevated by hand.
    std::mt19937 rng(404);
    const Curve c = mustMake(randomSpec(rng, CurveType::BSpline, 6, 3));  // knots 0^4 1 2 3^4
    Result<CurveSpec> r = elevateDegree(c);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->knots, (std::vector<double>{0, 0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 3, 3, 3}));
    const Curve e = mustMake(*r);
    Result<std::vector<BezierSegment>> pieces = bezierSegmentsByKnotInsertion(e);
    ASSERT_TRUE(pieces.ok());
    const std::vector<BezierSegment> original = c.bezierSegments();
    ASSERT_EQ(pieces->size(), original.size());
    for (std::size_t k = 0; k < original.size(); ++k) {
        const BezierSegment byHand = elevate(original[k]);
        for (std::size_t i = 0; i < byHand.points.size(); ++i)
            EXPECT_LT(glm::length((*pieces)[k].points[i] - byHand.points[i]) / scaleOf(c.points()),
                      1e-12);
    }
}

TEST(DegreeElevation, AJumpStaysAJump) {
    // Multiplicity p+1 inside the domain: the curve jumps at t = 1, on both sides of which the
    // elevated curve must still agree.
    std::mt19937 rng(408);
    CurveSpec s = randomSpec(rng, CurveType::Nurbs, 6, 2);
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 1, 1, 1, 2, 2, 2};
    const Curve c = mustMake(s);
    Result<CurveSpec> r = elevateDegree(c, 1);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->knots, (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2}));
    const Curve e = mustMake(*r);
    EXPECT_LT(maxRelativeDeviation(c, e), 1e-12);  // 1000 samples, t = 1 itself not among them
    EXPECT_LT(glm::length(e.point(1.0) - c.point(1.0)) / scaleOf(s.points), 1e-12);
}

TEST(DegreeElevation, ZeroTimesIsTheSameSpec) {
    std::mt19937 rng(405);
    const CurveSpec s = randomSpec(rng, CurveType::Nurbs, 5, 2);
    Result<CurveSpec> r = elevateDegree(mustMake(s), 0);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->points, s.points);
    EXPECT_EQ(r->weights, s.weights);
}

TEST(DegreeElevationErrors, NegativeTimes) {
    std::mt19937 rng(406);
    EXPECT_FALSE(elevateDegree(mustMake(randomSpec(rng, CurveType::Bezier, 4, 3)), -1).ok());
}

TEST(DegreeElevationErrors, FixedDegreeFamilies) {
    std::mt19937 rng(407);
    for (CurveType type : {CurveType::Polyline, CurveType::Hermite, CurveType::CatmullRom}) {
        Result<CurveSpec> r = elevateDegree(mustMake(randomSpec(rng, type, 4)));
        ASSERT_FALSE(r.ok()) << toString(type);
        EXPECT_NE(r.error().message.find("fixed degree"), std::string::npos);
    }
}

}  // namespace
}  // namespace curvedit::core
