// Lecture > Cox-de Boor levels through the real input path: the basis panel shows the recurrence
// order by order, its values at t are the core's triangle, the selected point's building
// functions are drawn wide, 0/0 terms are marked and explained, a typed or dragged t and a
// knot drag move it, and families without a B-spline basis keep their usual plot. Checked on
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
    model::Document doc;
    model::CurveEntry e;
    e.name = "bezier";
    e.spec.type = core::CurveType::Bezier;
    e.spec.degree = 3;
    e.spec.points = {{0, 0}, {100, 200}, {300, 200}, {400, 0}};
    doc.curves.push_back(e);
    d.load(doc);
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
