// Every command does, undoes and redoes exactly: document equality before and after.
#include "model_fixtures.h"

namespace curvedit::model::test {
namespace {

using core::EndTangents;
using core::JointMode;
using core::KnotKind;
using core::Status;

constexpr std::size_t kPoly = 0, kHerm = 1, kBez = 2, kCr = 3, kBsp = 4, kNrb = 5;

TEST(UndoRedo, MovesAndDrags) {
    Editor ed = sampleEditor();
    expectExactUndoRedo(ed, [](Editor& e) { return e.moveControls(kPoly, {pointRef(1)}, {3, 4}); },
                        "move polyline point");
    expectExactUndoRedo(ed, [](Editor& e) { return e.moveControls(kHerm, {tangentRef(2)}, {1, 1}); },
                        "move Hermite tangent");
    expectExactUndoRedo(ed, [](Editor& e) { return e.moveControls(kBez, {pointRef(2)}, {0, 5}); },
                        "move Bézier handle (the mirrored one follows)");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setControl(kNrb, pointRef(0), {-7, 2}); },
                        "set a NURBS point");
    expectExactUndoRedo(ed,
                        [](Editor& e) {
                            if (Status st = e.beginDrag(kBsp, {pointRef(2), pointRef(3)}); !st) return st;
                            for (int f = 1; f <= 30; ++f)
                                if (Status st = e.updateDrag({f * 0.5, -f * 0.25}); !st) return st;
                            return e.endDrag();
                        },
                        "a 30-frame drag");
}

TEST(UndoRedo, PointCommands) {
    Editor ed = sampleEditor();
    for (std::size_t c : {kPoly, kHerm, kBez, kCr, kBsp, kNrb}) {
        const double t = ed.curve(c).domain().t0 + 0.37 * ed.curve(c).domain().length();
        expectExactUndoRedo(ed, [&](Editor& e) { return e.insertPointAt(c, t); },
                            "insert at t in curve " + std::to_string(c));
        expectExactUndoRedo(ed, [&](Editor& e) { return e.appendPoint(c, {60, 60}); },
                            "append to curve " + std::to_string(c));
        expectExactUndoRedo(ed, [&](Editor& e) { return e.deletePoints(c, {0}); },
                            "delete the first point of curve " + std::to_string(c));
    }
}

TEST(UndoRedo, TypeCommands) {
    Editor ed = sampleEditor();
    expectExactUndoRedo(ed, [](Editor& e) { return e.changeType(kPoly, core::CurveType::Hermite, TypeChange::KeepPoints); },
                        "polyline read as Hermite");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setEndTangents(kCr, EndTangents::Zero); }, "CR zero ends");
    expectExactUndoRedo(ed, [](Editor& e) { return e.changeType(kCr, core::CurveType::Bezier, TypeChange::Convert); },
                        "Catmull-Rom converted to Bézier");
    expectExactUndoRedo(ed, [](Editor& e) { return e.changeType(kBsp, core::CurveType::Nurbs, TypeChange::Convert); },
                        "B-spline converted to NURBS");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setDegree(kNrb, 2); }, "NURBS degree 2");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setKnots(kBsp, KnotKind::Uniform); }, "uniform knots");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setKnots(kBsp, KnotKind::Explicit, {0, 0, 0, 0, 1, 3, 4, 4, 4, 4}); },
                        "explicit knots");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setWeight(kNrb, 1, 4.0); }, "one weight");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setWeights(kNrb, {1, 1, 1, 1, 1, 1}); }, "all weights");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setJointMode(kBez, 0, JointMode::Free); }, "joint free");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setClosed(kHerm, true); }, "close Hermite");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setClosed(kBez, true); }, "close Bézier");
    expectExactUndoRedo(ed, [](Editor& e) { return e.insertKnot(kNrb, 1.5, 2); }, "insert a knot twice");
    expectExactUndoRedo(ed, [](Editor& e) { return e.rename(kHerm, "swoosh"); }, "rename");
}

TEST(UndoRedo, CurveCommands) {
    Editor ed = sampleEditor();
    expectExactUndoRedo(ed, [](Editor& e) { return e.addCurve({"new", polyline(), "{\"k\":1}"}, 1); }, "add curve");
    expectExactUndoRedo(ed, [](Editor& e) { return e.deleteCurve(kBez); }, "delete curve");
    expectExactUndoRedo(ed, [](Editor& e) { return e.setSpec(0, hermite(), "replace"); }, "replace spec");
    expectExactUndoRedo(
        ed, [](Editor& e) { return e.addCurves({{"new", polyline(), ""}, {"new", hermite(), "{\"k\":1}"}}, "Paste 2 curves"); },
        "add two curves in one step");
}

// addCurves: one step for all, unique names among themselves too, the first selected; a curve
// that cannot be made adds none of them.
TEST(UndoRedo, AddCurvesIsOneStepAndAllOrNothing) {
    Editor ed = sampleEditor();
    const std::size_t count = ed.curveCount(), steps = ed.history().undoCount();
    ASSERT_TRUE(ed.addCurves({{"p", polyline(), ""}, {"p", polyline(), ""}}, "Paste 2 curves").ok());
    ASSERT_EQ(ed.curveCount(), count + 2);
    EXPECT_EQ(ed.entry(count).name, "p");
    EXPECT_EQ(ed.entry(count + 1).name, "p 2");
    EXPECT_EQ(ed.selection().curve, std::optional<std::size_t>(count));
    EXPECT_EQ(ed.history().undoCount(), steps + 1);
    EXPECT_EQ(ed.undoLabel(), "Paste 2 curves");
    CurveSpec broken = polyline();
    broken.points.resize(1);
    const auto refused = ed.addCurves({{"fine", polyline(), ""}, {"broken", broken, ""}}, "Paste 2 curves");
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().message.rfind("curve \"broken\": ", 0), 0u) << refused.error().message;
    EXPECT_EQ(ed.curveCount(), count + 2) << "nothing added";
    EXPECT_FALSE(ed.addCurves({}, "Paste").ok());
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(ed.curveCount(), count);
}

TEST(UndoRedo, LongSequenceUndoesToTheStartAndRedoesToTheEnd) {
    Editor ed = sampleEditor();
    const Document start = ed.document();
    std::vector<Document> states{start};
    for (int i = 0; i < 200; ++i) {
        const std::size_t c = static_cast<std::size_t>(i) % ed.curveCount();
        ASSERT_TRUE(ed.moveControls(c, {pointRef(static_cast<std::size_t>(i) % 3)}, {i * 0.1, 1.0}).ok());
        if (i % 7 == 0) {
            ASSERT_TRUE(ed.appendPoint(c, {i * 1.0, -i * 1.0}).ok());
        }
        states.push_back(ed.document());
    }
    while (ed.canUndo()) ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(ed.document() == start);
    while (ed.canRedo()) ASSERT_TRUE(ed.redo());
    EXPECT_TRUE(ed.document() == states.back());
    expectConsistent(ed);
}

TEST(UndoRedo, NewEditDropsTheRedoStack) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.moveControls(0, {pointRef(0)}, {1, 1}).ok());
    ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(ed.canRedo());
    ASSERT_TRUE(ed.moveControls(0, {pointRef(1)}, {1, 1}).ok());
    EXPECT_FALSE(ed.canRedo());
    EXPECT_FALSE(ed.redo());
}

TEST(UndoRedo, UndoRestoresTheSelection) {
    Editor ed = sampleEditor();
    ed.selectCurve(kPoly);
    ed.selectControl(pointRef(3));
    ed.selectControl(pointRef(2), true);
    const Selection chosen = ed.selection();
    ASSERT_TRUE(ed.deleteSelection().ok());
    EXPECT_EQ(ed.entry(kPoly).spec.points.size(), 2u);
    EXPECT_TRUE(ed.selection().controls.empty());
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(ed.selection(), chosen);
    EXPECT_EQ(ed.undoLabel(), "");
    EXPECT_EQ(ed.redoLabel(), "Delete 2 points");
}

}  // namespace
}  // namespace curvedit::model::test
