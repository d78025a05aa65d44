// Test support: the reference scene, drawn through the public Renderer API only.
#include "support_scene.h"

#include <gtest/gtest.h>

namespace curvedit::testing {

std::vector<render::Vertex> bezierVertices(const std::array<core::Vec2, 4>& p, int samples) {
    std::vector<render::Vertex> out;
    for (int i = 0; i <= samples; ++i) {
        const double t = static_cast<double>(i) / samples;
        const double u = 1.0 - t;
        const core::Vec2 q =
            u * u * u * p[0] + 3.0 * u * u * t * p[1] + 3.0 * u * t * t * p[2] + t * t * t * p[3];
        out.push_back({static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(t)});
    }
    return out;
}

std::vector<render::Vertex> toVertices(std::span<const core::Vec2> points) {
    std::vector<render::Vertex> out;
    for (std::size_t i = 0; i < points.size(); ++i)
        out.push_back({static_cast<float>(points[i].x), static_cast<float>(points[i].y),
                       static_cast<float>(i)});
    return out;
}

render::View ReferenceScene::view(double pixelScale) {
    return render::fullView({0.0, 0.0}, 20.0, static_cast<int>(320 * pixelScale),
                            static_cast<int>(240 * pixelScale), pixelScale);
}

void ReferenceScene::draw(render::Renderer& renderer, const render::View& view) const {
    const render::Palette& pal = render::kDarkPalette;
    renderer.beginFrame(view);
    renderer.drawGrid();
    const auto hullVertices = toVertices(hull);
    const render::Range hullRange{0, hullVertices.size()};
    renderer.drawHull(hullVertices, std::span(&hullRange, 1));
    renderer.drawLine(toVertices(controls), {pal.controlPolygon, 1.25f, false});
    renderer.drawLine(bezierVertices(controls, 64), {pal.curve, curveWidthPx, false});
    renderer.drawLine(toVertices(stroke), {pal.curveSelected, strokeWidthPx, false});
    const auto points = toVertices(controls);
    renderer.drawPoints(points, render::PointStyle{});
    render::PointStyle hovered;
    hovered.fill = pal.pointSelected;
    hovered.diameterPx = 12.0f;
    renderer.drawPoints(std::span(points).subspan(hoveredPoint, 1), hovered);
    renderer.endFrame();
}

render::Image renderReferenceScene(render::Renderer& renderer, double pixelScale) {
    const render::View v = ReferenceScene::view(pixelScale);
    auto target = render::OffscreenTarget::create(v.framebufferWidth, v.framebufferHeight, 4);
    EXPECT_TRUE(target) << target.error().message;
    if (!target) return {};
    ReferenceScene{}.draw(renderer, v);
    return target->read();
}

}  // namespace curvedit::testing
