// Test support: reading pixels of a rendered picture by document position and comparing them
// with palette colours.
#pragma once
#include "render/offscreen.h"
#include "render/palette.h"
#include "render/view.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace curvedit::testing {

using Rgba8Pixel = std::array<int, 4>;

/// The picture pixel (top-down rows) containing the screen position of a document point.
Rgba8Pixel pixelAtWorld(const render::Image& image, const render::View& view, core::Vec2 world);
Rgba8Pixel pixelAt(const render::Image& image, int x, int y);

/// A colour as the framebuffer stores it when drawn opaque: components x 255, rounded.
Rgba8Pixel bytesOf(render::Rgba c);
/// `top` (straight alpha) blended over an opaque `below`, as premultiplied blending gives it.
Rgba8Pixel blendOver(render::Rgba top, render::Rgba below);

/// Every channel within `tolerance` steps.
::testing::AssertionResult pixelNear(const Rgba8Pixel& actual, const Rgba8Pixel& expected,
                                     int tolerance = 1);

}  // namespace curvedit::testing
