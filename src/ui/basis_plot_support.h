// What the basis panel's two plots (the basis functions, and the Cox-de Boor levels of
// basis_panel_levels.cpp) share: plot vertices, colours for ImGui, knot marks and their dots.
#pragma once
#include "core/curve.h"
#include "render/palette.h"
#include "render/vertex_buffer.h"

#include <imgui.h>

#include <algorithm>
#include <cstddef>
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

}  // namespace curvedit::ui::basis_plot
