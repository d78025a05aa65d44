// The renderer draws the reference scene: specific pixels checked by number, then the whole
// picture against goldens at scale 1 and at HiDPI scale 2.
#include "support_gl.h"
#include "support_golden.h"
#include "support_pixels.h"
#include "support_scene.h"

#include <epoxy/gl.h>

namespace curvedit {
namespace {

using namespace testing;
namespace r = render;

using RendererScene = RendererTest;

const r::Palette& pal = r::kDarkPalette;

TEST_F(RendererScene, KnownPixelsHaveKnownColours) {
    const r::Image image = renderReferenceScene(renderer(), 1.0);
    ASSERT_EQ(image.width, 320);
    const r::View v = ReferenceScene::view(1.0);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    // Far from everything, between grid lines: the background itself.
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {7.5, -5.5}), bytesOf(pal.background), 0));
    // Grid: x = 7 is a minor line, x = 5 a major one, x = 0 the y axis (1.5 px: one full column
    // left of x = 0 and one half-strength column right of it), y = 0 the x axis.
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {7.0, -5.5}), bytesOf(pal.gridMinor), 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {5.0, -5.5}), bytesOf(pal.gridMajor), 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {-0.02, -5.5}), bytesOf(pal.axisY), 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {7.5, -0.02}), bytesOf(pal.axisX), 0));
    // Inside the hull, away from lines: the translucent fill over the background, once.
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {-2.5, -2.5}), blendOver(pal.hullFill, pal.background)));
    // The centre of the 6 px stroke (y = 5.5 is a pixel boundary: both rows are inside).
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {-3.5, 5.5}), bytesOf(pal.curveSelected), 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {-3.5, 5.5 + 0.5 / 20}), bytesOf(pal.curveSelected), 0));
    // y = 5.5 is a pixel boundary, so the horizontal part covers exactly 6 rows; 3.5 px above
    // the centre line is clear of it.
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {-3.5, 5.5 + 3.5 / 20}), bytesOf(pal.background), 0));
    // Across the sloped part (x = 3.5), some rows are fully covered and the edges are blended.
    int full = 0, blended = 0;
    for (double dy = -0.5; dy <= 0.5; dy += 1.0 / 20) {
        const auto p = pixelAtWorld(image, v, {3.5, 4.75 + dy});
        if (pixelNear(p, bytesOf(pal.curveSelected), 0)) ++full;
        else if (!pixelNear(p, bytesOf(pal.background), 0)) ++blended;
    }
    EXPECT_GE(full, 4);
    EXPECT_GE(blended, 2);
    // Control point 3's centre is the marker's fill; control point 1 is the hovered marker.
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {6, 3}), bytesOf(pal.pointFill), 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {-3, 4.5}), bytesOf(pal.pointSelected), 0));
    // 4 px right of point 3's centre lies in its dark outline ring (radius 4.5 px, ring 1.5 px).
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {6 + 4.0 / 20, 3}), bytesOf(pal.pointOutline), 24));
    // The curve passes through its end control points... and at t = 0.5 through B(0.5).
    const r::Vertex mid = bezierVertices(ReferenceScene{}.controls, 2)[1];
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, v, {mid.x, mid.y}), bytesOf(pal.curve), 40))
        << "B(0.5) = (" << mid.x << ", " << mid.y << ")";
}

TEST_F(RendererScene, MatchesGoldenAtScale1) {
    EXPECT_TRUE(matchesGolden("render", "scene", renderReferenceScene(renderer(), 1.0)));
}

TEST_F(RendererScene, MatchesGoldenAtHiDpiScale2) {
    EXPECT_TRUE(matchesGolden("render", "scene_hidpi2", renderReferenceScene(renderer(), 2.0)));
}

// The stroke's fully covered rows across its width: 6 at scale 1, 12 at scale 2.
int opaqueRowsAcrossStroke(const r::Image& image, const r::View& v) {
    const core::Vec2 s = v.camera.worldToScreen({-3.5, 5.5}) * v.pixelScale;
    const int x = static_cast<int>(s.x);
    int rows = 0;
    for (int y = 0; y < image.height; ++y)
        if (pixelNear(pixelAt(image, x, y), bytesOf(pal.curveSelected), 0)) ++rows;
    return rows;
}

TEST_F(RendererScene, ScaleTwoDoublesPixelSizes) {
    const r::Image one = renderReferenceScene(renderer(), 1.0);
    const r::Image two = renderReferenceScene(renderer(), 2.0);
    ASSERT_EQ(two.width, 640);
    ASSERT_EQ(two.height, 480);
    EXPECT_EQ(opaqueRowsAcrossStroke(one, ReferenceScene::view(1.0)), 6);
    EXPECT_EQ(opaqueRowsAcrossStroke(two, ReferenceScene::view(2.0)), 12);
    // Same document point, same colour, at both scales.
    EXPECT_TRUE(pixelNear(pixelAtWorld(two, ReferenceScene::view(2.0), {6, 3}), bytesOf(pal.pointFill), 0));
}

TEST_F(RendererScene, CanvasInAPartOfTheWindowLeavesTheRestAloneAndRestoresState) {
    // A 200 x 150 window at HiDPI scale 2 whose canvas sits below a 20 px menu bar and right of a
    // 50 px panel, as the editor lays it out; the ui draws ImGui over it afterwards.
    r::OffscreenTarget& t = target(400, 300);
    glClearColor(1, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    r::View v;
    v.pixelScale = 2.0;
    v.framebufferWidth = 400;
    v.framebufferHeight = 300;
    v.camera.viewportOrigin = {50, 20};
    v.camera.viewportSize = {150, 130};
    v.camera.zoom = 10;
    renderer().beginFrame(v);
    renderer().drawGrid();
    const r::Vertex dot{0, 0, 0};
    renderer().drawPoints(std::span(&dot, 1), {});
    renderer().endFrame();
    const bool scissorAfterEnd = glIsEnabled(GL_SCISSOR_TEST);
    const bool stencilAfterEnd = glIsEnabled(GL_STENCIL_TEST);
    GLint viewportAfterEnd[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewportAfterEnd);
    r::Image image = t.read();
    const Rgba8Pixel magenta{255, 0, 255, 255};
    EXPECT_TRUE(pixelNear(pixelAt(image, 99, 200), magenta, 0));   // the panel
    EXPECT_TRUE(pixelNear(pixelAt(image, 300, 39), magenta, 0));   // the menu bar
    EXPECT_TRUE(pixelNear(pixelAt(image, 100, 40), bytesOf(pal.background), 0));
    // The document origin is the canvas centre: logical (125, 85), device (250, 170).
    EXPECT_TRUE(pixelNear(pixelAt(image, 250, 170), bytesOf(pal.pointFill), 0));

    // After endFrame (checked before read(), which changes state itself) nothing clipped or
    // tested any more, and the viewport was the whole framebuffer again: a clear then reaches
    // every pixel.
    EXPECT_FALSE(scissorAfterEnd);
    EXPECT_FALSE(stencilAfterEnd);
    EXPECT_EQ(viewportAfterEnd[2], 400);
    EXPECT_EQ(viewportAfterEnd[3], 300);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    image = t.read();
    EXPECT_TRUE(pixelNear(pixelAt(image, 250, 170), {0, 255, 0, 255}, 0));
    EXPECT_TRUE(pixelNear(pixelAt(image, 0, 0), {0, 255, 0, 255}, 0));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace curvedit
