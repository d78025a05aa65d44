// FillPass: two passes over triangle fans. First the fans count winding in the stencil (colour
// writes off); then the same fans paint where the count is nonzero and reset it to zero there,
// so each sample is painted once however many fans cover it.
#include "render/fill_pass.h"

#include "render/shader_program.h"

namespace curvedit::render {

core::Result<FillPass> FillPass::create() {
    auto program = loadProgram("fill.vert", "fill.frag");
    if (!program) return program.error();
    return FillPass(std::move(program).value());
}

FillPass::FillPass(Program program) : m_program(std::move(program)), m_vao(makeVertexArray()) {
    m_view = ViewUniforms::locate(m_program.get());
    m_colour = glGetUniformLocation(m_program.get(), "u_colour");
}

void FillPass::bindAttributes(const VertexBuffer& vertices) {
    glBindVertexArray(m_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, vertices.buffer());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void FillPass::draw(const View& view, const VertexBuffer& vertices,
                    std::span<const Range> polygons, const FillStyle& style) {
    auto drawFans = [&] {
        for (const Range& r : polygons) {
            if (r.count < 3 || r.first + r.count > vertices.size()) continue;
            glDrawArrays(GL_TRIANGLE_FAN, static_cast<GLint>(r.first), static_cast<GLsizei>(r.count));
        }
    };
    glUseProgram(m_program.get());
    m_view.set(view);
    setColour(m_colour, style.colour);
    bindAttributes(vertices);
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xff);

    // Winding count: front faces add one, back faces subtract one.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
    glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    drawFans();

    // Cover: paint nonzero samples and zero them, which also leaves the stencil clean.
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    drawFans();

    glDisable(GL_STENCIL_TEST);
    glBindVertexArray(0);
}

void FillPass::draw(const View& view, std::span<const Vertex> vertices,
                    std::span<const Range> polygons, const FillStyle& style) {
    m_scratch.assign(vertices);
    draw(view, m_scratch, polygons, style);
}

}  // namespace curvedit::render
