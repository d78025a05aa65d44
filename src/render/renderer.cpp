// Renderer: pass creation and per-frame GL state.
#include "render/renderer.h"

namespace curvedit::render {

core::Result<Renderer> Renderer::create() {
    auto line = LinePass::create();
    if (!line) return line.error();
    auto point = PointPass::create();
    if (!point) return point.error();
    auto fill = FillPass::create();
    if (!fill) return fill.error();
    auto grid = GridPass::create();
    if (!grid) return grid.error();
    return Renderer(std::move(line).value(), std::move(point).value(), std::move(fill).value(),
                    std::move(grid).value());
}

void Renderer::beginFrame(const View& view, Rgba background) {
    m_view = view;
    const auto r = view.viewportRect();
    glViewport(r[0], r[1], r[2], r[3]);
    glEnable(GL_SCISSOR_TEST);
    glScissor(r[0], r[1], r[2], r[3]);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilMask(0xff);
    glClearColor(background.r * background.a, background.g * background.a,
                 background.b * background.a, background.a);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void Renderer::endFrame() {
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glViewport(0, 0, m_view.framebufferWidth, m_view.framebufferHeight);
    glUseProgram(0);
    glBindVertexArray(0);
    glActiveTexture(GL_TEXTURE0);
}

void Renderer::drawHull(std::span<const Vertex> vertices, std::span<const Range> polygons,
                        const HullStyle& style) {
    m_hullScratch.assign(vertices);
    m_fill.draw(m_view, m_hullScratch, polygons, FillStyle{style.fill});
    const LineStyle outline{style.outline, style.outlineWidthPx, true};
    for (const Range& r : polygons) m_line.draw(m_view, m_hullScratch, r, outline);
}

}  // namespace curvedit::render
