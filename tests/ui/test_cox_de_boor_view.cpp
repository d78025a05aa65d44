// Lecture > Cox-de Boor levels through the real input path: the basis panel shows the recurrence
// order by order, its values at t are the core's triangle, the selected point's building
// functions are drawn wide, 0/0 terms are marked and explained, a typed or dragged t and a
// knot drag move it, a closed curve's wrapped functions count as its first points', and families without a B-spline basis keep their usual plot. Checked on
// pixels at computed positions and against a golden in tests/golden/lecture/.
#include "core/bspline_basis.h"
#include "core/cox_de_boor_levels.h"
#include "render/support_golden.h"
#include "ui/basis_panel.h"
#include "ui/keys.h"
#include "ui/lecture_tools.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>

#include <cmath>

namespace curvedit::testing {
namespace {

using core::Vec2;
using model::pointRef;

class LevelsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(d.ok()) << d.error();
        d.load(sampleDocument());  // the arch: a clamped cubic B-spline of 5 points, domain [0, 2]
    }
    ui::LectureTools& lecture() { return d.editor().lecture(); }
    // Lecture > Cox-de Boor levels, with the mouse then moved off the menu.
    ::testing::AssertionResult toggleLevels() {
        auto chosen = d.chooseMenu("Lecture/Cox-de Boor levels");
        d.moveTo(kAway);
        d.frames(2);
        return chosen;
    }
    ui::BasisPanel& panel() { return lecture().basisPanel(); }
    // Screen x of parameter t in the plot (the domain between the margins).
    float plotX(double t) {
        const core::Interval dom = d.model().curve(0).domain();
        const ui::ItemRect r = panel().plotRect();
        const double inner = (r.max.x - r.min.x) - ui::BasisPanel::kMarginLeft - panel().plotMarginRight();
        return static_cast<float>(r.min.x + ui::BasisPanel::kMarginLeft + (t - dom.t0) / dom.length() * inner);
    }
    // Screen y of value b in the strip of `order`.
    float stripY(int order, double b) {
        const ui::ItemRect s = panel().levelStrip(order);
        return static_cast<float>(s.max.y - b * (s.max.y - s.min.y));
    }
    UiDriver d;
};

TEST_F(LevelsTest, TheBasisPanelShowsEveryOrderOfTheRecurrenceAndItsValuesAtT) {
    EXPECT_FALSE(panel().levelsShown());
    ASSERT_TRUE(toggleLevels());
    ASSERT_TRUE(panel().levelsShown());
    const std::vector<double> u{0, 0, 0, 0, 1, 2, 2, 2, 2};
    ASSERT_EQ(d.model().curve(0).knots(), u);

    // t typed exactly: 0.5, in span 3 = [0, 1).
    ASSERT_TRUE(d.clickItem("Basis/t"));
    d.type("0.5");
    d.tap(ui::key::Enter);
    d.frames(2);
    ASSERT_EQ(panel().parameter(), 0.5);
    const auto expected = core::recurrenceTriangle(u, 4, 0.5);
    const auto& shown = panel().triangle();
    ASSERT_EQ(shown.size(), 4u);
    for (std::size_t r = 0; r < 4; ++r) {
        ASSERT_EQ(shown[r].size(), r + 1);
        for (std::size_t e = 0; e <= r; ++e) {
            EXPECT_EQ(shown[r][e].index, expected[r][e].index);
            EXPECT_EQ(shown[r][e].value, expected[r][e].value);
        }
        // Every entry is listed, under its order's sum.
        EXPECT_TRUE(d.editor().locator().find("Basis/order " + std::to_string(r + 1)));
        for (const auto& v : shown[r])
            EXPECT_TRUE(d.editor().locator().find("Basis/N_{" + std::to_string(v.index) + "," + std::to_string(r + 1) + "}"));
    }
    // The bottom order is the curve's basis: its values are the panel's b_i(t).
    for (const auto& v : shown[3]) EXPECT_NEAR(v.value, panel().values()[v.index], 1e-15);

    // Order 1 is a box: N_{3,1}'s colour at height 1 across [0, 1), nothing of it over [1, 2).
    d.click(rounded(d.screenOf(0, pointRef(1))));  // select P1: its functions drawn wide
    d.moveTo(kAway);
    d.frames(2);
    const render::Image shot = d.capture();
    const render::Rgba box = ui::basisColour(3, 0);
    EXPECT_LE(distanceTo(shot, {plotX(0.25), stripY(1, 1.0)}, box), 60) << "N_{3,1} = 1 on [0, 1)";
    // Over [1, 2) the box at 1 is N_{4,1}'s (a neighbouring hue: nearer its own than N_{3,1}'s).
    const Vec2 right{plotX(1.5), stripY(1, 1.0)};
    EXPECT_LT(distanceTo(shot, right, ui::basisColour(4, 0)), distanceTo(shot, right, box)) << "N_{4,1} on [1, 2)";
    EXPECT_LE(distanceTo(shot, right, ui::basisColour(4, 0)), 40);
    // Order 2: N_{3,2} is the hat 0 -> 1 -> 0 over [0, 2], its peak at the knot 1.
    EXPECT_LE(distanceTo(shot, {plotX(1.0), stripY(2, 1.0) + 1.0f}, box), 80) << "N_{3,2}'s peak";
    // Order 4: the selected P1's N_{1,4} (wide) at its largest, about 0.58 near t = 0.5.
    const double n14 = core::coxDeBoor(u, 3, 0.5)[1];
    EXPECT_LE(distanceTo(shot, {plotX(0.5) + 6.0f, stripY(4, core::coxDeBoor(u, 3, 0.5 + 6.0 / (plotX(1) - plotX(0)))[1])},
                         ui::basisColour(1, 0)), 70)
        << "N_{1,4} = " << n14 << " at 0.5";
    EXPECT_TRUE(matchesGolden("lecture", "cox_de_boor_levels", shot));
}

TEST_F(LevelsTest, AZeroOverZeroTermIsMarkedAndExplainedOnHover) {
    ASSERT_TRUE(toggleLevels());
    panel().setParameter(0.5);
    d.frames(2);
    // N_{2,2} at 0.5: (t - u_2)/(u_3 - u_2) divides 0 by 0 (u_2 = u_3 = 0).
    const auto& row = panel().triangle()[1];
    ASSERT_EQ(row.front().index, 2u);
    EXPECT_TRUE(row.front().left.zeroOverZero);
    const auto entry = d.editor().locator().find("Basis/N_{2,2}");
    ASSERT_TRUE(entry);
    EXPECT_FALSE(d.shownTooltip());
    d.moveTo(rounded({entry->center().x, entry->center().y}));
    d.frames(2);
    EXPECT_TRUE(d.shownTooltip()) << "the recurrence of N_{2,2}, its 0/0 named";
    const std::string& why = panel().hoveredExplanation();
    EXPECT_NE(why.find("N_{2,2}(0.5) = (t - u_2)/(u_3 - u_2) N_{2,1} + (u_4 - t)/(u_4 - u_3) N_{3,1}"), std::string::npos) << why;
    EXPECT_NE(why.find("= 0/0 + (1 - 0.5)/(1 - 0) * 1"), std::string::npos) << why;
    EXPECT_NE(why.find("u_3 = u_2 = 0: N_{2,1} has no support"), std::string::npos) << why;
}

TEST_F(LevelsTest, AKnotDraggedOnTheRulerReshapesEveryOrder) {
    ASSERT_TRUE(toggleLevels());
    panel().setParameter(1.25);
    d.frames(2);
    ASSERT_EQ(panel().triangle()[0][0].index, 4u) << "t in [1, 2)";
    const std::size_t renders = panel().plotRenders();
    // The inner knot 1 dragged right, to about 1.5: t = 1.25 now lies in [0, 1.5).
    const ui::KnotRuler& ruler = panel().ruler();
    const Vec2 knot = rounded({ruler.xOf(1.0), ruler.lineY()});
    const float half = ruler.xOf(1.5) - ruler.xOf(1.0);
    d.moveTo(knot);
    d.press();
    d.moveTo(knot + Vec2(std::round(half * 0.5f), 0));
    d.moveTo(knot + Vec2(std::round(half), 0));
    d.frames(1);  // the panel draws the preview the ruler made in the frame before
    ASSERT_TRUE(ruler.preview());
    EXPECT_EQ(panel().triangle()[0][0].index, 3u) << "the preview's knots: t in [0, 1.5)";
    EXPECT_GT(panel().plotRenders(), renders) << "the strips follow the drag";
    d.release();
    d.frames(2);
    const std::vector<double> u = d.model().curve(0).knots();
    ASSERT_NEAR(u[4], 1.5, 0.05);
    // The bottom order is the curve's basis on the new knots, from the reference recurrence.
    const std::vector<double> reference = core::coxDeBoor(u, 3, 1.25);
    ASSERT_EQ(panel().triangle().size(), 4u);
    for (const auto& v : panel().triangle()[3]) EXPECT_NEAR(v.value, reference[v.index], 1e-14);
}

TEST_F(LevelsTest, AClosedCurvesWrappedFunctionsAreItsFirstPointsAndBuildTheirFunctions) {
    core::CurveSpec ring;
    ring.type = core::CurveType::BSpline;
    ring.degree = 3;
    ring.knotKind = core::KnotKind::Uniform;
    ring.closed = true;
    ring.points = {{0, 0}, {200, -60}, {400, 0}, {420, 200}, {200, 260}, {-20, 200}};
    d.load(documentOf("ring", ring));
    ASSERT_TRUE(toggleLevels());
    d.click(rounded(d.screenOf(0, pointRef(0))));
    d.moveTo(kAway);
    d.frames(2);
    // Knots 0..12, domain [3, 9]: P0's function is N_{0,4} on [0, 4] and its copy N_{6,4] on [6, 10].
    const core::Interval dom = d.model().curve(0).domain();
    ASSERT_EQ(dom.t0, 3.0);
    ASSERT_EQ(dom.t1, 9.0);
    const std::vector<double>& u = d.model().curve(0).knots();
    const double n64 = core::coxDeBoor(u, 3, 8.0)[6];
    ASSERT_NEAR(n64, 2.0 / 3.0, 1e-12);
    const render::Image shot = d.capture();
    const Vec2 peak{plotX(8.0), stripY(4, n64)};
    EXPECT_LE(distanceTo(shot, peak, ui::basisColour(0, 0)), 25) << "the copy's peak in P0's colour";
    EXPECT_LT(distanceTo(shot, peak, ui::basisColour(0, 0)), distanceTo(shot, peak, ui::basisColour(6, 0)))
        << "not in a seventh point's";
    // Wide: the pixel 1 px off the line is still its colour (the others are 1.5 px wide and faded).
    EXPECT_LE(distanceTo(shot, peak + Vec2(0, 1), ui::basisColour(0, 0)), 40);
}

TEST_F(LevelsTest, DraggingTInThePlotMovesTheTriangle) {
    ASSERT_TRUE(toggleLevels());
    const ui::ItemRect plot = panel().plotRect();
    const float y = std::round(plot.center().y);
    d.drag({std::round(plotX(0.2)), y}, {std::round(plotX(1.5)), y});
    const double t = panel().parameter();
    EXPECT_NEAR(t, 1.5, 0.02);
    ASSERT_FALSE(panel().triangle().empty());
    EXPECT_EQ(panel().triangle()[0][0].index, 4u) << "t in span 4 = [1, 2)";
    const auto expected = core::recurrenceTriangle(d.model().curve(0).knots(), 4, t);
    EXPECT_EQ(panel().triangle()[3].back().value, expected[3].back().value);
}

TEST_F(LevelsTest, ACurveWithoutABSplineBasisKeepsItsBasisPlotAndTheMenuSaysWhy) {
    ASSERT_TRUE(toggleLevels());
    ASSERT_TRUE(panel().levelsShown());
    ASSERT_TRUE(d.clickItem("Inspector/Curves/wave"));  // the Catmull-Rom
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_FALSE(panel().levelsShown());
    EXPECT_EQ(panel().values().size(), 5u) << "its own basis plot, as before";
    // Turned off, the arch shows its basis functions again.
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    d.frames(2);
    EXPECT_TRUE(panel().levelsShown());
    ASSERT_TRUE(toggleLevels());
    EXPECT_FALSE(panel().levelsShown());
    EXPECT_FALSE(lecture().options().recurrence);
}

TEST_F(LevelsTest, ABezierShowsItsBernsteinBasisAsTheTopOrderWithZeroOverZeroBelow) {
    core::CurveSpec bezier;
    bezier.type = core::CurveType::Bezier;
    bezier.degree = 3;
    bezier.points = {{0, 0}, {100, 200}, {300, 200}, {400, 0}};
    d.load(documentOf("bezier", bezier));
    ASSERT_TRUE(toggleLevels());
    ASSERT_TRUE(panel().levelsShown());
    panel().setParameter(0.25);
    d.frames(2);
    const auto& tri = panel().triangle();
    ASSERT_EQ(tri.size(), 4u);
    const double s = 0.25;
    const double bernstein[4] = {std::pow(1 - s, 3), 3 * s * std::pow(1 - s, 2), 3 * s * s * (1 - s), s * s * s};
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(tri[3][i].value, bernstein[i], 1e-15);
    int zeros = 0;
    for (const auto& row : tri)
        for (const auto& v : row) zeros += v.left.zeroOverZero + v.right.zeroOverZero;
    EXPECT_EQ(zeros, 6) << "on 0,0,0,0,1,1,1,1: two at each order from 2 up, where the ends repeat";
}

}  // namespace
}  // namespace curvedit::testing
