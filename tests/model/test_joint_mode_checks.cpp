// Joint modes that a document states but its handles do not obey: measured, reported in one
// line, and kept as they are until an edit makes them hold.
#include "model/joints.h"
#include "model/curve_edits.h"
#include "model_fixtures.h"

namespace curvedit::model::test {
namespace {

using core::JointMode;

// A two-segment cubic with its joint at point 3 = (20, 10), the handle before it at (10, 10).
CurveSpec twoSegments(JointMode mode, Vec2 after) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 3;
    s.points = {{0, 0}, {5, 10}, {10, 10}, {20, 10}, after, {40, -5}, {50, 0}};
    s.joints = {mode};
    return s;
}

TEST(JointModeMiss, MirroredIsTheDistanceFromTheMirrorImage) {
    EXPECT_EQ(jointModeMiss(twoSegments(JointMode::Mirrored, {30, 10}), 0), 0.0);
    EXPECT_TRUE(jointModeHolds(twoSegments(JointMode::Mirrored, {30, 10}), 0));
    EXPECT_DOUBLE_EQ(jointModeMiss(twoSegments(JointMode::Mirrored, {33, 14}), 0), 5.0);
    EXPECT_FALSE(jointModeHolds(twoSegments(JointMode::Mirrored, {33, 14}), 0));
    // Collinear but longer is aligned, not mirrored.
    EXPECT_DOUBLE_EQ(jointModeMiss(twoSegments(JointMode::Mirrored, {40, 10}), 0), 10.0);
}

TEST(JointModeMiss, AlignedIsTheDistanceFromTheRayThroughTheAnchor) {
    EXPECT_EQ(jointModeMiss(twoSegments(JointMode::Aligned, {40, 10}), 0), 0.0);  // any length
    EXPECT_DOUBLE_EQ(jointModeMiss(twoSegments(JointMode::Aligned, {40, 13}), 0), 3.0);
    // Behind the anchor (a cusp): the distance to the anchor itself.
    EXPECT_DOUBLE_EQ(jointModeMiss(twoSegments(JointMode::Aligned, {17, 14}), 0), 5.0);
    // A handle of zero length sets no direction.
    EXPECT_EQ(jointModeMiss(twoSegments(JointMode::Aligned, {20, 10}), 0), 0.0);
}

TEST(JointModeMiss, FreeJointsAndOtherFamiliesNeverMiss) {
    EXPECT_EQ(jointModeMiss(twoSegments(JointMode::Free, {33, 50}), 0), 0.0);
    Document doc;
    CurveSpec bspline = twoSegments(JointMode::Mirrored, {33, 14});
    bspline.type = CurveType::BSpline;
    bspline.joints.clear();
    doc.curves.push_back({"b", bspline, ""});
    EXPECT_EQ(jointModeWarning(doc), "");
}

TEST(JointModeWarning, NamesTheFirstJointAndCountsTheRest) {
    Document doc;
    doc.curves.push_back({"fine", twoSegments(JointMode::Mirrored, {30, 10}), ""});
    EXPECT_EQ(jointModeWarning(doc), "");
    doc.curves.push_back({"heart", twoSegments(JointMode::Mirrored, {33, 14}), ""});
    EXPECT_EQ(jointModeWarning(doc), "\"heart\" joint 1 misses its mode (mirrored) by 5 units: a drag of a handle, or "
                                     "choosing the mode again, makes it hold");
    doc.curves.push_back({"other", twoSegments(JointMode::Aligned, {40, 13}), ""});
    EXPECT_NE(jointModeWarning(doc).find("(and 1 more joint)"), std::string::npos) << jointModeWarning(doc);
}

TEST(JointModeWarning, LoadingKeepsTheHandlesAndChoosingTheModeAgainMakesItHold) {
    const CurveSpec loose = twoSegments(JointMode::Mirrored, {33, 14});
    Editor ed;
    Document doc;
    doc.curves.push_back({"c", loose, ""});
    ASSERT_TRUE(ed.setDocument(doc).ok());
    EXPECT_TRUE(sameSpec(ed.entry(0).spec, loose)) << "nothing the file said is changed on load";
    ASSERT_TRUE(ed.setJointMode(0, 0, JointMode::Mirrored).ok());
    EXPECT_TRUE(jointModeHolds(ed.entry(0).spec, 0));
    EXPECT_EQ(ed.entry(0).spec.points[2], loose.points[2]) << "the handle before the joint leads";
    EXPECT_EQ(ed.entry(0).spec.points[4], Vec2(30, 10));
    ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(sameSpec(ed.entry(0).spec, loose));
}

}  // namespace
}  // namespace curvedit::model::test
