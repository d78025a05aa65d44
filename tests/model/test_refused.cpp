// Commands that would make an invalid curve (or make no sense) are refused and change nothing.
#include "model/curve_edits.h"
#include "model_fixtures.h"

#include <cmath>

namespace curvedit::model::test {
namespace {

using core::JointMode;
using core::KnotKind;

constexpr std::size_t kPoly = 0, kHerm = 1, kBez = 2, kCr = 3, kBsp = 4, kNrb = 5;

struct Case {
    const char* what;
    std::function<core::Status(Editor&)> command;
};

TEST(Refused, InvalidCurvesAndNonsense) {
    const std::vector<Case> cases = {
        {"degree above the point count", [](Editor& e) { return e.setDegree(kBsp, 6); }},
        {"negative degree", [](Editor& e) { return e.setDegree(kNrb, -1); }},
        {"Bézier degree 0", [](Editor& e) { return e.setDegree(kBez, 0); }},
        {"Bézier degree that does not fit the points", [](Editor& e) { return e.setDegree(kBez, 4); }},
        {"degree of a polyline", [](Editor& e) { return e.setDegree(kPoly, 2); }},
        {"zero weight", [](Editor& e) { return e.setWeight(kNrb, 2, 0.0); }},
        {"negative weight", [](Editor& e) { return e.setWeight(kNrb, 2, -1.0); }},
        {"NaN weight", [](Editor& e) { return e.setWeight(kNrb, 0, NAN); }},
        {"weight past the end", [](Editor& e) { return e.setWeight(kNrb, 6, 1.0); }},
        {"wrong weight count", [](Editor& e) { return e.setWeights(kNrb, {1, 1}); }},
        {"weights of a B-spline", [](Editor& e) { return e.setWeight(kBsp, 0, 1.0); }},
        {"decreasing knots", [](Editor& e) { return e.setKnots(kBsp, KnotKind::Explicit, {0, 0, 0, 0, 2, 1, 3, 3, 3, 3}); }},
        {"wrong knot count", [](Editor& e) { return e.setKnots(kBsp, KnotKind::Explicit, {0, 1, 2}); }},
        {"knots of a Hermite curve", [](Editor& e) { return e.setKnots(kHerm, KnotKind::Uniform); }},
        {"joint mode of a B-spline", [](Editor& e) { return e.setJointMode(kBsp, 0, JointMode::Aligned); }},
        {"joint past the end", [](Editor& e) { return e.setJointMode(kBez, 1, JointMode::Aligned); }},
        {"end tangents of a Bézier", [](Editor& e) { return e.setEndTangents(kBez, core::EndTangents::Zero); }},
        {"too few points left", [](Editor& e) { return e.deletePoints(kPoly, {0, 1, 2}); }},
        {"B-spline below its order", [](Editor& e) { return e.deletePoints(kBsp, {0, 1, 2}); }},
        {"delete nothing", [](Editor& e) { return e.deletePoints(kPoly, {17}); }},
        {"append NaN", [](Editor& e) { return e.appendPoint(kCr, {NAN, 0}); }},
        {"insert outside the domain", [](Editor& e) { return e.insertPointAt(kPoly, 3.5); }},
        {"insert at the start", [](Editor& e) { return e.insertPointAt(kBsp, 0.0); }},
        {"insert NaN", [](Editor& e) { return e.insertPointAt(kHerm, NAN); }},
        {"insert on a polyline joint", [](Editor& e) { return e.insertPointAt(kPoly, 1.0); }},
        {"knot above the degree's multiplicity", [](Editor& e) { return e.insertKnot(kBsp, 1.0, 3); }},
        {"convert a corner to Hermite", [](Editor& e) {
             return e.changeType(kPoly, core::CurveType::Hermite, TypeChange::Convert);
         }},
        {"empty name", [](Editor& e) { return e.rename(kHerm, ""); }},
        {"taken name", [](Editor& e) { return e.rename(kHerm, "bez"); }},
        {"invalid new curve", [](Editor& e) {
             CurveSpec s = bspline();
             s.points.resize(2);
             return e.addCurve({"short", s, ""});
         }},
        {"no such curve", [](Editor& e) { return e.deleteCurve(6); }},
        {"no such curve to move", [](Editor& e) { return e.moveControls(9, {pointRef(0)}, {1, 1}); }},
        {"non-finite move", [](Editor& e) { return e.moveControls(kPoly, {pointRef(0)}, {INFINITY, 1}); }},
        {"non-finite set", [](Editor& e) { return e.setControl(kPoly, pointRef(0), {NAN, 1}); }},
        {"set beyond the file limit", [](Editor& e) { return e.setControl(kBsp, pointRef(3), {1e20, 250}); }},
        {"move beyond the file limit", [](Editor& e) { return e.moveControls(kNrb, {pointRef(1)}, {0, 2e15}); }},
        {"replace with nonsense", [](Editor& e) { return e.setSpec(kBez, CurveSpec{}, "x"); }},
    };
    for (const Case& c : cases) {
        Editor ed = sampleEditor();
        ASSERT_TRUE(ed.moveControls(kCr, {pointRef(0)}, {1, 1}).ok());  // a history to keep
        ASSERT_TRUE(ed.moveControls(kCr, {pointRef(1)}, {1, 1}).ok());
        ASSERT_TRUE(ed.undo());
        ed.selectCurve(kBez);
        ed.selectControl(pointRef(3));
        expectRefused(ed, c.command, c.what);
    }
}

// degreeFits answers as setDegree does: the same yes, the same reason for a no.
void expectFitsAsSetDegree(const CurveSpec& s, int degree) {
    Editor ed;
    if (!ed.setDocument(Document{{{"c", s, ""}}, ""}).ok()) return;  // no such curve to start from
    const core::Status set = ed.setDegree(0, degree);
    const core::Status fits = degreeFits(s, degree);
    EXPECT_EQ(fits.ok(), set.ok()) << "degree " << degree << ": " << (fits ? "" : fits.error().message);
    if (!fits && !set) {
        EXPECT_EQ(fits.error().message, set.error().message) << "degree " << degree;
    }
}

// degreeFits, which the menus use to grey degrees out, says yes exactly where a degree change
// is taken, for every family with a degree, open and closed, 1 to 13 points, degrees -1 to 9;
// where it says no, its reason is the refusal's.
TEST(Refused, DegreeFitsAgreesWithSetDegree) {
    int taken = 0, refused = 0;
    for (CurveType type : {CurveType::Bezier, CurveType::BSpline, CurveType::Nurbs})
        for (bool closed : {false, true})
            for (std::size_t n = closed ? 2 : 1; n <= 13; ++n)  // no closed curve has 1 point
                for (int degree = -1; degree <= 9; ++degree) {
                    CurveSpec s;
                    s.type = type;
                    s.degree = 1;
                    s.closed = closed;
                    if (closed && type != CurveType::Bezier) s.knotKind = KnotKind::Uniform;
                    for (std::size_t i = 0; i < n; ++i) s.points.push_back({double(i), double(i * i % 7)});
                    if (type == CurveType::Nurbs) s.weights.assign(n, 1.0);
                    SCOPED_TRACE(::testing::Message() << core::toString(type) << (closed ? " closed" : " open") << ", "
                                                      << n << " points, degree " << degree);
                    expectFitsAsSetDegree(s, degree);
                    (degreeFits(s, degree) ? taken : refused) += 1;
                }
    EXPECT_GT(taken, 100);
    EXPECT_GT(refused, 100);
    // Explicit knots as a split or a knot insertion leave them: resampled to a lower degree,
    // the triple knot at 1 would be a run longer than the new degree + 1 allows.
    CurveSpec cut;
    cut.type = CurveType::BSpline;
    cut.degree = 3;
    cut.knotKind = KnotKind::Explicit;
    cut.knots = {0, 0, 0, 0, 1, 1, 1, 1.5, 2, 2, 2, 2};
    for (std::size_t i = 0; i < 8; ++i) cut.points.push_back({double(i), double(i % 3)});
    for (int degree = 0; degree <= 8; ++degree) expectFitsAsSetDegree(cut, degree);
    CurveSpec seven;
    seven.type = CurveType::Bezier;
    seven.degree = 3;
    seven.points.assign(7, Vec2(0.0));
    EXPECT_EQ(fittingDegrees(seven, 7), (std::vector<int>{1, 2, 3, 6}));
    seven.type = CurveType::BSpline;
    EXPECT_EQ(fittingDegrees(seven, 9), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
    EXPECT_TRUE(fittingDegrees(CurveSpec{}, 7).empty()) << "a polyline has no degree to choose";
}

TEST(Refused, ClosingNeedsEnoughPoints) {
    Editor ed;
    CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{0, 0}, {1, 0}};
    ASSERT_TRUE(ed.setDocument(Document{{{"seg", s, ""}}, ""}).ok());
    expectRefused(ed, [](Editor& e) { return e.setClosed(0, true); }, "closed polyline of 2 points");
}

TEST(Refused, InvalidDocumentsAreNotTaken) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.moveControls(0, {pointRef(0)}, {1, 1}).ok());
    Document bad = sampleDocument();
    bad.curves[3].spec.points[2] = {NAN, 0};
    const Document before = ed.document();
    auto st = ed.setDocument(bad);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("curves[3] \"cr\""), std::string::npos) << st.error().message;
    EXPECT_TRUE(ed.document() == before);
    EXPECT_TRUE(ed.canUndo());
}

TEST(Refused, CommandsThatChangeNothingRecordNothing) {
    Editor ed = sampleEditor();
    ASSERT_TRUE(ed.setClosed(kPoly, false).ok());
    ASSERT_TRUE(ed.rename(kPoly, "poly").ok());
    ASSERT_TRUE(ed.setDegree(kBsp, 3).ok());
    ASSERT_TRUE(ed.moveControls(kPoly, {pointRef(0)}, {0, 0}).ok());
    ASSERT_TRUE(ed.changeType(kBsp, core::CurveType::BSpline, TypeChange::Convert).ok());
    EXPECT_FALSE(ed.canUndo());
    EXPECT_FALSE(ed.isDirty());
    EXPECT_TRUE(ed.document() == sampleDocument());
}

}  // namespace
}  // namespace curvedit::model::test
