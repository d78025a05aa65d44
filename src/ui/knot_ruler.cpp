// The knot ruler: ticks and multiplicity dots drawn with ImGui, knot moves through core::moveKnot
// from the vector as it was when the drag began (so nothing drifts).
#include "ui/knot_ruler.h"

#include "core/knot_edit.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace curvedit::ui {

float KnotRuler::xOf(double u) const {
    const double span = m_u1 > m_u0 ? m_u1 - m_u0 : 1.0;
    return m_x0 + static_cast<float>((u - m_u0) / span) * (m_x1 - m_x0);
}

namespace {

// The presets, stacked in a column at the right end of the ruler's row.
constexpr std::pair<core::KnotKind, const char*> kPresets[] = {
    {core::KnotKind::Clamped, "Clamped"},
    {core::KnotKind::Uniform, "Uniform"},
};

}  // namespace

KnotRulerRequest KnotRuler::draw(const core::Curve& curve, float width, ItemLocator& locator) {
    const bool spline = curve.type() == core::CurveType::BSpline || curve.type() == core::CurveType::Nurbs;
    if (!spline) {
        m_dragging = false;
        m_preview.reset();
        ImGui::Dummy(ImVec2(width, kHeight * 0.5f));
        ImGui::TextDisabled("knot ruler: B-spline and NURBS curves have knots");
        return {};
    }
    // A closed curve's knots are uniform by rule (curve.h): shown, not editable.
    const bool editable = !curve.closed();
    const std::vector<double>& current = m_dragging ? m_original : curve.knots();
    m_u0 = current.front();
    m_u1 = current.back();

    const ImGuiStyle& style = ImGui::GetStyle();
    float presetWidth = 0.0f;
    for (const auto& [kind, label] : kPresets)
        presetWidth = std::max(presetWidth, ImGui::CalcTextSize(label).x + 2.0f * style.FramePadding.x);
    const float rulerWidth = std::max(4.0f * kMargin, width - presetWidth - style.ItemSpacing.x);
    const ImVec2 rowStart = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##knot ruler", ImVec2(rulerWidth, kHeight));
    locator.recordLastItem("Basis/knot ruler");
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    m_x0 = min.x + kMargin;
    m_x1 = max.x - kMargin;
    m_lineY = max.y - 7.0f;
    const float mouseX = ImGui::GetIO().MousePos.x;

    KnotRulerRequest request;
    if (editable && ImGui::IsItemActivated()) {
        // Grab the nearest run within reach.
        const auto runs = core::knotRuns(current);
        float best = kPickRadius;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const float d = std::abs(xOf(runs[r].value) - mouseX);
            if (d <= best) {
                best = d;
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
        const double value = run.value + dx / (m_x1 - m_x0) * (m_u1 - m_u0);
        // Leaving a run: the copy on the side of the move goes, the others stay.
        const std::size_t index = dx > 0 ? run.first + run.multiplicity - 1 : run.first;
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
    list->AddLine(ImVec2(m_x0, m_lineY), ImVec2(m_x1, m_lineY), dim, 1.0f);
    const core::Interval dom = curve.domain();
    list->AddLine(ImVec2(xOf(dom.t0), m_lineY), ImVec2(xOf(dom.t1), m_lineY), bright, 2.0f);
    const auto runs = core::knotRuns(shown);
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const float x = std::round(xOf(runs[r].value));
        const bool grabbed = m_dragging && r == m_run;
        const ImU32 c = grabbed ? amber : bright;
        list->AddLine(ImVec2(x, m_lineY - 3.0f), ImVec2(x, m_lineY + 3.0f), c, 1.0f);
        for (std::size_t k = 0; k < runs[r].multiplicity; ++k)
            list->AddCircleFilled(ImVec2(x, m_lineY - 7.0f - 5.0f * static_cast<float>(k)), 2.0f, c);
    }
    if (m_preview) {
        char buf[48];
        const auto runsNow = core::knotRuns(*m_preview);
        std::snprintf(buf, sizeof buf, "%zu distinct knots", runsNow.size());
        list->AddText(ImVec2(m_x1 - ImGui::CalcTextSize(buf).x, min.y), amber, buf);
    }

    // The presets, one column beside the line; the kind in use looks pressed. They wait while a
    // knot is being dragged, so a drag and a preset never ask at once.
    const ImVec2 after = ImGui::GetCursorScreenPos();
    ImGui::BeginDisabled(!editable || m_dragging);
    // Two rows of text in the ruler's height: no vertical padding, as ImGui's small buttons.
    ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(style.FramePadding.x, 0.0f));
    float y = rowStart.y;
    for (const auto& [kind, label] : kPresets) {
        ImGui::SetCursorScreenPos(ImVec2(rowStart.x + rulerWidth + style.ItemSpacing.x, y));
        const bool inUse = curve.spec().knotKind == kind;
        if (inUse) ImGui::PushStyleColor(ImGuiCol_Button, style.Colors[ImGuiCol_ButtonActive]);
        const std::string id = std::string(label) + "##knot preset";
        if (ImGui::Button(id.c_str(), ImVec2(presetWidth, 0.5f * (kHeight - style.ItemSpacing.y))))
            request.preset = kind;
        if (inUse) ImGui::PopStyleColor();
        locator.recordLastItem(std::string("Basis/") + label);
        y += 0.5f * (kHeight + style.ItemSpacing.y);
    }
    ImGui::PopStyleVar();
    ImGui::EndDisabled();
    // The row ends where the ruler does, as one item of kHeight would.
    ImGui::SetCursorScreenPos(after);
    return request;
}

}  // namespace curvedit::ui
