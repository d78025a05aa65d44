// LinePass: anti-aliased polylines of a width in pixels, expanded in the shader (instanced quads
// per segment, round joins and caps), one colour per polyline and an optional per-vertex tint.
#pragma once
#include "core/result.h"
#include "render/gl_objects.h"
#include "render/palette.h"
#include "render/pass_common.h"
#include "render/vertex_buffer.h"
#include "render/view.h"

#include <span>

namespace curvedit::render {

struct LineStyle {
    Rgba colour = kDarkPalette.curve;
    float widthPx = 2.0f;  ///< logical pixels; multiplied by the view's pixel scale
    bool closed = false;   ///< join the last vertex to the first (a repeated first vertex is fine)
};

class LinePass {
public:
    static core::Result<LinePass> create();

    /// Draws vertices[range] as one polyline, or as several where it holds break vertices
    /// (isBreak: one draw for many polylines, each with open ends). `tint`, when given, is
    /// parallel to `vertices` and multiplies the colour per vertex (interpolated along each
    /// segment).
    void draw(const View& view, const VertexBuffer& vertices, Range range, const LineStyle& style,
              const ColourBuffer* tint = nullptr);
    /// Convenience for small, changing polylines (control polygons, handles): streams `vertices`
    /// through a buffer the pass owns, then draws them all.
    void draw(const View& view, std::span<const Vertex> vertices, const LineStyle& style);

private:
    explicit LinePass(Program program);

    Program m_program;
    VertexArray m_vao;  // core profile needs one bound even with no attributes
    VertexBuffer m_scratch;
    ViewUniforms m_view;
    GLint m_first, m_count, m_closed, m_halfWidth, m_useTint, m_tints, m_colour, m_alphaScale;
};

}  // namespace curvedit::render
