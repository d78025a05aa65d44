// One test per way a curve spec can make no sense: each returns an Error naming the culprit.
#include "core/curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace curvedit::core {
namespace {

CurveSpec bspline(std::size_t n, int degree) {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = degree;
    for (std::size_t i = 0; i < n; ++i) s.points.push_back(Vec2(double(i), double(i % 2)));
    return s;
}

std::string errorOf(const CurveSpec& s) {
    auto r = makeCurve(s);
    return r.ok() ? std::string("<no error>") : r.error().message;
}

TEST(CurveValidation, NanCoordinate) {
    CurveSpec s = bspline(5, 3);
    s.points[3] = Vec2(std::nan(""), 2);
    EXPECT_EQ(errorOf(s), "points[3] = (nan, 2): coordinates must be finite numbers");
}

TEST(CurveValidation, InfiniteCoordinate) {
    CurveSpec s = bspline(5, 3);
    s.points[1].y = -std::numeric_limits<double>::infinity();
    EXPECT_EQ(errorOf(s), "points[1] = (1, -inf): coordinates must be finite numbers");
}

// Near 1e308 squares overflow: the curve evaluated to inf and drew nothing, yet it was valid.
TEST(CurveValidation, HugeCoordinate) {
    CurveSpec s = bspline(5, 3);
    s.points[2] = Vec2(1e308, 0);
    EXPECT_EQ(errorOf(s), "points[2] = (1e+308, 0): coordinates must be within -1e15 to 1e15");
    s.points[2] = Vec2(-kMaxCoordinate, kMaxCoordinate);
    EXPECT_EQ(errorOf(s), "<no error>");
}

TEST(CurveValidation, TooFewPointsForTheDegree) {
    EXPECT_EQ(errorOf(bspline(2, 3)), "a B-spline of degree 3 needs at least 4 points, got 2");
}

TEST(CurveValidation, NegativeDegree) {
    EXPECT_EQ(errorOf(bspline(4, -1)), "B-spline degree must be at least 0, got -1");
}

TEST(CurveValidation, WrongKnotCount) {
    CurveSpec s = bspline(4, 2);
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 1, 2, 2};
    EXPECT_EQ(errorOf(s), "wrong knot count: 6 knots for 4 points of degree 2, expected n + degree + 1 = 7");
}

TEST(CurveValidation, DecreasingKnots) {
    CurveSpec s = bspline(6, 2);
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 1, 3, 2, 4, 4, 4};
    EXPECT_EQ(errorOf(s), "knots[5] = 2 < knots[4] = 3: knots must not decrease");
}

TEST(CurveValidation, KnotMultiplicityAboveOrder) {
    CurveSpec s = bspline(6, 2);
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 0, 1, 2, 3, 3, 3};
    EXPECT_EQ(errorOf(s), "knots[3] = 0 has multiplicity 4: at most degree + 1 = 3 equal knots are allowed");
}

TEST(CurveValidation, NonFiniteKnot) {
    CurveSpec s = bspline(4, 2);
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, std::nan(""), 2, 2, 2};
    EXPECT_EQ(errorOf(s), "knots[3] = nan: knots must be finite numbers");
}

TEST(CurveValidation, EmptyDomain) {
    CurveSpec s = bspline(3, 2);
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 1, 1, 1, 2};
    EXPECT_EQ(errorOf(s), "empty domain: knots[2] = 1 must be less than knots[3] = 1");
}

// A width that overflows made every t NaN; one below what double steps through, an infinite basis.
TEST(CurveValidation, DomainWidthDoubleCanWorkWith) {
    CurveSpec s = bspline(4, 3);
    s.knotKind = KnotKind::Explicit;
    s.knots = {-1e308, -1e308, -1e308, -1e308, 1e308, 1e308, 1e308, 1e308};
    EXPECT_EQ(errorOf(s), "domain [-1e+308, 1e+308] (knots[3] to knots[4]): its width must be finite and at "
                          "least 1e-12 of its largest end (or of 1)");
    s.knots = {0, 0, 0, 0, 5e-324, 5e-324, 5e-324, 5e-324};
    EXPECT_NE(errorOf(s).find("its width must be finite"), std::string::npos);
    s.knots = {1e6, 1e6, 1e6, 1e6, 1e6 + 1e-7, 1e6 + 1e-7, 1e6 + 1e-7, 1e6 + 1e-7};
    EXPECT_NE(errorOf(s).find("its width must be finite"), std::string::npos) << "relative to its ends";
    s.knots = {0, 0, 0, 0, 1e-10, 1e-10, 1e-10, 1e-10};
    EXPECT_EQ(errorOf(s), "<no error>") << "a small domain is fine";
}

TEST(CurveValidation, NurbsWeights) {
    CurveSpec s = bspline(4, 2);
    s.type = CurveType::Nurbs;
    s.weights = {1, 1, 1};
    EXPECT_EQ(errorOf(s), "NURBS needs one weight per point: 4 points, 3 weights");
    s.weights = {1, 0, 1, 1};
    EXPECT_EQ(errorOf(s), "weights[1] = 0: weights must be finite and greater than 0");
    s.weights = {1, 1, -2, 1};
    EXPECT_EQ(errorOf(s), "weights[2] = -2: weights must be finite and greater than 0");
    s.weights = {1, 1, 1, std::nan("")};
    EXPECT_EQ(errorOf(s), "weights[3] = nan: weights must be finite and greater than 0");
    s.weights = {std::numeric_limits<double>::infinity(), 1, 1, 1};
    EXPECT_EQ(errorOf(s), "weights[0] = inf: weights must be finite and greater than 0");
    // Beyond a ratio of 1e12 flattening took minutes (the curve runs through a parameter
    // interval double cannot resolve); equal denormal weights gave infinite points.
    s.weights = {1, 1e20, 1, 1};
    EXPECT_EQ(errorOf(s), "weights[1] = 1e+20: weights must be from 1e-6 to 1e6");
    s.weights = {5e-324, 5e-324, 5e-324, 5e-324};
    EXPECT_EQ(errorOf(s), "weights[0] = 5e-324: weights must be from 1e-6 to 1e6");
    s.weights = {kMinWeight, kMaxWeight, kMinWeight, kMaxWeight};
    EXPECT_TRUE(makeCurve(s).ok()) << "the ends of the range are allowed";
}

TEST(CurveValidation, ClosedBSplineNeedsUniformKnots) {
    CurveSpec s = bspline(5, 3);
    s.closed = true;
    EXPECT_EQ(errorOf(s), "a closed B-spline uses uniform (periodic) knots; got clamped knots");
}

TEST(CurveValidation, BezierPointCount) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 3;
    s.points.assign(6, Vec2(0, 0));
    EXPECT_EQ(errorOf(s), "a Bézier curve of degree 3 needs 3*m+1 points (4, 7, ...), got 6");
    s.degree = 0;
    EXPECT_EQ(errorOf(s), "Bézier degree must be at least 1, got 0");
    s.degree = 3;
    s.points.assign(7, Vec2(0, 0));
    s.joints = {JointMode::Free, JointMode::Free};
    EXPECT_EQ(errorOf(s), "a Bézier curve of 2 segments has 1 joints, got 2 joint modes");
    s.closed = true;
    s.joints.clear();
    EXPECT_EQ(errorOf(s), "a closed Bézier curve of degree 3 needs a multiple of 3 points (at least 3), got 7");
}

TEST(CurveValidation, HermiteTangents) {
    CurveSpec s;
    s.type = CurveType::Hermite;
    s.points = {{0, 0}, {1, 1}, {2, 0}};
    s.tangents = {{1, 0}, {1, 0}};
    EXPECT_EQ(errorOf(s), "a Hermite curve needs one tangent per point: 3 points, 2 tangents");
    s.tangents.push_back(Vec2(std::nan(""), 0));
    EXPECT_EQ(errorOf(s), "tangents[2] = (nan, 0): coordinates must be finite numbers");
}

TEST(CurveValidation, TooFewPointsForOtherFamilies) {
    CurveSpec s;
    s.points = {{0, 0}};
    s.type = CurveType::Polyline;
    EXPECT_EQ(errorOf(s), "a polyline needs at least 2 points, got 1");
    s.type = CurveType::CatmullRom;
    s.closed = true;
    s.points.push_back(Vec2(1, 1));
    EXPECT_EQ(errorOf(s), "a Catmull-Rom curve needs at least 3 points, got 2");
}

TEST(CurveValidation, MoveControlRefusesNonFiniteAndMissingControls) {
    auto c = makeCurve(bspline(5, 3));
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->moveControl(9, Vec2(0, 0)).error().message, "control 9 does not exist: the curve has 5 controls");
    EXPECT_EQ(c->moveControl(1, Vec2(INFINITY, 0)).error().message, "control 1 = (inf, 0): coordinates must be finite numbers");
    EXPECT_EQ(c->moveControl(1, Vec2(1e20, 250)).error().message,
              "control 1 = (1e+20, 250): coordinates must be within -1e15 to 1e15");
    EXPECT_TRUE(c->moveControl(1, Vec2(-1e15, 1e15)).ok()) << "the limit itself is allowed, as makeCurve allows it";
    EXPECT_TRUE(c->moveControl(1, Vec2(3, 4)).ok());
    EXPECT_EQ(c->points()[1], Vec2(3, 4));
}


// Legal, but probably not meant: an explicit knot vector whose domain ends at a knot of full
// multiplicity leaves the points after it with nothing to shape.
TEST(CurveValidation, PointsBeyondTheDomainHaveNoEffectAndAreNamed) {
    CurveSpec s = bspline(7, 3);
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2};
    auto c = makeCurve(s);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_EQ(idleControls(*c), (std::vector<std::size_t>{4, 5, 6}));
    EXPECT_EQ(describeIdleControls(*c), "P4-P6 have no effect: their basis functions are zero on the whole domain [0, 1]");
    // They really do nothing: moving one leaves every point of the curve where it was.
    const Vec2 mid = c->point(0.5);
    ASSERT_TRUE(c->moveControl(5, Vec2(900, -900)).ok());
    EXPECT_EQ(c->point(0.5), mid);

    // At the start too (the domain [u2, u5] = [0, 1] starts at a triple knot), two of them.
    s = bspline(5, 2);
    s.knotKind = KnotKind::Explicit;
    s.knots = {-2, -1, 0, 0, 0, 1, 1, 1};
    ASSERT_TRUE(makeCurve(s).ok()) << makeCurve(s).error().message;
    EXPECT_EQ(describeIdleControls(*makeCurve(s)), "P0, P1 have no effect: their basis functions are zero on the whole domain [0, 1]");
    // And one alone.
    s = bspline(4, 2);
    s.knotKind = KnotKind::Explicit;
    s.knots = {-1, 0, 0, 0, 1, 1, 1};
    ASSERT_TRUE(makeCurve(s).ok()) << makeCurve(s).error().message;
    EXPECT_EQ(describeIdleControls(*makeCurve(s)), "P0 has no effect: its basis function is zero on the whole domain [0, 1]");

    // Every preset and every other family: none.
    for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform}) {
        CurveSpec t = bspline(7, 3);
        t.knotKind = kind;
        EXPECT_TRUE(idleControls(*makeCurve(t)).empty());
    }
    CurveSpec closed = bspline(6, 3);
    closed.knotKind = KnotKind::Uniform;
    closed.closed = true;
    EXPECT_TRUE(idleControls(*makeCurve(closed)).empty());
    CurveSpec bezier;
    bezier.type = CurveType::Bezier;
    bezier.degree = 3;
    bezier.points = {{0, 0}, {1, 1}, {2, 1}, {3, 0}};
    EXPECT_EQ(describeIdleControls(*makeCurve(bezier)), "");
}

}  // namespace
}  // namespace curvedit::core
