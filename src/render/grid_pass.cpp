// GridPass: picks the spacing for the zoom and anchors the lattice near the camera (in double)
// so that the shader works with small numbers.
#include "render/grid_pass.h"

#include "render/shader_program.h"

#include <algorithm>

namespace curvedit::render {

core::Result<GridPass> GridPass::create() {
    auto program = loadProgram("grid.vert", "grid.frag");
    if (!program) return program.error();
    return GridPass(std::move(program).value());
}

GridPass::GridPass(Program program) : m_program(std::move(program)), m_vao(makeVertexArray()) {
    const GLuint p = m_program.get();
    m_view = ViewUniforms::locate(p);
    m_gridOffset = glGetUniformLocation(p, "u_gridOffset");
    m_minorStep = glGetUniformLocation(p, "u_minorStep");
    m_majorStep = glGetUniformLocation(p, "u_majorStep");
    m_lineHalfWidth = glGetUniformLocation(p, "u_lineHalfWidth");
    m_axisHalfWidth = glGetUniformLocation(p, "u_axisHalfWidth");
    m_axisPixels = glGetUniformLocation(p, "u_axisPixels");
    m_minorColour = glGetUniformLocation(p, "u_minorColour");
    m_majorColour = glGetUniformLocation(p, "u_majorColour");
    m_axisXColour = glGetUniformLocation(p, "u_axisXColour");
    m_axisYColour = glGetUniformLocation(p, "u_axisYColour");
}

void GridPass::draw(const View& view, const GridStyle& style) {
    // Spacing is chosen in logical pixels so that a HiDPI screen shows the same grid, sharper.
    const GridSpacing spacing = gridSpacing(view.camera.zoom, style.minMinorSpacingPx);
    const core::Vec2 c = view.camera.center;
    const core::Vec2 anchor{snapToStep(c.x, spacing.major), snapToStep(c.y, spacing.major)};
    const core::Vec2 axis = view.worldToFramebuffer({0.0, 0.0});
    const float scale = static_cast<float>(view.pixelScale);

    glUseProgram(m_program.get());
    m_view.set(view);
    glUniform2f(m_gridOffset, static_cast<float>(c.x - anchor.x), static_cast<float>(c.y - anchor.y));
    glUniform1f(m_minorStep, static_cast<float>(spacing.minor));
    glUniform1f(m_majorStep, static_cast<float>(spacing.major));
    glUniform1f(m_lineHalfWidth, 0.5f * style.lineWidthPx * scale);
    glUniform1f(m_axisHalfWidth, 0.5f * style.axisWidthPx * scale);
    // Far off-screen the axis position may not fit a float's range usefully; clamp it away.
    const double far = 1e7;
    glUniform2f(m_axisPixels, static_cast<float>(std::clamp(axis.x, -far, far)),
                static_cast<float>(std::clamp(axis.y, -far, far)));
    setColour(m_minorColour, style.minor);
    setColour(m_majorColour, style.major);
    setColour(m_axisXColour, style.axisX);
    setColour(m_axisYColour, style.axisY);
    glBindVertexArray(m_vao.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

}  // namespace curvedit::render
