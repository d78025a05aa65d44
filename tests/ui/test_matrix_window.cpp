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
    // The window first covers the canvas's top left: dragged by its title out of the way.
    const auto title = d.editor().locator().find("Matrices");
    ASSERT_TRUE(title);
    d.drag(rounded({title->min.x + 60.0f, title->min.y + 8.0f}), rounded({title->min.x + 460.0f, title->min.y + 8.0f}));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_GT(d.editor().locator().find("Matrices")->min.x, title->min.x + 390.0f) << "moved";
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
    const Vec2 from = rounded(d.screenOf(1, pointRef(2)));
    d.drag(from, from + Vec2(0, -30));
    d.frames(2);
    ASSERT_TRUE(window().own());
    EXPECT_EQ(window().own()->controls[2], d.model().curve(1).points()[2]);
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
