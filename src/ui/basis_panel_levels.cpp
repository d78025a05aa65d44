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

constexpr std::size_t kNearT = 12;  // spans on each side of t's drawn, past kManyFunctions

// The 0/0 mark: violet, apart from the selection's amber (it is no warning either).
const ImVec4 kZeroOverZeroColour(0.78f, 0.55f, 0.92f, 1.0f);
const ImVec4 kChainColour(0.95f, 0.71f, 0.31f, 1.0f);  // the highlighted entries of the main list
const ImU32 kLabelGrey = IM_COL32(141, 150, 168, 255);   // as the basis plot's labels

std::string nameOf(std::size_t i, int r) {
    char text[40];
    std::snprintf(text, sizeof text, "N_{%zu,%d}", i, r);
    return text;
}

}  // namespace

render::Rgba BasisPanel::levelColour(const core::Curve& curve, std::size_t i) {
    // N_{i,r} takes control i's hue; a closed curve's wrapped functions (past its points) are its
    // first points' again. No index is a Hermite tangent here: no point count.
    const std::size_t n = curve.points().size();
    return basisColour(curve.closed() && n > 0 ? i % n : i, 0);
}

std::vector<std::size_t> BasisPanel::chainOf(const core::Curve& curve, const std::vector<std::size_t>& highlighted) {
    if (highlighted.size() != 1 || highlighted.front() >= curve.points().size()) return {};
    // A closed curve's point c also has the wrapped function c + n at the top order.
    const std::size_t c = highlighted.front(), n = curve.points().size();
    std::vector<std::size_t> tops{c};
    if (curve.closed() && c + n < curve.effectivePoints().size()) tops.push_back(c + n);
    return tops;
}

bool BasisPanel::inChain(const std::vector<std::size_t>& chain, std::size_t i, int order) const {
    const std::size_t reach = static_cast<std::size_t>(m_recurrence->order - order);
    for (std::size_t c : chain)
        if (i >= c && i <= c + reach) return true;
    return false;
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

const std::vector<std::vector<core::Polyline>>* BasisPanel::levelGraphs(const core::Curve& curve, double width,
                                                                        double height, double pixelScale) {
    // The graphs depend on the knots and the plot's size, not on t or the selection: dragging
    // t redraws the image from them (a degree-7 curve of 256 points took 73 ms to plot).
    const std::vector<double>& u = m_recurrence->knots;
    const int k = m_recurrence->order;
    const core::Interval dom = curve.domain();
    double from = dom.t0, to = dom.t1;
    const std::size_t functions = u.size() - static_cast<std::size_t>(k);
    if (functions > basis_plot::kManyFunctions && !m_triangle.empty() && !m_triangle[0].empty()) {
        const std::size_t j = m_triangle[0][0].index;
        from = std::max(from, u[j >= kNearT ? j - kNearT : 0]);
        to = std::min(to, u[std::min(j + kNearT + 1, u.size() - 1)]);
    }
    const double tolerance = 0.2 / pixelScale;
    LevelGraphs key{u, k, from, to, width, height, tolerance, {}};
    if (m_levelGraphs && m_levelGraphs->knots == key.knots && m_levelGraphs->order == k && m_levelGraphs->from == from &&
        m_levelGraphs->to == to && m_levelGraphs->width == width && m_levelGraphs->height == height &&
        m_levelGraphs->tolerance == tolerance)
        return &m_levelGraphs->graphs;
    const double sx = (width - kMarginLeft - m_marginRight) / (dom.t1 - dom.t0);
    std::vector<core::PlotFrame> frames;
    for (int order = 1; order <= k; ++order) {
        const Strip s = strip(order, height);
        frames.push_back({{kMarginLeft - dom.t0 * sx, s.bottom}, {sx, s.height}});
    }
    auto graphs = core::plotRecurrenceLevels(u, k, from, to, frames, tolerance);
    if (!graphs) {
        m_levelGraphs.reset();
        return nullptr;
    }
    key.graphs = std::move(graphs).value();
    m_levelGraphs = std::move(key);
    return &m_levelGraphs->graphs;
}

void BasisPanel::renderLevels(const core::Curve& curve, const std::vector<std::size_t>& highlighted, double width,
                              double height, double pixelScale) {
    const std::vector<double>& u = m_recurrence->knots;
    const int k = m_recurrence->order;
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
    basis_plot::drawKnots(r, m_gpu->knotLines, m_gpu->knotDots, marks, X, bottom, top, kMarginBottom * 0.5,
                          marks.size() <= basis_plot::kManyFunctions);
    r.drawLine(ones, {pal.gridMinor, 1.0f});
    r.drawLine(zeros, {pal.gridMajor, 1.0f});

    // The graphs, order by order: those that build the selected point's function last and
    // wider, the rest receding while there is such a chain.
    const std::vector<std::size_t> chain = chainOf(curve, highlighted);
    const auto* graphs = levelGraphs(curve, width, height, pixelScale);
    std::vector<render::Vertex> all;
    std::vector<render::Rgba8> tints;
    render::Range widths[2];
    for (int pass = 0; pass < 2 && graphs; ++pass) {
        widths[pass].first = all.size();
        for (int order = 1; order <= k; ++order) {
            const auto& level = (*graphs)[static_cast<std::size_t>(order - 1)];
            for (std::size_t i = 0; i < level.size(); ++i) {
                const bool wide = inChain(chain, i, order);
                if (wide != (pass == 1)) continue;
                basis_plot::appendGraph(all, widths[pass].first, level[i]);
                const render::Rgba c = levelColour(curve, i);
                tints.resize(all.size(), render::toRgba8(!chain.empty() && !wide ? render::withAlpha(c, 0.45f) : c));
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
        r.drawPoints(m_gpu->dots, {d, 1},
                     {levelColour(curve, v.index), pal.pointOutline, inChain(chain, v.index, v.order) ? 8.0f : 6.0f, 1.0f});
    }
}

void BasisPanel::drawLevelLabels(ImDrawList* list, ImVec2 plotMin) const {
    // "r=1" .. "r=k" in the left margin, at each strip's middle; where the strips are lower
    // than a line of text, the first and the last only (the rest would overlap).
    const int k = m_recurrence->order;
    const float h = ImGui::GetTextLineHeight();
    for (int order = 1; order <= k; ++order) {
        const Strip s = strip(order, m_plotHeight);
        if (s.height < h && order != 1 && order != k) continue;
        char text[16];
        std::snprintf(text, sizeof text, "r=%d", order);
        const float y = plotMin.y + m_plotHeight - static_cast<float>(s.bottom + 0.5 * s.height) - 0.5f * h;
        list->AddText(ImVec2(plotMin.x + 3.0f, y), kLabelGrey, text);
    }
}

void BasisPanel::drawLevelList(const core::Curve& curve, const std::vector<std::size_t>& highlighted,
                               ItemLocator& locator) {
    const std::vector<double>& u = m_recurrence->knots;
    const int k = m_recurrence->order;
    const std::vector<std::size_t> chain = chainOf(curve, highlighted);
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
                                imColour(levelColour(curve, v.index)));
            ImGui::Dummy(ImVec2(h, h));
            ImGui::SameLine();
            const double shown = std::abs(v.value) < 5e-5 ? 0.0 : v.value;
            ImGui::TextColored(inChain(chain, v.index, order) ? kChainColour : style.Colors[ImGuiCol_Text], "%s %.4f",
                               nameOf(v.index, order).c_str(), shown);
            if (v.left.zeroOverZero || v.right.zeroOverZero) {
                ImGui::SameLine();
                ImGui::TextColored(kZeroOverZeroColour, "0/0");
            }
            ImGui::EndGroup();
            locator.recordLastItem("Basis/" + nameOf(v.index, order));
            if (ImGui::IsItemHovered()) {
                m_hoveredExplanation = core::explainRecurrence(u, v, m_t);
                tooltip("%s", m_hoveredExplanation.c_str());
            }
        }
    }
    ImGui::PopStyleVar();
}

}  // namespace curvedit::ui
