// PointPass: round (or diamond) anti-aliased point markers (filled, outlined or both) of a size in pixels.
#pragma once
#include "core/result.h"
#include "render/gl_objects.h"
#include "render/palette.h"
#include "render/pass_common.h"
#include "render/vertex_buffer.h"
#include "render/view.h"

#include <span>

namespace curvedit::render {

/// A disc for control points; a diamond (a square on its corner) for markers that must not be
/// taken for one, such as the parameter t on the curve.
enum class PointShape { Disc, Diamond };

struct PointStyle {
    Rgba fill = kDarkPalette.pointFill;        ///< alpha 0 for an outlined ring
    Rgba outline = kDarkPalette.pointOutline;
    float diameterPx = 9.0f;                   ///< logical pixels, outer edge to outer edge
    float outlineWidthPx = 1.5f;               ///< 0 for a plain disc
    PointShape shape = PointShape::Disc;       ///< diameterPx is then corner to corner
};

class PointPass {
public:
    static core::Result<PointPass> create();

    /// One marker at each of vertices[range] (t is ignored). `tint`, when given, is parallel to
    /// `vertices` and multiplies the fill and outline colours per point.
    void draw(const View& view, const VertexBuffer& vertices, Range range, const PointStyle& style,
              const ColourBuffer* tint = nullptr);
    /// Streams `points` through a buffer the pass owns (control points change every drag frame).
    void draw(const View& view, std::span<const Vertex> points, const PointStyle& style);

private:
    explicit PointPass(Program program);

    Program m_program;
    VertexArray m_vao;
    VertexBuffer m_scratch;
    ViewUniforms m_view;
    GLint m_first, m_radius, m_fill, m_outline, m_outlineWidth, m_diamond, m_useTint, m_tints;
};

}  // namespace curvedit::render
