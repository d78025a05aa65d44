// PointPass: a per-point tint multiplies fill and outline, so markers of many colours are one
// draw with the pixels of one draw per colour (the canvas rings every control of a long curve).
#include "support_gl.h"
#include "support_pixels.h"

#include "render/renderer.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace curvedit {
namespace {

using namespace testing;
namespace r = render;

class PointPassTest : public RendererTest {
protected:
    r::View view() const { return r::fullView({0, 0}, 1.0, 160, 120); }
};

TEST_F(PointPassTest, TintedPointsInOneDrawMatchOneDrawPerColour) {
    // Overlapping markers, so that the order of drawing shows too.
    const std::vector<r::Vertex> points = {{-40, 0, 0}, {-30, 5, 0}, {-20, 0, 0}, {30, -20, 0}};
    const std::vector<r::Rgba> colours = {r::rgb(0xe06c75), r::rgb(0x98c379), r::rgb(0x61afef), r::rgb(0xe5c07b)};
    const r::Rgba white{1, 1, 1, 1};
    r::OffscreenTarget& t = target(160, 120);

    renderer().beginFrame(view(), {0, 0, 0, 1});
    for (std::size_t i = 0; i < points.size(); ++i)
        renderer().drawPoints(std::span(&points[i], 1), {r::withAlpha(colours[i], 0.5f), colours[i], 17.0f, 2.5f});
    renderer().endFrame();
    const r::Image apart = t.read();

    r::VertexBuffer vertices;
    r::ColourBuffer tints;
    vertices.assign(points);
    std::vector<r::Rgba8> bytes;
    for (const r::Rgba& c : colours) bytes.push_back(r::toRgba8(c));
    tints.assign(bytes);
    renderer().beginFrame(view(), {0, 0, 0, 1});
    renderer().drawPoints(vertices, {0, points.size()}, {r::withAlpha(white, 0.5f), white, 17.0f, 2.5f}, &tints);
    renderer().endFrame();
    const r::Image together = t.read();

    int worst = 0, differing = 0;
    for (std::size_t i = 0; i < apart.rgba.size(); ++i) {
        const int d = std::abs(int(apart.rgba[i]) - int(together.rgba[i]));
        worst = std::max(worst, d);
        differing += d > 0 ? 1 : 0;
    }
    // The colour reaches the shader as 8-bit texels rather than floats: at most 1 level apart.
    EXPECT_LE(worst, 1) << differing << " channels differ";
    // Not vacuous: the outline of the last point is its own colour.
    EXPECT_TRUE(pixelNear(pixelAtWorld(together, view(), {30.5, -12.0}), {0xe5, 0xc0, 0x7b, 255}, 24));
}

}  // namespace
}  // namespace curvedit
