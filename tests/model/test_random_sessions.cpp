// Random editing sessions: whatever runs, accepted or refused, undo all gives the start back,
// redo all gives the end, refusals change nothing and the cached curves always validate.
#include "core/transform.h"
#include "model_fixtures.h"

#include <random>

namespace curvedit::model::test {
namespace {

class Session {
public:
    explicit Session(unsigned seed) : m_rng(seed) {}

    double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_rng); }
    std::size_t index(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(m_rng); }
    Vec2 point() { return {real(-50, 50), real(-50, 50)}; }

    /// One random command on a random curve (some invalid on purpose).
    core::Status step(Editor& ed) {
        const std::size_t c = index(ed.curveCount() + 1);  // sometimes past the end
        const bool exists = c < ed.curveCount();
        const std::size_t n = exists ? ed.entry(c).spec.points.size() : 3;
        const core::Interval d = exists ? ed.curve(c).domain() : core::Interval{0, 1};
        const double t = d.t0 + real(-0.1, 1.1) * d.length();
        switch (index(19)) {
        case 0: return ed.moveControls(c, {pointRef(index(n + 1))}, point());
        case 1: {
            if (auto st = ed.beginDrag(c, {pointRef(index(n)), pointRef(index(n))}); !st) return st;
            for (int f = 0; f < 5; ++f) (void)ed.updateDrag(point());
            return ed.endDrag();
        }
        case 2: return ed.insertPointAt(c, t);
        case 3: return ed.appendPoint(c, point());
        case 4: return ed.deletePoints(c, {index(n), index(n)});
        case 5: return ed.changeType(c, static_cast<CurveType>(index(6)), TypeChange::KeepPoints);
        case 6: return ed.changeType(c, static_cast<CurveType>(index(6)), TypeChange::Convert);
        case 7: return ed.setDegree(c, static_cast<int>(index(6)));
        case 8: return ed.setKnots(c, static_cast<core::KnotKind>(index(3)));
        case 9: return ed.setWeight(c, index(n), real(-0.5, 3));
        case 10: return ed.setJointMode(c, index(4), static_cast<core::JointMode>(index(3)));
        case 11: return ed.setClosed(c, index(2) == 0);
        case 12: return ed.setEndTangents(c, static_cast<core::EndTangents>(index(2)));
        case 13: return ed.insertKnot(c, t, 1 + static_cast<int>(index(3)));
        case 14: return ed.splitCurve(c, t);
        case 15: return ed.elevateDegree(c);
        case 16: return ed.transformCurves({c}, core::Affine2::rotation(real(-3, 3), point()));
        case 17: return index(3) == 0 ? ed.deleteCurve(c) : ed.rename(c, "r" + std::to_string(index(5)));
        default: {
            const CurveSpec specs[] = {polyline(), hermite(), bezier(), catmullRom(), bspline(), nurbs()};
            return ed.addCurve({"", specs[index(6)], ""}, index(ed.curveCount() + 2));
        }
        }
    }

private:
    std::mt19937 m_rng;
};

TEST(RandomSessions, UndoAllRedoAll) {
    int accepted = 0, refused = 0;
    for (unsigned seed = 1; seed <= 40; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        Editor ed = sampleEditor();
        Session session(seed);
        const Document start = ed.document();
        for (int i = 0; i < 60; ++i) {
            const Document before = ed.document();
            const std::size_t depth = ed.history().undoCount();
            const core::Status st = session.step(ed);
            ASSERT_FALSE(ed.dragging());
            if (st.ok()) {
                ++accepted;
                // An accepted command is one step, or none if it changed nothing.
                EXPECT_EQ(ed.history().undoCount(), depth + (ed.document() == before ? 0 : 1));
            } else {
                ++refused;
                // Refused, whatever it was (a drag that could not begin included): no change.
                EXPECT_TRUE(ed.document() == before) << "refused but changed: " << st.error().message;
            }
            expectConsistent(ed);
        }
        const Document end = ed.document();
        while (ed.canUndo()) ASSERT_TRUE(ed.undo());
        EXPECT_TRUE(ed.document() == start);
        EXPECT_FALSE(ed.isDirty());
        while (ed.canRedo()) ASSERT_TRUE(ed.redo());
        EXPECT_TRUE(ed.document() == end);
        expectConsistent(ed);
    }
    // The sessions exercise both paths.
    EXPECT_GT(accepted, 600);
    EXPECT_GT(refused, 300);
    std::printf("accepted %d, refused %d\n", accepted, refused);
}

}  // namespace
}  // namespace curvedit::model::test
