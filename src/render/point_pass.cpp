// PointPass: uniforms and the instanced draw (see shaders/point.*).
#include "render/point_pass.h"

#include "render/shader_program.h"

#include <algorithm>

namespace curvedit::render {

core::Result<PointPass> PointPass::create() {
    auto program = loadProgram("point.vert", "point.frag");
    if (!program) return program.error();
    return PointPass(std::move(program).value());
}

PointPass::PointPass(Program program) : m_program(std::move(program)), m_vao(makeVertexArray()) {
    const GLuint p = m_program.get();
    m_view = ViewUniforms::locate(p);
    m_first = glGetUniformLocation(p, "u_first");
    m_radius = glGetUniformLocation(p, "u_radius");
    m_fill = glGetUniformLocation(p, "u_fill");
    m_outline = glGetUniformLocation(p, "u_outline");
    m_outlineWidth = glGetUniformLocation(p, "u_outlineWidth");
    m_diamond = glGetUniformLocation(p, "u_diamond");
    m_useTint = glGetUniformLocation(p, "u_useTint");
    m_tints = glGetUniformLocation(p, "u_tints");
}

void PointPass::draw(const View& view, const VertexBuffer& vertices, Range range, const PointStyle& style,
                     const ColourBuffer* tint) {
    const std::size_t count =
        std::min(range.count, vertices.size() - std::min(range.first, vertices.size()));
    if (count == 0) return;
    const float scale = static_cast<float>(view.pixelScale);
    glUseProgram(m_program.get());
    m_view.set(view);
    glUniform1i(m_first, static_cast<GLint>(range.first));
    glUniform1f(m_radius, 0.5f * style.diameterPx * scale);
    glUniform1f(m_outlineWidth, style.outlineWidthPx * scale);
    glUniform1i(m_diamond, style.shape == PointShape::Diamond ? 1 : 0);
    setColour(m_fill, style.fill);
    setColour(m_outline, style.outline);
    glUniform1i(m_useTint, tint != nullptr ? 1 : 0);
    glUniform1i(m_tints, 1);
    bindTextureBuffer(0, vertices.texture());
    if (tint != nullptr) bindTextureBuffer(1, tint->texture());
    glBindVertexArray(m_vao.get());
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count));
    glBindVertexArray(0);
}

void PointPass::draw(const View& view, std::span<const Vertex> points, const PointStyle& style) {
    m_scratch.assign(points);
    draw(view, m_scratch, Range{0, points.size()}, style);
}

}  // namespace curvedit::render
