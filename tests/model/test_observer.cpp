// Observers and revisions let caches update only what changed (during a drag: which controls).
#include "model_fixtures.h"

#include <algorithm>

namespace curvedit::model::test {
namespace {

struct Recorder : DocumentObserver {
    std::vector<std::string> log;
    std::vector<std::vector<std::size_t>> moved;
    void documentReset() override { log.push_back("reset"); }
    void curveInserted(std::size_t i) override { log.push_back("inserted " + std::to_string(i)); }
    void curveRemoved(std::size_t i, CurveId) override { log.push_back("removed " + std::to_string(i)); }
    void curveChanged(std::size_t i) override { log.push_back("changed " + std::to_string(i)); }
    void curveRenamed(std::size_t i) override { log.push_back("renamed " + std::to_string(i)); }
    void controlsMoved(std::size_t i, std::span<const std::size_t> c) override {
        log.push_back("moved " + std::to_string(i));
        moved.emplace_back(c.begin(), c.end());
    }
    void selectionChanged() override { log.push_back("selection"); }
};

std::vector<std::uint64_t> revisions(const Editor& ed) {
    std::vector<std::uint64_t> r;
    for (std::size_t i = 0; i < ed.curveCount(); ++i) r.push_back(ed.curveRevision(i));
    return r;
}

TEST(Observer, OnlyTheEditedCurveChanges) {
    Editor ed = sampleEditor();
    Recorder rec;
    ed.addObserver(&rec);
    const auto before = revisions(ed);
    ASSERT_TRUE(ed.setWeight(5, 0, 2.0).ok());
    const auto after = revisions(ed);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(after[i], before[i]);
    EXPECT_NE(after[5], before[5]);
    EXPECT_EQ(rec.log, (std::vector<std::string>{"changed 5"}));
    ASSERT_TRUE(ed.undo());
    EXPECT_NE(ed.curveRevision(5), after[5]);  // a new revision, not the old number back
    ed.removeObserver(&rec);
    ASSERT_TRUE(ed.redo());
    EXPECT_EQ(rec.log.size(), 2u);
}

TEST(Observer, ADragReportsWhichControlsMoved) {
    Editor ed = sampleEditor();
    Recorder rec;
    ed.addObserver(&rec);
    // Bézier handle 2 at a mirrored joint: 2 moves, 4 follows.
    ASSERT_TRUE(ed.beginDrag(2, {pointRef(2)}).ok());
    EXPECT_EQ(ed.draggedControls(), (std::vector<std::size_t>{2, 4}));
    const std::uint64_t r0 = ed.curveRevision(2);
    ASSERT_TRUE(ed.updateDrag({1, 2}).ok());
    const std::uint64_t r1 = ed.curveRevision(2);
    ASSERT_TRUE(ed.updateDrag({2, 2}).ok());
    EXPECT_LT(r0, r1);
    EXPECT_LT(r1, ed.curveRevision(2));
    ASSERT_TRUE(ed.endDrag().ok());
    EXPECT_EQ(rec.log, (std::vector<std::string>{"moved 2", "moved 2"}));
    EXPECT_EQ(rec.moved[0], (std::vector<std::size_t>{2, 4}));
    // Undo of a move is a move too: the tessellation can stay incremental.
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(rec.log.back(), "moved 2");
    // Hermite tangents are numbered after the points, as in core.
    ASSERT_TRUE(ed.moveControls(1, {tangentRef(1)}, {1, 0}).ok());
    EXPECT_EQ(rec.moved.back(), (std::vector<std::size_t>{4}));
    ed.removeObserver(&rec);
}

TEST(Observer, CurveIdsStayWhileOthersComeAndGo) {
    Editor ed = sampleEditor();
    Recorder rec;
    ed.addObserver(&rec);
    const CurveId herm = ed.curveId(1), bez = ed.curveId(2);
    ASSERT_TRUE(ed.deleteCurve(1).ok());
    EXPECT_EQ(ed.curveId(1), bez);
    EXPECT_FALSE(ed.indexOf(herm));
    ASSERT_TRUE(ed.undo());
    EXPECT_EQ(ed.curveId(1), herm);  // the restored curve is the same curve
    EXPECT_EQ(ed.indexOf(bez), 2u);
    ASSERT_TRUE(ed.addCurve({"", polyline(), ""}, 0).ok());
    EXPECT_EQ(ed.entry(0).name, "curve");
    EXPECT_EQ(ed.indexOf(herm), 2u);
    const std::uint64_t shape = ed.curveRevision(2);
    ASSERT_TRUE(ed.rename(2, "h").ok());
    EXPECT_EQ(ed.curveRevision(2), shape);  // a rename is not a new shape
    // Nothing was selected before the delete, so only addCurve (which selects) reports one.
    EXPECT_EQ(rec.log, (std::vector<std::string>{"removed 1", "inserted 1", "inserted 0", "selection",
                                                 "renamed 2"}));
}

TEST(Observer, SelectionChangesAreReported) {
    Editor ed = sampleEditor();
    Recorder rec;
    ed.addObserver(&rec);
    ed.selectCurve(1);
    ed.selectAll();
    EXPECT_EQ(ed.selection().controls.size(), 3u);  // the 3 points; the tangents go alone
    EXPECT_FALSE(ed.selection().contains(tangentRef(0)));
    ed.toggleControl(pointRef(0));
    EXPECT_FALSE(ed.selection().contains(pointRef(0)));
    ed.toggleControl(tangentRef(1));  // a tangent among points: dropped, it goes alone
    EXPECT_FALSE(ed.selection().contains(tangentRef(1)));
    EXPECT_EQ(ed.selection().controls.size(), 2u);
    ed.selectControl(pointRef(9));  // does not exist: dropped
    EXPECT_TRUE(ed.selection().controls.empty());
    ed.clearSelection();
    EXPECT_EQ(std::count(rec.log.begin(), rec.log.end(), "selection"), 5);
    ed.clearSelection();  // no change, no report
    EXPECT_EQ(std::count(rec.log.begin(), rec.log.end(), "selection"), 5);
}

}  // namespace
}  // namespace curvedit::model::test
