// The basis panel's GL objects, shared by its two plots (basis_panel.cpp, basis_panel_levels.cpp).
#pragma once
#include "render/renderer.h"
#include "render/texture_target.h"
#include "render/vertex_buffer.h"
#include "ui/basis_panel.h"

#include <optional>

namespace curvedit::ui {

struct BasisPanel::Gpu {
    render::Renderer renderer;
    std::optional<render::TextureTarget> target;
    // Every graph's vertices back to back (a break between two graphs) and their colours,
    // uploaded once a frame and drawn in one draw per line width; the knot lines, knot marks
    // and dots likewise uploaded once each, not once per line or dot.
    render::VertexBuffer graphs, dots, knotLines, knotDots;
    render::ColourBuffer graphTints;
};

}  // namespace curvedit::ui
