// What each command does to the curve: exact where it says exact, refusals that change nothing.
#include "model/curve_edits.h"
#include "model/joints.h"
#include "model_fixtures.h"

#include <algorithm>
#include <cmath>

namespace curvedit::model::test {
namespace {

using core::JointMode;
using core::KnotKind;

constexpr std::size_t kPoly = 0, kHerm = 1, kBez = 2, kCr = 3, kBsp = 4, kNrb = 5;

TEST(InsertPoint, PolylineAndBezierAreExactSplits) {
    Editor ed = sampleEditor();
    for (std::size_t c : {kPoly, kBez}) {
        const core::Curve before = ed.curve(c);
        const double t = 1.3;  // segment 1, u = 0.3
        std::optional<ShapeChange> change = ShapeChange{};
        ASSERT_TRUE(ed.insertPointAt(c, t, &change).ok());
        EXPECT_FALSE(change) << "exact: nothing changed";
        const core::Curve& after = ed.curve(c);
        EXPECT_EQ(after.segmentCount(), before.segmentCount() + 1);
        expectSameTrace(before, 0.0, 1.0, after, 0.0, 1.0);
        expectSameTrace(before, 1.0, 1.3, after, 1.0, 2.0);
        expectSameTrace(before, 1.3, 2.0, after, 2.0, 3.0);
        const std::size_t point = ed.selection().controls.at(0).index;
        EXPECT_NEAR(glm::length(ed.entry(c).spec.points[point] - before.point(t)), 0.0, 1e-12);
    }
    // The Bézier's new joint is aligned (G1: the halves run at different speeds), and so is the
    // mirrored joint before the split segment, whose handle on that side is now 0.3 as long:
    // both modes hold, so the next drag moves nothing it should not.
    EXPECT_EQ(ed.entry(kBez).spec.joints, (std::vector<JointMode>{JointMode::Aligned, JointMode::Aligned}));
    for (std::size_t j = 0; j < 2; ++j) EXPECT_TRUE(jointModeHolds(ed.entry(kBez).spec, j)) << "joint " << j;
}

TEST(InsertPoint, BSplinesKeepShapeAndParameter) {
    Editor ed = sampleEditor();
    for (std::size_t c : {kBsp, kNrb}) {
        const core::Curve before = ed.curve(c);
        std::optional<ShapeChange> change = ShapeChange{};
        ASSERT_TRUE(ed.insertPointAt(c, 1.7, &change).ok());
        EXPECT_FALSE(change) << "exact: nothing changed";
        EXPECT_EQ(ed.entry(c).spec.points.size(), before.points().size() + 1);
        EXPECT_EQ(ed.entry(c).spec.knotKind, KnotKind::Explicit);
        expectSameTrace(before, before.domain().t0, before.domain().t1, ed.curve(c),
                        before.domain().t0, before.domain().t1);
    }
}

TEST(InsertPoint, HermiteAndCatmullRomPassThroughTheCurvePoint) {
    Editor ed = sampleEditor();
    const core::Curve hermite = ed.curve(kHerm);
    for (std::size_t c : {kHerm, kCr}) {
        const core::Curve before = ed.curve(c);
        std::optional<ShapeChange> change;
        ASSERT_TRUE(ed.insertPointAt(c, 0.4, &change).ok());
        // Where it changes: a Catmull-Rom from two points before the new one (P1) to two after
        // it, a Hermite in the two segments between its neighbours P0 and P2.
        ASSERT_TRUE(change);
        EXPECT_EQ(*change, (c == kCr ? ShapeChange{0, 3, false} : ShapeChange{0, 2, false}));
        EXPECT_EQ(ed.entry(c).spec.points[1], before.point(0.4));
        EXPECT_EQ(ed.curve(c).point(1.0), before.point(0.4));
    }
    // Further in, and closed (wrapping round): the Catmull-Rom's change spans five points.
    CurveSpec loop = ed.entry(kCr).spec;
    loop.closed = true;
    ASSERT_TRUE(ed.setSpec(kCr, loop, "close").ok());
    std::optional<ShapeChange> change;
    ASSERT_TRUE(ed.insertPointAt(kCr, ed.curve(kCr).domain().t1 - 0.5, &change).ok());
    const std::size_t n = ed.entry(kCr).spec.points.size();
    ASSERT_TRUE(change);
    EXPECT_EQ(*change, (ShapeChange{n - 3, 1, false})) << "the new point is the last, P" << n - 1;
    // The new tangent: the curve's direction there, at half speed (each half spans about half).
    EXPECT_EQ(ed.entry(kHerm).spec.tangents[1], hermite.derivative(0.4, 1) * 0.5);
}

// The smallest closed curves: a Catmull-Rom of 4 points after the insertion changes whole (its
// 4 changed segments are all of them); a Hermite's neighbours wrap round the seam.
TEST(InsertPoint, SmallClosedCurvesSayWhatChangesRoundTheSeam) {
    CurveSpec cr;
    cr.type = CurveType::CatmullRom;
    cr.closed = true;
    cr.points = {{0, 0}, {100, 0}, {50, 80}};
    CurveSpec herm;
    herm.type = CurveType::Hermite;
    herm.closed = true;
    herm.points = {{0, 0}, {100, 0}, {50, 80}};
    herm.tangents = {{50, -20}, {20, 60}, {-60, 0}};
    Editor ed;
    ASSERT_TRUE(ed.setDocument(Document{{{"cr", cr, ""}, {"herm", herm, ""}}, ""}).ok());
    for (double t : {0.5, 1.5, 2.5}) {
        Editor e = ed;
        std::optional<ShapeChange> change;
        ASSERT_TRUE(e.insertPointAt(0, t, &change).ok()) << t;
        ASSERT_TRUE(change);
        EXPECT_TRUE(change->whole) << "t " << t;
    }
    std::optional<ShapeChange> change;
    ASSERT_TRUE(ed.insertPointAt(1, 2.5, &change).ok());  // the closing segment: the new point is P3
    ASSERT_TRUE(change);
    EXPECT_EQ(*change, (ShapeChange{2, 0, false})) << "its neighbours are P2 and P0, round the seam";
}

TEST(InsertPoint, ClosedBSplineStaysClosed) {
    CurveSpec s = bspline();
    s.closed = true;
    s.knotKind = KnotKind::Uniform;
    Editor ed;
    ASSERT_TRUE(ed.setDocument(Document{{{"loop", s, ""}}, ""}).ok());
    const core::Curve before = ed.curve(0);
    const double t = before.domain().t0 + 2.5;
    std::optional<ShapeChange> change;
    ASSERT_TRUE(ed.insertPointAt(0, t, &change).ok());
    ASSERT_TRUE(change) << "not a knot insertion: the spans about the new control change";
    EXPECT_FALSE(change->whole);
    EXPECT_TRUE(ed.entry(0).spec.closed);
    EXPECT_EQ(ed.entry(0).spec.points.size(), 7u);
    // The 4 spans that hold the new control change: they run from near P(c - 2) to near
    // P(c + 2). The rest keep their controls, so the old curve's spans are still there, point
    // for point.
    const std::size_t c = 4;  // the new control, between the middle two of span 2's
    EXPECT_EQ(ed.entry(0).spec.points[c], before.point(t));
    EXPECT_EQ(*change, (ShapeChange{2, 6, false}));
    const core::Curve after = ed.curve(0);
    for (double u = 0.05; u < 1.0; u += 0.1) {
        // Old span 5 (controls 5, 0, 1, 2) is new span 6 (controls 6, 0, 1, 2), old span 0
        // new span 0; the changed spans 1 to 4 lie between P2 and P6's ends of them.
        for (const auto& [from, to] : {std::pair{5.0, 6.0}, std::pair{0.0, 0.0}}) {
            const Vec2 a = before.point(before.domain().t0 + from + u);
            const Vec2 b = after.point(after.domain().t0 + to + u);
            EXPECT_NEAR(a.x, b.x, 1e-9) << from << " + " << u;
            EXPECT_NEAR(a.y, b.y, 1e-9) << from << " + " << u;
        }
    }
}

TEST(DeletePoints, BezierAnchorsMergeSegments) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.points = {{0, 0}, {1, 1}, {2, 1}, {3, 0}, {4, -1}, {5, -1}, {6, 0}, {7, 1}, {8, 1}, {9, 0}};
    s.joints = {JointMode::Aligned, JointMode::Mirrored};
    Editor ed;
    ASSERT_TRUE(ed.setDocument(Document{{{"b", s, ""}}, ""}).ok());
    ASSERT_TRUE(ed.deletePoints(0, {3, 4}).ok());  // the handle 4 is ignored, anchor 3 goes
    const CurveSpec& r = ed.entry(0).spec;
    EXPECT_EQ(r.points, (std::vector<Vec2>{{0, 0}, {1, 1}, {5, -1}, {6, 0}, {7, 1}, {8, 1}, {9, 0}}));
    EXPECT_EQ(r.joints, (std::vector<JointMode>{JointMode::Mirrored}));
    EXPECT_FALSE(ed.deletePoints(0, {1, 2}).ok());  // handles only
    ASSERT_TRUE(ed.deletePoints(0, {0}).ok());      // first anchor: the first segment goes
    EXPECT_EQ(ed.entry(0).spec.points, (std::vector<Vec2>{{6, 0}, {7, 1}, {8, 1}, {9, 0}}));
    EXPECT_TRUE(ed.entry(0).spec.joints.empty());
    EXPECT_FALSE(ed.deletePoints(0, {3}).ok());     // the last segment stays
}

// deleteSelection says what went: a Bézier anchor takes its two handles along (the selected
// handle beside it is one of them), other families lose just the points asked for.
TEST(DeletePoints, DeleteSelectionCountsWhatWent) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.points = {{0, 0}, {1, 1}, {2, 1}, {3, 0}, {4, -1}, {5, -1}, {6, 0}, {7, 1}, {8, 1}, {9, 0}};
    Editor ed;
    ASSERT_TRUE(ed.setDocument(Document{{{"b", s, ""}, {"p", bspline(), ""}}, ""}).ok());
    ed.setSelection(Selection{0, {pointRef(3), pointRef(4)}});
    Editor::Deleted gone{9, 9, 9};
    ASSERT_TRUE(ed.deleteSelection(&gone).ok());
    EXPECT_EQ(gone.points, 2u);
    EXPECT_EQ(gone.anchors, 1u);
    EXPECT_EQ(gone.handles, 2u);
    EXPECT_EQ(ed.entry(0).spec.points.size(), 7u);

    ed.setSelection(Selection{1, {pointRef(1), pointRef(2)}});
    ASSERT_TRUE(ed.deleteSelection(&gone).ok());
    EXPECT_EQ(gone.points, 2u);
    EXPECT_EQ(gone.anchors, 0u);
    EXPECT_EQ(gone.handles, 0u);

    // A refusal leaves the counts as they were.
    gone = Editor::Deleted{9, 9, 9};
    ed.setSelection(Selection{0, {pointRef(1)}});  // a handle alone
    EXPECT_FALSE(ed.deleteSelection(&gone).ok());
    EXPECT_EQ(gone.points, 9u);
}

TEST(DeletePoints, ClosedBezierSeamMovesToTheNextAnchor) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.closed = true;
    s.points = {{0, 0}, {1, 1}, {2, 1}, {3, 0}, {4, -1}, {5, -1}, {6, 0}, {5, 3}, {1, 3}};
    s.joints = {JointMode::Aligned, JointMode::Mirrored, JointMode::Free};  // anchors 3, 6, seam 0
    Editor ed;
    ASSERT_TRUE(ed.setDocument(Document{{{"b", s, ""}}, ""}).ok());
    ASSERT_TRUE(ed.deletePoints(0, {0}).ok());
    const CurveSpec& r = ed.entry(0).spec;
    EXPECT_EQ(r.points, (std::vector<Vec2>{{3, 0}, {4, -1}, {5, -1}, {6, 0}, {5, 3}, {2, 1}}));
    EXPECT_EQ(r.joints, (std::vector<JointMode>{JointMode::Mirrored, JointMode::Aligned}));
}

TEST(DeletePoints, ExplicitKnotsStayValidAndClamped) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.setKnots(kBsp, KnotKind::Explicit, {0, 0, 0, 0, 1, 2, 3, 3, 3, 3}).ok());
    ASSERT_TRUE(ed.deletePoints(kBsp, {2}).ok());
    // Point 2's support is [u2, u6] = [0, 3]: its middle knot u4 = 1 goes.
    EXPECT_EQ(ed.entry(kBsp).spec.knots, (std::vector<double>{0, 0, 0, 0, 2, 3, 3, 3, 3}));
    ASSERT_TRUE(ed.appendPoint(kBsp, {70, 0}).ok());
    EXPECT_EQ(ed.entry(kBsp).spec.knots, (std::vector<double>{0, 0, 0, 0, 2, 3, 4, 4, 4, 4}));
    EXPECT_EQ(ed.curve(kBsp).point(4.0), Vec2(70, 0));  // still clamped at the end
}

TEST(Degree, ExplicitKnotsFollowTheDegreeAndStayClamped) {
    Editor ed = sampleEditor();
    // An interior knot dragged by hand (0.4), as on the knot ruler.
    ASSERT_TRUE(ed.setKnots(kBsp, KnotKind::Explicit, {0, 0, 0, 0, 0.4, 2, 3, 3, 3, 3}).ok());
    const std::vector<Vec2> points = ed.entry(kBsp).spec.points;
    ASSERT_TRUE(ed.setDegree(kBsp, 2).ok());
    // [0, 0.4, 2, 3] resampled to five values at index steps of 3/4.
    const std::vector<double> expected{0, 0, 0, 0.3, 1.2, 2.25, 3, 3, 3};
    const std::vector<double>& knots = ed.entry(kBsp).spec.knots;
    ASSERT_EQ(knots.size(), expected.size());
    for (std::size_t j = 0; j < knots.size(); ++j) EXPECT_NEAR(knots[j], expected[j], 1e-12) << j;
    EXPECT_EQ(ed.entry(kBsp).spec.knotKind, KnotKind::Explicit);
    EXPECT_EQ(ed.curve(kBsp).point(0.0), points.front());
    EXPECT_EQ(ed.curve(kBsp).point(3.0), points.back());
    ASSERT_TRUE(ed.setDegree(kBsp, 5).ok());
    EXPECT_EQ(ed.entry(kBsp).spec.knots, (std::vector<double>{0, 0, 0, 0, 0, 0, 3, 3, 3, 3, 3, 3}));
    ASSERT_TRUE(ed.undo());
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(ed.entry(kBsp).spec.knots, (std::vector<double>{0, 0, 0, 0, 0.4, 2, 3, 3, 3, 3}));
    EXPECT_EQ(ed.entry(kBsp).spec.degree, 3);
}

TEST(Degree, EvenlySpacedKnotsComeBackAfterARoundTrip) {
    Editor ed = sampleEditor();
    const std::vector<double> clamped{0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
    ASSERT_TRUE(ed.setKnots(kNrb, KnotKind::Explicit, clamped).ok());
    ASSERT_TRUE(ed.setDegree(kNrb, 2).ok());
    ASSERT_TRUE(ed.setDegree(kNrb, 3).ok());
    EXPECT_EQ(ed.entry(kNrb).spec.knots, clamped);
    // Unclamped ends are resampled whole: first and last knot kept, the spacing even.
    const std::vector<double> open{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    ASSERT_TRUE(ed.setKnots(kBsp, KnotKind::Explicit, open).ok());
    ASSERT_TRUE(ed.setDegree(kBsp, 2).ok());
    const std::vector<double>& k = ed.entry(kBsp).spec.knots;
    ASSERT_EQ(k.size(), 9u);
    for (std::size_t j = 0; j < k.size(); ++j) EXPECT_NEAR(k[j], 9.0 * double(j) / 8.0, 1e-12) << j;
}

TEST(DeletePoints, NurbsWeightsAndHermiteTangentsGoWithTheirPoints) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.deletePoints(kNrb, {1}).ok());
    EXPECT_EQ(ed.entry(kNrb).spec.weights, (std::vector<double>{1, 0.5, 1, 3, 1}));
    ASSERT_TRUE(ed.deletePoints(kHerm, {0}).ok());
    EXPECT_EQ(ed.entry(kHerm).spec.tangents, (std::vector<Vec2>{{10, 0}, {5, -5}}));
}

TEST(ChangeType, KeepPointsReinterpretsThem) {
    Editor ed = sampleEditor();
    const std::vector<Vec2> points = ed.entry(kCr).spec.points;
    ASSERT_TRUE(ed.changeType(kCr, CurveType::Bezier, TypeChange::KeepPoints).ok());
    EXPECT_EQ(ed.entry(kCr).spec.points, points);
    EXPECT_EQ(ed.entry(kCr).spec.degree, 4);  // 5 points fit no cubic: one quartic
    ASSERT_TRUE(ed.changeType(kCr, CurveType::Hermite, TypeChange::KeepPoints).ok());
    EXPECT_EQ(ed.entry(kCr).spec.tangents.size(), 5u);
    EXPECT_EQ(ed.entry(kCr).spec.tangents[2], (points[3] - points[1]) * 0.5);
    ASSERT_TRUE(ed.changeType(kCr, CurveType::Nurbs, TypeChange::KeepPoints).ok());
    EXPECT_EQ(ed.entry(kCr).spec.weights, std::vector<double>(5, 1.0));
    EXPECT_TRUE(ed.entry(kCr).spec.tangents.empty());  // what the family ignores is dropped
    ASSERT_TRUE(ed.changeType(kCr, CurveType::Polyline, TypeChange::KeepPoints).ok());
    EXPECT_TRUE(sameSpec(ed.entry(kCr).spec, [&] { CurveSpec s; s.type = CurveType::Polyline; s.points = points; return s; }()));
}

TEST(ChangeType, TracesAlikeTellsAKeptShapeFromANewOne) {
    Editor ed = sampleEditor();
    const core::Curve bspline = ed.curve(kBsp);
    ASSERT_TRUE(ed.changeType(kBsp, CurveType::Nurbs, TypeChange::KeepPoints).ok());
    EXPECT_TRUE(tracesAlike(bspline, ed.curve(kBsp))) << "weights 1: the same curve";
    ASSERT_TRUE(ed.changeType(kBsp, CurveType::Bezier, TypeChange::KeepPoints).ok());
    EXPECT_FALSE(tracesAlike(bspline, ed.curve(kBsp)));
    EXPECT_TRUE(tracesAlike(ed.curve(kBsp), ed.curve(kBsp)));
}

// To a polyline: only what is straight and in one piece. A degree-1 B-spline with a knot of full
// multiplicity jumps: a polyline would bridge the jump with a line no part of the curve (and lost
// the point after it); a rational one runs its lines at another speed.
TEST(ChangeType, APolylineIsRefusedAcrossAJumpAndForUnequalWeights) {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 1;
    s.points = {{0, 0}, {1, 0}, {2, 1}, {3, 1}};
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 1, 1, 2, 2};
    auto gap = convertedTo(*core::makeCurve(s), CurveType::Polyline);
    ASSERT_FALSE(gap.ok());
    EXPECT_EQ(gap.error().message, "the curve jumps at t = 1: a polyline has no gaps");
    s.knots = {0, 0, 1, 2, 3, 3};
    auto whole = convertedTo(*core::makeCurve(s), CurveType::Polyline);
    ASSERT_TRUE(whole.ok()) << whole.error().message;
    EXPECT_EQ(whole->points, s.points);
    s.type = CurveType::Nurbs;
    s.weights = {1, 2, 1, 1};
    auto rational = convertedTo(*core::makeCurve(s), CurveType::Polyline);
    ASSERT_FALSE(rational.ok());
    EXPECT_NE(rational.error().message.find("unequal weights"), std::string::npos);
}

// Round trips of conversions give back the numbers the user had, not 400.00000000000006 (the
// rounding of the exact conversions in double; from the UX test's two round trips).
TEST(ChangeType, RoundTripsGiveBackTheSameNumbers) {
    Document doc;
    CurveSpec arch;
    arch.type = CurveType::BSpline;
    arch.degree = 3;
    arch.points = {{100, 120}, {180, 560}, {400, 620}, {500, 250}, {620, 620}, {820, 560}, {900, 120}};
    CurveSpec wave;
    wave.type = CurveType::CatmullRom;
    wave.points = {{100, 200}, {250, 500}, {400, 300}, {550, 560}, {700, 220}, {900, 450}};
    doc.curves = {{"arch", arch, ""}, {"wave", wave, ""}};
    Editor ed;
    ASSERT_TRUE(ed.setDocument(doc).ok());
    auto convert = [&](std::size_t c, CurveType type) {
        const core::Status st = ed.changeType(c, type, TypeChange::Convert);
        ASSERT_TRUE(st.ok()) << st.error().message;
    };
    convert(0, CurveType::Bezier);
    convert(0, CurveType::BSpline);
    EXPECT_EQ(ed.entry(0).spec.points, arch.points);
    EXPECT_EQ(ed.entry(0).spec.knotKind, KnotKind::Clamped);
    for (CurveType type : {CurveType::BSpline, CurveType::Bezier, CurveType::CatmullRom, CurveType::Hermite,
                           CurveType::CatmullRom})
        convert(1, type);
    EXPECT_EQ(ed.entry(1).spec.points, wave.points);
    // Values that are no short decimal stay exact: the Bezier controls of the arch have thirds.
    convert(0, CurveType::Bezier);
    const CurveSpec& bez = ed.entry(0).spec;
    EXPECT_TRUE(std::any_of(bez.points.begin(), bez.points.end(),
                            [](core::Vec2 p) { return p.x != std::round(p.x * 1e6) / 1e6; }));
    expectSameTrace(core::makeCurve(arch).value(), 0, 4, ed.curve(0), 0, 4);
}

TEST(ChangeType, ConvertIsExact) {
    Editor ed = sampleEditor();
    const core::Curve cr = ed.curve(kCr), poly = ed.curve(kPoly), bsp = ed.curve(kBsp), bez = ed.curve(kBez);
    ASSERT_TRUE(ed.changeType(kCr, CurveType::Bezier, TypeChange::Convert).ok());
    EXPECT_EQ(ed.entry(kCr).spec.type, CurveType::Bezier);
    expectSameTrace(cr, 0, 4, ed.curve(kCr), 0, 4);
    ASSERT_TRUE(ed.changeType(kCr, CurveType::CatmullRom, TypeChange::Convert).ok());  // and back
    expectSameTrace(cr, 0, 4, ed.curve(kCr), 0, 4);
    ASSERT_TRUE(ed.changeType(kPoly, CurveType::BSpline, TypeChange::Convert).ok());
    expectSameTrace(poly, 0, 3, ed.curve(kPoly), 0, 3);
    expectRefused(ed, [](Editor& e) { return e.changeType(kPoly, CurveType::Polyline, TypeChange::Convert); },
                  "a cubic is no polyline");
    ASSERT_TRUE(ed.changeType(kBsp, CurveType::Nurbs, TypeChange::Convert).ok());
    expectSameTrace(bsp, 0, 3, ed.curve(kBsp), 0, 3);
    ASSERT_TRUE(ed.changeType(kBez, CurveType::Nurbs, TypeChange::Convert).ok());
    expectSameTrace(bez, 0, 2, ed.curve(kBez), 0, 2);
    ASSERT_TRUE(ed.setWeight(kBsp, 1, 2.0).ok());  // rational now: no polynomial form
    expectRefused(ed, [](Editor& e) { return e.changeType(kBsp, CurveType::Bezier, TypeChange::Convert); }, "rational to Bézier");
    expectRefused(ed, [](Editor& e) { return e.changeType(kBsp, CurveType::BSpline, TypeChange::Convert); }, "rational to B-spline");
    ASSERT_TRUE(ed.setWeight(kBsp, 1, 1.0).ok());
    ASSERT_TRUE(ed.changeType(kBsp, CurveType::BSpline, TypeChange::Convert).ok());  // equal weights
    ASSERT_TRUE(ed.changeType(kBsp, CurveType::Bezier, TypeChange::Convert).ok());
    // Span by span: the clamped knots 0,0,0,0,1,2,3,3,3,3 are unit spans, so t is kept.
    expectSameTrace(bsp, 0, 3, ed.curve(kBsp), 0, 3);
}

TEST(Closed, ClosingABezierAddsAStraightSegmentAndOpeningTakesItAway) {
    Editor ed = sampleEditor();
    const core::CurveSpec open = ed.entry(kBez).spec;
    const core::Curve before = ed.curve(kBez);
    ASSERT_TRUE(ed.setClosed(kBez, true).ok());
    const core::Curve closed = ed.curve(kBez);
    EXPECT_EQ(closed.segmentCount(), 3u);  // a straight closing segment was added
    EXPECT_EQ(ed.entry(kBez).spec.joints.size(), 3u);
    expectSameTrace(before, 0, 2, closed, 0, 2);
    ASSERT_TRUE(ed.setClosed(kBez, false).ok());
    EXPECT_EQ(ed.entry(kBez).spec.points, open.points) << "on, then off: the curve as it was";
    EXPECT_EQ(ed.entry(kBez).spec.joints, open.joints);
}

// A closed shape drawn as an open curve ending on its start: closing makes that point the seam,
// and opening right after gives back the same open curve, its last edge kept.
TEST(Closed, OpeningRightAfterClosingACurveThatEndsOnItsStartKeepsItsLastEdge) {
    Editor ed = sampleEditor();
    CurveSpec triangle;
    triangle.type = CurveType::Bezier;
    triangle.degree = 1;
    triangle.points = {{0, 0}, {100, 0}, {50, 80}, {0, 0}};
    ASSERT_TRUE(ed.setSpec(kBez, triangle, "triangle").ok());
    ASSERT_TRUE(ed.setClosed(kBez, true).ok());
    EXPECT_EQ(ed.entry(kBez).spec.points.size(), 3u) << "the end on the start became the seam";
    ASSERT_TRUE(ed.setClosed(kBez, false).ok());
    EXPECT_EQ(ed.entry(kBez).spec.points, triangle.points);
}

TEST(Closed, OpeningACurvedClosingSegmentCutsAtTheSeamAndKeepsTheShape) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.setClosed(kBez, true).ok());
    // Bend the closing segment: it is no longer the straight one that closing added.
    const std::size_t inner = ed.entry(kBez).spec.points.size() - 1;
    ASSERT_TRUE(ed.moveControls(kBez, {ControlRef{ControlKind::Point, inner}}, core::Vec2(-40.0, 90.0)).ok());
    const core::Curve closed = ed.curve(kBez);
    ASSERT_TRUE(ed.setClosed(kBez, false).ok());
    expectSameTrace(closed, 0, 3, ed.curve(kBez), 0, 3);
    ASSERT_TRUE(ed.setClosed(kBez, true).ok());  // last point on the first: it becomes the seam
    expectSameTrace(closed, 0, 3, ed.curve(kBez), 0, 3);
    EXPECT_EQ(ed.entry(kBez).spec.points.size(), 9u);
}

}  // namespace
}  // namespace curvedit::model::test
