// Every spline type of the lecture as the editor shows it: the bundled example of each type with
// its control polygon, convex hull and basis panel, compared with a golden per type.
#include "io/json_format.h"
#include "render/support_golden.h"
#include "ui/basis_panel.h"
#include "ui/lecture_tools.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace curvedit::testing {
namespace {

using core::Vec2;

// The largest channel difference between the pixel at screen position p and the canvas colour.
int distanceFromBackground(const render::Image& image, Vec2 p) {
    const std::uint8_t* px = image.pixel(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    const int background[3] = {0x1b, 0x1e, 0x24};
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(px[c] - background[c]));
    return worst;
}

class SplineTypes : public ::testing::TestWithParam<std::string> {};

TEST_P(SplineTypes, ExampleWithPolygonHullAndBasisPanel) {
    const std::string name = GetParam();
    const auto doc = io::loadDocument(std::string(CURVEDIT_SOURCE_DIR) + "/assets/examples/" + name + ".json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    d.editor().viewOptions().controlPolygon = true;
    d.editor().viewOptions().hull = true;
    d.editor().viewOptions().basisPanel = true;
    d.load(*doc);
    d.model().selectCurve(0);
    d.moveTo({-500, -500});
    d.frames(3);
    const render::Image shot = d.capture();
    // The curve itself is drawn where p(t) is, for several t across the domain.
    const core::Curve& curve = d.model().curve(0);
    for (double f : {0.1, 0.37, 0.5, 0.81}) {
        const double t = curve.domain().t0 + f * curve.domain().length();
        const Vec2 at = d.editor().camera().worldToScreen(curve.point(t));
        EXPECT_GT(distanceFromBackground(shot, at), 40) << name << ": nothing drawn at p(" << t << ")";
    }
    EXPECT_TRUE(matchesGolden("ui", "type_" + name, shot));
    // Every basis value is in view: the list takes two columns rather than scroll (the glyph
    // has 18 points), one where one fits.
    const ui::BasisPanel::LegendLayout legend = d.editor().lecture().basisPanel().legendLayout();
    EXPECT_TRUE(legend.fits) << name << ": " << legend.columns << " columns";
    if (name == "glyph") {
        EXPECT_EQ(legend.columns, 2u) << "18 values";
    }
    if (name == "bspline") {
        EXPECT_EQ(legend.columns, 1u) << "7 values, in one column while they fit";
    }
}

// How far the pixels on a small circle about p stray from the canvas colour, at most.
int ringContrast(const render::Image& image, Vec2 p, double radius) {
    int most = 0;
    for (int k = 0; k < 24; ++k) {
        const double a = k * (2.0 * M_PI / 24.0);
        most = std::max(most, distanceFromBackground(image, p + radius * Vec2(std::cos(a), std::sin(a))));
    }
    return most;
}

// The end condition of a Catmull-Rom can be seen: extrapolated end tangents come from phantom
// points 2 p0 - p1 and 2 p[n-1] - p[n-2], drawn as faint hollow rings joined to the ends; with
// zero end tangents the phantoms lie on p1 and p[n-2] and nothing is drawn beyond the ends.
TEST(CatmullRomEnds, ThePhantomPointsOfExtrapolatedEndsAreDrawnAndZeroEndsHaveNone) {
    const auto doc = io::loadDocument(std::string(CURVEDIT_SOURCE_DIR) + "/assets/examples/catmull-rom.json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    d.editor().viewOptions().basisPanel = false;
    d.load(*doc);
    const ui::Rect canvas = d.editor().canvasRect();
    d.wheel((canvas.min + canvas.max) * 0.5, -3.0f);  // zoom out: the phantoms lie past the ends
    d.moveTo({-500, -500});
    d.frames(2);
    const core::CurveSpec& spec = d.model().entry(0).spec;
    ASSERT_EQ(spec.endTangents, core::EndTangents::Extrapolate);
    const std::size_t n = spec.points.size();
    const Vec2 phantoms[2] = {2.0 * spec.points[0] - spec.points[1], 2.0 * spec.points[n - 1] - spec.points[n - 2]};
    const Vec2 outward[2] = {glm::normalize(spec.points[0] - spec.points[1]), glm::normalize(spec.points[n - 1] - spec.points[n - 2])};
    const render::Image extrapolated = d.capture();
    for (int k = 0; k < 2; ++k) {
        const Vec2 at = d.editor().camera().worldToScreen(phantoms[k]);
        ASSERT_TRUE(at.x > canvas.min.x + 8 && at.x < canvas.max.x - 8 && at.y > canvas.min.y + 8 && at.y < canvas.max.y - 8)
            << "phantom " << k << " on the canvas at " << at.x << ", " << at.y;
        EXPECT_GT(ringContrast(extrapolated, at, 3.4), 25) << "the ring of phantom " << k;
        // Past the phantom, away from the curve, the line stops: the canvas is bare there.
        const Vec2 beyond = d.editor().camera().worldToScreen(phantoms[k]) + 14.0 * Vec2(outward[k].x, -outward[k].y);
        EXPECT_LT(distanceFromBackground(extrapolated, beyond), 25) << "nothing beyond phantom " << k;
    }
    // Hovered, a phantom says what it is (no control: nothing grabs it); elsewhere, no tooltip.
    for (int k = 0; k < 2; ++k) {
        d.moveTo(glm::round(d.editor().camera().worldToScreen(phantoms[k])));
        d.frames(2);
        EXPECT_TRUE(d.shownTooltip().has_value()) << "over phantom " << k;
        EXPECT_FALSE(d.editor().canvas().hovered()) << "a phantom is no handle";
    }
    d.moveTo({-500, -500});
    d.frames(2);
    EXPECT_FALSE(d.shownTooltip().has_value());
    ASSERT_TRUE(d.model().setEndTangents(0, core::EndTangents::Zero).ok());
    d.frames(2);
    const render::Image zero = d.capture();
    for (int k = 0; k < 2; ++k) {
        const Vec2 at = d.editor().camera().worldToScreen(phantoms[k]);
        EXPECT_LT(ringContrast(zero, at, 3.4), 25) << "zero end tangents: no phantom " << k;
    }
}

INSTANTIATE_TEST_SUITE_P(Examples, SplineTypes,
                         ::testing::Values("polyline", "hermite", "bezier", "catmull-rom", "bspline", "nurbs",
                                           "nurbs-circle", "bspline-closed", "glyph"),
                         [](const auto& info) {
                             std::string s = info.param;
                             for (char& c : s)
                                 if (c == '-') c = '_';
                             return s;
                         });

}  // namespace
}  // namespace curvedit::testing
