// Dirty state against the saved revision, and the autosave policy (never mid-drag).
#include "model_fixtures.h"

namespace curvedit::model::test {
namespace {

TEST(Dirty, FollowsTheSavedStateThroughUndoAndRedo) {
    Editor ed = sampleEditor();
    EXPECT_FALSE(ed.isDirty());
    ASSERT_TRUE(ed.moveControls(0, {pointRef(0)}, {1, 0}).ok());
    EXPECT_TRUE(ed.isDirty());
    ASSERT_TRUE(ed.undo());
    EXPECT_FALSE(ed.isDirty());  // back at what was loaded
    ASSERT_TRUE(ed.redo());
    EXPECT_TRUE(ed.isDirty());
    ed.markSaved();
    EXPECT_FALSE(ed.isDirty());
    ASSERT_TRUE(ed.appendPoint(0, {5, 5}).ok());
    EXPECT_TRUE(ed.isDirty());
    ASSERT_TRUE(ed.undo());
    EXPECT_FALSE(ed.isDirty());  // undo back to the saved state is clean
    ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(ed.isDirty());   // before the saved state
    ASSERT_TRUE(ed.redo());
    EXPECT_FALSE(ed.isDirty());
}

TEST(Dirty, TheSavedStateCanBeLostForGood) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.moveControls(0, {pointRef(0)}, {1, 0}).ok());
    ed.markSaved();
    ASSERT_TRUE(ed.undo());
    // A new edit drops the saved state from the redo stack: no undo or redo reaches it again,
    // even one that gives an equal-looking document.
    ASSERT_TRUE(ed.moveControls(0, {pointRef(0)}, {1, 0}).ok());
    EXPECT_TRUE(ed.isDirty());
    ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(ed.isDirty());
}

TEST(Dirty, ADragIsDirtyWhileItMovesSomething) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.beginDrag(0, {pointRef(1)}).ok());
    EXPECT_FALSE(ed.isDirty());
    ASSERT_TRUE(ed.updateDrag({1, 1}).ok());
    EXPECT_TRUE(ed.isDirty());
    ed.cancelDrag();
    EXPECT_FALSE(ed.isDirty());
}

TEST(Dirty, ARecoveredDocumentIsUnsaved) {
    Editor ed;
    ASSERT_TRUE(ed.setDocument(sampleDocument(), /*unsaved=*/true).ok());
    EXPECT_TRUE(ed.isDirty());
    EXPECT_FALSE(ed.needsAutosave());  // it came from the recovery file
    ed.markSaved();
    EXPECT_FALSE(ed.isDirty());
}

TEST(Autosave, OnlyWhenModifiedSinceTheLastAutosave) {
    Editor ed = sampleEditor();
    EXPECT_FALSE(ed.needsAutosave());
    ASSERT_TRUE(ed.rename(0, "renamed").ok());
    EXPECT_TRUE(ed.needsAutosave());
    ed.markAutosaved();
    EXPECT_FALSE(ed.needsAutosave());
    EXPECT_TRUE(ed.isDirty());  // autosaving is not saving
    ASSERT_TRUE(ed.undo());
    EXPECT_TRUE(ed.needsAutosave());  // the recovery file holds the renamed curve
    ed.markSaved();
    EXPECT_FALSE(ed.needsAutosave());  // the saved file holds it all
    // Selection is not a modification.
    ed.selectCurve(2);
    ed.selectAll();
    EXPECT_FALSE(ed.needsAutosave());
    EXPECT_FALSE(ed.isDirty());
}

TEST(Autosave, NeverInTheMiddleOfADrag) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.appendPoint(3, {1, 2}).ok());
    EXPECT_TRUE(ed.needsAutosave());
    ASSERT_TRUE(ed.beginDrag(3, {pointRef(0)}).ok());
    EXPECT_FALSE(ed.needsAutosave());  // even though an earlier edit is unsaved
    for (int f = 1; f <= 10; ++f) {
        ASSERT_TRUE(ed.updateDrag({f * 1.0, 0}).ok());
        EXPECT_FALSE(ed.needsAutosave());
    }
    ASSERT_TRUE(ed.endDrag().ok());
    EXPECT_TRUE(ed.needsAutosave());
    ed.markAutosaved();
    EXPECT_FALSE(ed.needsAutosave());
}

}  // namespace
}  // namespace curvedit::model::test
