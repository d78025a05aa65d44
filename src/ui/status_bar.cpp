// The status bar window.
#include "ui/status_bar.h"

#include <imgui.h>

#include <algorithm>

namespace curvedit::ui {

float drawStatusBar(const StatusInfo& info, ItemLocator& locator) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float height = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y;
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - height));
    ImGui::SetNextWindowSize(ImVec2(vp->Size.x, height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f, ImGui::GetStyle().WindowPadding.y * 0.5f));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("##status", nullptr, flags)) {
        ImGui::AlignTextToFramePadding();
        if (info.cursor) {
            ImGui::Text("x %9.3f  y %9.3f", info.cursor->x, info.cursor->y);
        } else {
            ImGui::TextDisabled("x          -  y          -");
        }
        ImGui::SameLine(0, 24);
        if (!info.curveType.empty() && info.tessellation) {
            // The view's two methods instead of the canvas's own chords: the point is how many
            // more chords uniform steps need for the same tolerance. The one drawn is in the
            // colour of its line on the canvas.
            const StatusInfo::Tessellation& t = *info.tessellation;
            const ImVec4 drawn(0.596f, 0.765f, 0.475f, 1.0f);  // 0x98c379
            ImGui::Text("%s, %zu segment%s; chords at %.2f px:", info.curveType.c_str(), info.segments,
                        info.segments == 1 ? "" : "s", t.tolerancePx);
            ImGui::SameLine();
            if (t.uniformShown) ImGui::Text("adaptive %zu,", t.adaptive);
            else ImGui::TextColored(drawn, "adaptive %zu,", t.adaptive);
            ImGui::SameLine();
            if (t.uniformShown) ImGui::TextColored(drawn, "uniform %zu", t.uniform);
            else ImGui::Text("uniform %zu", t.uniform);
        } else if (!info.curveType.empty()) {
            ImGui::Text("%s, %zu segment%s, %zu chords", info.curveType.c_str(), info.segments,
                        info.segments == 1 ? "" : "s", info.chords);
        } else {
            ImGui::TextDisabled("no curve selected");
        }
        ImGui::SameLine(0, 24);
        ImGui::Text("tolerance %.3g  zoom %.3g px/unit", info.tolerance, info.zoom);
        if (!info.message.empty()) {
            ImGui::SameLine(0, 24);
            const bool clipped = ImGui::CalcTextSize(info.message.c_str()).x > ImGui::GetContentRegionAvail().x;
            if (info.messageIsError) {
                ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", info.message.c_str());
            } else {
                ImGui::TextUnformatted(info.message.c_str());
            }
            locator.recordLastItem("Status/Message");
            // A message longer than the bar is cut at the window's edge: all of it on hover.
            // (By the rectangle: the bar never comes to the front, so ImGui's window under the
            // mouse may be another.)
            if (clipped && ImGui::IsMouseHoveringRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax())) {
                ImGui::BeginTooltip();
                ImGui::PushTextWrapPos(std::min(vp->Size.x * 0.8f, 640.0f));  // wrapped inside the window
                ImGui::TextUnformatted(info.message.c_str());
                ImGui::PopTextWrapPos();
                ImGui::EndTooltip();
                locator.recordLastItem("Status/Message in full");
            }
        }
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
    return height;
}

}  // namespace curvedit::ui
