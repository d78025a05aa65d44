// Every spline type of the lecture as the editor shows it: the bundled example of each type with
// its control polygon, convex hull and basis panel, compared with a golden per type.
#include "io/json_format.h"
#include "render/support_golden.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>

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
