// The basis panel's Cox-de Boor levels (Lecture > Cox-de Boor levels): one strip per order of
// the recurrence, from the boxes of order 1 at the top to the curve's own order at the bottom,
// on the same t axis as the knot ruler, and beside them the triangle of values at t.
//
// Why strips and not one plot: each order is a blend of two neighbours of the order above it,
// so the eye should go from a function to the two it is made of, straight up. The functions
// that build the selected point's basis function (N_{c,r} .. N_{c+k-r,r} at order r, a triangle
// that narrows to N_{c,k}) are drawn wide, so that the widening support (one span an order) and
// the smoothing can be followed down; a repeated knot shows as a function of an upper order that
// is missing (0 everywhere, its 0/0 kept out) and as a jump one order further down.
#include "core/cox_de_boor_levels.h"
#include "ui/basis_panel.h"
#include "ui/basis_panel_gpu.h"
#include "ui/basis_plot_support.h"
#include "ui/tooltip.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace curvedit::ui {
namespace {

using basis_plot::imColour;
using basis_plot::vertex;

// Past this many functions an order cannot tell them apart, and drawing all of them (each
// order has as many) would cost what the basis plot avoids: only those near t are drawn.
constexpr std::size_t kManyFunctions = 256;
constexpr std::size_t kNearT = 12;  // functions on each side of t's span, then

// The 0/0 mark: violet, apart from the selection's amber (it is no warning either).
const ImVec4 kZeroOverZeroColour(0.78f, 0.55f, 0.92f, 1.0f);
const ImVec4 kChainColour(0.95f, 0.71f, 0.31f, 1.0f);  // the highlighted entries of the main list

// Colours by index at every order: N_{i,r} takes control i's hue (no index is a Hermite
// tangent here: no point count).
render::Rgba levelColour(std::size_t i) { return basisColour(i, 0); }

std::string nameOf(std::size_t i, int r) {
    char text[40];
    std::snprintf(text, sizeof text, "N_{%zu,%d}", i, r);
    return text;
}

}  // namespace

std::optional<std::size_t> BasisPanel::chainOf(const core::Curve& curve, const std::vector<std::size_t>& highlighted) {
    if (highlighted.size() != 1 || highlighted.front() >= curve.points().size()) return std::nullopt;
    return highlighted.front();
}

BasisPanel::Strip BasisPanel::strip(int order, double imageHeight) const {
    const int k = m_recurrence ? m_recurrence->order : 1;
    const double inner = std::max(1.0, imageHeight - kMarginTop - kMarginBottom);
    // Gaps keep the strips apart; never more than a quarter of the height in all.
    const double gap = k > 1 ? std::min(7.0, 0.25 * inner / (k - 1)) : 0.0;
    const double slot = (inner - gap * (k - 1)) / k;
    // Value 1 a little below the strip's top, so that a box or a peak at 1 does not run into
    // the strip above.
    return {kMarginBottom + (k - order) * (slot + gap), slot * 0.86};
}

ItemRect BasisPanel::levelStrip(int order) const {
    if (!m_recurrence || order < 1 || order > m_recurrence->order) return {};
    const Strip s = strip(order, m_plotHeight);
    const float bottom = m_plotRect.min.y + m_plotHeight;
    return {ImVec2(m_plotRect.min.x, bottom - static_cast<float>(s.bottom + s.height)),
            ImVec2(m_plotRect.max.x, bottom - static_cast<float>(s.bottom))};
}

void BasisPanel::renderLevels(const core::Curve& curve, const std::vector<std::size_t>& highlighted, double width,
                              double height, double pixelScale) {
    const core::RecurrenceKnots& rk = *m_recurrence;
    const std::vector<double>& u = rk.knots;
    const int k = rk.order;
    const core::Interval dom = curve.domain();
    const double sx = (width - kMarginLeft - m_marginRight) / (dom.t1 - dom.t0);
    auto X = [&](double t) { return kMarginLeft + (t - dom.t0) * sx; };
    render::Renderer& r = m_gpu->renderer;
    const render::Palette& pal = render::kDarkPalette;
    const double top = strip(1, height).bottom + strip(1, height).height, bottom = strip(k, height).bottom;

    // Each strip's b = 0 line, brighter, and b = 1, fainter; the knots across all strips.
    std::vector<render::Vertex> zeros, ones;
    for (int order = 1; order <= k; ++order) {
        const Strip s = strip(order, height);
        for (auto* lines : {&zeros, &ones}) {
            const double y = lines == &zeros ? s.bottom : s.bottom + s.height;
            if (!lines->empty()) lines->push_back(render::breakAfter(lines->back()));
            lines->insert(lines->end(), {vertex(X(dom.t0), y), vertex(X(dom.t1), y)});
        }
    }
    const auto marks = basis_plot::knotMarks(u, dom.t0, dom.t1);
    std::vector<render::Vertex> knotLines, knotDots;
    for (const auto& [knot, mult] : marks) {
        if (marks.size() <= kManyFunctions) {
            if (!knotLines.empty()) knotLines.push_back(render::breakAfter(knotLines.back()));
            knotLines.insert(knotLines.end(), {vertex(X(knot), bottom), vertex(X(knot), top)});
        }
        knotDots.push_back(vertex(X(knot), kMarginBottom * 0.5));
    }
    m_gpu->knotLines.assign(knotLines);
    r.drawLine(m_gpu->knotLines, {0, knotLines.size()}, {pal.gridMinor, 1.0f});
    r.drawLine(ones, {pal.gridMinor, 1.0f});
    r.drawLine(zeros, {pal.gridMajor, 1.0f});
    m_gpu->knotDots.assign(knotDots);
    render::forEachRun(marks.size(), [&](std::size_t a, std::size_t b) { return marks[a].second == marks[b].second; },
                       [&](render::Range run) {
                           const float size = basis_plot::knotDotDiameter(marks[run.first].second);
                           r.drawPoints(m_gpu->knotDots, run, {pal.controlPolygon, pal.pointOutline, size, 1.0f});
                       });

    // The graphs, order by order: those that build the selected point's function last and wider.
    const std::optional<std::size_t> chain = chainOf(curve, highlighted);
    const std::size_t m = u.size() - 1, functions = m - static_cast<std::size_t>(k) + 1;
    const std::size_t span = m_triangle.empty() || m_triangle[0].empty() ? 0 : m_triangle[0][0].index;
    const bool many = functions > kManyFunctions;
    std::vector<render::Vertex> all;
    std::vector<render::Rgba8> tints;
    render::Range widths[2];
    for (int pass = 0; pass < 2; ++pass) {
        widths[pass].first = all.size();
        for (int order = 1; order <= k; ++order) {
            const Strip s = strip(order, height);
            const core::PlotFrame frame{{kMarginLeft - dom.t0 * sx, s.bottom}, {sx, s.height}};
            const std::size_t count = m - static_cast<std::size_t>(order) + 1;  // N_{0,r} .. N_{m-r,r}
            const std::size_t last = static_cast<std::size_t>(k - order);
            for (std::size_t i = 0; i < count; ++i) {
                const bool inChain = chain && i >= *chain && i <= *chain + last;
                if (inChain != (pass == 1)) continue;
                if (many && !inChain && (i + kNearT + static_cast<std::size_t>(k) < span || i > span + kNearT)) continue;
                auto graph = core::plotRecurrenceFunction(u, i, order, dom.t0, dom.t1, frame, 0.2 / pixelScale);
                if (!graph || graph->points.empty()) continue;
                if (all.size() > widths[pass].first) all.push_back(render::breakAfter(all.back())), tints.push_back({});
                // A jump is drawn apart, not as a riser, as in the basis plot.
                std::size_t nextJump = 0;
                for (std::size_t j = 0; j < graph->points.size(); ++j) {
                    all.push_back(vertex(graph->points[j].x, graph->points[j].y));
                    if (nextJump < graph->jumps.size() && graph->jumps[nextJump] == j) {
                        all.push_back(render::breakAfter(all.back()));
                        ++nextJump;
                    }
                }
                // With a point selected, the rest recede.
                const render::Rgba c = levelColour(i);
                tints.resize(all.size(), render::toRgba8(chain && !inChain ? render::withAlpha(c, 0.45f) : c));
            }
        }
        widths[pass].count = all.size() - widths[pass].first;
    }
    m_gpu->graphs.assign(all);
    m_gpu->graphTints.assign(tints);
    for (int pass = 0; pass < 2; ++pass)
        r.drawLine(m_gpu->graphs, widths[pass], {{1, 1, 1, 1}, pass == 1 ? 2.75f : 1.5f}, &m_gpu->graphTints);

    // The marker through every strip, and a dot at each value of the triangle at t.
    const render::Vertex marker[] = {vertex(X(m_t), bottom), vertex(X(m_t), top)};
    r.drawLine(marker, {render::withAlpha(pal.pointFill, 0.7f), 1.5f});
    std::vector<render::Vertex> dots;
    std::vector<const core::RecurrenceValue*> dotOf;
    for (const auto& row : m_triangle) {
        for (const core::RecurrenceValue& v : row) {
            const Strip s = strip(v.order, height);
            dots.push_back(vertex(X(m_t), s.bottom + v.value * s.height));
            dotOf.push_back(&v);
        }
    }
    m_gpu->dots.assign(dots);
    for (std::size_t d = 0; d < dots.size(); ++d) {
        const core::RecurrenceValue& v = *dotOf[d];
        const bool inChain = chain && v.index >= *chain && v.index <= *chain + static_cast<std::size_t>(k - v.order);
        r.drawPoints(m_gpu->dots, {d, 1}, {levelColour(v.index), pal.pointOutline, inChain ? 8.0f : 6.0f, 1.0f});
    }
}

void BasisPanel::drawLevelLabels(ImDrawList* list, ImVec2 plotMin) const {
    // "r=1" .. "r=k" in the left margin, at each strip's middle; where the strips are lower
    // than a line of text, the first and the last only (the rest would overlap).
    const int k = m_recurrence->order;
    const float h = ImGui::GetTextLineHeight();
    const ImU32 grey = IM_COL32(141, 150, 168, 255);
    for (int order = 1; order <= k; ++order) {
        const Strip s = strip(order, m_plotHeight);
        if (s.height < h && order != 1 && order != k) continue;
        char text[16];
        std::snprintf(text, sizeof text, "r=%d", order);
        const float y = plotMin.y + m_plotHeight - static_cast<float>(s.bottom + 0.5 * s.height) - 0.5f * h;
        list->AddText(ImVec2(plotMin.x + 3.0f, y), grey, text);
    }
}

void BasisPanel::drawLevelList(const core::Curve& curve, const std::vector<std::size_t>& highlighted,
                               ItemLocator& locator) {
    const std::vector<double>& u = m_recurrence->knots;
    const int k = m_recurrence->order;
    const std::optional<std::size_t> chain = chainOf(curve, highlighted);
    ImDrawList* list = ImGui::GetWindowDrawList();
    const float h = ImGui::GetTextLineHeight();
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(style.ItemSpacing.x, 2.0f));
    for (int order = 1; order <= k && order <= static_cast<int>(m_triangle.size()); ++order) {
        const auto& row = m_triangle[static_cast<std::size_t>(order - 1)];
        double sum = 0.0;
        for (const core::RecurrenceValue& v : row) sum += v.value;
        ImGui::TextDisabled("order %d: sum %.4f", order, sum);
        locator.recordLastItem("Basis/order " + std::to_string(order));
        if (ImGui::IsItemHovered())
            tooltip("Order %d (degree %d): the %zu functions N_{i,%d} not zero at t. They sum to 1 wherever\n"
                    "%d knots lie on each side of t, as they do inside the curve's domain.",
                    order, order - 1, row.size(), order, order);
        for (const core::RecurrenceValue& v : row) {
            ImGui::BeginGroup();
            const ImVec2 at = ImGui::GetCursorScreenPos();
            list->AddRectFilled(ImVec2(at.x, at.y + 2.0f), ImVec2(at.x + h - 4.0f, at.y + h - 2.0f),
                                imColour(levelColour(v.index)));
            ImGui::Dummy(ImVec2(h, h));
            ImGui::SameLine();
            const bool inChain = chain && v.index >= *chain && v.index <= *chain + static_cast<std::size_t>(k - order);
            const double shown = std::abs(v.value) < 5e-5 ? 0.0 : v.value;
            ImGui::TextColored(inChain ? kChainColour : style.Colors[ImGuiCol_Text], "%s %.4f", nameOf(v.index, order).c_str(),
                               shown);
            if (v.left.zeroOverZero || v.right.zeroOverZero) {
                ImGui::SameLine();
                ImGui::TextColored(kZeroOverZeroColour, "0/0");
            }
            ImGui::EndGroup();
            locator.recordLastItem("Basis/" + nameOf(v.index, order));
            if (ImGui::IsItemHovered()) tooltip("%s", core::explainRecurrence(u, v, m_t).c_str());
        }
    }
    ImGui::PopStyleVar();
}

}  // namespace curvedit::ui
