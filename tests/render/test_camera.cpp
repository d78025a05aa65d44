// The 2D camera and the grid spacing: pure math, no GL.
#include "render/camera.h"
#include "render/grid_spacing.h"
#include "render/view.h"

#include <gtest/gtest.h>

namespace curvedit {
namespace {

using render::Camera2D;
using core::Vec2;

Camera2D canvas() {
    Camera2D c;
    c.center = {3.0, -2.0};
    c.zoom = 40.0;
    c.viewportOrigin = {100.0, 20.0};  // a canvas below a menu bar, right of a panel
    c.viewportSize = {800.0, 600.0};
    return c;
}

void expectNear(Vec2 a, Vec2 b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
}

TEST(Camera2D, CentreLandsMidViewportAndYGoesUp) {
    const Camera2D c = canvas();
    expectNear(c.worldToScreen(c.center), {500.0, 320.0}, 1e-12);
    // One unit up in the document is 40 pixels up on screen (smaller screen y).
    expectNear(c.worldToScreen(c.center + Vec2(1.0, 1.0)), {540.0, 280.0}, 1e-12);
}

TEST(Camera2D, ScreenToWorldInvertsWorldToScreen) {
    const Camera2D c = canvas();
    for (Vec2 p : {Vec2(0, 0), Vec2(-1234.5, 987.25), Vec2(1e4, -1e4), Vec2(3.0, -2.0)})
        expectNear(c.screenToWorld(c.worldToScreen(p)), p, 1e-9 * (1 + glm::length(p)));
}

TEST(Camera2D, ZoomAboutKeepsThePointUnderTheCursorFixed) {
    Camera2D c = canvas();
    for (Vec2 cursor : {Vec2(150, 40), Vec2(777, 555), Vec2(500, 320)}) {
        for (double factor : {1.1, 1 / 1.1, 8.0, 0.01}) {
            Camera2D z = c;
            const Vec2 under = z.screenToWorld(cursor);
            z.zoomAbout(cursor, factor);
            EXPECT_NEAR(z.zoom, c.zoom * factor, 1e-12 * c.zoom * factor);
            expectNear(z.worldToScreen(under), cursor, 1e-9);
            expectNear(z.screenToWorld(cursor), under, 1e-9);
        }
    }
    // Zooming about any point other than the centre moves the centre.
    c.zoomAbout({150, 40}, 2.0);
    EXPECT_GT(glm::length(c.center - canvas().center), 1.0);
}

TEST(Camera2D, ZoomIsClamped) {
    Camera2D c = canvas();
    c.zoomAbout({200, 200}, 1e30);
    EXPECT_EQ(c.zoom, Camera2D::kMaxZoom);
    c.zoomAbout({200, 200}, 1e-60);
    EXPECT_EQ(c.zoom, Camera2D::kMinZoom);
}

TEST(Camera2D, PanMovesContentWithTheMouse) {
    Camera2D c = canvas();
    const Vec2 p{5.0, 1.0};
    const Vec2 before = c.worldToScreen(p);
    c.panByPixels({30.0, -12.0});
    expectNear(c.worldToScreen(p), before + Vec2(30.0, -12.0), 1e-9);
}

TEST(Camera2D, FitShowsTheBoxWithItsMargin) {
    Camera2D c = canvas();
    c.fit({-10, -1}, {30, 4}, 20.0);
    // 40 units wide into 760 px: 19 px per unit (the height would allow more).
    EXPECT_NEAR(c.zoom, 19.0, 1e-12);
    expectNear(c.worldToScreen({-10, 1.5}), {120.0, 320.0}, 1e-9);
}

TEST(Camera2D, FitInASmallViewportShrinksTheMarginToAFifthOfItsSmallerSide) {
    Camera2D c = canvas();
    c.viewportSize = {300.0, 100.0};
    c.fit({0, 0}, {10, 10}, 48.0);
    // A 48 px margin would leave 4 px of 100; a fifth of 100 (20 px) leaves 60: 6 px per unit.
    EXPECT_NEAR(c.zoom, 6.0, 1e-12);
    c.viewportSize = {800.0, 600.0};
    c.fit({0, 0}, {10, 10}, 48.0);
    EXPECT_NEAR(c.zoom, (600.0 - 96.0) / 10.0, 1e-12) << "a large viewport keeps the margin asked for";
}

TEST(View, FramebufferCoordinatesScaleWithHiDpiAndFlipY) {
    render::View v;
    v.camera = canvas();
    v.pixelScale = 2.0;
    v.framebufferWidth = 2000;
    v.framebufferHeight = 1300;
    // Screen (500, 320) is device (1000, 640) from the top: 660 from the bottom.
    expectNear(v.worldToFramebuffer(v.camera.center), {1000.0, 660.0}, 1e-9);
    EXPECT_EQ(v.framebufferZoom(), 80.0);
    const auto rect = v.viewportRect();
    EXPECT_EQ(rect[0], 200);
    EXPECT_EQ(rect[1], 1300 - 1240);
    EXPECT_EQ(rect[2], 1600);
    EXPECT_EQ(rect[3], 1200);
    EXPECT_NEAR(v.tessellationTolerance(), 0.25 / 80.0, 1e-15);
}

TEST(GridSpacing, StepsAreOneTwoFiveAndNeverTooDense) {
    struct Case { double zoom, minor, major; };
    for (const Case& k : {Case{20, 1, 5}, Case{24, 0.5, 5}, Case{12, 1, 5}, Case{11.9, 2, 10},
                          Case{3, 5, 50}, Case{2.4, 5, 50}, Case{2.3, 10, 50}, Case{1e4, 0.002, 0.01},
                          Case{1e-3, 20000, 100000}}) {
        const render::GridSpacing s = render::gridSpacing(k.zoom, 12.0);
        EXPECT_NEAR(s.minor, k.minor, 1e-9 * k.minor) << "zoom " << k.zoom;
        EXPECT_NEAR(s.major, k.major, 1e-9 * k.major) << "zoom " << k.zoom;
        EXPECT_GE(s.minor * k.zoom, 12.0 * (1 - 1e-9));
    }
    EXPECT_EQ(render::snapToStep(3.74, 0.5), 3.5);
    EXPECT_EQ(render::snapToStep(-3.76, 0.5), -4.0);
}

}  // namespace
}  // namespace curvedit
