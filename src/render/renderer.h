// The canvas renderer: the four passes behind one object, and the frame's GL state. It draws
// into whatever framebuffer is bound (the window's or an OffscreenTarget), so ImGui can draw its
// frame on top afterwards (ImGui_ImplOpenGL3_RenderDrawData after endFrame).
#pragma once
#include "core/result.h"
#include "render/fill_pass.h"
#include "render/grid_pass.h"
#include "render/line_pass.h"
#include "render/palette.h"
#include "render/point_pass.h"
#include "render/vertex_buffer.h"
#include "render/view.h"

#include <span>

namespace curvedit::render {

/// A hull: translucent fill and an outline drawn by the LinePass.
struct HullStyle {
    Rgba fill = kDarkPalette.hullFill;
    Rgba outline = kDarkPalette.hullOutline;
    float outlineWidthPx = 1.0f;
};

class Renderer {
public:
    /// Compiles every pass's shaders; needs a current GL 3.3 core context.
    static core::Result<Renderer> create();

    /// Sets the viewport and scissor to the view's canvas, clears it to `background` (and the
    /// stencil to 0), and sets premultiplied blending. Call with the target framebuffer bound.
    void beginFrame(const View& view, Rgba background = kDarkPalette.background);
    /// Restores what ImGui's backend and others expect: no scissor, no stencil, the viewport on
    /// the whole framebuffer, no program or vertex array bound.
    void endFrame();

    void drawGrid(const GridStyle& style = {}) { m_grid.draw(m_view, style); }
    void drawLine(const VertexBuffer& vertices, Range range, const LineStyle& style,
                  const ColourBuffer* tint = nullptr) {
        m_line.draw(m_view, vertices, range, style, tint);
    }
    void drawLine(std::span<const Vertex> vertices, const LineStyle& style) {
        m_line.draw(m_view, vertices, style);
    }
    void drawPoints(const VertexBuffer& vertices, Range range, const PointStyle& style,
                    const ColourBuffer* tint = nullptr) {
        m_point.draw(m_view, vertices, range, style, tint);
    }
    void drawPoints(std::span<const Vertex> points, const PointStyle& style) {
        m_point.draw(m_view, points, style);
    }
    /// Fills the union of the polygons and outlines each one (closed).
    void drawHull(std::span<const Vertex> vertices, std::span<const Range> polygons,
                  const HullStyle& style = {});

    const View& view() const { return m_view; }
    LinePass& lines() { return m_line; }
    PointPass& points() { return m_point; }
    FillPass& fills() { return m_fill; }
    GridPass& grid() { return m_grid; }

private:
    Renderer(LinePass line, PointPass point, FillPass fill, GridPass grid)
        : m_line(std::move(line)), m_point(std::move(point)), m_fill(std::move(fill)),
          m_grid(std::move(grid)) {}

    LinePass m_line;
    PointPass m_point;
    FillPass m_fill;
    GridPass m_grid;
    VertexBuffer m_hullScratch;
    View m_view;
};

}  // namespace curvedit::render
