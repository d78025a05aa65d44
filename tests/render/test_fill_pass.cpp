// FillPass and PointPass: a union of overlapping polygons is tinted once, concave polygons fill
// by winding, the stencil is left clean; markers are round, filled or outlined rings.
#include "support_gl.h"
#include "support_pixels.h"
#include "support_scene.h"

namespace curvedit {
namespace {

using namespace testing;
namespace r = render;

const r::Rgba kBlack{0, 0, 0, 1};
const r::Rgba kHalfGreen{0, 1, 0, 0.5f};

class FillPassTest : public RendererTest {
protected:
    r::View view() const { return r::fullView({0, 0}, 1.0, 120, 100); }
    r::Image fill(const std::vector<r::Vertex>& vertices, const std::vector<r::Range>& polygons) {
        r::OffscreenTarget& t = target(120, 100);
        renderer().beginFrame(view(), kBlack);
        renderer().fills().draw(view(), vertices, polygons, {kHalfGreen});
        renderer().endFrame();
        return t.read();
    }
};

std::vector<r::Vertex> square(double x0, double y0, double x1, double y1) {
    const std::array<core::Vec2, 4> corners{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
    return toVertices(corners);
}

TEST_F(FillPassTest, OverlappingPolygonsAreTintedOnce) {
    auto vertices = square(-40, -30, 10, 20);
    const auto second = square(-10, -10, 40, 35);
    vertices.insert(vertices.end(), second.begin(), second.end());
    const r::Image image = fill(vertices, {{0, 4}, {4, 4}});
    const Rgba8Pixel once = blendOver(kHalfGreen, kBlack);
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {-30, 0}), once));  // first only
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {30, 30}), once));  // second only
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {0, 0}), once));    // both: still once
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {30, -20}), bytesOf(kBlack), 0));
}

TEST_F(FillPassTest, ConcavePolygonFillsOnlyItsInside) {
    // An L shape: its notch at the top right must stay empty (a plain fan would cover it).
    const std::array<core::Vec2, 6> ell{{{-40, -40}, {40, -40}, {40, 0}, {0, 0}, {0, 40}, {-40, 40}}};
    const r::Image image = fill(toVertices(ell), {{0, 6}});
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {20, -20}), blendOver(kHalfGreen, kBlack)));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {-20, 20}), blendOver(kHalfGreen, kBlack)));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {20, 20}), bytesOf(kBlack), 0));
}

TEST_F(FillPassTest, StencilIsCleanAfterwardsSoTheNextFillIsRight) {
    r::OffscreenTarget& t = target(120, 100);
    renderer().beginFrame(view(), kBlack);
    renderer().fills().draw(view(), square(-40, -30, 10, 20), std::vector<r::Range>{{0, 4}}, {kHalfGreen});
    // A second fill over the first in the same frame blends over it once more: 0.75 green.
    renderer().fills().draw(view(), square(-20, -20, 30, 30), std::vector<r::Range>{{0, 4}}, {kHalfGreen});
    renderer().endFrame();
    const r::Image image = t.read();
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {0, 0}), {0, 191, 0, 255}));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {25, 25}), {0, 128, 0, 255}));
}

TEST_F(FillPassTest, PointMarkersAreRoundDiscsOrRings) {
    const std::vector<r::Vertex> points{{-30, 0, 0}, {30, 0, 1}};
    r::OffscreenTarget& t = target(120, 100);
    renderer().beginFrame(view(), kBlack);
    renderer().drawPoints(std::span(points).first(1),
                          {.fill = {1, 1, 1, 1}, .outline = {1, 0, 0, 1}, .diameterPx = 20, .outlineWidthPx = 3});
    renderer().drawPoints(std::span(points).last(1),
                          {.fill = {0, 0, 0, 0}, .outline = {1, 1, 1, 1}, .diameterPx = 20, .outlineWidthPx = 2});
    renderer().endFrame();
    const r::Image image = t.read();
    // Filled marker: white centre, red ring 8.5 px out, nothing beyond the 10 px radius; round,
    // so the square's corner (7.5, 7.5) at 10.6 px is outside.
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {-30, 0}), {255, 255, 255, 255}, 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {-30 + 8.5, 0.5}), {255, 0, 0, 255}, 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {-30 + 11.5, 0.5}), {0, 0, 0, 255}, 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {-30 + 7.5, 7.5}), {0, 0, 0, 255}, 0));
    // Ring: hollow middle, white 8.5 px out.
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {30.5, 0.5}), {0, 0, 0, 255}, 0));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {30 + 8.5, 0.5}), {255, 255, 255, 255}, 1));
}

}  // namespace
}  // namespace curvedit
