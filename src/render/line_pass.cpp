// LinePass: uniforms and the instanced draw (see shaders/line.vert for the geometry).
#include "render/line_pass.h"

#include "render/shader_program.h"

#include <algorithm>

namespace curvedit::render {

core::Result<LinePass> LinePass::create() {
    auto program = loadProgram("line.vert", "line.frag");
    if (!program) return program.error();
    return LinePass(std::move(program).value());
}

LinePass::LinePass(Program program) : m_program(std::move(program)), m_vao(makeVertexArray()) {
    const GLuint p = m_program.get();
    m_view = ViewUniforms::locate(p);
    m_first = glGetUniformLocation(p, "u_first");
    m_count = glGetUniformLocation(p, "u_count");
    m_closed = glGetUniformLocation(p, "u_closed");
    m_halfWidth = glGetUniformLocation(p, "u_halfWidth");
    m_useTint = glGetUniformLocation(p, "u_useTint");
    m_tints = glGetUniformLocation(p, "u_tints");
    m_colour = glGetUniformLocation(p, "u_colour");
    m_alphaScale = glGetUniformLocation(p, "u_alphaScale");
}

void LinePass::draw(const View& view, const VertexBuffer& vertices, Range range,
                    const LineStyle& style, const ColourBuffer* tint) {
    const std::size_t count =
        std::min(range.count, vertices.size() - std::min(range.first, vertices.size()));
    if (count < 2) return;
    // Two points closed would be the same segment twice, blended twice: draw it open.
    const bool closed = style.closed && count >= 3;
    const std::size_t segments = closed ? count : count - 1;
    // Strokes under a pixel are drawn one pixel wide and faded, which reads as thinner and
    // does not break up into dots.
    const float width = style.widthPx * static_cast<float>(view.pixelScale);
    const float drawnWidth = std::max(width, 1.0f);

    glUseProgram(m_program.get());
    m_view.set(view);
    glUniform1i(m_first, static_cast<GLint>(range.first));
    glUniform1i(m_count, static_cast<GLint>(count));
    glUniform1i(m_closed, closed ? 1 : 0);
    glUniform1f(m_halfWidth, 0.5f * drawnWidth);
    glUniform1f(m_alphaScale, width / drawnWidth);
    setColour(m_colour, style.colour);
    glUniform1i(m_useTint, tint != nullptr ? 1 : 0);
    glUniform1i(m_tints, 1);
    bindTextureBuffer(0, vertices.texture());
    if (tint != nullptr) bindTextureBuffer(1, tint->texture());
    glBindVertexArray(m_vao.get());
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(segments));
    glBindVertexArray(0);
}

void LinePass::draw(const View& view, std::span<const Vertex> vertices, const LineStyle& style) {
    m_scratch.assign(vertices);
    draw(view, m_scratch, Range{0, vertices.size()}, style);
}

}  // namespace curvedit::render
