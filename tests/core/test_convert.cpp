// Whole-curve conversions: cubic Bézier segments and composite Bézier curves evaluate like the
// source at matching parameters, round trips return the controls, and inexact conversions
// name the joint or point that breaks them.
#include "core/convert.h"

#include "core/knot_insertion.h"
#include "core/number_format.h"
#include "core/shape_test_support.h"

namespace curvedit::core {
namespace {

using namespace curvedit::core::testing;

CurveSpec spec(CurveType type, std::vector<Vec2> points, bool closed = false) {
    CurveSpec s;
    s.type = type;
    s.points = std::move(points);
    s.closed = closed;
    return s;
}

CurveSpec bspline(std::mt19937& rng, int p, std::size_t n, KnotKind kind, bool closed = false) {
    CurveSpec s = spec(CurveType::BSpline, randomPoints(rng, n), closed);
    s.degree = p;
    s.knotKind = kind;
    if (kind == KnotKind::Explicit) s.knots = randomKnots(rng, n, p);
    return s;
}

CurveSpec hermite(std::mt19937& rng, std::size_t n, bool closed = false) {
    CurveSpec s = spec(CurveType::Hermite, randomPoints(rng, n), closed);
    s.tangents = randomPoints(rng, n, 300.0);
    return s;
}

CurveSpec catmullRom(std::mt19937& rng, std::size_t n, EndTangents ends, bool closed = false) {
    CurveSpec s = spec(CurveType::CatmullRom, randomPoints(rng, n), closed);
    s.endTangents = ends;
    return s;
}

CurveSpec bezier(std::mt19937& rng, int d, std::size_t segments, bool closed = false) {
    CurveSpec s = spec(CurveType::Bezier, randomPoints(rng, d * segments + (closed ? 0 : 1)), closed);
    s.degree = d;
    return s;
}

// Every polynomial family of degree <= 3, open and closed, all end conditions and knot kinds.
std::vector<CurveSpec> cubicOrLower(std::mt19937& rng) {
    std::vector<CurveSpec> out;
    out.push_back(spec(CurveType::Polyline, randomPoints(rng, 5)));
    out.push_back(spec(CurveType::Polyline, randomPoints(rng, 4), true));
    out.push_back(hermite(rng, 5));
    out.push_back(hermite(rng, 3, true));
    out.push_back(catmullRom(rng, 6, EndTangents::Extrapolate));
    out.push_back(catmullRom(rng, 5, EndTangents::Zero));
    out.push_back(catmullRom(rng, 2, EndTangents::Extrapolate));
    out.push_back(catmullRom(rng, 5, EndTangents::Zero, true));
    for (int d = 1; d <= 3; ++d) {
        out.push_back(bezier(rng, d, 3));
        out.push_back(bezier(rng, d, 2, true));
    }
    for (int p = 0; p <= 3; ++p)
        for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform, KnotKind::Explicit})
            out.push_back(bspline(rng, p, 7, kind));
    out.push_back(bspline(rng, 3, 6, KnotKind::Uniform, true));
    out.push_back(bspline(rng, 2, 5, KnotKind::Uniform, true));
    CurveSpec equalWeights = bspline(rng, 3, 6, KnotKind::Clamped);
    equalWeights.type = CurveType::Nurbs;
    equalWeights.weights.assign(6, 2.5);
    out.push_back(equalWeights);
    return out;
}

// Source parameter t -> composite Bézier parameter: segment index + local u.
std::function<double(double)> toUnitSegments(const Curve& c) {
    return [c](double t) {
        const std::size_t k = c.segmentAt(t);
        const Interval iv = c.segmentInterval(k);
        return static_cast<double>(k) + (t - iv.t0) / iv.length();
    };
}

std::string describe(const CurveSpec& s) {
    return std::string(toString(s.type)) + " degree " + std::to_string(s.degree) + " n " +
           std::to_string(s.points.size()) + (s.closed ? " closed" : " open") + " " +
           toString(s.knotKind) + " " + toString(s.endTangents);
}

TEST(Convert, CubicSegmentsEvaluateLikeTheCurve) {
    std::mt19937 rng(101);
    for (const CurveSpec& s : cubicOrLower(rng)) {
        const Curve c = curveOf(s);
        Result<std::vector<BezierSegment>> segs = toCubicBezierSegments(c);
        ASSERT_TRUE(segs.ok()) << describe(s) << ": " << segs.error().message;
        ASSERT_EQ(segs->size(), c.segmentCount()) << describe(s);
        const double scale = scaleOf(c.points());
        for (std::size_t k = 0; k < segs->size(); ++k) {
            const BezierSegment& seg = (*segs)[k];
            EXPECT_EQ(seg.degree(), 3);
            EXPECT_FALSE(seg.rational());
            EXPECT_EQ(seg.interval(), c.segmentInterval(k));
            // u = 1 is the next segment's start (a different point where degree 0 jumps).
            const int last = k + 1 == segs->size() ? 200 : 199;
            for (int i = 0; i <= last; ++i) {
                const double u = i / 200.0;
                const double t = seg.t0 + u * (seg.t1 - seg.t0);
                EXPECT_LT(glm::length(evaluate(seg, u) - c.point(std::min(t, seg.t1))) / scale, 1e-12)
                    << describe(s) << " segment " << k << " u " << u;
            }
        }
    }
}

// The geometry-matrix path and Curve's own Bézier segments are independent implementations.
TEST(Convert, MatrixPathAgreesWithCurveSegments) {
    std::mt19937 rng(102);
    const std::vector<CurveSpec> specs = {
        hermite(rng, 5), hermite(rng, 4, true), catmullRom(rng, 6, EndTangents::Extrapolate),
        catmullRom(rng, 6, EndTangents::Zero), catmullRom(rng, 4, EndTangents::Zero, true),
        bspline(rng, 3, 8, KnotKind::Uniform), bspline(rng, 3, 5, KnotKind::Uniform, true)};
    for (const CurveSpec& s : specs) {
        const Curve c = curveOf(s);
        Result<std::vector<BezierSegment>> segs = toCubicBezierSegments(c);
        ASSERT_TRUE(segs.ok());
        const double scale = scaleOf(c.points());
        for (std::size_t k = 0; k < c.segmentCount(); ++k) {
            const BezierSegment ref = c.bezierSegment(k);
            for (int i = 0; i < 4; ++i)
                EXPECT_LT(glm::length((*segs)[k].points[i] - ref.points[i]) / scale, 1e-13)
                    << describe(s) << " segment " << k;
        }
    }
}

TEST(Convert, CompositeCubicBezierEvaluatesLikeTheSource) {
    std::mt19937 rng(103);
    for (const CurveSpec& s : cubicOrLower(rng)) {
        const Curve c = curveOf(s);
        if (s.type == CurveType::BSpline && s.degree == 0) continue;  // discontinuous: error test
        Result<CurveSpec> b = toCompositeCubicBezier(c);
        ASSERT_TRUE(b.ok()) << describe(s) << ": " << b.error().message;
        EXPECT_EQ(b->type, CurveType::Bezier);
        EXPECT_EQ(b->degree, 3);
        EXPECT_EQ(b->closed, s.closed);
        const Curve bc = curveOf(*b);
        EXPECT_EQ(bc.segmentCount(), c.segmentCount());
        EXPECT_LT(maxRelativeDeviation(c, bc, toUnitSegments(c)), 1e-12) << describe(s);
    }
}

TEST(Convert, JointModesReflectContinuity) {
    std::mt19937 rng(104);
    // C1 families: every joint mirrored, the seam of closed curves included.
    for (const CurveSpec& s : {hermite(rng, 5), hermite(rng, 4, true),
                               catmullRom(rng, 6, EndTangents::Zero),
                               catmullRom(rng, 5, EndTangents::Zero, true),
                               bspline(rng, 3, 7, KnotKind::Uniform),
                               bspline(rng, 3, 6, KnotKind::Uniform, true)}) {
        Result<CurveSpec> b = toCompositeCubicBezier(curveOf(s));
        ASSERT_TRUE(b.ok());
        ASSERT_EQ(b->joints.size(), curveOf(s).segmentCount() - (s.closed ? 0 : 1));
        for (JointMode m : b->joints) EXPECT_EQ(m, JointMode::Mirrored) << describe(s);
    }
    // A cubic B-spline on unequal knot spacing is C2 in t, but only G1 once every span is
    // stretched to unit length.
    CurveSpec nonUniform = bspline(rng, 3, 6, KnotKind::Explicit);
    nonUniform.knots = {0, 0, 0, 0, 1, 3, 4, 4, 4, 4};
    Result<CurveSpec> b = toCompositeCubicBezier(curveOf(nonUniform));
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->joints, (std::vector<JointMode>{JointMode::Aligned, JointMode::Aligned}));
    // A random polyline has corners; a straight evenly spaced one is C1.
    Result<CurveSpec> corners =
        toCompositeCubicBezier(curveOf(spec(CurveType::Polyline, {{0, 0}, {1, 0}, {1, 1}})));
    ASSERT_TRUE(corners.ok());
    EXPECT_EQ(corners->joints, std::vector<JointMode>{JointMode::Free});
    Result<CurveSpec> straight =
        toCompositeCubicBezier(curveOf(spec(CurveType::Polyline, {{0, 0}, {1, 1}, {2, 2}})));
    ASSERT_TRUE(straight.ok());
    EXPECT_EQ(straight->joints, std::vector<JointMode>{JointMode::Mirrored});
}

TEST(Convert, BezierSourceKeepsItsJointModes) {
    // Collinear handles at a Free joint: a user's corner that happens to look smooth.
    CurveSpec s = spec(CurveType::Bezier, {{0, 0}, {1, 0}, {2, 0}, {4, 0}, {5, 1}});
    s.degree = 2;
    s.joints = {JointMode::Free};
    Result<CurveSpec> b = toCompositeCubicBezier(curveOf(s));
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->joints, std::vector<JointMode>{JointMode::Free});
    // The same segments without the Bézier spec classify the joint as aligned.
    Result<CurveSpec> classified = compositeBezierFromSegments(curveOf(*b).bezierSegments(), false, 5.0);
    ASSERT_TRUE(classified.ok());
    EXPECT_EQ(classified->joints, std::vector<JointMode>{JointMode::Aligned});
}

void expectSamePoints(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double scale,
                      const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_LT(glm::length(a[i] - b[i]) / scale, 1e-12) << what << " [" << i << "]";
}

TEST(Convert, CatmullRomRoundTrip) {
    std::mt19937 rng(105);
    for (const CurveSpec& s : {catmullRom(rng, 7, EndTangents::Extrapolate),
                               catmullRom(rng, 6, EndTangents::Zero),
                               catmullRom(rng, 5, EndTangents::Zero, true)}) {
        Result<CurveSpec> b = toCompositeCubicBezier(curveOf(s));
        ASSERT_TRUE(b.ok());
        Result<CurveSpec> back = toCatmullRom(curveOf(*b));
        ASSERT_TRUE(back.ok()) << describe(s) << ": " << back.error().message;
        EXPECT_EQ(back->closed, s.closed);
        if (!s.closed) {
            EXPECT_EQ(back->endTangents, s.endTangents);
        }
        expectSamePoints(back->points, s.points, scaleOf(s.points), describe(s));
    }
}

TEST(Convert, HermiteRoundTrip) {
    std::mt19937 rng(106);
    for (const CurveSpec& s : {hermite(rng, 6), hermite(rng, 4, true)}) {
        Result<CurveSpec> b = toCompositeCubicBezier(curveOf(s));
        ASSERT_TRUE(b.ok());
        Result<CurveSpec> back = toHermite(curveOf(*b));
        ASSERT_TRUE(back.ok()) << back.error().message;
        EXPECT_EQ(back->closed, s.closed);
        expectSamePoints(back->points, s.points, scaleOf(s.points), describe(s));
        expectSamePoints(back->tangents, s.tangents, scaleOf(s.points), describe(s) + " tangents");
    }
}

TEST(Convert, UniformBSplineRoundTrip) {
    std::mt19937 rng(107);
    for (const CurveSpec& s : {bspline(rng, 3, 9, KnotKind::Uniform),
                               bspline(rng, 3, 4, KnotKind::Uniform),
                               bspline(rng, 3, 6, KnotKind::Uniform, true)}) {
        Result<CurveSpec> b = toCompositeCubicBezier(curveOf(s));
        ASSERT_TRUE(b.ok());
        Result<CurveSpec> back = toUniformBSpline(curveOf(*b));
        ASSERT_TRUE(back.ok()) << describe(s) << ": " << back.error().message;
        EXPECT_EQ(back->closed, s.closed);
        EXPECT_EQ(back->knotKind, KnotKind::Uniform);
        expectSamePoints(back->points, s.points, scaleOf(s.points), describe(s));
        // And the curve itself, B-spline parameter to B-spline parameter.
        EXPECT_LT(maxRelativeDeviation(curveOf(s), curveOf(*back)), 1e-12);
    }
}

TEST(Convert, CrossConversionsThroughBezier) {
    std::mt19937 rng(108);
    // Catmull-Rom and uniform B-splines are C1, so they are Hermite curves exactly.
    for (const CurveSpec& s : {catmullRom(rng, 6, EndTangents::Extrapolate),
                               bspline(rng, 3, 7, KnotKind::Uniform),
                               bspline(rng, 3, 5, KnotKind::Uniform, true)}) {
        const Curve c = curveOf(s);
        Result<CurveSpec> h = toHermite(c);
        ASSERT_TRUE(h.ok()) << h.error().message;
        EXPECT_LT(maxRelativeDeviation(c, curveOf(*h), toUnitSegments(c)), 1e-12) << describe(s);
    }
    // A Hermite curve built from B-spline tangents is a B-spline again.
    const CurveSpec bs = bspline(rng, 3, 8, KnotKind::Uniform);
    Result<CurveSpec> h = toHermite(curveOf(bs));
    ASSERT_TRUE(h.ok());
    Result<CurveSpec> again = toUniformBSpline(curveOf(*h));
    ASSERT_TRUE(again.ok()) << again.error().message;
    expectSamePoints(again->points, bs.points, scaleOf(bs.points), "B-spline via Hermite");
}

TEST(Convert, OwnDegreeCompositeBezierOfAHighDegreeBSpline) {
    std::mt19937 rng(109);
    for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform, KnotKind::Explicit}) {
        const CurveSpec s = bspline(rng, 5, 11, kind);
        const Curve c = curveOf(s);
        Result<CurveSpec> b = toCompositeBezier(c);
        ASSERT_TRUE(b.ok()) << b.error().message;
        EXPECT_EQ(b->degree, 5);
        const Curve bc = curveOf(*b);
        EXPECT_LT(maxRelativeDeviation(c, bc, toUnitSegments(c)), 1e-12) << toString(kind);
        // Knot insertion and Curve::bezierSegment give the same composite controls.
        const std::vector<BezierSegment> ref = c.bezierSegments();
        for (std::size_t k = 0; k < ref.size(); ++k)
            for (int i = 0; i <= 5; ++i)
                EXPECT_LT(glm::length(bc.points()[5 * k + i] - ref[k].points[i]) / scaleOf(s.points),
                          1e-12);
    }
}

// --- Errors: one test each ---------------------------------------------------------------

TEST(ConvertErrors, CornerRefusesHermite) {
    const CurveSpec b = spec(CurveType::Bezier, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}});
    Result<CurveSpec> h = toHermite(curveOf(b));
    ASSERT_FALSE(h.ok());
    EXPECT_NE(h.error().message.find("joint 1 (t = 1): the tangent jumps"), std::string::npos)
        << h.error().message;
}

TEST(ConvertErrors, C1ButNotC2RefusesBSpline) {
    // Mirrored handles at the joint (C1) but unequal curvature.
    const CurveSpec b = spec(CurveType::Bezier, {{0, 0}, {1, 2}, {2, 0}, {3, 0}, {4, 0}, {5, 5}, {6, 0}});
    Result<CurveSpec> s = toUniformBSpline(curveOf(b));
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("joint 1 (t = 1): the second derivative jumps"),
              std::string::npos)
        << s.error().message;
}

TEST(ConvertErrors, BSplineSeamBreakIsNamed) {
    std::mt19937 rng(110);
    Result<CurveSpec> b = toCompositeCubicBezier(curveOf(bspline(rng, 3, 5, KnotKind::Uniform, true)));
    ASSERT_TRUE(b.ok());
    ASSERT_TRUE(toUniformBSpline(curveOf(*b)).ok());
    b.value().points[1] += Vec2(0.5, 0.0);  // the handle leaving the seam: only the seam breaks
    Result<CurveSpec> s = toUniformBSpline(curveOf(*b));
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("the seam joint (t = 5, back to t = 0): the tangent jumps"),
              std::string::npos)
        << s.error().message;
}

TEST(ConvertErrors, ClosedBSplineNeedsFourSegments) {
    std::mt19937 rng(111);
    Result<CurveSpec> s = toUniformBSpline(curveOf(bezier(rng, 3, 3, true)));
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("at least 4"), std::string::npos) << s.error().message;
}

TEST(ConvertErrors, WrongTangentRefusesCatmullRom) {
    std::mt19937 rng(112);
    // A uniform B-spline is C1 but its tangents are not (p[k+1] - p[k-1]) / 2 of its joints.
    const Curve source = curveOf(bspline(rng, 3, 7, KnotKind::Uniform));
    Result<CurveSpec> cr = toCatmullRom(source);
    ASSERT_FALSE(cr.ok());
    // The first inner joint, named by its t (the curve's own parameter: its domain starts at
    // knot 3; "point 1" read as control point P1), and the numbers are for reading (4 digits).
    const std::string at = "at the joint at t = " + formatNumber(source.joints().front()) + " its tangent";
    EXPECT_NE(cr.error().message.find(at), std::string::npos) << cr.error().message;
    EXPECT_EQ(cr.error().message.find("0000000"), std::string::npos) << cr.error().message;
    EXPECT_LT(cr.error().message.size(), 200u) << cr.error().message;
}

TEST(ConvertErrors, MixedEndConditionsRefuseCatmullRom) {
    std::mt19937 rng(113);
    // Zero tangent at the start, extrapolated at the end: a Hermite curve can say that.
    CurveSpec cr = catmullRom(rng, 5, EndTangents::Extrapolate);
    const Curve c = curveOf(cr);
    Result<CurveSpec> h = toHermite(c);
    ASSERT_TRUE(h.ok());
    h.value().tangents.front() = Vec2(0.0);
    Result<CurveSpec> back = toCatmullRom(curveOf(*h));
    ASSERT_FALSE(back.ok());
    EXPECT_NE(back.error().message.find("match neither"), std::string::npos) << back.error().message;
}

TEST(ConvertErrors, DegreeAboveThreeHasNoCubicSegments) {
    std::mt19937 rng(114);
    Result<std::vector<BezierSegment>> r = toCubicBezierSegments(curveOf(bezier(rng, 4, 2)));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("degree 4"), std::string::npos);
}

TEST(ConvertErrors, RationalNurbsHasNoPolynomialSegments) {
    std::mt19937 rng(115);
    CurveSpec s = bspline(rng, 2, 5, KnotKind::Clamped);
    s.type = CurveType::Nurbs;
    s.weights = {1, 2, 1, 0.5, 1};
    EXPECT_FALSE(toCubicBezierSegments(curveOf(s)).ok());
    Result<CurveSpec> composite = toCompositeBezier(curveOf(s));
    ASSERT_FALSE(composite.ok());
    EXPECT_NE(composite.error().message.find("rational"), std::string::npos);
}

TEST(ConvertErrors, DiscontinuousBSplineIsNoCompositeBezier) {
    std::mt19937 rng(116);
    CurveSpec s = bspline(rng, 2, 6, KnotKind::Explicit);
    s.knots = {0, 0, 0, 1, 1, 1, 2, 2, 2};  // multiplicity 3 = p + 1 at t = 1: a jump
    Result<CurveSpec> b = toCompositeCubicBezier(curveOf(s));
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.error().message.find("jumps by"), std::string::npos) << b.error().message;
}

TEST(ConvertErrors, ToleranceMustBeAFiniteNumber) {
    std::mt19937 rng(118);
    const Curve c = curveOf(hermite(rng, 4));
    for (double tol : {std::nan(""), -1e-9, HUGE_VAL}) {
        Result<CurveSpec> r = toCompositeCubicBezier(c, tol);
        ASSERT_FALSE(r.ok()) << tol;
        EXPECT_NE(r.error().message.find("finite and not negative"), std::string::npos);
    }
    // A NaN tolerance must not let a corner pass as C1.
    const CurveSpec corner = spec(CurveType::Bezier, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}});
    EXPECT_FALSE(toHermite(curveOf(corner), std::nan("")).ok());
}

TEST(ConvertErrors, ClosedHermiteNeedsTwoSegments) {
    // One closed cubic segment from p0 around to p0: C1 at its seam, but a closed Hermite
    // curve needs two points.
    CurveSpec b = spec(CurveType::Bezier, {{0, 0}, {3, 3}, {-3, 3}}, true);
    b.degree = 3;
    Result<CurveSpec> h = toHermite(curveOf(b));
    ASSERT_FALSE(h.ok());
    EXPECT_NE(h.error().message.find("at least 2"), std::string::npos) << h.error().message;
}

// The phantom points are the neighbours the end tangents come from: the curve's tangent at
// each end is (next - previous) / 2 with the phantom as the missing neighbour, as inside.
TEST(CatmullRomPhantoms, GiveTheEndTangentsAsAnyOtherNeighbourWould) {
    std::mt19937 rng(118);
    for (EndTangents ends : {EndTangents::Extrapolate, EndTangents::Zero}) {
        for (std::size_t n : {2u, 3u, 7u}) {
            const CurveSpec s = catmullRom(rng, n, ends);
            const auto phantom = catmullRomPhantoms(s);
            ASSERT_TRUE(phantom.has_value());
            const Curve c = curveOf(s);
            const Vec2 start = 0.5 * (s.points[1] - phantom->first);
            const Vec2 end = 0.5 * (phantom->second - s.points[n - 2]);
            const Vec2 d0 = c.derivative(c.domain().t0), d1 = c.derivative(c.domain().t1);
            EXPECT_NEAR(glm::length(d0 - start), 0.0, 1e-9) << n << " points";
            EXPECT_NEAR(glm::length(d1 - end), 0.0, 1e-9) << n << " points";
            if (ends == EndTangents::Extrapolate) {
                EXPECT_GT(glm::length(d0), 0.0);
                EXPECT_EQ(phantom->first, 2.0 * s.points[0] - s.points[1]);
            } else {
                EXPECT_EQ(glm::length(d0), 0.0);
            }
        }
    }
    EXPECT_FALSE(catmullRomPhantoms(catmullRom(rng, 5, EndTangents::Extrapolate, true))) << "closed: none";
    EXPECT_FALSE(catmullRomPhantoms(hermite(rng, 3))) << "another family: none";
}

TEST(ConvertErrors, SegmentControlsOnlyForMatrixFamilies) {
    std::mt19937 rng(117);
    EXPECT_FALSE(segmentControls(curveOf(bezier(rng, 3, 2)), 0).ok());
    EXPECT_FALSE(segmentControls(curveOf(bspline(rng, 3, 6, KnotKind::Clamped)), 0).ok());
    EXPECT_FALSE(segmentControls(curveOf(hermite(rng, 3)), 2).ok());  // only segments 0 and 1
}

}  // namespace
}  // namespace curvedit::core
