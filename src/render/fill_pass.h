// FillPass: translucent polygon fills (the convex hull) drawn by stencil-then-cover, so a union
// of overlapping polygons is tinted once and any simple polygon fills correctly.
#pragma once
#include "core/result.h"
#include "render/gl_objects.h"
#include "render/palette.h"
#include "render/pass_common.h"
#include "render/vertex_buffer.h"
#include "render/view.h"

#include <span>

namespace curvedit::render {

struct FillStyle {
    Rgba colour = kDarkPalette.hullFill;
};

class FillPass {
public:
    static core::Result<FillPass> create();

    /// Fills the union of the polygons vertices[polygons[i]] (nonzero winding). Needs a stencil
    /// buffer in the bound framebuffer, cleared to 0 (Renderer::beginFrame does that); leaves it 0.
    void draw(const View& view, const VertexBuffer& vertices, std::span<const Range> polygons,
              const FillStyle& style);
    /// Streams the polygons' vertices through a buffer the pass owns.
    void draw(const View& view, std::span<const Vertex> vertices, std::span<const Range> polygons,
              const FillStyle& style);

private:
    explicit FillPass(Program program);
    void bindAttributes(const VertexBuffer& vertices);

    Program m_program;
    VertexArray m_vao;
    VertexBuffer m_scratch;
    ViewUniforms m_view;
    GLint m_colour;
};

}  // namespace curvedit::render
