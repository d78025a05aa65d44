// Test support: pixel lookup and colour arithmetic for numeric checks.
#include "support_pixels.h"

#include <cmath>
#include <cstdlib>

namespace curvedit::testing {

Rgba8Pixel pixelAt(const render::Image& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
}

Rgba8Pixel pixelAtWorld(const render::Image& image, const render::View& view, core::Vec2 world) {
    const core::Vec2 s = view.camera.worldToScreen(world) * view.pixelScale;
    return pixelAt(image, static_cast<int>(std::floor(s.x)), static_cast<int>(std::floor(s.y)));
}

Rgba8Pixel bytesOf(render::Rgba c) {
    auto b = [](float v) { return static_cast<int>(std::lround(v * 255.0f)); };
    return {b(c.r), b(c.g), b(c.b), b(c.a)};
}

Rgba8Pixel blendOver(render::Rgba top, render::Rgba below) {
    const float a = top.a;
    return bytesOf({top.r * a + below.r * (1 - a), top.g * a + below.g * (1 - a),
                    top.b * a + below.b * (1 - a), 1.0f});
}

::testing::AssertionResult pixelNear(const Rgba8Pixel& actual, const Rgba8Pixel& expected,
                                     int tolerance) {
    for (int c = 0; c < 4; ++c) {
        if (std::abs(actual[c] - expected[c]) > tolerance)
            return ::testing::AssertionFailure()
                   << "pixel (" << actual[0] << ", " << actual[1] << ", " << actual[2] << ", "
                   << actual[3] << ") is not within " << tolerance << " of (" << expected[0]
                   << ", " << expected[1] << ", " << expected[2] << ", " << expected[3] << ")";
    }
    return ::testing::AssertionSuccess();
}

}  // namespace curvedit::testing
