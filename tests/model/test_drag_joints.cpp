// Drags: one undo step per drag, live updates, cancel; joint modes held under handle drags.
#include "model/joints.h"
#include "model_fixtures.h"

#include <cmath>

namespace curvedit::model::test {
namespace {

using core::JointMode;

/// The three-segment cubic used for joint tests: joints at points 3 and 6.
CurveSpec threeSegments(JointMode first, JointMode second) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 3;
    s.points = {{0, 0}, {5, 10}, {10, 10}, {20, 10}, {25, 10}, {30, 5}, {30, 0}, {30, -5}, {40, -10}, {50, 0}};
    s.joints = {first, second};
    return s;
}

Editor editorWith(const CurveSpec& spec) {
    Editor ed;
    Document doc;
    doc.curves.push_back({"c", spec, ""});
    EXPECT_TRUE(ed.setDocument(doc).ok());
    return ed;
}

/// Collinear on opposite sides of the anchor (relative to the handle lengths).
void expectAligned(const CurveSpec& s, const BezierJoint& j) {
    const Vec2 a = s.points[j.anchor], in = s.points[j.in] - a, out = s.points[j.out] - a;
    const double scale = glm::length(in) * glm::length(out);
    EXPECT_NEAR(core::cross(in, out), 0.0, 1e-12 * scale) << "joint at " << j.anchor;
    EXPECT_LT(glm::dot(in, out), 0.0) << "joint at " << j.anchor;
}

void expectMirrored(const CurveSpec& s, const BezierJoint& j) {
    const Vec2 a = s.points[j.anchor];
    EXPECT_NEAR(glm::length(s.points[j.in] + s.points[j.out] - 2.0 * a), 0.0, 1e-12)
        << "joint at " << j.anchor;
}

TEST(Drag, AWholeDragIsOneUndoStep) {
    Editor ed = sampleEditor();
    const Document before = ed.document();
    ed.selectCurve(4);
    ed.selectControl(pointRef(1));
    ed.selectControl(pointRef(2), true);
    ASSERT_TRUE(ed.beginDragSelection().ok());
    for (int frame = 1; frame <= 120; ++frame) {
        ASSERT_TRUE(ed.updateDrag({frame * 0.1, frame * -0.05}).ok());
        // Live: the document and the cached curve follow every frame.
        EXPECT_EQ(ed.entry(4).spec.points[1], before.curves[4].spec.points[1] + Vec2(frame * 0.1, frame * -0.05));
        EXPECT_EQ(ed.curve(4).points()[2], ed.entry(4).spec.points[2]);
        EXPECT_FALSE(ed.canUndo());  // nothing to undo mid-drag
    }
    ASSERT_TRUE(ed.endDrag().ok());
    EXPECT_EQ(ed.history().undoCount(), 1u);
    EXPECT_EQ(ed.undoLabel(), "Move 2 points");
    const Document after = ed.document();
    EXPECT_EQ(after.curves[4].spec.points[2], before.curves[4].spec.points[2] + Vec2(12.0, -6.0));
    ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(ed.document() == before);
    ASSERT_TRUE(ed.redo());
    EXPECT_TRUE(ed.document() == after);
    expectConsistent(ed);
}

// A Bézier's undo step names what moved: anchors take their handles along.
TEST(Drag, ABezierMoveNamesItsAnchorsAndHandles) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.points = {{0, 0}, {1, 1}, {2, 1}, {3, 0}, {4, -1}, {5, -1}, {6, 0}};
    Editor ed;
    ASSERT_TRUE(ed.setDocument(Document{{{"b", s, ""}}, ""}).ok());
    ASSERT_TRUE(ed.moveControls(0, {pointRef(3)}, {0.5, 0.5}).ok());
    EXPECT_EQ(ed.undoLabel(), "Move anchor and 2 handles");
    ASSERT_TRUE(ed.moveControls(0, {pointRef(0), pointRef(6)}, {0.5, 0.5}).ok());
    EXPECT_EQ(ed.undoLabel(), "Move 2 anchors and 2 handles");
    ASSERT_TRUE(ed.moveControls(0, {pointRef(2)}, {0.0, 0.5}).ok());
    EXPECT_EQ(ed.undoLabel().rfind("Move handle", 0), 0u) << ed.undoLabel();
}

TEST(Drag, OffsetsAreTotalsSoNothingDrifts) {
    Editor ed = sampleEditor();
    const Vec2 start = ed.entry(0).spec.points[1];
    ASSERT_TRUE(ed.beginDrag(0, {pointRef(1)}).ok());
    for (int frame = 0; frame < 1000; ++frame) ASSERT_TRUE(ed.updateDrag({0.1 * frame, 0.3}).ok());
    ASSERT_TRUE(ed.updateDrag({0.1, 0.3}).ok());
    ASSERT_TRUE(ed.endDrag().ok());
    EXPECT_EQ(ed.entry(0).spec.points[1], start + Vec2(0.1, 0.3));
}

TEST(Drag, ADragThatEndsWhereItBeganRecordsNothing) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.beginDrag(0, {pointRef(1)}).ok());
    ASSERT_TRUE(ed.updateDrag({5, 5}).ok());
    EXPECT_TRUE(ed.isDirty());
    ASSERT_TRUE(ed.updateDrag({0, 0}).ok());
    ASSERT_TRUE(ed.endDrag().ok());
    EXPECT_FALSE(ed.canUndo());
    EXPECT_FALSE(ed.isDirty());
}

TEST(Drag, CancelPutsEverythingBack) {
    Editor ed = sampleEditor();
    const Document before = ed.document();
    ASSERT_TRUE(ed.beginDrag(2, {pointRef(2)}).ok());
    ASSERT_TRUE(ed.updateDrag({3, -8}).ok());
    EXPECT_FALSE(ed.document() == before);
    ed.cancelDrag();
    EXPECT_TRUE(ed.document() == before);
    EXPECT_FALSE(ed.canUndo());
    EXPECT_FALSE(ed.dragging());
    expectConsistent(ed);
}

TEST(Drag, RefusalsDuringADrag) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.moveControls(0, {pointRef(0)}, {1, 0}).ok());
    ASSERT_TRUE(ed.beginDrag(0, {pointRef(1)}).ok());
    ASSERT_TRUE(ed.updateDrag({2, 2}).ok());
    const Document mid = ed.document();
    EXPECT_FALSE(ed.updateDrag({NAN, 0}).ok());
    EXPECT_FALSE(ed.updateDrag({INFINITY, 0}).ok());
    EXPECT_TRUE(ed.document() == mid);  // keeps the last good position
    EXPECT_FALSE(ed.beginDrag(1, {pointRef(0)}).ok());
    EXPECT_FALSE(ed.appendPoint(1, {1, 1}).ok());
    EXPECT_FALSE(ed.deleteCurve(1).ok());
    EXPECT_FALSE(ed.undo());
    EXPECT_TRUE(ed.document() == mid);
    ASSERT_TRUE(ed.endDrag().ok());
    EXPECT_EQ(ed.history().undoCount(), 2u);
    EXPECT_FALSE(ed.endDrag().ok());
    EXPECT_FALSE(ed.updateDrag({1, 1}).ok());
}

TEST(Drag, BadDragRequestsAreRefused) {
    Editor ed = sampleEditor();
    EXPECT_FALSE(ed.beginDrag(99, {pointRef(0)}).ok());
    EXPECT_FALSE(ed.beginDrag(0, {pointRef(4)}).ok());
    EXPECT_FALSE(ed.beginDrag(0, {tangentRef(0)}).ok());  // a polyline has no tangents
    EXPECT_FALSE(ed.beginDrag(0, {}).ok());
    EXPECT_FALSE(ed.beginDragSelection().ok());
    EXPECT_FALSE(ed.dragging());
}

TEST(Drag, HermiteTangentFollowsItsPoint) {
    Editor ed = sampleEditor();
    const CurveSpec before = ed.entry(1).spec;
    // Point and its tangent handle dragged together: the point moves, the tangent vector stays.
    ASSERT_TRUE(ed.moveControls(1, {pointRef(1), tangentRef(1)}, {2, 3}).ok());
    EXPECT_EQ(ed.entry(1).spec.points[1], before.points[1] + Vec2(2, 3));
    EXPECT_EQ(ed.entry(1).spec.tangents[1], before.tangents[1]);
    // The tangent alone: its vector changes by the offset.
    ASSERT_TRUE(ed.moveControls(1, {tangentRef(0)}, {1, -1}).ok());
    EXPECT_EQ(ed.entry(1).spec.tangents[0], before.tangents[0] + Vec2(1, -1));
    EXPECT_EQ(ed.undoLabel(), "Move tangent");
}

TEST(Drag, TangentScaleKeepsMixedDragsUnderTheMouse) {
    Editor ed = sampleEditor();
    const CurveSpec before = ed.entry(1).spec;
    // Point 0 and the tangent handle of point 2 (drawn at p + m/3) dragged together by (1, 2).
    ASSERT_TRUE(ed.beginDrag(1, {pointRef(0), tangentRef(2)}, 3.0).ok());
    ASSERT_TRUE(ed.updateDrag({1, 2}).ok());
    ASSERT_TRUE(ed.endDrag().ok());
    EXPECT_EQ(ed.entry(1).spec.points[0], before.points[0] + Vec2(1, 2));
    EXPECT_EQ(ed.entry(1).spec.tangents[2], before.tangents[2] + Vec2(3, 6));
    EXPECT_EQ(ed.entry(1).spec.tangents[0], before.tangents[0]);
    EXPECT_FALSE(ed.beginDrag(1, {tangentRef(0)}, 0.0).ok());
    EXPECT_FALSE(ed.beginDrag(1, {tangentRef(0)}, NAN).ok());
}

TEST(Joints, MirroredHandleFollowsUnderADrag) {
    Editor ed = editorWith(threeSegments(JointMode::Mirrored, JointMode::Free));
    ASSERT_TRUE(ed.beginDrag(0, {pointRef(2)}).ok());
    for (int f = 1; f <= 50; ++f) {
        ASSERT_TRUE(ed.updateDrag({f * 0.3, std::sin(f * 0.2) * 7}).ok());
        expectMirrored(ed.entry(0).spec, *bezierJoint(ed.entry(0).spec, 0));
    }
    ASSERT_TRUE(ed.endDrag().ok());
    const CurveSpec& s = ed.entry(0).spec;
    EXPECT_EQ(s.points[3], Vec2(20, 10));  // the anchor stays
    EXPECT_EQ(s.points[2], Vec2(10 + 15, 10 + std::sin(10.0) * 7));
    // The free joint 1 is untouched.
    EXPECT_EQ(s.points[5], Vec2(30, 5));
    EXPECT_EQ(s.points[7], Vec2(30, -5));
    EXPECT_EQ(ed.history().undoCount(), 1u);
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(ed.entry(0).spec.points[4], Vec2(25, 10));
}

TEST(Joints, AlignedHandleTurnsAndKeepsItsLength) {
    Editor ed = editorWith(threeSegments(JointMode::Free, JointMode::Aligned));
    const double outLength = glm::length(Vec2(30, -5) - Vec2(30, 0));
    ASSERT_TRUE(ed.beginDrag(0, {pointRef(5)}).ok());  // handle before joint 1 (anchor 6)
    for (int f = 1; f <= 40; ++f) {
        ASSERT_TRUE(ed.updateDrag({-f * 0.5, f * 0.2}).ok());
        const CurveSpec& s = ed.entry(0).spec;
        expectAligned(s, *bezierJoint(s, 1));
        EXPECT_NEAR(glm::length(s.points[7] - s.points[6]), outLength, 1e-12);
    }
    ASSERT_TRUE(ed.endDrag().ok());
    // Dragging the handle on top of its anchor leaves the other where it was.
    const Vec2 out = ed.entry(0).spec.points[7];
    ASSERT_TRUE(ed.setControl(0, pointRef(5), {30, 0}).ok());
    EXPECT_EQ(ed.entry(0).spec.points[7], out);
}

TEST(Joints, AnAnchorCarriesItsHandles) {
    Editor ed = editorWith(threeSegments(JointMode::Aligned, JointMode::Free));
    const CurveSpec before = ed.entry(0).spec;
    ASSERT_TRUE(ed.moveControls(0, {pointRef(3)}, {4, -2}).ok());
    const CurveSpec& s = ed.entry(0).spec;
    for (std::size_t i : {2u, 3u, 4u}) EXPECT_EQ(s.points[i], before.points[i] + Vec2(4, -2));
    for (std::size_t i : {0u, 1u, 5u, 6u}) EXPECT_EQ(s.points[i], before.points[i]);
    // An end anchor carries its one handle.
    ASSERT_TRUE(ed.moveControls(0, {pointRef(9)}, {1, 1}).ok());
    EXPECT_EQ(ed.entry(0).spec.points[8], before.points[8] + Vec2(1, 1));
}

TEST(Joints, BothHandlesGrabbedTheFirstLeads) {
    Editor ed = editorWith(threeSegments(JointMode::Mirrored, JointMode::Free));
    ASSERT_TRUE(ed.moveControls(0, {pointRef(4), pointRef(2)}, {0, 6}).ok());
    const CurveSpec& s = ed.entry(0).spec;
    EXPECT_EQ(s.points[4], Vec2(25, 16));
    expectMirrored(s, *bezierJoint(s, 0));
}

TEST(Joints, QuadraticChainsPropagate) {
    // Degree 2: each handle is shared by two joints; all aligned, the rule runs down the curve.
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 2;
    s.points = {{0, 0}, {5, 5}, {10, 5}, {15, 5}, {20, 5}, {25, 5}, {30, 0}};
    s.joints = {JointMode::Aligned, JointMode::Mirrored};
    Editor ed = editorWith(s);
    ASSERT_TRUE(ed.beginDrag(0, {pointRef(1)}).ok());
    ASSERT_TRUE(ed.updateDrag({0, 3}).ok());
    ASSERT_TRUE(ed.endDrag().ok());
    const CurveSpec& r = ed.entry(0).spec;
    expectAligned(r, *bezierJoint(r, 0));
    expectMirrored(r, *bezierJoint(r, 1));
    EXPECT_NE(r.points[5], s.points[5]);  // reached the far handle
    EXPECT_EQ(ed.history().undoCount(), 1u);
}

TEST(Joints, ClosedQuadraticLoopStopsWhereItStarted) {
    // Every handle of a closed all-mirrored quadratic is tied to the next one around the loop:
    // the grabbed handle turns both its neighbours (its two joints hold), and the joint between
    // those two, where the rule meets itself coming round the other way, cannot hold as well.
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 2;
    s.closed = true;
    s.points = {{0, 0}, {5, 5}, {10, 0}, {5, -5}, {0, -8}, {-5, -5}};
    s.joints = {JointMode::Mirrored, JointMode::Mirrored, JointMode::Mirrored};
    Editor ed = editorWith(s);
    ASSERT_TRUE(ed.beginDrag(0, {pointRef(1)}).ok());
    EXPECT_EQ(ed.draggedControls(), (std::vector<std::size_t>{1, 5, 3}));
    ASSERT_TRUE(ed.updateDrag({1, 2}).ok());
    ASSERT_TRUE(ed.endDrag().ok());
    const CurveSpec& r = ed.entry(0).spec;
    EXPECT_EQ(r.points[1], Vec2(6, 7));
    expectMirrored(r, *bezierJoint(r, 0));  // anchor 2: handles 1 and 3
    expectMirrored(r, *bezierJoint(r, 2));  // the seam, anchor 0: handles 5 and 1
    EXPECT_EQ(ed.history().undoCount(), 1u);
}

TEST(Joints, InspectorValuesKeepTheConstraintToo) {
    Editor ed = editorWith(threeSegments(JointMode::Mirrored, JointMode::Aligned));
    ASSERT_TRUE(ed.setControl(0, pointRef(4), {22, 14}).ok());
    expectMirrored(ed.entry(0).spec, *bezierJoint(ed.entry(0).spec, 0));
    EXPECT_EQ(ed.entry(0).spec.points[2], Vec2(18, 6));
    ASSERT_TRUE(ed.setControl(0, pointRef(7), {35, -5}).ok());
    expectAligned(ed.entry(0).spec, *bezierJoint(ed.entry(0).spec, 1));
    EXPECT_EQ(ed.history().undoCount(), 2u);
}

TEST(Joints, ClosedSeamJointHolds) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 3;
    s.closed = true;
    s.points = {{0, 0}, {5, 5}, {10, 5}, {15, 0}, {10, -5}, {5, -5}};
    s.joints = {JointMode::Free, JointMode::Mirrored};  // joint 1 is the seam at points[0]
    Editor ed = editorWith(s);
    ASSERT_TRUE(ed.moveControls(0, {pointRef(1)}, {-2, 4}).ok());
    const CurveSpec& r = ed.entry(0).spec;
    const auto seam = bezierJoint(r, 1);
    ASSERT_TRUE(seam);
    EXPECT_EQ(seam->anchor, 0u);
    EXPECT_EQ(seam->in, 5u);
    expectMirrored(r, *seam);
}

TEST(Joints, SettingAModeEnforcesIt) {
    Editor ed = editorWith(threeSegments(JointMode::Free, JointMode::Free));
    ASSERT_TRUE(ed.setJointMode(0, 1, JointMode::Aligned).ok());
    expectAligned(ed.entry(0).spec, *bezierJoint(ed.entry(0).spec, 1));
    EXPECT_EQ(ed.entry(0).spec.points[5], Vec2(30, 5));  // the handle before the joint leads
    ASSERT_TRUE(ed.setJointMode(0, 1, JointMode::Mirrored).ok());
    expectMirrored(ed.entry(0).spec, *bezierJoint(ed.entry(0).spec, 1));
    ASSERT_TRUE(ed.setJointMode(0, 0, JointMode::Mirrored).ok());
    expectMirrored(ed.entry(0).spec, *bezierJoint(ed.entry(0).spec, 0));
    EXPECT_EQ(ed.history().undoCount(), 3u);
    EXPECT_FALSE(ed.setJointMode(0, 2, JointMode::Free).ok());
}

TEST(Joints, PlanOfAFreeCurveIsATranslation) {
    const CurveSpec s = threeSegments(JointMode::Free, JointMode::Free);
    const DragPlan plan = planDrag(s, {pointRef(2)});
    ASSERT_EQ(plan.steps.size(), 1u);
    EXPECT_EQ(plan.steps[0].rule, DragPlan::Rule::Translate);
}

}  // namespace
}  // namespace curvedit::model::test
