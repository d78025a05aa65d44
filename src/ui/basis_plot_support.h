// What the basis panel's two plots (the basis functions, and the Cox-de Boor levels of
// basis_panel_levels.cpp) share: plot vertices, colours for ImGui, knot marks and their dots.
#pragma once
#include "core/flatten.h"
#include "render/palette.h"
#include "render/renderer.h"
#include "render/vertex_buffer.h"

#include <imgui.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace curvedit::ui::basis_plot {

inline render::Vertex vertex(double x, double y) { return {static_cast<float>(x), static_cast<float>(y), 0.0f}; }

inline ImU32 imColour(render::Rgba c) {
    return IM_COL32(static_cast<int>(c.r * 255.0f + 0.5f), static_cast<int>(c.g * 255.0f + 0.5f),
                    static_cast<int>(c.b * 255.0f + 0.5f), static_cast<int>(c.a * 255.0f + 0.5f));
}

inline bool contains(const std::vector<std::size_t>& v, std::size_t i) { return std::find(v.begin(), v.end(), i) != v.end(); }

/// The knot values in [from, to] with their multiplicities, ascending.
std::vector<std::pair<double, int>> knotMarks(const std::vector<double>& knots, double from, double to);

/// A knot's dot on the plot's bottom line grows with its multiplicity (logical pixels).
inline float knotDotDiameter(int multiplicity) { return 5.0f + 2.0f * static_cast<float>(multiplicity - 1); }

/// Past this many functions a plot cannot tell them apart: the basis plot draws each over its
/// support only, without the knot lines, and the levels only those near t. Drawn whole, n
/// strokes along the b = 0 line cost n full-width lines of fragments a frame; for 10,000 points,
/// seconds a frame under llvmpipe.
constexpr std::size_t kManyFunctions = 256;

/// The knots: a vertical line from y0 to y1 at each mark's x(value) (unless `lines` is false),
/// all in one draw, and under the plot a dot at dotY sized by multiplicity, a run of equal dots
/// a draw (plot units, between beginFrame and endFrame).
void drawKnots(render::Renderer& renderer, render::VertexBuffer& lineBuffer, render::VertexBuffer& dotBuffer,
               const std::vector<std::pair<double, int>>& marks, const std::function<double(double)>& x, double y0,
               double y1, double dotY, bool lines);

/// Appends a graph's vertices to `all`, after a break if anything past `first` is there already
/// (graphs drawn back to back in one draw). A jump (degree 0, a knot of full multiplicity) is
/// drawn apart, not as a riser: the function has no value between its two sides.
void appendGraph(std::vector<render::Vertex>& all, std::size_t first, const core::Polyline& graph);

}  // namespace curvedit::ui::basis_plot
