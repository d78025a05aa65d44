// Test support: the reference canvas scene (a cubic Bézier with its control polygon, hull and
// control points over the grid, plus a thick amber stroke) and the helpers that build it.
#pragma once
#include "render/offscreen.h"
#include "render/renderer.h"
#include "render/vertex_buffer.h"
#include "render/view.h"

#include <array>
#include <vector>

namespace curvedit::testing {

/// The cubic Bézier with these controls sampled at `samples` + 1 evenly spaced t in [0, 1]
/// (t stored in each vertex), in double and then rounded to float as core's tessellation does.
std::vector<render::Vertex> bezierVertices(const std::array<core::Vec2, 4>& controls, int samples);
std::vector<render::Vertex> toVertices(std::span<const core::Vec2> points);

struct ReferenceScene {
    // Document coordinates; the view shows x in [-8, 8] and y in [-6, 6] at 20 px per unit.
    std::array<core::Vec2, 4> controls{{{-6, -4}, {-3, 4.5}, {2, -4.5}, {6, 3}}};
    std::array<core::Vec2, 4> hull{{{-6, -4}, {2, -4.5}, {6, 3}, {-3, 4.5}}};
    std::array<core::Vec2, 3> stroke{{{-7, 5.5}, {0, 5.5}, {7, 4}}};
    float strokeWidthPx = 6.0f;
    float curveWidthPx = 2.5f;
    std::size_t hoveredPoint = 1;

    static render::View view(double pixelScale);  ///< 320 x 240 logical pixels
    void draw(render::Renderer& renderer, const render::View& view) const;
};

/// Renders the scene into a fresh offscreen target of the view's size and reads it back.
render::Image renderReferenceScene(render::Renderer& renderer, double pixelScale);

}  // namespace curvedit::testing
