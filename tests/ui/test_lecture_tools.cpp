// Issue 6 through the real input path: the basis panel's marker dragged with the mouse, the
// Lecture menu's construction, split, knot insertion and degree elevation, continuity badges,
// the curvature comb, the local-control tint of a drag and the segment hulls, checked on the
// document, on pixels at computed positions and against goldens in tests/golden/lecture/.
#include "core/bounds.h"
#include "core/construction.h"
#include "core/continuity.h"
#include "core/flatten.h"
#include "core/hull.h"
#include "core/knot_insertion.h"
#include "core/nearest.h"
#include "io/json_format.h"
#include "render/support_golden.h"
#include "ui/keys.h"
#include "ui/lecture_tools.h"
#include "ui/menus.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>

namespace curvedit::testing {
namespace {

using core::Vec2;
using model::pointRef;

// The rows [y0, y1) of an image (the status bar, say), for goldens of one strip of the window.
render::Image rows(const render::Image& image, int y0, int y1) {
    render::Image strip;
    strip.width = image.width;
    strip.height = y1 - y0;
    strip.rgba.assign(image.rgba.begin() + static_cast<std::ptrdiff_t>(y0) * image.width * 4,
                      image.rgba.begin() + static_cast<std::ptrdiff_t>(y1) * image.width * 4);
    return strip;
}

model::Document hermiteDocument() {
    model::Document doc;
    model::CurveEntry e;
    e.name = "hermite";
    e.spec.type = core::CurveType::Hermite;
    e.spec.points = {{0, 0}, {200, 150}, {420, 20}};
    e.spec.tangents = {{300, 0}, {200, -200}, {300, 100}};
    doc.curves.push_back(e);
    return doc;
}

class LectureTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(d.ok()) << d.error();
        d.load(sampleDocument());
    }
    ui::LectureTools& lecture() { return d.editor().lecture(); }
    /// Screen x in the plot image for parameter t of a curve with the given domain.
    float plotX(double t, core::Interval dom) {
        const ui::ItemRect r = lecture().basisPanel().plotRect();
        const double inner = (r.max.x - r.min.x) - ui::BasisPanel::kMarginLeft - lecture().basisPanel().plotMarginRight();
        return static_cast<float>(r.min.x + ui::BasisPanel::kMarginLeft + (t - dom.t0) / dom.length() * inner);
    }
    Vec2 plotPoint(double t, core::Interval dom) {
        const ui::ItemRect r = lecture().basisPanel().plotRect();
        return {std::round(plotX(t, dom)), std::round(r.center().y)};
    }
    UiDriver d;
};

// ---- item 1: the basis panel ------------------------------------------------------------------

TEST_F(LectureTest, DraggingInTheBasisPanelMovesTheMarkerAndListsEveryBasisValue) {
    ASSERT_TRUE(d.editor().locator().find("Basis/plot")) << "the panel is shown by default";
    // Select control point 2 (its function is highlighted), then drag the marker to t ~ 1.5.
    d.click(rounded(d.screenOf(0, pointRef(2))));
    ASSERT_EQ(d.model().selection().controls.size(), 1u);
    const core::Interval dom = d.model().curve(0).domain();
    ASSERT_EQ(dom.t1, 2.0);
    d.drag(plotPoint(0.25, dom), plotPoint(1.5, dom));
    const double t = lecture().parameter();
    const ui::ItemRect r = lecture().basisPanel().plotRect();
    const double pixelInT = dom.length() / (r.max.x - r.min.x - ui::BasisPanel::kMarginLeft - lecture().basisPanel().plotMarginRight());
    EXPECT_NEAR(t, 1.5, pixelInT) << "the marker follows the mouse to a pixel";
    EXPECT_EQ(d.model().selection().controls.size(), 1u) << "a drag in the panel leaves the canvas selection";

    d.moveTo(kAway);
    d.frames(2);
    const std::vector<double> listed = lecture().basisPanel().values();
    EXPECT_EQ(listed, d.model().curve(0).basis(t));
    double sum = 0;
    for (double b : listed) sum += b;
    EXPECT_NEAR(sum, 1.0, 1e-12);

    // The marker on the curve: a hollow white diamond centred on p(t), 17 px corner to corner.
    // Along the axes its white reaches the corners (8.5 px out), along the diagonals only the
    // edges' middles (6 px out): a disc would reach as far both ways.
    const render::Image shot = d.capture();
    const Vec2 onCurve = d.editor().camera().worldToScreen(d.model().curve(0).point(t));
    auto reach = [&](Vec2 dir) {
        double farthest = 0.0;
        for (double r = 0.0; r <= 12.0; r += 0.25)
            if (distanceTo(shot, onCurve + r * dir, 0xffffff) <= 40) farthest = r;
        return farthest;
    };
    const double axis = 0.5 * (reach({1, 0}) + reach({0, -1}));
    const double diagonal = 0.5 * (reach(glm::normalize(Vec2(1, 1))) + reach(glm::normalize(Vec2(-1, -1))));
    EXPECT_NEAR(axis, 7.5, 1.5) << "corners on the axes, at p(t) = " << onCurve.x << "," << onCurve.y;
    EXPECT_GT(axis - diagonal, 0.75) << "edges across the diagonals, " << diagonal << " px out";
    EXPECT_GT(distanceTo(shot, onCurve, 0xffffff), 60) << "hollow: the curve shows through its middle";
    EXPECT_TRUE(matchesGolden("lecture", "basis_panel_bspline", shot));
}

// The panel's p(t): two decimals for a curve of 100 units and more, enough for a small one to
// tell its points apart (one 0.003 wide read "(0.00, 0.00)" at every t).
TEST(BasisPanelText, PointOfASmallCurveHasTheDecimalsItNeeds) {
    core::CurveSpec s;
    s.type = core::CurveType::Polyline;
    s.points = {{0, 0}, {300, 100}};
    auto big = core::makeCurve(s);
    ASSERT_TRUE(big);
    EXPECT_EQ(ui::BasisPanel::pointText(*big, 0.5), "p(t) = (150.00, 50.00)");
    s.points = {{0.001, 0.0012}, {0.004, 0.0021}};
    auto tiny = core::makeCurve(s);
    ASSERT_TRUE(tiny);
    EXPECT_EQ(ui::BasisPanel::pointText(*tiny, 0.5), "p(t) = (0.0025000, 0.0016500)");
}

// Twenty points, twenty colours: past ten the hues come round paler, so P10 is not P0's red.
// (The ten hues' closest pair, P3 and P8, is 0.17 apart in summed RGB; paling keeps 55% of it.)
TEST(BasisColours, TwentyPointsHaveTwentyDifferentColours) {
    auto apart = [](std::size_t i, std::size_t j) {
        const render::Rgba a = ui::basisColour(i, 20), b = ui::basisColour(j, 20);
        return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
    };
    for (std::size_t i = 0; i < 20; ++i)
        for (std::size_t j = i + 1; j < 20; ++j) EXPECT_GT(apart(i, j), 0.09f) << "P" << i << " and P" << j;
    for (std::size_t i = 0; i < 10; ++i) EXPECT_GT(apart(i, i + 10), 0.3f) << "P" << i << " and P" << i + 10;
}

TEST_F(LectureTest, TIsTypedExactlyAfterAClickOnIt) {
    // The arch: a clamped cubic B-spline of 5 points, t in [0, 2].
    const auto plotBefore = d.editor().locator().find("Basis/plot");
    ASSERT_TRUE(plotBefore);
    const model::Selection selectedBefore = d.model().selection();
    ASSERT_TRUE(d.clickItem("Basis/t"));
    d.frames(2);
    ASSERT_TRUE(d.editor().locator().find("Basis/t field")) << "a click on t makes it a field";
    EXPECT_TRUE(ImGui::GetIO().WantTextInput) << "with the keyboard, ready to type";
    EXPECT_EQ(d.editor().locator().find("Basis/plot")->min.y, plotBefore->min.y) << "the plot stays put";
    d.tap(ui::key::A, true);
    d.type("0.25");
    d.tap(ui::key::Enter);
    d.frames(2);
    EXPECT_EQ(lecture().basisPanel().parameter(), 0.25) << "exactly";
    EXPECT_FALSE(d.editor().locator().find("Basis/t field")) << "Enter ends it";
    EXPECT_TRUE(d.editor().locator().find("Basis/t"));
    EXPECT_EQ(d.model().selection(), selectedBefore) << "Ctrl+A went to the field, not the canvas";
    EXPECT_EQ(d.model().history().undoCount(), 0u);

    // Typed at once after the click, no frame between (the field holds t all selected, so the
    // typing replaces it): every key counts, the first too (it was lost: ".25").
    ASSERT_TRUE(d.clickItem("Basis/t"));
    d.type("1.25");
    d.tap(ui::key::Enter);
    d.frames(2);
    EXPECT_EQ(lecture().basisPanel().parameter(), 1.25);

    // Typed over what the field holds, and left with Enter or Escape.
    auto typeT = [&](const std::string& text, int leaveWith) {
        ASSERT_TRUE(d.clickItem("Basis/t"));
        d.frames(2);
        d.tap(ui::key::A, true);
        d.type(text);
        d.tap(leaveWith);
        d.frames(2);
    };
    typeT("7", ui::key::Enter);
    EXPECT_EQ(lecture().basisPanel().parameter(), 2.0) << "beyond the domain: its end";
    typeT("1.5", ui::key::Escape);
    EXPECT_EQ(lecture().basisPanel().parameter(), 2.0) << "Escape keeps t as it was";
    EXPECT_FALSE(d.editor().locator().find("Basis/t field"));
    EXPECT_TRUE(d.model().selection().curve) << "the Escape that left the field kept the selection";
}

TEST_F(LectureTest, HermitePanelShowsTheTangentFunctionsToo) {
    d.load(hermiteDocument());
    d.moveTo(kAway);
    d.frames(2);
    const core::Curve& c = d.model().curve(0);
    EXPECT_EQ(lecture().basisPanel().values().size(), 6u) << "3 point and 3 tangent functions";
    // Drag the marker to the middle of the first segment: h10(0.5) = 1/8, h11(0.5) = -1/8.
    d.drag(plotPoint(0.2, c.domain()), plotPoint(0.5, c.domain()));
    d.moveTo(kAway);
    d.frames(2);
    const auto& v = lecture().basisPanel().values();
    ASSERT_EQ(v.size(), 6u);
    EXPECT_NEAR(lecture().parameter(), 0.5, 0.01);
    EXPECT_NEAR(v[3], 0.125, 0.02);
    EXPECT_NEAR(v[4], -0.125, 0.02);
    EXPECT_TRUE(matchesGolden("lecture", "basis_panel_hermite", d.capture()));
}

TEST_F(LectureTest, TheBasisPanelCanBeHiddenFromTheViewMenu) {
    const double canvasBottom = d.editor().canvasRect().max.y;
    ASSERT_TRUE(d.chooseMenu("View/Basis Functions"));
    d.frames(2);
    EXPECT_FALSE(d.editor().locator().find("Basis/plot"));
    EXPECT_GT(d.editor().canvasRect().max.y, canvasBottom) << "the canvas takes the panel's room";
}

TEST_F(LectureTest, ALectureActionSaysWhatItDidOnTheStatusBarWithThePanelHidden) {
    ASSERT_TRUE(d.chooseMenu("View/Basis Functions"));
    ASSERT_TRUE(d.clickItem("Inspector/Curves/wave"));
    // Knot insertion does not apply to a Catmull-Rom: the item is off, and choosing it does nothing.
    const core::CurveSpec wave = d.model().entry(1).spec;
    d.chooseMenu("Lecture/Insert knot at t");
    d.frames(2);
    EXPECT_EQ(d.model().entry(1).spec.points, wave.points);
    EXPECT_EQ(d.model().entry(1).spec.type, wave.type);
    EXPECT_EQ(d.editor().statusMessage(), "");
    // Split at t = 0, the curve's start, is greyed (its tooltip says why): nothing happens.
    ASSERT_TRUE(d.chooseMenu("Lecture/Split at t"));
    d.tap(ui::key::Escape);
    d.frames(2);
    EXPECT_EQ(d.model().curveCount(), 2u);
    EXPECT_EQ(d.editor().statusMessage(), "");
    EXPECT_EQ(lecture().refusalAtT(ui::LectureTools::ActionAtT::Split), "t = 0 is an end of the curve's domain [0, 4]: a curve is cut strictly between its ends");
    // A conversion that cannot be exact is off in the menu, with the reason from trying it
    // (it was on, and refused when chosen); asked anyway, the refusal goes to the status bar.
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    EXPECT_EQ(lecture().conversionRefusal(core::CurveType::CatmullRom).rfind("not a Catmull-Rom curve: at the joint at t = 1", 0), 0u)
        << lecture().conversionRefusal(core::CurveType::CatmullRom);
    EXPECT_EQ(lecture().conversionRefusal(core::CurveType::Bezier), "");
    const std::size_t undoBefore = d.model().history().undoCount();
    EXPECT_TRUE(d.chooseMenu("Lecture/Convert to/Catmull-Rom")) << "the item is there";
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).spec.type, core::CurveType::BSpline) << "choosing it changes nothing";
    EXPECT_EQ(d.model().history().undoCount(), undoBefore);
    EXPECT_FALSE(lecture().convertTo(core::CurveType::CatmullRom).ok());
    d.frames(2);
    EXPECT_EQ(d.editor().statusMessage().rfind("not a Catmull-Rom curve", 0), 0u) << d.editor().statusMessage();
    EXPECT_EQ(d.editor().statusInfo().message, d.editor().statusMessage()) << "shown, not only kept";
    EXPECT_TRUE(d.editor().statusInfo().messageIsError);
    // A success is a notice like any other: it goes after its time and does not come back.
    ASSERT_TRUE(d.chooseMenu("Lecture/Elevate degree"));
    d.frames(2);
    EXPECT_EQ(d.editor().statusInfo().message, "degree 4 (the curve is unchanged)");
    d.wait(ui::Editor::kNoticeSeconds + 1.0);
    d.frames(2);
    EXPECT_EQ(d.editor().statusInfo().message, "");
}

// The actions at t are greyed where t refuses them, the reason ready for their tooltip: at the
// clamped start t = 0 neither a cut nor a knot fits; once t is inside, both work.
TEST_F(LectureTest, TheActionsAtTAreGreyedWhereTheirTRefusesThem) {
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    d.frames(1);
    ASSERT_EQ(lecture().parameter(), 0.0);
    EXPECT_EQ(lecture().refusalAtT(ui::LectureTools::ActionAtT::InsertKnot),
              "knot t = 0 has multiplicity 4 already, degree + 1 (a clamped end of the domain): inserting it adds "
              "nothing");
    EXPECT_FALSE(lecture().refusalAtT(ui::LectureTools::ActionAtT::Split).empty());
    EXPECT_TRUE(lecture().refusalAtT(ui::LectureTools::ActionAtT::Subdivide).empty()) << "not a Bézier: the item is off anyway";
    const std::vector<double> knots = d.model().curve(0).knots();
    ASSERT_TRUE(d.chooseMenu("Lecture/Insert knot at t"));
    d.tap(ui::key::Escape);
    d.frames(2);
    EXPECT_EQ(d.model().curve(0).knots(), knots) << "greyed: nothing inserted";
    EXPECT_EQ(d.editor().statusMessage(), "");

    const core::Interval dom = d.model().curve(0).domain();
    d.drag(plotPoint(0.0, dom), plotPoint(0.5, dom));
    ASSERT_GT(lecture().parameter(), 0.3);
    EXPECT_EQ(lecture().refusalAtT(ui::LectureTools::ActionAtT::InsertKnot), "");
    EXPECT_EQ(lecture().refusalAtT(ui::LectureTools::ActionAtT::Split), "");
    ASSERT_TRUE(d.chooseMenu("Lecture/Insert knot at t"));
    d.frames(2);
    EXPECT_EQ(d.model().curve(0).knots().size(), knots.size() + 1);
}

// ---- item 3: construction and split -----------------------------------------------------------

TEST_F(LectureTest, ConstructionAtTIsDrawnAndSplitAtTCutsThere) {
    const core::Interval dom = d.model().curve(0).domain();
    d.drag(plotPoint(0.2, dom), plotPoint(0.8, dom));
    ASSERT_TRUE(d.chooseMenu("Lecture/Construction at t"));
    EXPECT_TRUE(lecture().options().construction);
    d.moveTo(kAway);
    d.frames(2);
    const double t = lecture().parameter();
    const core::Construction c = core::constructionAt(d.model().curve(0), t);
    ASSERT_EQ(c.levels.size(), 4u) << "de Boor of a cubic: 4, 3, 2, 1 points";
    const render::Image shot = d.capture();
    // The middle of a level-2 chord is drawn in the construction's colour, not the background.
    const Vec2 mid = d.editor().camera().worldToScreen(0.5 * (c.levels[2][0] + c.levels[2][1]));
    EXPECT_GT(distanceTo(shot, mid, 0x1b1e24), 40) << "a level-2 line at " << mid.x << "," << mid.y;
    EXPECT_TRUE(matchesGolden("lecture", "construction_bspline", shot));

    const Vec2 cut = d.model().curve(0).point(t);
    ASSERT_TRUE(d.clickItem("Basis/Split at t"));
    ASSERT_EQ(d.model().curveCount(), 3u);
    const Vec2 end = d.model().curve(0).point(d.model().curve(0).domain().t1);
    EXPECT_NEAR(end.x, cut.x, 1e-9);
    EXPECT_NEAR(end.y, cut.y, 1e-9);
    EXPECT_DOUBLE_EQ(lecture().parameter(), d.model().curve(0).domain().t1) << "t stays on the cut, the first part's end";
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curveCount(), 2u) << "the split is one undo step";
    EXPECT_NEAR(lecture().parameter(), t, 1e-9) << "undo puts t back where the split was made";
    d.tap(ui::key::Y, true);
    ASSERT_EQ(d.model().curveCount(), 3u);
    EXPECT_NEAR(lecture().parameter(), d.model().curve(0).domain().t1, 1e-9) << "and redo on the cut again";
}

// The lecture's subdivision of a Bezier curve: one curve, one more segment, the same trace, and t
// still on its point (the new joint).
TEST_F(LectureTest, SubdivideAtTSplitsTheBezierSegmentUnderTIntoTwo) {
    d.load(cubicBezierDocument("s", {{0, 0}, {60, 200}, {300, 200}, {360, 0}}));
    const core::Interval dom = d.model().curve(0).domain();
    d.drag(plotPoint(0.1, dom), plotPoint(0.3, dom));
    const double t = lecture().parameter();
    ASSERT_GT(t, 0.2);
    const core::Curve before = d.model().curve(0);
    ASSERT_TRUE(d.chooseMenu("Lecture/Subdivide at t"));
    d.frames(2);
    ASSERT_EQ(d.model().curveCount(), 1u) << "one curve, not two";
    const core::Curve& after = d.model().curve(0);
    EXPECT_EQ(after.segmentCount(), 2u);
    for (int i = 0; i <= 40; ++i) {
        const double u = after.domain().t0 + i / 40.0 * (after.domain().t1 - after.domain().t0);
        const auto near = core::nearestPoint(before, after.point(u));
        ASSERT_TRUE(near.ok());
        EXPECT_LT(near->distance, 1e-9) << "the same curve, sample " << i;
    }
    const Vec2 at = before.point(t);
    EXPECT_LT(glm::length(after.point(lecture().parameter()) - at), 1e-9) << "t follows its point";
    EXPECT_LT(glm::length(after.point(after.joints().front()) - at), 1e-9) << "the new joint is there";
    EXPECT_NE(d.editor().statusMessage().find("subdivided"), std::string::npos) << d.editor().statusMessage();
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(0).segmentCount(), 1u) << "one undo step";
    EXPECT_NEAR(lecture().parameter(), t, 1e-9) << "undo puts t back on its point";
    EXPECT_EQ(d.editor().statusMessage(), "undid subdivide");
}

// Subdividing a segment beside a mirrored (C1) joint makes that joint aligned (G1): the new half
// runs at another speed, so its handle is shorter. The curve is the same; the message says why
// the joint's label changed.
TEST_F(LectureTest, SubdivisionSaysWhyAMirroredJointBesideItIsAlignedNow) {
    auto doc = io::loadDocument(std::filesystem::path(CURVEDIT_SOURCE_DIR) / "assets/examples/bezier.json");
    ASSERT_TRUE(doc.ok());
    d.load(doc.value());
    d.model().selectCurve(0);
    d.frames(1);
    ASSERT_EQ(d.model().entry(0).spec.joints, std::vector<core::JointMode>{core::JointMode::Mirrored});
    const core::Interval dom = d.model().curve(0).domain();
    d.drag(plotPoint(0.1, dom), plotPoint(0.3, dom));  // inside the first segment
    ASSERT_TRUE(d.chooseMenu("Lecture/Subdivide at t"));
    d.frames(1);
    const auto& joints = d.model().entry(0).spec.joints;
    ASSERT_EQ(joints.size(), 2u);
    EXPECT_EQ(joints[1], core::JointMode::Aligned) << "the old joint, now the second";
    EXPECT_NE(d.editor().statusMessage().find("the mirrored (C1) joint beside it is aligned (G1) now"), std::string::npos)
        << d.editor().statusMessage();
    // At the middle of a segment the new joint is mirrored itself (the halves run at one speed)
    // and its neighbour still loses its mirror: said all the same (a count of mirrored joints
    // would not see it).
    d.tap(ui::key::Z, true);
    d.frames(1);
    ASSERT_EQ(d.model().entry(0).spec.joints.size(), 1u);
    lecture().basisPanel().setParameter(0.5);  // the first segment's middle, exactly
    d.frames(1);
    ASSERT_TRUE(d.chooseMenu("Lecture/Subdivide at t"));
    d.frames(1);
    ASSERT_EQ(d.model().entry(0).spec.joints,
              (std::vector<core::JointMode>{core::JointMode::Mirrored, core::JointMode::Aligned}));
    EXPECT_NE(d.editor().statusMessage().find("the mirrored (C1) joint beside it is aligned (G1) now"), std::string::npos)
        << d.editor().statusMessage();
}

// At t = t0 every level of the construction collapses onto P0 (at a joint, onto the joint):
// turned on there, it moves t to the middle of the segment nearest the domain's middle, so that
// there is something to see; a t the user chose inside stays.
TEST_F(LectureTest, ConstructionTurnedOnAtAnEndOfTheDomainStartsAtItsMiddle) {
    const core::Interval dom = d.model().curve(0).domain();
    ASSERT_EQ(lecture().parameter(), dom.t0);
    ASSERT_TRUE(d.chooseMenu("Lecture/Construction at t"));
    // Not the domain's middle, a joint here, where every level collapses onto one point: the
    // middle of the segment nearest it.
    const core::Curve& arch = d.model().curve(0);
    const std::vector<double> joints = arch.joints();
    ASSERT_NE(std::find(joints.begin(), joints.end(), 0.5 * (dom.t0 + dom.t1)), joints.end());
    const core::Interval segment = arch.segmentInterval(arch.segmentAt(lecture().parameter()));
    EXPECT_DOUBLE_EQ(lecture().parameter(), 0.5 * (segment.t0 + segment.t1));
    EXPECT_LT(std::abs(lecture().parameter() - 0.5 * (dom.t0 + dom.t1)), segment.t1 - segment.t0);
    ASSERT_TRUE(d.chooseMenu("Lecture/Construction at t"));
    d.drag(plotPoint(0.5, dom), plotPoint(0.3, dom));
    const double chosen = lecture().parameter();
    ASSERT_TRUE(d.chooseMenu("Lecture/Construction at t"));
    EXPECT_EQ(lecture().parameter(), chosen);
}

TEST_F(LectureTest, DeCasteljauOfAQuarticBezierAtADraggedT) {
    // One Bézier of degree 4: de Casteljau's levels of 5, 4, 3, 2 and 1 points, the last on the curve.
    model::Document doc;
    model::CurveEntry e;
    e.name = "quartic";
    e.spec.type = core::CurveType::Bezier;
    e.spec.degree = 4;
    e.spec.points = {{0, 0}, {80, 260}, {260, 300}, {420, 40}, {520, 200}};
    doc.curves.push_back(e);
    d.load(doc);
    const core::Interval dom = d.model().curve(0).domain();
    d.drag(plotPoint(0.1, dom), plotPoint(0.35, dom));
    ASSERT_TRUE(d.chooseMenu("Lecture/Construction at t"));
    d.moveTo(kAway);
    d.frames(2);
    const double t = lecture().parameter();
    EXPECT_NEAR(t, 0.35, 0.02) << "t follows the drag in the basis panel";
    const core::Construction c = core::constructionAt(d.model().curve(0), t);
    ASSERT_EQ(c.levels.size(), 5u);
    for (std::size_t level = 0; level < c.levels.size(); ++level) EXPECT_EQ(c.levels[level].size(), 5 - level);
    EXPECT_NEAR(glm::length(c.levels[4][0] - d.model().curve(0).point(t)), 0.0, 1e-9);
    const render::Image shot = d.capture();
    // The middle of a level-1 chord is drawn in the construction's colour, not the background.
    const Vec2 mid = d.editor().camera().worldToScreen(0.5 * (c.levels[1][1] + c.levels[1][2]));
    EXPECT_GT(distanceTo(shot, mid, 0x1b1e24), 40) << "a level-1 line at " << mid.x << "," << mid.y;
    EXPECT_TRUE(matchesGolden("lecture", "construction_bezier_quartic", shot));
}

TEST_F(LectureTest, TheMarkerOnTheCurveCanBeDraggedAlongIt) {
    const core::Curve& c = d.model().curve(0);
    d.drag(plotPoint(0.2, c.domain()), plotPoint(0.6, c.domain()));
    const double t0 = lecture().parameter();
    const auto& cam = d.editor().camera();
    const Vec2 from = rounded(cam.worldToScreen(c.point(t0)));
    const Vec2 to = rounded(cam.worldToScreen(c.point(1.4)));
    const std::vector<Vec2> points = d.model().entry(0).spec.points;
    d.drag(from, to, 12);
    EXPECT_NEAR(lecture().parameter(), 1.4, 0.02) << "t follows the nearest curve point to the mouse";
    EXPECT_EQ(d.model().entry(0).spec.points, points) << "sliding the marker edits nothing";
    EXPECT_EQ(d.model().history().undoCount(), 0u);
}

TEST_F(LectureTest, TheMarkerNextToAControlPointIsStillAHandleAndThePointIsToo) {
    // t where the marker sits about 11 px from the nearest point, Pk: the old marker (a 14 px
    // handle that stood down for any control within 14 px) could not be dragged there.
    const core::Curve& c = d.model().curve(0);
    const auto& cam = d.editor().camera();
    double t = c.domain().t0;
    std::size_t k = 0;
    for (double s = c.domain().t0 + 1e-4; s <= c.domain().t1 && t == c.domain().t0; s += 1e-4) {
        double gap = HUGE_VAL;
        for (std::size_t i = 0; i < c.points().size(); ++i) {
            const double g = glm::length(cam.worldToScreen(c.point(s)) - cam.worldToScreen(c.points()[i]));
            if (g < gap) gap = g, k = i;
        }
        if (gap > 10.5 && gap < 11.5) t = s;
    }
    ASSERT_GT(t, c.domain().t0) << "the curve passes about 11 px from a point";
    const Vec2 pk = cam.worldToScreen(c.points()[k]);
    lecture().basisPanel().setParameter(t);
    d.frames(2);
    const std::vector<Vec2> points = d.model().entry(0).spec.points;
    const Vec2 marker = cam.worldToScreen(c.point(t));
    // Pressed on the marker's own side: t slides and nothing is edited.
    d.drag(rounded(marker + 0.2 * (marker - pk)), rounded(cam.worldToScreen(c.point(1.4))), 12);
    EXPECT_NEAR(lecture().parameter(), 1.4, 0.02) << "t follows the mouse from a marker 11 px from P" << k;
    EXPECT_EQ(d.model().entry(0).spec.points, points) << "sliding the marker edits nothing";
    // Put back; pressed on Pk itself: the point moves, t stays.
    lecture().basisPanel().setParameter(t);
    d.frames(2);
    d.drag(rounded(pk), rounded(pk + Vec2(0, -30)), 6);
    EXPECT_DOUBLE_EQ(lecture().parameter(), t) << "a press on the point is the point's";
    EXPECT_NE(d.model().entry(0).spec.points[k], points[k]) << "P" << k << " was dragged";
}

// ---- item 12: knot insertion and degree elevation ----------------------------------------------

TEST_F(LectureTest, KnotInsertionAndDegreeElevationFromTheMenuLeaveTheCurveUnchanged) {
    const core::Curve before = d.model().curve(0);
    const core::Interval dom = before.domain();
    d.drag(plotPoint(0.1, dom), plotPoint(1.3, dom));
    ASSERT_TRUE(d.chooseMenu("Lecture/Insert knot at t"));
    EXPECT_EQ(d.model().curve(0).knots().size(), before.knots().size() + 1);
    ASSERT_TRUE(d.chooseMenu("Lecture/Elevate degree"));
    EXPECT_EQ(d.model().curve(0).degree(), 4);
    for (int k = 0; k <= 20; ++k) {
        const double t = dom.t0 + dom.length() * k / 20.0;
        const Vec2 a = before.point(t), b = d.model().curve(0).point(t);
        EXPECT_NEAR(a.x, b.x, 1e-9);
        EXPECT_NEAR(a.y, b.y, 1e-9);
    }
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("lecture", "knot_and_elevation", d.capture()));
}

// ---- item 2: seeing the basis functions -------------------------------------------------------

TEST_F(LectureTest, SeeingTheBasisFunctionsMakesTheCurveTraceTheLiftedPointsFunction) {
    d.click(rounded(d.screenOf(0, pointRef(2))));
    ASSERT_TRUE(d.chooseMenu("Lecture/Seeing the basis functions"));
    const core::Curve& c = d.model().curve(0);
    const core::CurveSpec& spec = c.spec();
    // Every control but P2 lies on one line y = y0; P2 is lifted by h above it.
    const double y0 = spec.points[0].y;
    const double h = spec.points[2].y - y0;
    ASSERT_GT(h, 0.0);
    for (int k = 0; k <= 16; ++k) {
        const double t = c.domain().t0 + c.domain().length() * k / 16.0;
        EXPECT_NEAR(c.point(t).y, y0 + h * c.basis(t)[2], 1e-9) << "t = " << t;
    }
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("lecture", "seeing_basis_p2", d.capture()));
    // Again on the same state: nothing moves and no step is added; it says what to do instead.
    const core::CurveSpec demo = d.model().entry(0).spec;
    const std::size_t steps = d.model().history().undoCount();
    ASSERT_TRUE(d.chooseMenu("Lecture/Seeing the basis functions"));
    EXPECT_TRUE(model::sameSpec(d.model().entry(0).spec, demo));
    EXPECT_EQ(d.model().history().undoCount(), steps);
    EXPECT_NE(lecture().message().find("already"), std::string::npos) << lecture().message();
    // Another point lifted on the same line: only the lifted control changes places.
    d.click(rounded(d.screenOf(0, pointRef(3))));
    ASSERT_TRUE(d.chooseMenu("Lecture/Seeing the basis functions"));
    const core::CurveSpec& p3 = d.model().entry(0).spec;
    for (std::size_t i = 0; i < p3.points.size(); ++i) {
        if (i == 2) EXPECT_EQ(p3.points[i].y, y0) << "P2 back on the line";
        else if (i == 3) EXPECT_EQ(p3.points[i].y, y0 + h) << "P3 lifted as high";
        else EXPECT_EQ(p3.points[i], demo.points[i]) << "P" << i << " stays";
    }
    d.tap(ui::key::Z, true);
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().entry(0).spec.points[2], (Vec2{300, 200})) << "an undo step each brings the arch back";
}

// ---- item 7: conversion -----------------------------------------------------------------------

TEST_F(LectureTest, ConvertCatmullRomToBezierKeepsTheCurveAndShowsTheControls) {
    ASSERT_TRUE(d.clickItem("Inspector/Curves/wave"));
    const core::Curve before = d.model().curve(1);
    ASSERT_TRUE(d.chooseMenu(std::string("Lecture/Convert to/") + ui::typeLabel(core::CurveType::Bezier)));
    ASSERT_EQ(d.model().curve(1).type(), core::CurveType::Bezier) << lecture().message();
    EXPECT_EQ(d.model().curve(1).points().size(), 3 * before.segmentCount() + 1);
    for (int k = 0; k <= 16; ++k) {
        const double t = before.domain().length() * k / 16.0;
        const Vec2 a = before.point(t), b = d.model().curve(1).point(t);
        EXPECT_NEAR(a.x, b.x, 1e-9);
        EXPECT_NEAR(a.y, b.y, 1e-9);
    }
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("lecture", "convert_catmull_rom_to_bezier", d.capture()));
    d.tap(ui::key::Z, true);
    ASSERT_EQ(d.model().curve(1).type(), core::CurveType::CatmullRom);
    ASSERT_TRUE(d.chooseMenu("Lecture/Equivalent Bezier controls"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("lecture", "equivalent_bezier_catmull_rom", d.capture()));
}

// "Seeing the basis functions" is off for a closed curve, with the reason (it was on, and
// refused when chosen).
TEST_F(LectureTest, TheBasisDemoIsOffForAClosedCurveWithTheReason) {
    ASSERT_TRUE(d.clickItem("Inspector/Curves/wave"));
    EXPECT_EQ(lecture().basisDemoRefusal(), "");
    ASSERT_TRUE(d.model().setClosed(1, true).ok());
    d.frames(1);
    EXPECT_NE(lecture().basisDemoRefusal().find("closed"), std::string::npos) << lecture().basisDemoRefusal();
    const std::size_t undoBefore = d.model().history().undoCount();
    const std::vector<Vec2> before = d.model().entry(1).spec.points;
    EXPECT_TRUE(d.chooseMenu("Lecture/Seeing the basis functions"));
    d.frames(2);
    EXPECT_EQ(d.model().entry(1).spec.points, before) << "choosing it changes nothing";
    EXPECT_EQ(d.model().history().undoCount(), undoBefore);
}

// A clamped B-spline converted to Bézier and back has its clamped knots again, and the
// inspector says so: it said "explicit" for the same knot vector.
TEST_F(LectureTest, ABSplineConvertedToBezierAndBackIsClampedAgain) {
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    const core::CurveSpec original = d.model().entry(0).spec;
    ASSERT_EQ(original.knotKind, core::KnotKind::Clamped);
    ASSERT_TRUE(d.chooseMenu(std::string("Lecture/Convert to/") + ui::typeLabel(core::CurveType::Bezier)));
    ASSERT_EQ(d.model().entry(0).spec.type, core::CurveType::Bezier) << lecture().message();
    ASSERT_TRUE(d.chooseMenu(std::string("Lecture/Convert to/") + ui::typeLabel(core::CurveType::BSpline)));
    const core::CurveSpec& back = d.model().entry(0).spec;
    ASSERT_EQ(back.type, core::CurveType::BSpline) << lecture().message();
    EXPECT_EQ(back.knotKind, core::KnotKind::Clamped);
    EXPECT_TRUE(back.knots.empty());
    ASSERT_EQ(back.points.size(), original.points.size());
    for (std::size_t i = 0; i < back.points.size(); ++i) {
        EXPECT_NEAR(back.points[i].x, original.points[i].x, 1e-9) << i;
        EXPECT_NEAR(back.points[i].y, original.points[i].y, 1e-9) << i;
    }
}

TEST_F(LectureTest, ConvertThroughEveryExactFamilyTracesTheSameCurve) {
    // Catmull-Rom -> Hermite -> Bézier -> B-spline, each through the menu, each exactly the same
    // point set (every sample of the original within 1e-9 of the converted curve); one undo each.
    // The marker at t = 1.37 stays on its point through every conversion, although the
    // parameter it has there changes (core::followParameter).
    ASSERT_TRUE(d.clickItem("Inspector/Curves/wave"));
    const core::Curve original = d.model().curve(1);
    lecture().basisPanel().setParameter(1.37);
    const Vec2 marked = original.point(1.37);
    std::size_t steps = 0;
    for (core::CurveType type : {core::CurveType::Hermite, core::CurveType::Bezier, core::CurveType::BSpline}) {
        SCOPED_TRACE(ui::typeLabel(type));
        ASSERT_TRUE(d.chooseMenu(std::string("Lecture/Convert to/") + ui::typeLabel(type)));
        ASSERT_EQ(d.model().curve(1).type(), type) << lecture().message();
        EXPECT_EQ(d.model().history().undoCount(), ++steps);
        for (int k = 0; k <= 40; ++k) {
            const double t = original.domain().t0 + original.domain().length() * k / 40.0;
            const auto nearest = core::nearestPoint(d.model().curve(1), original.point(t));
            ASSERT_TRUE(nearest);
            EXPECT_LT(nearest->distance, 1e-9) << "t = " << t;
        }
        EXPECT_LT(glm::length(d.model().curve(1).point(lecture().parameter()) - marked), 1e-9)
            << "the marker moved to t = " << lecture().parameter();
    }
    // The knots carry the continuity: a C1 curve's joints need double knots, not the triple ones
    // of its Bézier segments (a joint where it happens to be C2 needs one).
    const core::Curve& bspline = d.model().curve(1);
    for (const double joint : bspline.joints()) EXPECT_LE(core::knotMultiplicity(bspline.knots(), joint), 2) << joint;
    EXPECT_LT(bspline.points().size(), 3 * bspline.segmentCount() + 1);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("lecture", "convert_to_bspline", d.capture()));
    // On to a NURBS: the same knots and points, every weight 1. A polyline it is not (degree 3):
    // that item is off, with the reason.
    const core::CurveSpec asBSpline = d.model().entry(1).spec;
    ASSERT_TRUE(d.chooseMenu(std::string("Lecture/Convert to/") + ui::typeLabel(core::CurveType::Nurbs)));
    ASSERT_EQ(d.model().curve(1).type(), core::CurveType::Nurbs) << lecture().message();
    ++steps;
    EXPECT_EQ(d.model().entry(1).spec.points, asBSpline.points);
    EXPECT_EQ(d.model().entry(1).spec.weights, std::vector<double>(asBSpline.points.size(), 1.0));
    EXPECT_EQ(d.model().curve(1).knots(), core::Curve(*core::makeCurve(asBSpline)).knots());
    EXPECT_NE(lecture().conversionRefusal(core::CurveType::Polyline).find("degree 1"), std::string::npos)
        << lecture().conversionRefusal(core::CurveType::Polyline);
    for (std::size_t i = 0; i < steps; ++i) d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(1).type(), core::CurveType::CatmullRom);
    EXPECT_EQ(d.model().curve(1).points(), original.points());
}

// ---- items 4-6: continuity, comb, local control, hulls -----------------------------------------

TEST_F(LectureTest, ContinuityBadgesAndCurvatureComb) {
    ASSERT_TRUE(d.chooseMenu("Lecture/Continuity badges"));
    ASSERT_TRUE(d.chooseMenu("Lecture/Curvature comb"));
    EXPECT_TRUE(lecture().options().continuity);
    EXPECT_TRUE(lecture().options().comb);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("lecture", "continuity_comb", d.capture()));

    // A composite Bézier with a smooth joint and a corner: two different badges, a comb jump.
    d.load(cubicBezierDocument("joints", {{0, 0}, {60, 120}, {140, 120}, {200, 60}, {260, 0}, {320, 40}, {380, 140},
                                          {420, 40}, {480, 40}, {520, 120}}));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(lecture().options().continuity) << "the options outlive the document";
    EXPECT_TRUE(matchesGolden("lecture", "continuity_bezier_joints", d.capture()));
    // The badges: the first joint C1 with its jump of p'', the second a corner with its jump of p'.
    const auto joints = core::analyzeContinuity(d.model().curve(0));
    ASSERT_EQ(joints.size(), 2u);
    const std::string smooth = ui::LectureTools::badgeText(joints[0]), corner = ui::LectureTools::badgeText(joints[1]);
    EXPECT_EQ(smooth.rfind("C1", 0), 0u) << smooth;
    EXPECT_NE(smooth.find(": p'' jumps by "), std::string::npos) << smooth;
    EXPECT_EQ(corner.rfind("C0", 0), 0u) << corner;
    EXPECT_NE(corner.find(": p' jumps by "), std::string::npos) << corner;

    // Hovered, a badge says what it means in words (its tooltip, ImGui's window of its own).
    const auto badge = d.editor().locator().find("Canvas/badge 1");
    ASSERT_TRUE(badge);
    d.moveTo(rounded({badge->center().x, badge->center().y}));
    d.frames(2);
    EXPECT_TRUE(d.shownTooltip().has_value()) << "over the corner's badge";
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_FALSE(d.shownTooltip().has_value());
    // Anywhere on the canvas (hovering was clipped to ImGui's fallback window, a corner of the
    // screen), and not while a button is held over it.
    d.drag({300, 300}, {450, 380}, 5, 2);  // a middle-button pan
    d.frames(1);
    const auto panned = d.editor().locator().find("Canvas/badge 1");
    ASSERT_TRUE(panned);
    ASSERT_GT(panned->min.x, 456.0f) << "beyond the corner that hovering was clipped to";
    d.moveTo(rounded({panned->center().x, panned->center().y}));
    d.frames(2);
    EXPECT_TRUE(d.shownTooltip().has_value()) << "over the panned badge at " << panned->min.x << ", " << panned->min.y;
    d.press(2);
    d.frames(2);
    EXPECT_FALSE(d.shownTooltip().has_value()) << "a button held (a pan going over it)";
    d.release(2);
}

// A badge covers neither branch at its joint: at a corner whose leaving branch runs up and to the
// right, where a badge put at a fixed place up and to the right of the joint lay on it, and at a
// smooth joint, with and without the comb.
TEST_F(LectureTest, ContinuityBadgesKeepOffTheCurve) {
    d.load(cubicBezierDocument("corner", {{0, 0}, {100, 0}, {200, 0}, {300, 0}, {350, 50}, {400, 100}, {450, 150},
                                          {500, 200}, {550, 250}, {650, 250}}));
    ASSERT_TRUE(d.chooseMenu("Lecture/Continuity badges"));
    const core::Curve& curve = d.model().curve(0);
    ASSERT_EQ(core::analyzeContinuity(curve).size(), 2u);
    for (bool comb : {false, true}) {
        SCOPED_TRACE(comb ? "with the comb" : "without the comb");
        lecture().options().comb = comb;
        d.moveTo(kAway);
        d.frames(2);
        for (int k = 0; k < 2; ++k) {
            const auto box = d.editor().locator().find("Canvas/badge " + std::to_string(k));
            ASSERT_TRUE(box) << "badge " << k;
            int inside = 0;
            for (int i = 0; i <= 4000; ++i) {
                const Vec2 s = d.editor().camera().worldToScreen(curve.point(curve.domain().length() * i / 4000.0));
                inside += s.x > box->min.x - 2 && s.x < box->max.x + 2 && s.y > box->min.y - 2 && s.y < box->max.y + 2;
            }
            EXPECT_EQ(inside, 0) << "badge " << k << " at " << box->min.x << "," << box->min.y;
        }
    }
}

// Joints close together: each badge finds a place of its own, over no control point and no
// other badge, and a leader ties a badge that had to move away to its joint.
TEST_F(LectureTest, CrowdedBadgesCoverNeitherEachOtherNorThePoints) {
    // Short cubic segments with corners and smooth joints mixed, 50-60 units apart, then one long
    // one: fitted to the view, the short ones' joints are a few badge heights apart.
    d.load(cubicBezierDocument("zigzag", {{0, 0}, {20, 40}, {40, 40}, {60, 0}, {80, -40}, {100, -40}, {120, 0},
                                          {130, 40}, {150, 40}, {170, 0}, {190, -40}, {200, -40}, {220, 0},
                                          {500, 0}, {800, 0}, {1000, 0}}));
    ASSERT_TRUE(d.chooseMenu("Lecture/Continuity badges"));
    d.moveTo(kAway);
    d.frames(2);
    const core::Curve& curve = d.model().curve(0);
    const std::size_t n = core::analyzeContinuity(curve).size();
    ASSERT_EQ(n, 4u);
    std::vector<ui::ItemRect> boxes;
    for (std::size_t k = 0; k < n; ++k) {
        const auto box = d.editor().locator().find("Canvas/badge " + std::to_string(k));
        ASSERT_TRUE(box) << "badge " << k;
        boxes.push_back(*box);
    }
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            const bool overlap = boxes[a].min.x < boxes[b].max.x && boxes[b].min.x < boxes[a].max.x &&
                                 boxes[a].min.y < boxes[b].max.y && boxes[b].min.y < boxes[a].max.y;
            EXPECT_FALSE(overlap) << "badges " << a << " and " << b;
        }
        for (std::size_t i = 0; i < curve.points().size(); ++i) {
            const Vec2 p = d.editor().camera().worldToScreen(curve.points()[i]);
            const bool covered = p.x > boxes[a].min.x - 6 && p.x < boxes[a].max.x + 6 && p.y > boxes[a].min.y - 6 &&
                                 p.y < boxes[a].max.y + 6;
            EXPECT_FALSE(covered) << "badge " << a << " covers P" << i;
        }
    }
    EXPECT_TRUE(matchesGolden("lecture", "badges_crowded", d.capture()));
}

TEST_F(LectureTest, ASelectedOrDraggedPointTintsOnlyItsSupport) {
    // P0 of the clamped cubic arch reaches only the span [0, 1].
    const core::Curve& c = d.model().curve(0);
    ASSERT_EQ(c.supportSegments(0), (std::vector<std::size_t>{0}));
    const Vec2 start = rounded(d.screenOf(0, pointRef(0)));
    d.moveTo(start);
    d.press();
    d.moveTo(start + Vec2(0, 6));
    d.moveTo(start + Vec2(0, 12));
    d.frames(1);
    ASSERT_TRUE(d.editor().canvas().dragging());
    const render::Image shot = d.capture();
    // 4 px beside the curve (inside the 10 px tint, outside the 2 px line): tinted in the
    // support, plain background elsewhere.
    auto beside = [&](double t) {
        const core::Curve& now = d.model().curve(0);
        const Vec2 p = d.editor().camera().worldToScreen(now.point(t));
        const Vec2 tangent = glm::normalize(d.editor().camera().worldToScreen(now.point(t + 1e-3)) - p);
        return p + 4.0 * Vec2(-tangent.y, tangent.x);
    };
    EXPECT_GT(distanceTo(shot, beside(0.5), 0x1b1e24), 30) << "inside the support";
    EXPECT_LE(distanceTo(shot, beside(1.6), 0x1b1e24), 20) << "outside the support";
    EXPECT_TRUE(matchesGolden("lecture", "support_tint_drag", shot));
    const int dragTint = distanceTo(shot, beside(0.5), 0x1b1e24);
    d.release();

    // Selected, no longer dragged: the same support, fainter (what moving it would change).
    d.moveTo(kAway);
    d.frames(2);
    const render::Image selected = d.capture();
    ASSERT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(0)}));
    const int selectedTint = distanceTo(selected, beside(0.5), 0x1b1e24);
    EXPECT_LT(selectedTint, dragTint) << "fainter than while dragged";
    EXPECT_LE(distanceTo(selected, beside(1.6), 0x1b1e24), 20) << "outside the support";
    d.tap(ui::key::Escape);
    d.frames(1);
    const int untinted = distanceTo(d.capture(), beside(0.5), 0x1b1e24);
    EXPECT_GT(selectedTint, untinted + 10) << "the selected point's support is tinted";
    ASSERT_TRUE(d.model().selection().controls.empty());
}

TEST_F(LectureTest, SegmentHullsAndTheCatmullRomHullExit) {
    // A peak: between the two top points the Catmull-Rom bulges over the hull's top edge.
    model::Document doc;
    model::CurveEntry peak;
    peak.name = "peak";
    peak.spec.type = core::CurveType::CatmullRom;
    peak.spec.endTangents = core::EndTangents::Zero;
    peak.spec.points = {{0, 0}, {150, 220}, {260, 220}, {420, 0}};
    doc.curves.push_back(peak);
    d.load(doc);
    ASSERT_TRUE(d.chooseMenu("Lecture/Segment hulls (and overshoot)"));
    EXPECT_TRUE(lecture().options().segmentHulls);
    d.moveTo(kAway);
    d.frames(2);
    const core::HullContainment h = core::checkCurveInHull(d.model().curve(0), 1e-6);
    ASSERT_TRUE(h.firstExitT) << "this Catmull-Rom overshoots the hull of its points";
    // The overshoot: the farthest curve point outside the hull, ringed in its own red and tied
    // to the hull point nearest to it by a line (its length is the distance the label gives).
    const auto& over = lecture().hullOvershoot();
    ASSERT_TRUE(over);
    EXPECT_DOUBLE_EQ(over->distance, h.maxOutsideDistance);
    EXPECT_NEAR(glm::length(over->point - over->onHull), h.maxOutsideDistance, 1e-9);
    EXPECT_GT(over->point.y, 220.0) << "over the top edge, between the two top points";
    const render::Image shot = d.capture();
    const auto& cam = d.editor().camera();
    const Vec2 ring = cam.worldToScreen(over->point);
    EXPECT_LE(distanceTo(shot, ring + Vec2(0, 7), ui::LectureTools::kHullExitColour), 30)
        << "ring at " << ring.x << "," << ring.y;
    const Vec2 gap = cam.worldToScreen(0.5 * (over->point + over->onHull));
    ASSERT_GT(glm::length(ring - cam.worldToScreen(over->onHull)), 20.0) << "a gap that shows beyond the ring";
    EXPECT_LE(distanceTo(shot, gap, ui::LectureTools::kHullExitColour), 40) << "the gap's line";
    // With the hulls off there is nothing to find.
    ASSERT_TRUE(d.chooseMenu("Lecture/Segment hulls (and overshoot)"));
    d.frames(1);
    EXPECT_FALSE(lecture().hullOvershoot());
    ASSERT_TRUE(d.chooseMenu("Lecture/Segment hulls (and overshoot)"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("lecture", "segment_hulls_catmull_rom", shot));
}

// ---- item 10: tessellation view -----------------------------------------------------------------

TEST_F(LectureTest, TessellationViewCountsBothMethodsAndFollowsTheToleranceSlider) {
    // Uniform steps are a choice of the flattening view: off (and so unchanged) without it.
    EXPECT_TRUE(d.chooseMenu("Lecture/Uniform steps (forward differencing)"));
    d.tap(ui::key::Escape);
    d.frames(1);
    EXPECT_FALSE(lecture().options().uniform);
    ASSERT_TRUE(d.chooseMenu("Lecture/Flattening: adaptive vs uniform"));
    d.moveTo(kAway);
    d.frames(2);
    const std::size_t adaptive = lecture().adaptiveChords(), uniform = lecture().uniformChords();
    EXPECT_GT(adaptive, 2u);
    EXPECT_GE(uniform, adaptive) << "uniform steps need at least as many chords for the same tolerance";
    // A click on the slider (log scale 0.05..16 px) sets a coarser tolerance: fewer chords.
    ASSERT_TRUE(d.chooseMenu("Lecture/Tolerance (px)"));
    d.tap(ui::key::Escape);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_GT(lecture().options().tolerancePx, 0.5f);
    EXPECT_LT(lecture().adaptiveChords(), adaptive);
    EXPECT_LT(lecture().uniformChords(), uniform);
    ASSERT_TRUE(d.chooseMenu("Lecture/Uniform steps (forward differencing)"));
    EXPECT_TRUE(lecture().options().uniform);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("lecture", "tessellation_uniform", d.capture()));

    // The polylines are kept between frames, and made again after an edit: the counts are those
    // of the curve as it is now (a point pulled far out needs more chords).
    const double shownTol = lecture().flatteningToleranceUnits();
    ASSERT_TRUE(d.model().moveControls(0, {model::pointRef(1)}, Vec2(0.0, 400.0)).ok());
    d.frames(2);
    const core::Curve& edited = d.model().curve(0);
    auto fresh = core::flatten(edited, shownTol);
    ASSERT_TRUE(fresh.ok());
    EXPECT_EQ(lecture().adaptiveChords(), fresh->points.size() - 1);
    EXPECT_EQ(lecture().uniformChords(), edited.segmentCount() * ui::LectureTools::uniformSteps(edited, shownTol));
    ASSERT_TRUE(d.model().undo());
    d.frames(2);

    // The uniform step count keeps every chord within the tolerance (checked at chord middles).
    const core::Curve& c = d.model().curve(0);
    const double tol = 0.5;
    const std::size_t steps = ui::LectureTools::uniformSteps(c, tol);
    for (std::size_t k = 0; k < c.segmentCount(); ++k) {
        const core::Interval seg = c.segmentInterval(k);
        for (std::size_t j = 0; j < steps; ++j) {
            const double a = seg.t0 + seg.length() * j / steps, b = seg.t0 + seg.length() * (j + 1) / steps;
            const Vec2 mid = 0.5 * (c.point(a) + c.point(b));
            EXPECT_LE(glm::length(c.point(0.5 * (a + b)) - mid), tol);
        }
    }
}

TEST_F(LectureTest, TheStatusBarShowsBothTessellationCountsLiveWithTheSlider) {
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_FALSE(d.editor().statusInfo().tessellation) << "only while the tessellation view is on";
    ASSERT_TRUE(d.chooseMenu("Lecture/Flattening: adaptive vs uniform"));
    d.moveTo(kAway);
    d.frames(2);
    const auto& shown = d.editor().statusInfo().tessellation;
    ASSERT_TRUE(shown);
    const std::size_t adaptive = lecture().adaptiveChords(), uniform = lecture().uniformChords();
    EXPECT_GT(adaptive, 2u);
    EXPECT_EQ(shown->adaptive, adaptive);
    EXPECT_EQ(shown->uniform, uniform);
    EXPECT_FALSE(shown->uniformShown);
    EXPECT_FLOAT_EQ(shown->tolerancePx, lecture().options().tolerancePx);
    // The bar is the last frame-height strip of the window.
    const render::Image shot = d.capture();
    const int barTop = static_cast<int>(std::floor(d.editor().canvasRect().max.y + d.editor().basisPanelHeight()));
    const render::Image bar = rows(shot, barTop, shot.height);
    EXPECT_TRUE(matchesGolden("lecture", "status_tessellation", bar));

    // The tolerance slider (a click at its middle: coarser) changes both counts in the bar.
    ASSERT_TRUE(d.chooseMenu("Lecture/Tolerance (px)"));
    d.tap(ui::key::Escape);
    d.moveTo(kAway);
    d.frames(2);
    ASSERT_TRUE(shown);
    EXPECT_LT(shown->adaptive, adaptive);
    EXPECT_LT(shown->uniform, uniform);
    EXPECT_EQ(shown->adaptive, lecture().adaptiveChords());
    EXPECT_EQ(shown->uniform, lecture().uniformChords());
    EXPECT_FLOAT_EQ(shown->tolerancePx, lecture().options().tolerancePx);
    EXPECT_NE(rows(d.capture(), barTop, shot.height).rgba, bar.rgba) << "the bar's numbers changed on screen";
    ASSERT_TRUE(d.chooseMenu("Lecture/Uniform steps (forward differencing)"));
    d.moveTo(kAway);
    d.frames(2);
    ASSERT_TRUE(shown);
    EXPECT_TRUE(shown->uniformShown);
    ASSERT_TRUE(d.chooseMenu("Lecture/Flattening: adaptive vs uniform"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_FALSE(d.editor().statusInfo().tessellation);
}

// ---- item 9: the knot ruler ---------------------------------------------------------------------

// The ruler shares the plot's x axis: each knot's tick is under the plot's knot line. An
// unclamped vector's knots outside the domain fit in the row beyond the domain's ends, in order.
TEST_F(LectureTest, TheRulersTicksAreUnderThePlotsKnotLines) {
    const ui::KnotRuler& ruler = lecture().basisPanel().ruler();
    const auto row = d.editor().locator().find("Basis/knot ruler");
    ASSERT_TRUE(row);
    auto expectAligned = [&] {
        const core::Curve& c = d.model().curve(0);
        const core::Interval dom = c.domain();
        for (double k : c.knots()) {
            if (k >= dom.t0 && k <= dom.t1) {
                EXPECT_NEAR(ruler.xOf(k), plotX(k, dom), 0.01) << "knot " << k;
            }
        }
        float last = -1e9f;
        for (double k : c.knots()) {
            const float x = ruler.xOf(k);
            EXPECT_GE(x, row->min.x) << "knot " << k;
            EXPECT_LE(x, row->max.x) << "knot " << k;
            EXPECT_GE(x, last) << "in order: knot " << k;
            EXPECT_NEAR(ruler.uOf(x), k, 1e-4 * dom.length()) << "and back: knot " << k;
            last = x;
        }
    };
    expectAligned();
    ASSERT_TRUE(d.clickItem("Basis/Uniform"));
    d.moveTo(kAway);
    d.frames(2);
    ASSERT_EQ(d.model().curve(0).knots().front(), 0.0);
    ASSERT_GT(d.model().curve(0).domain().t0, 0.0) << "knots outside the domain";
    expectAligned();
    // Those beyond the domain's end have the room those before its start have: equal steps on
    // both sides, wide enough to tell the dots apart (they were 2.7 px on the right, 8.7 on the left).
    const std::vector<double>& k = d.model().curve(0).knots();
    ASSERT_EQ(k, (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
    for (int i = 0; i < 3; ++i) {
        const float before = ruler.xOf(k[i + 1]) - ruler.xOf(k[i]);
        const float beyond = ruler.xOf(k[8 - i]) - ruler.xOf(k[7 - i]);
        EXPECT_NEAR(beyond, before, 0.01f) << "step " << i;
        EXPECT_GE(beyond, 6.0f) << "step " << i;
    }
    EXPECT_EQ(lecture().basisPanel().plotMarginRight(), ui::BasisPanel::kMarginLeft);
}

TEST_F(LectureTest, TheRulersPresetsSetUniformAndClampedKnotsAsOneUndoStepEach) {
    const std::vector<double> clamped = d.model().curve(0).knots();
    ASSERT_EQ(clamped, (std::vector<double>{0, 0, 0, 0, 1, 2, 2, 2, 2}));
    const Vec2 p0 = d.model().entry(0).spec.points.front();
    ASSERT_TRUE(d.clickItem("Basis/Uniform"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).spec.knotKind, core::KnotKind::Uniform) << lecture().message();
    EXPECT_EQ(d.model().curve(0).knots(), (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
    EXPECT_GT(glm::length(d.model().curve(0).point(d.model().curve(0).domain().t0) - p0), 1.0)
        << "uniform knots: the curve no longer starts at its first point";
    EXPECT_EQ(d.model().history().undoCount(), 1u);
    EXPECT_TRUE(matchesGolden("lecture", "knot_presets_uniform", d.capture()));

    // A knot dragged on the ruler makes the vector explicit; Clamped brings the standard one back.
    const ui::KnotRuler& ruler = lecture().basisPanel().ruler();
    const float y = std::round(ruler.lineY());
    d.drag({std::round(ruler.xOf(4.0)), y}, {std::round(ruler.xOf(4.4)), y});
    ASSERT_EQ(d.model().entry(0).spec.knotKind, core::KnotKind::Explicit);
    const std::vector<double> dragged = d.model().curve(0).knots();
    ASSERT_EQ(d.model().history().undoCount(), 2u);
    ASSERT_TRUE(d.clickItem("Basis/Clamped"));
    d.frames(1);
    EXPECT_EQ(d.model().entry(0).spec.knotKind, core::KnotKind::Clamped);
    EXPECT_EQ(d.model().curve(0).knots(), clamped);
    EXPECT_LT(glm::length(d.model().curve(0).point(0.0) - p0), 1e-12) << "clamped: it starts at its first point";
    EXPECT_EQ(d.model().history().undoCount(), 3u);
    // Clamped again changes nothing and adds no step.
    ASSERT_TRUE(d.clickItem("Basis/Clamped"));
    d.frames(1);
    EXPECT_EQ(d.model().history().undoCount(), 3u);

    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(0).knots(), dragged);
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().entry(0).spec.knotKind, core::KnotKind::Uniform);
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(0).knots(), clamped);
    EXPECT_EQ(d.model().entry(0).spec.knotKind, core::KnotKind::Clamped);
}


// A knot dragged up to a clamped end shares the end stack's pixel: a press there grabs the inner
// knot, which can move, not the end.
TEST_F(LectureTest, AKnotNextToTheEndStackIsGrabbedBeforeTheStack) {
    ASSERT_TRUE(d.model().setKnots(0, core::KnotKind::Explicit, {0, 0, 0, 0, 1.998, 2, 2, 2, 2}).ok());
    d.frames(2);
    const ui::KnotRuler& ruler = lecture().basisPanel().ruler();
    ASSERT_LT(std::abs(ruler.xOf(1.998) - ruler.xOf(2.0)), 1.0f) << "the same pixel";
    const float y = std::round(ruler.lineY());
    const Vec2 at{std::round(ruler.xOf(2.0)), y};
    d.drag(at, at - Vec2(40, 0));
    const std::vector<double>& knots = d.model().curve(0).knots();
    ASSERT_EQ(knots.size(), 9u);
    EXPECT_LT(knots[4], 1.9) << "the inner knot moved";
    EXPECT_EQ(knots[5], 2.0);
    EXPECT_EQ(knots[8], 2.0) << "the end stayed";
}

// A ruler drag whose release the panel never sees (B hides the panel mid-drag) is dropped:
// no preview stays, and nothing is committed when the panel comes back.
TEST_F(LectureTest, ARulerDragIsDroppedWhenThePanelGoesAwayMidDrag) {
    const std::vector<double> before = d.model().curve(0).knots();
    const ui::KnotRuler& ruler = lecture().basisPanel().ruler();
    const float y = std::round(ruler.lineY());
    const Vec2 from{std::round(ruler.xOf(1.0)), y};
    d.moveTo(from);
    d.press();
    for (int i = 1; i <= 4; ++i) d.moveTo(from + Vec2(10.0 * i, 0.0));
    ASSERT_TRUE(ruler.preview());
    d.tap(ui::key::B);
    d.frames(2);
    EXPECT_FALSE(ruler.preview()) << "dropped with the panel";
    EXPECT_FALSE(lecture().previewing(false));
    d.release();
    d.tap(ui::key::B);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_FALSE(ruler.preview());
    EXPECT_EQ(d.model().curve(0).knots(), before);
}

TEST_F(LectureTest, DraggingAKnotOnTheRulerMovesItValidlyAsOneUndoStep) {
    const std::vector<double> before = d.model().curve(0).knots();
    ASSERT_EQ(before, (std::vector<double>{0, 0, 0, 0, 1, 2, 2, 2, 2}));
    const ui::KnotRuler& ruler = lecture().basisPanel().ruler();
    const float y = std::round(ruler.lineY());
    const Vec2 from{std::round(ruler.xOf(1.0)), y};
    const Vec2 to{std::round(ruler.xOf(1.5)), y};
    const double pixelInU = 2.0 / (ruler.xOf(2.0) - ruler.xOf(0.0));
    lecture().basisPanel().setParameter(1.25);
    const std::vector<double> valuesBefore = d.model().curve(0).basis(1.25);
    // Mid-drag: the ruler previews, the document is untouched until the release.
    d.moveTo(from);
    d.press();
    for (int i = 1; i <= 6; ++i) d.moveTo(from + (to - from) * (i / 6.0));
    d.frames(2);
    ASSERT_TRUE(ruler.preview());
    EXPECT_NEAR((*ruler.preview())[4], 1.5, 2 * pixelInU);
    EXPECT_EQ(d.model().curve(0).knots(), before) << "committed only on release";
    // The panel shows the basis as the drag will leave it: its values are the previewed
    // curve's at t, not the curve's as it is.
    core::CurveSpec previewed = d.model().entry(0).spec;
    previewed.knotKind = core::KnotKind::Explicit;
    previewed.knots = *ruler.preview();
    const std::vector<double> expected = core::makeCurve(previewed).value().basis(1.25);
    ASSERT_EQ(lecture().basisPanel().values().size(), expected.size());
    double moved = 0.0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_NEAR(lecture().basisPanel().values()[i], expected[i], 1e-12) << "b_" << i;
        moved = std::max(moved, std::abs(expected[i] - valuesBefore[i]));
    }
    EXPECT_GT(moved, 0.05) << "the drag changes the values at t";
    lecture().basisPanel().setParameter(0.0);  // as the golden was made
    d.frames(1);
    EXPECT_TRUE(matchesGolden("lecture", "knot_ruler_drag", d.capture()));
    d.release();
    d.frames(1);
    const std::vector<double> after = d.model().curve(0).knots();
    EXPECT_NEAR(after[4], 1.5, 2 * pixelInU);
    EXPECT_EQ(d.model().history().undoCount(), 1u);

    // Pushed into the clamped end (already p+1 copies) it stops short: the vector stays valid.
    d.drag({std::round(ruler.xOf(after[4])), y}, {std::round(ruler.xOf(2.0)) + 30, y});
    const std::vector<double> pushed = d.model().curve(0).knots();
    EXPECT_LT(pushed[4], 2.0);
    EXPECT_GT(pushed[4], after[4]);
    d.tap(ui::key::Z, true);
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(0).knots(), before);
}

// ---- item 8: perspective ------------------------------------------------------------------------

TEST_F(LectureTest, PerspectiveDemoGivesTheExactImageAsANurbs) {
    const core::Curve before = d.model().curve(0);
    auto h = ui::LectureTools::perspectiveFor(before);
    ASSERT_TRUE(h) << h.error().message;
    d.moveTo(kAway);
    d.frames(2);
    const render::Image plain = d.capture();
    ASSERT_TRUE(d.chooseMenu("Lecture/Perspective demo"));
    const core::Curve& after = d.model().curve(0);
    ASSERT_EQ(after.type(), core::CurveType::Nurbs) << lecture().message();
    bool weightsChanged = false;
    for (double w : after.spec().weights) weightsChanged |= std::abs(w - after.spec().weights.front()) > 1e-6;
    EXPECT_TRUE(weightsChanged) << "a true perspective needs rational weights";
    // Exact: the image of every curve point, at the same parameter.
    for (int k = 0; k <= 32; ++k) {
        const double t = before.domain().t0 + before.domain().length() * k / 32.0;
        const Vec2 want = h->apply(before.point(t)), got = after.point(t);
        EXPECT_NEAR(got.x, want.x, 1e-9) << "t = " << t;
        EXPECT_NEAR(got.y, want.y, 1e-9) << "t = " << t;
    }
    d.moveTo(kAway);
    d.frames(2);
    const render::Image shot = d.capture();
    EXPECT_TRUE(matchesGolden("lecture", "perspective_nurbs", shot));
    ASSERT_TRUE(lecture().shownPerspectiveFrame());
    const ui::LectureTools::PerspectiveFrame drawnFrame = *lecture().shownPerspectiveFrame();
    // What the grey curve is stays said (the status line fades) while it is drawn.
    EXPECT_NE(lecture().basisPanel().note().find("grey: the points projected alone"), std::string::npos)
        << lecture().basisPanel().note();
    // Beside it, in grey, the curve of the projected points with their weights kept: another
    // curve. Where it is farthest from the exact one it is drawn, not the background.
    auto kept = core::projectPointsKeepingWeights(before, *h);
    ASSERT_TRUE(kept);
    auto keptCurve = core::makeCurve(std::move(kept).value());
    ASSERT_TRUE(keptCurve);
    double farthest = 0.0;
    Vec2 where{0, 0};
    for (int k = 0; k <= 64; ++k) {
        const Vec2 p = keptCurve->point(keptCurve->domain().t0 + keptCurve->domain().length() * k / 64.0);
        const auto near = core::nearestPoint(after, p);
        ASSERT_TRUE(near);
        if (near->distance > farthest) farthest = near->distance, where = p;
    }
    const Vec2 pixel = rounded(d.editor().camera().worldToScreen(where));
    ASSERT_GT(farthest * d.editor().camera().zoom, 6.0) << "the two curves are visibly apart";
    EXPECT_GT(distanceTo(shot, pixel, 0x1b1e24), 40) << "the grey curve at " << pixel.x << "," << pixel.y;
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(0).type(), core::CurveType::BSpline);
    d.frames(2);
    const std::uint8_t* was = plain.pixel(static_cast<int>(pixel.x), static_cast<int>(pixel.y));
    const std::uint32_t plainColour = (std::uint32_t(was[0]) << 16) | (std::uint32_t(was[1]) << 8) | was[2];
    EXPECT_LT(distanceTo(d.capture(), pixel, plainColour), 40) << "gone with the edit it went with";
    EXPECT_EQ(lecture().basisPanel().note(), "");
    // The box of the curve and its points and the trapezoid it maps to are drawn with it (the
    // map applied, not one of the image), each corner of the trapezoid an image of the box's.
    ASSERT_FALSE(lecture().shownPerspectiveFrame()) << "gone with the undo";
    const auto frame = drawnFrame;
    for (int k = 0; k < 4; ++k) {
        const Vec2 image = h->apply(frame.box[k]);
        EXPECT_NEAR(image.x, frame.trapezoid[k].x, 1e-9);
        EXPECT_NEAR(image.y, frame.trapezoid[k].y, 1e-9);
    }
    const core::BoundingBox curveBox = core::boundingBox(before);
    EXPECT_LE(frame.box[0].x, curveBox.min.x);
    EXPECT_LE(frame.box[0].y, curveBox.min.y);
    EXPECT_GE(frame.box[2].x, curveBox.max.x);
    EXPECT_GE(frame.box[2].y, curveBox.max.y);
    for (const Vec2& p : before.points()) {
        EXPECT_GE(p.x, frame.box[0].x);
        EXPECT_GE(p.y, frame.box[0].y);
        EXPECT_LE(p.x, frame.box[2].x);
        EXPECT_LE(p.y, frame.box[2].y);
    }
}

// A curve that bulges past its points (a Hermite with steep tangents) still projects: the map's
// box holds the curve as well as its points, so no curve point reaches the map's horizon.
TEST(PerspectiveFrame, HoldsACurveThatLeavesTheBoxOfItsPoints) {
    core::CurveSpec spec;
    spec.type = core::CurveType::Hermite;
    spec.points = {{0, 0}, {100, 0}};
    spec.tangents = {{0, -300}, {0, 300}};
    auto curve = core::makeCurve(spec);
    ASSERT_TRUE(curve);
    auto h = ui::LectureTools::perspectiveFor(*curve);
    ASSERT_TRUE(h) << h.error().message;
    auto image = core::projectCurve(*curve, *h);
    EXPECT_TRUE(image) << (image ? "" : image.error().message);
    const auto frame = ui::LectureTools::perspectiveFrame(*curve);
    const core::BoundingBox box = core::boundingBox(*curve);
    EXPECT_LE(frame.box[0].y, box.min.y);
    EXPECT_LT(box.min.y, -10.0) << "the curve dips below its points";
}

// After the demo the trapezoid's corners are handles: a corner dragged is another perspective,
// the exact image of the curve as it was before the demo (not of the image before it), as one
// undo step; Escape during the drag keeps the perspective there was.
TEST_F(LectureTest, ATrapezoidCornerDraggedIsAnotherPerspectiveOfTheCurveBeforeTheDemo) {
    const core::Curve before = d.model().curve(0);
    auto sameControls = [](const core::CurveSpec& a, const core::CurveSpec& b) {
        return a.type == b.type && a.points == b.points && a.weights == b.weights && a.knots == b.knots;
    };
    ASSERT_TRUE(d.chooseMenu("Lecture/Perspective demo"));
    d.moveTo(kAway);
    d.frames(2);
    const core::CurveSpec first = d.model().curve(0).spec();
    ASSERT_TRUE(lecture().shownPerspectiveFrame());
    const ui::LectureTools::PerspectiveFrame frame = *lecture().shownPerspectiveFrame();
    const auto corner = d.editor().locator().find("Canvas/perspective corner 2");
    ASSERT_TRUE(corner) << "the corners are handles";
    const Vec2 at = rounded({corner->center().x, corner->center().y});
    const Vec2 cornerOnScreen = d.editor().camera().worldToScreen(frame.trapezoid[2]);
    EXPECT_NEAR(glm::length(at - cornerOnScreen), ui::PerspectiveCorners::kOffset, 1.0) << "beside its corner";

    const std::size_t steps = d.model().history().undoCount();
    d.moveTo(at);
    d.press();
    d.moveTo(at + Vec2(-20, 10));
    d.moveTo(at + Vec2(-40, 20));
    d.frames(1);
    EXPECT_TRUE(lecture().previewing(true)) << "the image follows the corner";
    EXPECT_TRUE(sameControls(d.model().curve(0).spec(), first)) << "nothing committed while the corner is held";
    d.release();
    d.frames(2);
    EXPECT_EQ(d.model().history().undoCount(), steps + 1);
    ASSERT_TRUE(lecture().shownPerspectiveFrame()) << "the demo goes on, in its new frame";
    const ui::LectureTools::PerspectiveFrame moved = *lecture().shownPerspectiveFrame();
    const double zoom = d.editor().camera().zoom;
    EXPECT_NEAR(moved.trapezoid[2].x, frame.trapezoid[2].x - 40.0 / zoom, 1e-6);
    EXPECT_NEAR(moved.trapezoid[2].y, frame.trapezoid[2].y - 20.0 / zoom, 1e-6) << "screen y grows downwards";
    EXPECT_EQ(moved.box, frame.box);
    auto h = ui::LectureTools::perspectiveMap(moved);
    ASSERT_TRUE(h) << h.error().message;
    const core::Curve& after = d.model().curve(0);
    for (int k = 0; k <= 16; ++k) {
        const double t = before.domain().t0 + before.domain().length() * k / 16.0;
        const Vec2 want = h->apply(before.point(t)), got = after.point(t);
        EXPECT_NEAR(got.x, want.x, 1e-9) << "t = " << t;
        EXPECT_NEAR(got.y, want.y, 1e-9) << "t = " << t;
    }
    // Escape during a drag: the perspective stays.
    const core::CurveSpec second = after.spec();
    const auto again = d.editor().locator().find("Canvas/perspective corner 3");
    ASSERT_TRUE(again);
    const Vec2 at3 = rounded({again->center().x, again->center().y});
    d.moveTo(at3);
    d.press();
    d.moveTo(at3 + Vec2(30, 0));
    d.moveTo(at3 + Vec2(60, 0));
    d.tap(ui::key::Escape);
    EXPECT_EQ(d.editor().statusMessage(), "Escape cancelled the perspective: nothing changed");
    d.moveTo(at3 + Vec2(80, 0));
    d.release();
    d.frames(2);
    EXPECT_TRUE(sameControls(d.model().curve(0).spec(), second));
    EXPECT_EQ(d.model().history().undoCount(), steps + 1);
    // A second corner committed: still the image of the curve before the demo (not of the
    // perspective before it).
    d.drag(at3, at3 + Vec2(-30, 0));
    d.frames(2);
    EXPECT_EQ(d.model().history().undoCount(), steps + 2);
    ASSERT_TRUE(lecture().shownPerspectiveFrame());
    const ui::LectureTools::PerspectiveFrame third = *lecture().shownPerspectiveFrame();
    EXPECT_NEAR(third.trapezoid[3].x, moved.trapezoid[3].x - 30.0 / zoom, 1e-6) << "the release's own motion counts";
    auto h3 = ui::LectureTools::perspectiveMap(third);
    ASSERT_TRUE(h3);
    for (int k = 0; k <= 8; ++k) {
        const double t = before.domain().t0 + before.domain().length() * k / 8.0;
        EXPECT_LT(glm::length(d.model().curve(0).point(t) - h3->apply(before.point(t))), 1e-9) << "t = " << t;
    }
    // Undo and redo bring each perspective back with its own frame and handles.
    d.tap(ui::key::Z, true);
    EXPECT_TRUE(sameControls(d.model().curve(0).spec(), second));
    ASSERT_TRUE(lecture().shownPerspectiveFrame()) << "the demo goes on after an undo";
    EXPECT_EQ(lecture().shownPerspectiveFrame()->trapezoid, moved.trapezoid);
    EXPECT_TRUE(d.editor().locator().find("Canvas/perspective corner 3"));
    d.tap(ui::key::Z, true, true);
    ASSERT_TRUE(lecture().shownPerspectiveFrame()) << "and after a redo";
    EXPECT_EQ(lecture().shownPerspectiveFrame()->trapezoid, third.trapezoid);
    d.tap(ui::key::Z, true);
    // A corner dragged past the opposite one (no convex trapezoid) gives no map and changes nothing.
    const auto c0 = d.editor().locator().find("Canvas/perspective corner 0");
    ASSERT_TRUE(c0);
    const Vec2 at0 = rounded({c0->center().x, c0->center().y});
    const Vec2 across = rounded(d.editor().camera().worldToScreen(moved.trapezoid[2])) + Vec2(40, -40);
    d.drag(at0, across);
    d.frames(2);
    EXPECT_TRUE(sameControls(d.model().curve(0).spec(), second));
    EXPECT_NE(d.editor().statusMessage().find("convex quadrilateral"), std::string::npos) << d.editor().statusMessage();
    // The first point is the box's corner, and its handle leaves it free: a click there picks it.
    d.click(rounded(d.screenOf(0, pointRef(0))));
    ASSERT_EQ(d.model().selection().controls.size(), 1u);
    EXPECT_EQ(d.model().selection().controls.front(), pointRef(0));
    // One undo more: the first perspective.
    d.tap(ui::key::Z, true);
    EXPECT_TRUE(sameControls(d.model().curve(0).spec(), first));
    EXPECT_EQ(lecture().shownPerspectiveFrame()->trapezoid, frame.trapezoid);
}

// ---- item 8: the affine gizmo ---------------------------------------------------------------------

TEST_F(LectureTest, GizmoRotatesAndMovesTheCurveAsOneUndoStepEach) {
    ASSERT_TRUE(d.chooseMenu("Lecture/Affine gizmo"));
    d.frames(1);
    const std::vector<Vec2> before = d.model().curve(0).points();
    const Vec2 c = d.editor().camera().worldToScreen(ui::LectureTools::gizmoCentre(d.model().curve(0)));
    auto handle = [&](const char* path) {
        auto r = d.editor().locator().find(path);
        EXPECT_TRUE(r) << path;
        return r ? rounded({r->center().x, r->center().y}) : Vec2(0.0);
    };
    // Rotate: from the handle on the right a quarter turn up (screen y down: counter-clockwise).
    const Vec2 from = handle("Gizmo/Rotate");
    const double radius = from.x - c.x;
    d.moveTo(from);
    d.press();
    for (int i = 1; i <= 8; ++i) {
        const double a = 0.5 * M_PI * i / 8.0;
        d.moveTo(rounded(c + radius * Vec2(std::cos(a), -std::sin(a))));
    }
    d.frames(1);
    ASSERT_TRUE(lecture().gizmo().preview());
    EXPECT_EQ(d.model().curve(0).points(), before) << "previewed, not yet committed";
    EXPECT_TRUE(matchesGolden("lecture", "gizmo_rotate_drag", d.capture()));
    d.release();
    d.frames(1);
    const std::vector<Vec2> rotated = d.model().curve(0).points();
    ASSERT_EQ(rotated.size(), before.size());
    for (std::size_t i = 1; i < before.size(); ++i) {
        EXPECT_NEAR(glm::length(rotated[i] - rotated[0]), glm::length(before[i] - before[0]), 1e-9) << "a rotation keeps distances";
    }
    const double turn = std::atan2(rotated[3].y - rotated[0].y, rotated[3].x - rotated[0].x) -
                        std::atan2(before[3].y - before[0].y, before[3].x - before[0].x);
    EXPECT_NEAR(turn, 0.5 * M_PI, 0.03) << "a quarter turn counter-clockwise";
    EXPECT_EQ(d.model().history().undoCount(), 1u);

    // Move: the whole curve by the mouse's offset in document units.
    const double zoom = d.editor().camera().zoom;
    const Vec2 m = handle("Gizmo/Move");
    d.drag(m, m + Vec2(40, -30));
    const std::vector<Vec2> moved = d.model().curve(0).points();
    for (std::size_t i = 0; i < moved.size(); ++i) {
        EXPECT_NEAR(moved[i].x, rotated[i].x + 40.0 / zoom, 1e-9);
        EXPECT_NEAR(moved[i].y, rotated[i].y + 30.0 / zoom, 1e-9);
    }
    d.tap(ui::key::Z, true);
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(0).points(), before);
}

// Checks that `after` is `map` applied to `before`: every control, and the curve itself at
// parameters across its domain (affine invariance: transforming the controls transforms the curve).
void expectMapped(const core::Curve& before, const core::Curve& after, const std::function<Vec2(Vec2)>& map) {
    ASSERT_EQ(after.points().size(), before.points().size());
    for (std::size_t i = 0; i < before.points().size(); ++i) {
        EXPECT_NEAR(after.points()[i].x, map(before.points()[i]).x, 1e-9) << "point " << i;
        EXPECT_NEAR(after.points()[i].y, map(before.points()[i]).y, 1e-9) << "point " << i;
    }
    ASSERT_EQ(after.domain().t0, before.domain().t0);
    ASSERT_EQ(after.domain().t1, before.domain().t1);
    for (int k = 0; k <= 40; ++k) {
        const double t = before.domain().t0 + before.domain().length() * k / 40.0;
        EXPECT_NEAR(after.point(t).x, map(before.point(t)).x, 1e-9) << "t = " << t;
        EXPECT_NEAR(after.point(t).y, map(before.point(t)).y, 1e-9) << "t = " << t;
    }
}

TEST_F(LectureTest, GizmoScalesAboutItsCentreAndShearsAffinelyAsOneUndoStepEach) {
    ASSERT_TRUE(d.chooseMenu("Lecture/Affine gizmo"));
    d.frames(1);
    const core::Curve before = d.model().curve(0);
    const render::Camera2D& camera = d.editor().camera();
    const Vec2 centre = ui::LectureTools::gizmoCentre(before);
    const Vec2 c = camera.worldToScreen(centre);
    auto handle = [&](const char* path) {
        auto r = d.editor().locator().find(path);
        EXPECT_TRUE(r) << path;
        return r ? rounded({r->center().x, r->center().y}) : Vec2(0.0);
    };

    // Drags a handle in steps and holds it: previewed (and pictured), committed only on release.
    auto dragHandle = [&](Vec2 from, Vec2 to, ui::GizmoPart part, const char* golden) {
        const std::vector<Vec2> points = d.model().curve(0).points();
        d.moveTo(from);
        d.press();
        for (int i = 1; i <= 8; ++i) d.moveTo(rounded(from + (to - from) * (i / 8.0)));
        d.frames(1);
        EXPECT_TRUE(lecture().gizmo().preview());
        EXPECT_EQ(lecture().gizmo().active(), part);
        EXPECT_EQ(d.model().curve(0).points(), points) << "previewed, not yet committed";
        EXPECT_TRUE(matchesGolden("lecture", golden, d.capture()));
        d.release();
        d.frames(1);
    };

    // Scale: the handle dragged out along its diagonal to 1.5 times its distance from the centre.
    const Vec2 from = handle("Gizmo/Scale");
    const Vec2 to = rounded(c + 1.5 * (from - c));
    dragHandle(from, to, ui::GizmoPart::Scale, "gizmo_scale_drag");
    // The factor is the ratio of the mouse's distances from the centre, in document units.
    const double f = glm::length(camera.screenToWorld(to) - centre) / glm::length(camera.screenToWorld(from) - centre);
    EXPECT_NEAR(f, 1.5, 0.02);
    const core::Curve scaled = d.model().curve(0);
    expectMapped(before, scaled, [&](Vec2 p) { return centre + f * (p - centre); });
    const Vec2 stays = ui::LectureTools::gizmoCentre(scaled);
    EXPECT_NEAR(stays.x, centre.x, 1e-9) << "the centre stays where it was";
    EXPECT_NEAR(stays.y, centre.y, 1e-9);
    EXPECT_EQ(d.model().history().undoCount(), 1u);

    // Shear: the bar above the centre dragged 40 px right; the centre's horizontal line stays.
    d.frames(1);
    const Vec2 sFrom = handle("Gizmo/Shear");
    const Vec2 sTo = sFrom + Vec2(40, 0);
    dragHandle(sFrom, sTo, ui::GizmoPart::Shear, "gizmo_shear_drag");
    const Vec2 w0 = camera.screenToWorld(sFrom), w1 = camera.screenToWorld(sTo);
    const double k = (w1.x - w0.x) / (w0.y - centre.y);
    EXPECT_GT(std::abs(k), 0.05);
    const core::Curve sheared = d.model().curve(0);
    expectMapped(scaled, sheared, [&](Vec2 p) { return Vec2(p.x + k * (p.y - centre.y), p.y); });
    EXPECT_EQ(d.model().history().undoCount(), 2u);

    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(0).points(), scaled.points());
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curve(0).points(), before.points());
    d.tap(ui::key::Y, true);
    EXPECT_EQ(d.model().curve(0).points(), scaled.points());
}

TEST_F(LectureTest, GizmoOnSelectedPointsScalesOnlyThemAboutTheirCentre) {
    // Points 1 and 2 of the arch (Shift+click adds the second), then the gizmo.
    d.click(rounded(d.screenOf(0, pointRef(1))));
    d.keyDown(ui::key::LeftShift);
    d.click(rounded(d.screenOf(0, pointRef(2))));
    d.keyUp(ui::key::LeftShift);
    ASSERT_EQ(d.model().selection().controls.size(), 2u);
    ASSERT_TRUE(d.chooseMenu("Lecture/Affine gizmo"));
    d.frames(1);
    const std::vector<Vec2> before = d.model().entry(0).spec.points;
    const Vec2 centre = lecture().gizmoCentre();
    EXPECT_NEAR(centre.x, 0.5 * (before[1].x + before[2].x), 1e-9) << "the gizmo sits on the selection";
    EXPECT_NEAR(centre.y, 0.5 * (before[1].y + before[2].y), 1e-9);
    const render::Camera2D& camera = d.editor().camera();
    const Vec2 c = camera.worldToScreen(centre);
    const auto r = d.editor().locator().find("Gizmo/Scale");
    ASSERT_TRUE(r);
    const Vec2 from = rounded({r->center().x, r->center().y});
    const Vec2 to = rounded(c + 2.0 * (from - c));
    d.moveTo(from);
    d.press();
    for (int i = 1; i <= 8; ++i) d.moveTo(rounded(from + (to - from) * (i / 8.0)));
    d.frames(1);
    ASSERT_TRUE(lecture().gizmo().preview());
    EXPECT_EQ(d.model().entry(0).spec.points, before) << "previewed, not yet committed";
    EXPECT_TRUE(matchesGolden("lecture", "gizmo_points_scale_drag", d.capture()));
    d.release();
    d.frames(1);
    const double f = glm::length(camera.screenToWorld(to) - centre) / glm::length(camera.screenToWorld(from) - centre);
    EXPECT_NEAR(f, 2.0, 0.05);
    const std::vector<Vec2> after = d.model().entry(0).spec.points;
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
        const Vec2 expected = i == 1 || i == 2 ? centre + f * (before[i] - centre) : before[i];
        EXPECT_NEAR(after[i].x, expected.x, 1e-9) << "point " << i;
        EXPECT_NEAR(after[i].y, expected.y, 1e-9) << "point " << i;
    }
    EXPECT_EQ(d.model().history().undoCount(), 1u);
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().entry(0).spec.points, before);
}

// Escape in the middle of a gizmo drag cancels it: nothing moves, the selection stays. (Escape
// had stepped the selection back under the drag: the points went, and the release then mapped
// the whole curve.)
TEST_F(LectureTest, EscapeCancelsAGizmoDrag) {
    d.click(rounded(d.screenOf(0, pointRef(1))));
    d.keyDown(ui::key::LeftShift);
    d.click(rounded(d.screenOf(0, pointRef(2))));
    d.keyUp(ui::key::LeftShift);
    ASSERT_TRUE(d.chooseMenu("Lecture/Affine gizmo"));
    d.frames(1);
    const std::vector<Vec2> before = d.model().entry(0).spec.points;
    const model::Selection selected = d.model().selection();
    for (const char* part : {"Gizmo/Move", "Gizmo/Scale"}) {
        const auto r = d.editor().locator().find(part);
        ASSERT_TRUE(r) << part;
        const Vec2 from = rounded({r->center().x, r->center().y});
        d.moveTo(from);
        d.press();
        for (int i = 1; i <= 6; ++i) d.moveTo(from + Vec2(10.0 * i, 8.0 * i));
        ASSERT_TRUE(lecture().gizmo().preview()) << part;
        d.tap(ui::key::Escape);
        EXPECT_FALSE(lecture().gizmo().preview()) << part << ": the preview is gone";
        EXPECT_EQ(d.editor().statusMessage(), "Escape cancelled the map: nothing changed");
        EXPECT_EQ(d.model().selection(), selected) << part << ": the selection stays";
        d.moveTo(from + Vec2(80, 60));
        d.release();
        d.frames(2);
        EXPECT_EQ(d.model().entry(0).spec.points, before) << part << ": nothing moved";
        EXPECT_EQ(d.model().history().undoCount(), 0u) << part;
        EXPECT_FALSE(lecture().gizmo().preview());
    }
    // With nothing in hand, Escape steps the selection back as ever.
    d.tap(ui::key::Escape);
    EXPECT_TRUE(d.model().selection().controls.empty());
}

// ---- item 9: weights -------------------------------------------------------------------------------

TEST_F(LectureTest, TheWeightSliderPullsTheNurbsTowardsItsPointAndTheRingGrows) {
    ASSERT_TRUE(d.chooseMenu(std::string("Spline/") + ui::typeLabel(core::CurveType::Nurbs)));
    ASSERT_EQ(d.model().curve(0).type(), core::CurveType::Nurbs);
    d.click(rounded(d.screenOf(0, pointRef(2))));
    d.frames(1);
    const Vec2 p2 = d.model().entry(0).spec.points[2];
    const double t = 1.0;  // the middle of the arch
    const double before = glm::length(d.model().curve(0).point(t) - p2);
    // The slider is logarithmic over [w / 4, 4 w] of the weight it starts from: its middle
    // leaves the weight as it is, and three quarters along doubles it.
    ASSERT_TRUE(d.clickItem("Basis/weight"));
    d.moveTo(kAway);
    d.frames(2);
    ASSERT_EQ(d.model().entry(0).spec.weights.size(), 5u);
    EXPECT_EQ(d.model().entry(0).spec.weights[2], 1.0) << "the middle is the weight as it was";
    EXPECT_EQ(d.model().history().undoCount(), 1u) << "only the type change: an unchanged weight is no edit";
    // (The grab's own width makes three quarters of the widget a little more than three
    // quarters of the range.)
    ASSERT_TRUE(d.clickItemAt("Basis/weight", 0.75f));
    d.moveTo(kAway);
    d.frames(2);
    const double w = d.model().entry(0).spec.weights[2];
    EXPECT_GT(w, 1.8) << lecture().message();
    EXPECT_LT(w, 2.5) << lecture().message();
    // The document gets the 4 significant digits the slider shows, not the float's long tail.
    EXPECT_EQ(w, std::round(w * 1000.0) / 1000.0) << "4 digits, 3 of them decimals, for w in [1, 10)";
    char said[48];
    std::snprintf(said, sizeof said, "weight of P2: %.3f", w);
    EXPECT_EQ(d.editor().statusMessage(), said);
    EXPECT_LT(glm::length(d.model().curve(0).point(t) - p2), before) << "a heavier point pulls the curve";
    const render::Image shot = d.capture();
    // The ring of P2 (17 px at weight 1) is sqrt(2) times wider: its outline ~12 px from the centre.
    const Vec2 at = d.screenOf(0, pointRef(2));
    EXPECT_LE(distanceTo(shot, at + Vec2(0, -11), 0x98c379), 40) << "P2's green ring at the weighted size";
    EXPECT_TRUE(matchesGolden("lecture", "nurbs_weight", shot));
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().entry(0).spec.weights[2], 1.0);
}

// A click on the slider's grab that does not drag keeps the weight as it is: an exact conic's
// 1/sqrt(2) must not become the 0.7071 the slider shows.
TEST_F(LectureTest, AClickOnTheWeightSlidersGrabKeepsAnExactWeight) {
    ASSERT_TRUE(d.chooseMenu(std::string("Spline/") + ui::typeLabel(core::CurveType::Nurbs)));
    const double exact = 1.0 / std::sqrt(2.0);
    ASSERT_TRUE(d.model().setWeight(0, 2, exact).ok());
    d.click(rounded(d.screenOf(0, pointRef(2))));
    d.frames(2);
    const std::size_t steps = d.model().history().undoCount();
    for (float at : {0.5f, 0.47f, 0.53f}) {  // the grab's middle and a few pixels either side
        ASSERT_TRUE(d.clickItemAt("Basis/weight", at));
        d.moveTo(kAway);
        d.frames(2);
        EXPECT_EQ(d.model().entry(0).spec.weights[2], exact) << "a click at " << at << " of the slider";
    }
    EXPECT_EQ(d.model().history().undoCount(), steps) << "no edit";
    // A click away from the grab sets the value there, to the digits shown.
    ASSERT_TRUE(d.clickItemAt("Basis/weight", 0.9f));
    d.moveTo(kAway);
    d.frames(2);
    const double w = d.model().entry(0).spec.weights[2];
    EXPECT_GT(w, 1.5 * exact);
    char shown[32];
    std::snprintf(shown, sizeof shown, "%#.4g", w);
    EXPECT_EQ(w, std::strtod(shown, nullptr)) << "4 significant digits";
    EXPECT_EQ(d.model().history().undoCount(), steps + 1);
}

// With the basis panel put away its colour key goes, but a NURBS weight still shows: the points
// of weight other than 1 keep a ring of their weight's size, in grey; the others have none.
TEST_F(LectureTest, WithoutTheBasisPanelTheHeavyNurbsPointsKeepTheirRings) {
    ASSERT_TRUE(d.chooseMenu(std::string("Spline/") + ui::typeLabel(core::CurveType::Nurbs)));
    ASSERT_TRUE(d.model().setWeight(0, 2, 4.0).ok());
    d.tap(ui::key::B);
    ASSERT_FALSE(d.editor().viewOptions().showsBasisPanel());
    d.moveTo(kAway);
    d.frames(2);
    const render::Image shot = d.capture();
    // A ring of 17 sqrt(4) = 34 px, 2.5 px wide: its middle line 15.75 px from the centre. Eight
    // directions, so that the polygon's lines through the point cannot fake it.
    auto ringed = [&](std::size_t point, double radius) {
        const Vec2 at = d.screenOf(0, pointRef(point));
        int grey = 0;
        for (int k = 0; k < 8; ++k) {
            const double a = k * 0.7853981633974483 + 0.3;
            if (distanceTo(shot, at + radius * Vec2(std::cos(a), std::sin(a)), 0x8d96a8) <= 30) ++grey;
        }
        return grey;
    };
    EXPECT_GE(ringed(2, 15.75), 6) << "P2, weight 4: a grey ring twice the usual size";
    EXPECT_EQ(ringed(1, 7.25), 0) << "P1, weight 1: no ring (a 17 px one would be here)";
    EXPECT_EQ(ringed(1, 15.75), 0);
}

TEST_F(LectureTest, EscapeCancelsAnAltDragOfAWeight) {
    ASSERT_TRUE(d.chooseMenu(std::string("Spline/") + ui::typeLabel(core::CurveType::Nurbs)));
    const std::size_t steps = d.model().history().undoCount();
    const Vec2 at = rounded(d.screenOf(0, pointRef(2)));
    d.moveTo(at);
    d.keyDown(ui::key::LeftAlt);
    d.press();
    d.moveTo(at + Vec2(0, -40));
    d.moveTo(at + Vec2(0, -80));
    ASSERT_TRUE(lecture().weightDragPreview());
    d.tap(ui::key::Escape);
    EXPECT_FALSE(lecture().weightDragPreview()) << "the preview is gone";
    EXPECT_EQ(d.editor().statusMessage(), "Escape cancelled the weight change: nothing changed");
    d.moveTo(at + Vec2(0, -120));
    d.release();
    d.keyUp(ui::key::LeftAlt);
    d.frames(1);
    EXPECT_EQ(d.model().entry(0).spec.weights[2], 1.0);
    EXPECT_EQ(d.model().history().undoCount(), steps);
}

TEST_F(LectureTest, EscapeCancelsADragInTheBasisPanel) {
    // The arch: knots 0,0,0,0,1,2,2,2,2. A knot grabbed on the ruler, moved, Escape, released.
    const std::vector<double> knots = d.model().curve(0).knots();
    const std::size_t steps = d.model().history().undoCount();
    const ui::KnotRuler& ruler = lecture().basisPanel().ruler();
    const Vec2 knot = rounded({ruler.xOf(1.0), ruler.lineY()});
    d.moveTo(knot);
    d.press();
    d.moveTo(knot + Vec2(20, 0));
    d.moveTo(knot + Vec2(40, 0));
    ASSERT_TRUE(ruler.preview()) << "a knot in hand";
    const model::Selection selected = d.model().selection();
    d.tap(ui::key::Escape);
    EXPECT_FALSE(ruler.preview());
    EXPECT_EQ(d.editor().statusMessage(), "Escape cancelled the knot move: nothing changed");
    EXPECT_EQ(d.model().selection(), selected) << "Escape did one thing: the selection stays";
    d.tap(ui::key::Escape);
    EXPECT_EQ(d.model().selection(), selected) << "and a second one, the button still held";
    d.moveTo(knot + Vec2(60, 0));
    d.release();
    d.frames(1);
    EXPECT_EQ(d.model().curve(0).knots(), knots);
    EXPECT_EQ(d.model().history().undoCount(), steps);

    // t dragged in the plot and Escape: t back where the press found it.
    lecture().basisPanel().setParameter(0.5);
    d.frames(1);
    const core::Interval dom = d.model().curve(0).domain();
    d.moveTo(plotPoint(0.5, dom));
    d.press();
    d.moveTo(plotPoint(1.0, dom));
    d.moveTo(plotPoint(1.5, dom));
    EXPECT_GT(lecture().parameter(), 1.2);
    d.tap(ui::key::Escape);
    EXPECT_NEAR(lecture().parameter(), 0.5, 0.02) << "the press's t (a click moves t to the mouse)";
    EXPECT_EQ(d.editor().statusMessage(), "Escape cancelled the move of t: nothing changed");
    d.moveTo(plotPoint(1.8, dom));
    d.release();
    d.frames(1);
    EXPECT_NEAR(lecture().parameter(), 0.5, 0.02) << "the held button no longer drags t";

    // The t marker on the canvas, dragged along the curve, and Escape.
    lecture().basisPanel().setParameter(0.5);
    d.frames(2);
    const auto marker = d.editor().locator().find("Canvas/t marker");
    ASSERT_TRUE(marker);
    const Vec2 m0 = rounded({marker->center().x, marker->center().y});
    const Vec2 further = rounded(d.editor().camera().worldToScreen(d.model().curve(0).point(1.2)));
    d.moveTo(m0);
    d.press();
    d.moveTo(0.5 * (m0 + further));
    d.moveTo(further);
    EXPECT_GT(lecture().parameter(), 0.9);
    d.tap(ui::key::Escape);
    EXPECT_EQ(lecture().parameter(), 0.5) << "back where the press found it";
    EXPECT_EQ(d.editor().statusMessage(), "Escape cancelled the move of t: nothing changed");
    d.release();
    d.frames(1);
    EXPECT_EQ(lecture().parameter(), 0.5);

    // The NURBS weight slider of a selected point.
    ASSERT_TRUE(d.chooseMenu(std::string("Spline/") + ui::typeLabel(core::CurveType::Nurbs)));
    d.click(rounded(d.screenOf(0, pointRef(2))));
    d.moveTo(kAway);
    d.frames(2);
    const auto slider = d.editor().locator().find("Basis/weight");
    ASSERT_TRUE(slider);
    const std::size_t before = d.model().history().undoCount();
    const Vec2 grab = rounded({slider->center().x, slider->center().y});
    d.moveTo(grab);
    d.press();
    d.moveTo(grab + Vec2(30, 0));
    d.moveTo(grab + Vec2(60, 0));
    ASSERT_TRUE(lecture().basisPanel().weightPreview());
    d.tap(ui::key::Escape);
    EXPECT_FALSE(lecture().basisPanel().weightPreview());
    EXPECT_EQ(d.editor().statusMessage(), "Escape cancelled the weight change: nothing changed");
    d.moveTo(grab + Vec2(80, 0));
    d.release();
    d.frames(1);
    EXPECT_EQ(d.model().entry(0).spec.weights[2], 1.0);
    EXPECT_EQ(d.model().history().undoCount(), before);
    EXPECT_EQ(lecture().basisPanel().shownWeight(), 1.0f);
}

TEST_F(LectureTest, AltDraggingANurbsPointUpMakesItHeavierAsOneUndoStep) {
    // On a B-spline (no weights) Alt+drag is the ordinary drag: the point moves.
    const Vec2 p1 = d.model().entry(0).spec.points[1];
    const Vec2 at1 = rounded(d.screenOf(0, pointRef(1)));
    d.keyDown(ui::key::LeftAlt);
    d.drag(at1, at1 + Vec2(0, -30));
    d.keyUp(ui::key::LeftAlt);
    EXPECT_GT(glm::length(d.model().entry(0).spec.points[1] - p1), 1.0);
    d.tap(ui::key::Z, true);
    ASSERT_EQ(d.model().entry(0).spec.points[1], p1);

    ASSERT_TRUE(d.chooseMenu(std::string("Spline/") + ui::typeLabel(core::CurveType::Nurbs)));
    ASSERT_EQ(d.model().curve(0).type(), core::CurveType::Nurbs);
    const std::size_t steps = d.model().history().undoCount();
    const std::vector<Vec2> points = d.model().entry(0).spec.points;
    const Vec2 p2 = points[2];
    const double t = 1.0;  // the middle of the arch
    const double distanceBefore = glm::length(d.model().curve(0).point(t) - p2);
    const double up = ui::CanvasSettings{}.weightDoublingPixels;

    // Up by one doubling distance, in steps, sideways wobble ignored: w = 2.
    const Vec2 at = rounded(d.screenOf(0, pointRef(2)));
    d.moveTo(at);
    d.keyDown(ui::key::LeftAlt);
    d.press();
    for (int i = 1; i <= 8; ++i) d.moveTo(at + Vec2(i % 2 ? 6 : -6, -up * i / 8.0));
    d.moveTo(at + Vec2(0, -up));
    d.frames(1);
    ASSERT_TRUE(d.editor().canvas().weighting());
    ASSERT_TRUE(lecture().weightDragPreview());
    EXPECT_EQ(lecture().weightDragPreview()->first, 2u);
    EXPECT_NEAR(lecture().weightDragPreview()->second, 2.0, 1e-12);
    EXPECT_EQ(d.model().entry(0).spec.weights[2], 1.0) << "previewed, committed on release";
    EXPECT_EQ(d.model().entry(0).spec.points, points) << "an Alt+drag does not move the point";
    EXPECT_FLOAT_EQ(lecture().basisPanel().shownWeight(), 2.0f) << "the weight slider follows the drag";
    // The preview curve, P2's ring at the previewed size, the weight's tooltip, and the inspector's
    // weight field and the slider reading the previewed weight.
    EXPECT_TRUE(matchesGolden("lecture", "weight_alt_drag", d.capture()));
    d.release();
    d.keyUp(ui::key::LeftAlt);
    d.frames(1);
    EXPECT_NEAR(d.model().entry(0).spec.weights[2], 2.0, 1e-12);
    EXPECT_EQ(d.model().entry(0).spec.points, points);
    EXPECT_LT(glm::length(d.model().curve(0).point(t) - p2), distanceBefore) << "a heavier point pulls the curve";
    EXPECT_EQ(d.model().history().undoCount(), steps + 1);
    EXPECT_NE(d.editor().statusMessage().find("2.000"), std::string::npos) << d.editor().statusMessage();

    // Down by two doubling distances: a quarter of it, and still positive however far it goes.
    d.keyDown(ui::key::LeftAlt);
    d.drag(at, at + Vec2(0, 2 * up));
    EXPECT_NEAR(d.model().entry(0).spec.weights[2], 0.5, 1e-12);
    d.drag(at, at + Vec2(0, 20 * up));
    d.keyUp(ui::key::LeftAlt);
    EXPECT_GT(d.model().entry(0).spec.weights[2], 0.0);
    EXPECT_NEAR(d.model().entry(0).spec.weights[2], ui::BasisPanel::kMinWeight, 1e-6);
    EXPECT_EQ(d.model().history().undoCount(), steps + 3);

    // An Alt+click changes nothing; a drag without Alt still moves the point and keeps its weight.
    d.keyDown(ui::key::LeftAlt);
    d.click(at);
    d.keyUp(ui::key::LeftAlt);
    EXPECT_EQ(d.model().history().undoCount(), steps + 3);
    d.drag(at, at + Vec2(20, -20));
    EXPECT_GT(glm::length(d.model().entry(0).spec.points[2] - p2), 1.0);
    EXPECT_NEAR(d.model().entry(0).spec.weights[2], ui::BasisPanel::kMinWeight, 1e-6);
    EXPECT_EQ(d.model().history().undoCount(), steps + 4);
    for (int i = 0; i < 4; ++i) d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().entry(0).spec.weights[2], 1.0);
    EXPECT_EQ(d.model().entry(0).spec.points, points);
}

// Degree 0 (order 1): each piece of the curve is one control point, so the canvas shows a disc
// in the curve's colour around every point; and the basis functions are steps drawn apart, with
// no riser at the knots where they jump.
TEST_F(LectureTest, ADegreeZeroCurveShowsItsPiecesAndItsStepsApart) {
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    d.model().setSelection(model::Selection{0, {}});
    auto amberAround = [&](std::size_t point) {
        const render::Image shot = d.capture();
        const Vec2 c = d.screenOf(0, pointRef(point));
        int amber = 0;
        for (int k = 0; k < 16; ++k) {
            const double a = k * 2.0 * 3.14159265358979 / 16.0;
            const std::uint8_t* px = shot.pixel(static_cast<int>(std::lround(c.x + 12.0 * std::cos(a))),
                                                static_cast<int>(std::lround(c.y + 12.0 * std::sin(a))));
            amber += px[0] > px[1] && px[1] > px[2] && px[0] - px[2] > 40;
        }
        return amber;
    };
    d.moveTo(kAway);
    d.frames(2);
    const std::size_t n = d.model().entry(0).spec.points.size();
    for (std::size_t i = 0; i < n; ++i) EXPECT_LE(amberAround(i), 4) << "degree 3, point " << i;
    ASSERT_TRUE(d.model().setDegree(0, 0).ok());
    d.frames(2);
    for (std::size_t i = 0; i < n; ++i) EXPECT_GE(amberAround(i), 14) << "degree 0, point " << i;

    // The plot at an inner knot, between b = 0.25 and 0.75: no graph crosses there.
    const core::Curve& curve = d.model().curve(0);
    const core::Interval dom = curve.domain();
    const render::Image plot = lecture().basisPanel().readback();
    const double inner = plot.width - ui::BasisPanel::kMarginLeft - lecture().basisPanel().plotMarginRight();
    const double plotH = plot.height - ui::BasisPanel::kMarginTop - ui::BasisPanel::kMarginBottom;
    int coloured = 0, looked = 0;
    for (double k : curve.knots()) {
        if (k <= dom.t0 || k >= dom.t1) continue;
        const int x = static_cast<int>(std::lround(ui::BasisPanel::kMarginLeft + (k - dom.t0) / dom.length() * inner));
        for (int y = static_cast<int>(ui::BasisPanel::kMarginTop + 0.25 * plotH);
             y < static_cast<int>(ui::BasisPanel::kMarginTop + 0.75 * plotH); ++y)
            for (int dx = -1; dx <= 1; ++dx, ++looked) {
                const std::uint8_t* px = plot.pixel(x + dx, y);
                coloured += std::max({px[0], px[1], px[2]}) - std::min({px[0], px[1], px[2]}) > 50;
            }
    }
    EXPECT_GT(looked, 100);
    EXPECT_EQ(coloured, 0) << "a riser at a knot";
}

// ---- HiDPI ---------------------------------------------------------------------------------------

TEST(LectureHiDpi, ThePanelPlotIsRenderedInDevicePixels) {
    UiDriver d({960, 600, 2.0f, 4});
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    d.moveTo(kAway);
    d.frames(2);
    const ui::ItemRect r = d.editor().lecture().basisPanel().plotRect();
    const render::Image plot = d.editor().lecture().basisPanel().readback();
    EXPECT_EQ(plot.width, static_cast<int>(std::lround(2.0 * (r.max.x - r.min.x))));
    EXPECT_EQ(plot.height, static_cast<int>(std::lround(2.0 * (r.max.y - r.min.y))));
    EXPECT_TRUE(matchesGolden("lecture", "basis_plot_hidpi2", plot));
}

// The plot image is drawn again only when what it shows changes: not on idle frames, and not
// while a control point is dragged (b_i do not depend on where the controls are), but when the
// marker moves or the knots change.
TEST(BasisPlot, IsDrawnAgainOnlyWhenWhatItShowsChanges) {
    UiDriver d({960, 600, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    const Vec2 from = d.screenOf(0, model::pointRef(3));
    d.click(from);  // selected, so its function is drawn highlighted before and during the drag
    d.moveTo(kAway);
    d.frames(2);
    const ui::BasisPanel& panel = d.editor().lecture().basisPanel();
    const std::size_t drawn = panel.plotRenders();
    const render::Image before = panel.readback();
    d.frames(3);
    EXPECT_EQ(panel.plotRenders(), drawn) << "idle frames";
    d.drag(from, from + Vec2(40, 25));
    d.moveTo(kAway);
    d.frames(1);
    ASSERT_NE(d.model().entry(0).spec.points[3], sampleDocument().curves[0].spec.points[3]) << "the point moved";
    EXPECT_EQ(panel.plotRenders(), drawn) << "a point drag";
    EXPECT_EQ(panel.readback().rgba, before.rgba);

    const ui::ItemRect r = panel.plotRect();
    d.click({std::round(0.5 * (r.min.x + r.max.x)), std::round(0.5 * (r.min.y + r.max.y))});
    d.moveTo(kAway);
    d.frames(1);
    const std::size_t afterMarker = panel.plotRenders();
    EXPECT_GT(afterMarker, drawn) << "the marker moved";
    ASSERT_TRUE(d.clickItem("Basis/Uniform"));
    d.moveTo(kAway);
    d.frames(1);
    ASSERT_EQ(d.model().entry(0).spec.knotKind, core::KnotKind::Uniform);
    EXPECT_GT(panel.plotRenders(), afterMarker) << "new knots";
}

}  // namespace
}  // namespace curvedit::testing
