// Cutting curves, degree elevation and affine maps: pieces and images trace the original exactly.
#include "core/transform.h"
#include "model_fixtures.h"

namespace curvedit::model::test {
namespace {

constexpr std::size_t kPoly = 0, kHerm = 1, kBez = 2, kBsp = 4, kNrb = 5;

TEST(Split, OpenCurvesBecomeTwoPiecesOfTheSameShape) {
    Editor ed = sampleEditor();
    const core::Curve poly = ed.curve(kPoly);
    ASSERT_TRUE(ed.splitCurve(kPoly, 1.25).ok());
    ASSERT_EQ(ed.curveCount(), 7u);
    EXPECT_EQ(ed.entry(kPoly + 1).name, "poly 2");
    expectSameTrace(poly, 0, 1, ed.curve(kPoly), 0, 1);
    expectSameTrace(poly, 1, 1.25, ed.curve(kPoly), 1, 2);
    expectSameTrace(poly, 1.25, 2, ed.curve(kPoly + 1), 0, 1);
    expectSameTrace(poly, 2, 3, ed.curve(kPoly + 1), 1, 2);
}

TEST(Split, BSplinePiecesKeepTheirParameter) {
    Editor ed = sampleEditor();
    for (std::size_t c : {kNrb, kBsp}) {
        const core::Curve before = ed.curve(c);
        ASSERT_TRUE(ed.splitCurve(c, 1.4).ok());
        const core::Curve& left = ed.curve(c);
        const core::Curve& right = ed.curve(c + 1);
        EXPECT_EQ(left.domain(), (core::Interval{0.0, 1.4}));
        EXPECT_EQ(right.domain(), (core::Interval{1.4, 3.0}));
        expectSameTrace(before, 0, 1.4, left, 0, 1.4);
        expectSameTrace(before, 1.4, 3, right, 1.4, 3);
        expectConsistent(ed);
    }
}

TEST(Split, HermiteBecomesBezierPiecesAndClosedPolylinesOpen) {
    Editor ed = sampleEditor();
    const core::Curve herm = ed.curve(kHerm);
    ASSERT_TRUE(ed.splitCurve(kHerm, 0.5).ok());
    EXPECT_EQ(ed.entry(kHerm).spec.type, CurveType::Bezier);
    expectSameTrace(herm, 0, 0.5, ed.curve(kHerm), 0, 1);
    expectSameTrace(herm, 0.5, 1, ed.curve(kHerm + 1), 0, 1);  // segment 0's second half, stretched
    expectSameTrace(herm, 1, 2, ed.curve(kHerm + 1), 1, 2);
    ASSERT_TRUE(ed.setClosed(kPoly, true).ok());
    const std::size_t count = ed.curveCount();
    ASSERT_TRUE(ed.splitCurve(kPoly, 2.5).ok());
    EXPECT_EQ(ed.curveCount(), count);  // opened, not cut in two
    EXPECT_FALSE(ed.entry(kPoly).spec.closed);
    EXPECT_EQ(ed.entry(kPoly).spec.points.front(), Vec2(5, 10));
    EXPECT_EQ(ed.entry(kPoly).spec.points.back(), Vec2(5, 10));
    EXPECT_EQ(ed.entry(kPoly).spec.points.size(), 6u);
}

TEST(Split, ClosedBSplinesComeBackAsTwoOpenPieces) {
    CurveSpec s = nurbs();
    s.closed = true;
    s.knotKind = core::KnotKind::Uniform;
    Editor ed;
    ASSERT_TRUE(ed.setDocument(Document{{{"loop", s, ""}}, ""}).ok());
    const core::Curve before = ed.curve(0);
    const core::Interval d = before.domain();
    const double t = d.t0 + 0.4 * d.length();
    ASSERT_TRUE(ed.splitCurve(0, t).ok());
    ASSERT_EQ(ed.curveCount(), 2u);
    expectSameTrace(before, d.t0, t, ed.curve(0), d.t0, t);
    expectSameTrace(before, t, d.t1, ed.curve(1), t, d.t1);
    expectRefused(ed, [&](Editor& e) { return e.splitCurve(0, d.t0); }, "cut at an end");
}

TEST(Elevate, SameCurveOneDegreeHigher) {
    Editor ed = sampleEditor();
    for (std::size_t c : {kBez, kBsp, kNrb}) {
        SCOPED_TRACE("curve " + std::to_string(c));
        const core::Curve before = ed.curve(c);
        expectExactUndoRedo(ed, [&](Editor& e) { return e.elevateDegree(c); }, "elevate " + std::to_string(c));
        EXPECT_EQ(ed.curve(c).degree(), before.degree() + 1);
        expectSameTrace(before, before.domain().t0, before.domain().t1, ed.curve(c),
                        before.domain().t0, before.domain().t1, 1e-9);
    }
    expectRefused(ed, [](Editor& e) { return e.elevateDegree(kPoly); }, "polylines have degree 1");
    expectRefused(ed, [](Editor& e) { return e.elevateDegree(kBsp, -1); }, "negative times");
}

TEST(Transform, AffineMapsAreExactAndOneStep) {
    Editor ed = sampleEditor();
    std::vector<core::Curve> before;
    for (std::size_t i = 0; i < ed.curveCount(); ++i) before.push_back(ed.curve(i));
    const core::Affine2 map = core::compose(core::Affine2::translation({5, -3}),
                                            core::Affine2::rotation(0.7, {10, 10}));
    ASSERT_TRUE(ed.transformCurves({0, 1, 2, 3, 4, 5}, map).ok());
    EXPECT_EQ(ed.history().undoCount(), 1u);
    for (std::size_t i = 0; i < ed.curveCount(); ++i) {
        const core::Interval d = before[i].domain();
        for (int k = 0; k <= 20; ++k) {
            const double t = d.t0 + k / 20.0 * d.length();
            EXPECT_NEAR(glm::length(ed.curve(i).point(t) - map.apply(before[i].point(t))), 0.0, 1e-9);
        }
    }
    ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(ed.document() == sampleDocument());
    core::Affine2 bad;
    bad.offset = {NAN, 0};
    expectRefused(ed, [&](Editor& e) { return e.transformCurves({0, 1}, bad); }, "NaN map");
    expectRefused(ed, [&](Editor& e) { return e.transformCurves({0, 9}, core::Affine2::translation({1, 1})); },
                  "a curve that does not exist");
}

TEST(Transform, SelectedPointsAloneGoThroughTheMapAsOneStep) {
    Editor ed = sampleEditor();
    const CurveSpec before = ed.entry(kBsp).spec;
    const core::Affine2 map = core::Affine2::rotation(0.5, {3, 4});
    ASSERT_TRUE(ed.transformControls(kBsp, {pointRef(1), pointRef(2)}, map).ok());
    EXPECT_EQ(ed.history().undoCount(), 1u);
    const CurveSpec& after = ed.entry(kBsp).spec;
    for (std::size_t i = 0; i < before.points.size(); ++i) {
        const Vec2 expected = i == 1 || i == 2 ? map.apply(before.points[i]) : before.points[i];
        EXPECT_NEAR(glm::length(after.points[i] - expected), 0.0, 1e-12) << "point " << i;
    }
    ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(ed.document() == sampleDocument());
}

TEST(Transform, SelectedBezierControlsKeepTheirJointMode) {
    Editor ed = sampleEditor();
    const CurveSpec before = ed.entry(kBez).spec;  // anchor 3 mirrored between handles 2 and 4
    const core::Affine2 turn = core::Affine2::rotation(0.4, {0, 0});
    // One handle alone: the other turns with it, mirrored about the anchor that stays.
    ASSERT_TRUE(ed.transformControls(kBez, {pointRef(2)}, turn).ok());
    const CurveSpec& s = ed.entry(kBez).spec;
    EXPECT_NEAR(glm::length(s.points[2] - turn.apply(before.points[2])), 0.0, 1e-12);
    EXPECT_EQ(s.points[3], before.points[3]);
    EXPECT_NEAR(glm::length(s.points[4] - (2.0 * s.points[3] - s.points[2])), 0.0, 1e-12) << "still mirrored";
    // The anchor carries both handles through the map (an affine map keeps them mirrored).
    ASSERT_TRUE(ed.undo());
    ASSERT_TRUE(ed.transformControls(kBez, {pointRef(3)}, turn).ok());
    for (std::size_t i : {2u, 3u, 4u}) EXPECT_NEAR(glm::length(s.points[i] - turn.apply(before.points[i])), 0.0, 1e-12) << i;
    for (std::size_t i : {0u, 1u, 5u, 6u}) EXPECT_EQ(s.points[i], before.points[i]) << i;
}

TEST(Transform, HermitePointsTakeTheirTangentsThroughTheLinearPart) {
    Editor ed = sampleEditor();
    const CurveSpec before = ed.entry(kHerm).spec;
    const core::Affine2 map = core::compose(core::Affine2::translation({2, 1}), core::Affine2::scaling({2, 0.5}));
    ASSERT_TRUE(ed.transformControls(kHerm, {pointRef(1)}, map).ok());
    const CurveSpec& s = ed.entry(kHerm).spec;
    EXPECT_NEAR(glm::length(s.points[1] - map.apply(before.points[1])), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(s.tangents[1] - map.applyToVector(before.tangents[1])), 0.0, 1e-12);
    EXPECT_EQ(s.tangents[0], before.tangents[0]);
    EXPECT_EQ(s.points[0], before.points[0]);
    // A tangent handle alone (drawn at p + m / 3): its handle goes through the map, the point stays.
    ASSERT_TRUE(ed.undo());
    ASSERT_TRUE(ed.transformControls(kHerm, {tangentRef(0)}, map, 3.0).ok());
    const Vec2 handle = before.points[0] + before.tangents[0] / 3.0;
    EXPECT_EQ(s.points[0], before.points[0]);
    EXPECT_NEAR(glm::length(s.points[0] + s.tangents[0] / 3.0 - map.apply(handle)), 0.0, 1e-12);
}

TEST(Transform, SelectedPointsRefuseNonsense) {
    Editor ed = sampleEditor();
    core::Affine2 bad;
    bad.linear[0][0] = INFINITY;
    expectRefused(ed, [&](Editor& e) { return e.transformControls(kBsp, {pointRef(1)}, bad); }, "infinite map");
    expectRefused(ed, [&](Editor& e) { return e.transformControls(kBsp, {pointRef(99)}, core::Affine2{}); },
                  "a point that does not exist");
    expectRefused(ed, [&](Editor& e) { return e.transformControls(kBsp, {}, core::Affine2{}); }, "no control");
    expectRefused(ed, [&](Editor& e) { return e.transformControls(9, {pointRef(0)}, core::Affine2{}); },
                  "a curve that does not exist");
}

}  // namespace
}  // namespace curvedit::model::test
