// The knot ruler: ticks and multiplicity dots drawn with ImGui, knot moves through core::moveKnot
// from the vector as it was when the drag began (so nothing drifts).
#include "ui/knot_ruler.h"

#include "core/knot_edit.h"
#include "ui/tooltip.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace curvedit::ui {

namespace {

// v on the line through (a, xa) and (b, xb) (xa where a = b), and back: a > b is fine.
float along(double v, double a, double b, float xa, float xb) {
    return b != a ? xa + static_cast<float>((v - a) / (b - a)) * (xb - xa) : xa;
}
double back(float x, float xa, float xb, double a, double b) {
    return xb != xa ? a + static_cast<double>((x - xa) / (xb - xa)) * (b - a) : a;
}

}  // namespace

float KnotRuler::xOf(double u) const {
    if (u < m_t0) return along(u, m_t0, m_u0, m_x0, m_left);
    if (u > m_t1) return along(u, m_t1, m_u1, m_x1, m_right);
    return along(u, m_t0, m_t1, m_x0, m_x1);
}

double KnotRuler::uOf(float x) const {
    if (x < m_x0 && m_u0 < m_t0) return back(x, m_x0, m_left, m_t0, m_u0);
    if (x > m_x1 && m_u1 > m_t1) return back(x, m_x1, m_right, m_t1, m_u1);
    return back(x, m_x0, m_x1, m_t0, m_t1);
}

namespace {

constexpr std::pair<core::KnotKind, const char*> kPresets[] = {
    {core::KnotKind::Clamped, "Clamped"},
    {core::KnotKind::Uniform, "Uniform"},
};

}  // namespace

KnotRulerRequest KnotRuler::draw(const core::Curve& curve, float width, float domainX0, float domainX1,
                                 ItemLocator& locator) {
    if (!appliesTo(curve)) {
        m_dragging = false;
        m_preview.reset();
        ImGui::Dummy(ImVec2(width, kHeight * 0.5f));
        // The longest form that fits under the plot: a wider line would widen the plot's group
        // and push the basis values beside it out of the panel.
        for (const char* hint : {"knot ruler: B-spline and NURBS curves have knots", "knots: B-spline and NURBS only"}) {
            if (ImGui::CalcTextSize(hint).x <= width) {
                ImGui::TextDisabled("%s", hint);
                break;
            }
        }
        return {};
    }
    // A closed curve's knots are uniform by rule (curve.h): shown, not editable.
    const bool editable = !curve.closed();
    const std::vector<double>& current = m_dragging ? m_original : curve.knots();
    const core::Interval dom = curve.domain();
    m_u0 = std::min(current.front(), dom.t0);
    m_u1 = std::max(current.back(), dom.t1);
    m_t0 = dom.t0;
    m_t1 = dom.t1;

    ImGui::InvisibleButton("##knot ruler", ImVec2(std::max(width, 1.0f), kHeight));
    locator.recordLastItem("Basis/knot ruler");
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    m_left = min.x + kEndPad;
    m_right = max.x - kEndPad;
    m_x0 = std::clamp(domainX0, m_left, m_right);
    m_x1 = std::clamp(domainX1, m_x0, m_right);
    m_lineY = max.y - 7.0f;
    const float mouseX = ImGui::GetIO().MousePos.x;

    KnotRulerRequest request;
    if (editable && ImGui::IsItemActivated()) {
        // Grab the nearest run within reach; where runs share a pixel (a knot dragged up to a
        // clamped end), the one inside the domain, which can move, before the end's stack.
        const auto runs = core::knotRuns(current);
        float best = 0.0f;
        bool bestInside = false;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const float d = std::abs(xOf(runs[r].value) - mouseX);
            if (d > kPickRadius) continue;
            const bool inside = runs[r].value > m_t0 && runs[r].value < m_t1;
            // Within half a pixel of the best so far counts as the same place.
            const bool samePlace = m_dragging && std::abs(d - best) <= 0.5f;
            const bool better = !m_dragging || (samePlace ? inside && !bestInside : d < best) ||
                                (samePlace && inside == bestInside && d < best);
            if (better) {
                best = d;
                bestInside = inside;
                m_dragging = true;
                m_run = r;
            }
        }
        if (m_dragging) {
            m_original = current;
            m_pressX = mouseX;
        }
    }
    if (m_dragging && ImGui::IsItemActive()) {
        const auto runs = core::knotRuns(m_original);
        const core::KnotRun run = runs[std::min(m_run, runs.size() - 1)];
        const float dx = mouseX - m_pressX;
        const double value = run.value + (uOf(mouseX) - uOf(m_pressX));
        // Leaving a run: the copy on the side of the move goes, the others stay.
        const std::size_t index = dx > 0 ? run.first + run.multiplicity - 1 : run.first;
        m_index = index;
        auto moved = core::moveKnot(m_original, curve.degree(), curve.points().size(), index, value);
        m_preview = moved ? std::optional(std::move(moved).value()) : std::nullopt;
    }
    if (m_dragging && ImGui::IsItemDeactivated()) {
        if (m_preview && *m_preview != m_original) request.knots = *m_preview;
        m_dragging = false;
        m_preview.reset();
    }

    // Draw: the line, the domain [u_p, u_n] brighter, a tick per value, a dot per copy.
    const std::vector<double>& shown = m_preview ? *m_preview : current;
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImU32 dim = IM_COL32(90, 98, 112, 255), bright = IM_COL32(141, 150, 168, 255);
    const ImU32 amber = IM_COL32(242, 180, 80, 255);
    list->AddLine(ImVec2(xOf(m_u0), m_lineY), ImVec2(xOf(m_u1), m_lineY), dim, 1.0f);
    list->AddLine(ImVec2(m_x0, m_lineY), ImVec2(m_x1, m_lineY), bright, 2.0f);
    const auto runs = core::knotRuns(shown);
    float lastX = -HUGE_VALF;
    std::size_t lastMultiplicity = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const float x = std::round(xOf(runs[r].value));
        const bool grabbed = m_dragging && r == m_run;
        // A run on the pixel of the one before, no taller, would be drawn over it exactly:
        // skipped, so that thousands of knots (a long imported curve) cost a tick per pixel.
        if (!grabbed && x == lastX && runs[r].multiplicity <= lastMultiplicity) continue;
        lastX = x;
        lastMultiplicity = runs[r].multiplicity;
        const ImU32 c = grabbed ? amber : bright;
        list->AddLine(ImVec2(x, m_lineY - 3.0f), ImVec2(x, m_lineY + 3.0f), c, 1.0f);
        for (std::size_t k = 0; k < runs[r].multiplicity; ++k)
            list->AddCircleFilled(ImVec2(x, m_lineY - 7.0f - 5.0f * static_cast<float>(k)), 2.0f, c);
    }
    if (m_preview && m_dragging) {
        // Beside the mouse, where the ruler's stacks of dots cannot run into it.
        const std::size_t distinct = core::knotRuns(*m_preview).size();
        if (m_index < m_preview->size())
            tooltip("knots[%zu] = %.4g  (%zu distinct knots)", m_index, (*m_preview)[m_index], distinct);
    }
    return request;
}

KnotRulerRequest KnotRuler::drawPresets(const core::Curve& curve, float width, ItemLocator& locator) {
    KnotRulerRequest request;
    const ImGuiStyle& style = ImGui::GetStyle();
    const bool editable = !curve.closed();
    // The kind in use looks pressed. They wait while a knot is being dragged, so that a drag and
    // a preset never ask at once.
    const float each = std::max(1.0f, 0.5f * (width - style.ItemSpacing.x));
    bool first = true;
    for (const auto& [kind, label] : kPresets) {
        if (!first) ImGui::SameLine();
        first = false;
        ImGui::BeginDisabled(!editable || m_dragging);
        const bool inUse = curve.spec().knotKind == kind;
        if (inUse) ImGui::PushStyleColor(ImGuiCol_Button, style.Colors[ImGuiCol_ButtonActive]);
        const std::string id = std::string(label) + "##knot preset";
        if (ImGui::Button(id.c_str(), ImVec2(each, 0.0f))) request.preset = kind;
        if (inUse) ImGui::PopStyleColor();
        ImGui::EndDisabled();
        locator.recordLastItem(std::string("Basis/") + label);
        if (!editable && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            tooltip("a closed curve's knots are uniform (periodic) by rule");
    }
    return request;
}

}  // namespace curvedit::ui
