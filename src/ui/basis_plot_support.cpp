// Knot marks for the basis panel's plots (basis_plot_support.h).
#include "ui/basis_plot_support.h"

namespace curvedit::ui::basis_plot {

std::vector<std::pair<double, int>> knotMarks(const std::vector<double>& knots, double from, double to) {
    std::vector<std::pair<double, int>> marks;
    for (double k : knots) {
        if (k < from || k > to) continue;
        if (!marks.empty() && marks.back().first == k) ++marks.back().second;
        else marks.push_back({k, 1});
    }
    return marks;
}

void drawKnots(render::Renderer& r, render::VertexBuffer& lineBuffer, render::VertexBuffer& dotBuffer,
               const std::vector<std::pair<double, int>>& marks, const std::function<double(double)>& x, double y0,
               double y1, double dotY, bool lines) {
    const render::Palette& pal = render::kDarkPalette;
    std::vector<render::Vertex> knotLines, knotDots;
    for (const auto& [k, mult] : marks) {
        if (lines) {
            if (!knotLines.empty()) knotLines.push_back(render::breakAfter(knotLines.back()));
            knotLines.insert(knotLines.end(), {vertex(x(k), y0), vertex(x(k), y1)});
        }
        knotDots.push_back(vertex(x(k), dotY));
    }
    lineBuffer.assign(knotLines);
    r.drawLine(lineBuffer, {0, knotLines.size()}, {pal.gridMinor, 1.0f});
    dotBuffer.assign(knotDots);
    render::forEachRun(marks.size(), [&](std::size_t a, std::size_t b) { return marks[a].second == marks[b].second; },
                       [&](render::Range run) {
                           const float size = knotDotDiameter(marks[run.first].second);
                           r.drawPoints(dotBuffer, run, {pal.controlPolygon, pal.pointOutline, size, 1.0f});
                       });
}

void appendGraph(std::vector<render::Vertex>& all, std::size_t first, const core::Polyline& graph) {
    if (graph.points.empty()) return;
    if (all.size() > first) all.push_back(render::breakAfter(all.back()));
    std::size_t nextJump = 0;
    for (std::size_t j = 0; j < graph.points.size(); ++j) {
        all.push_back(vertex(graph.points[j].x, graph.points[j].y));
        if (nextJump < graph.jumps.size() && graph.jumps[nextJump] == j) {
            all.push_back(render::breakAfter(all.back()));
            ++nextJump;
        }
    }
}

}  // namespace curvedit::ui::basis_plot
