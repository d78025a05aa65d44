// Lecture > Geometry matrices through the real input path: the window writes the segment under t
// as T M P with the curve's own controls, converts it by M1^-1 M2 to the basis the user picks,
// draws the converted controls on the canvas where they are, says why a segment has no 4x4 form,
// and follows t and the curve's edits. Checked on the model, on pixels and against a golden.
#include "core/matrices.h"
#include "core/segment_geometry.h"
#include "render/support_golden.h"
#include "ui/keys.h"
#include "ui/lecture_tools.h"
#include "ui/matrix_window.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>

namespace curvedit::testing {
namespace {

using core::Vec2;
using model::pointRef;

class MatricesTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(d.ok()) << d.error();
        d.load(sampleDocument());  // the arch (clamped cubic B-spline) and the wave (Catmull-Rom)
    }
    ui::MatrixWindow& window() { return d.editor().lecture().matrixWindow(); }
    ::testing::AssertionResult toggleMatrices() {
        auto chosen = d.chooseMenu("Lecture/Geometry matrices");
        d.moveTo(kAway);
        d.frames(2);
        return chosen;
    }
    void typeT(const std::string& t) {
        ASSERT_TRUE(d.clickItem("Basis/t"));
        d.type(t);
        d.tap(ui::key::Enter);
        d.frames(2);
    }
    UiDriver d;
};

TEST_F(MatricesTest, ACatmullRomSegmentIsTMPAndConvertsToTheBasisChosen) {
    ASSERT_TRUE(d.clickItem("Inspector/Curves/wave"));
    ASSERT_TRUE(toggleMatrices());
    ASSERT_TRUE(d.editor().locator().find("Matrices"));
    typeT("1.25");
    const core::Curve& wave = d.model().curve(1);
    ASSERT_EQ(d.editor().lecture().parameter(), 1.25);
    ASSERT_TRUE(window().own());
    EXPECT_EQ(window().own()->basis, core::CubicBasis::CatmullRom);
    const std::vector<Vec2>& p = wave.points();
    EXPECT_EQ(window().own()->controls, (core::Controls4{p[0], p[1], p[2], p[3]})) << "segment 1: P0 .. P3";
    // Converted to Bézier by default: the segment's own Bézier controls, drawn on the canvas.
    ASSERT_TRUE(window().converted());
    EXPECT_EQ(window().converted()->basis, core::CubicBasis::Bezier);
    const core::BezierSegment own = wave.bezierSegment(1);
    for (std::size_t r = 0; r < 4; ++r)
        EXPECT_LT(glm::length(window().converted()->controls[r] - own.points[r]), 1e-9) << "b" << r;
    // The window first sits at the canvas's top right, over the wave in this small window:
    // dragged by its title out of the way, onto the inspector.
    const auto title = d.editor().locator().find("Matrices");
    ASSERT_TRUE(title);
    EXPECT_NEAR(title->max.x, d.editor().canvasRect().max.x - 12.0, 2.0) << "its top right corner at the canvas's";
    d.drag(rounded({title->min.x + 60.0f, title->min.y + 8.0f}), rounded({title->min.x + 360.0f, title->min.y + 8.0f}));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_GT(d.editor().locator().find("Matrices")->min.x, title->min.x + 290.0f) << "moved";
    const render::Image shot = d.capture();
    for (std::size_t r : {1u, 2u}) {  // the handles, off the curve's own points
        const Vec2 at = d.editor().camera().worldToScreen(own.points[r]);
        EXPECT_LE(distanceTo(shot, at, ui::MatrixWindow::kColour), 40) << "b" << r << " drawn at " << at.x << "," << at.y;
    }
    EXPECT_TRUE(matchesGolden("lecture", "geometry_matrices", shot));

    // To a uniform B-spline: the de Boor points d0..d3 whose T M_S d is the same segment.
    ASSERT_TRUE(d.clickItem("Matrices/to B-spline"));
    d.frames(2);
    EXPECT_EQ(window().target(), core::CubicBasis::UniformBSpline);
    ASSERT_TRUE(window().converted());
    for (double u : {0.0, 0.3, 1.0}) {
        const Vec2 got = core::evaluateCubic(core::CubicBasis::UniformBSpline, window().converted()->controls, u);
        EXPECT_LT(glm::length(got - wave.point(1.0 + u)), 1e-9) << "u = " << u;
    }
    // The own basis cannot be picked.
    ASSERT_TRUE(d.clickItem("Matrices/to Catmull-Rom"));
    d.frames(1);
    EXPECT_EQ(window().target(), core::CubicBasis::UniformBSpline);

    // A point dragged: the window follows the curve.
    const Vec2 p2 = d.model().curve(1).points()[2];
    const Vec2 from = rounded(d.screenOf(1, pointRef(2)));
    d.drag(from, from + Vec2(0, -30));
    d.frames(2);
    ASSERT_NE(d.model().curve(1).points()[2], p2) << "the drag moved P2";
    ASSERT_TRUE(window().own());
    EXPECT_EQ(window().own()->controls[2], d.model().curve(1).points()[2]);

    // The steppers go to the next and the previous segment (t to its middle), the panel hidden too.
    d.tap('B');
    d.frames(2);
    ASSERT_TRUE(d.clickItem("Matrices/next segment"));
    d.frames(2);
    EXPECT_EQ(d.editor().lecture().parameter(), 2.5);
    ASSERT_TRUE(window().own());
    EXPECT_EQ(window().own()->interval, (core::Interval{2.0, 3.0}));
    ASSERT_TRUE(d.clickItem("Matrices/previous segment"));
    d.frames(2);
    EXPECT_EQ(d.editor().lecture().parameter(), 1.5);
    // The target picked stays picked for the next curve that allows it.
    EXPECT_EQ(window().target(), core::CubicBasis::UniformBSpline);
}

TEST_F(MatricesTest, WithThePanelHiddenTIsClampedIntoTheCurveShown) {
    // t = 0.5 on the wave (domain [0, 4]); the panel hidden, the arch made uniform (domain
    // [3, 5], and M_S for its segments): the window shows its first segment at u = 0.
    ASSERT_TRUE(d.clickItem("Inspector/Curves/wave"));
    ASSERT_TRUE(toggleMatrices());
    typeT("0.5");
    d.tap('B');
    d.frames(2);
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    d.frames(2);
    ASSERT_TRUE(d.model().setKnots(0, core::KnotKind::Uniform).ok());
    d.frames(2);
    const core::Curve& arch = d.model().curve(0);
    ASSERT_TRUE(window().own()) << window().refusal();
    ASSERT_EQ(arch.domain().t0, 3.0);
    EXPECT_EQ(window().own()->interval.t0, arch.domain().t0) << "the first segment";
    EXPECT_EQ(window().u(), 0.0) << "t = 0.5 clamped into [3, 5]: u = 0, not -2.5";
    const Vec2 shown = core::evaluateCubic(window().own()->basis, window().own()->controls, 0.0);
    EXPECT_LT(glm::length(shown - arch.point(arch.domain().t0)), 1e-9) << "u = 0, on the curve";
}

TEST_F(MatricesTest, AClampedBSplinesEndSegmentsSayWhyTheyHaveNoMS) {
    ASSERT_TRUE(toggleMatrices());  // the arch: 5 points, knots 0,0,0,0,1,2,2,2,2
    EXPECT_FALSE(window().own());
    EXPECT_NE(window().refusal().find("not equally spaced"), std::string::npos) << window().refusal();
    // Made uniform (the ruler's preset), every segment has M_S.
    ASSERT_TRUE(d.clickItem("Basis/Uniform"));
    d.frames(2);
    ASSERT_TRUE(window().own()) << window().refusal();
    EXPECT_EQ(window().own()->basis, core::CubicBasis::UniformBSpline);
    // Closed from the menu again: nothing drawn, nothing converted.
    ASSERT_TRUE(toggleMatrices());
    EXPECT_FALSE(d.editor().locator().find("Matrices"));
    EXPECT_FALSE(window().converted());
}

}  // namespace
}  // namespace curvedit::testing
