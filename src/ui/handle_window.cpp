// Handles in windows of their own (see handle_window.h).
#include "ui/handle_window.h"

namespace curvedit::ui {

bool beginHandle(const char* id, ImVec2 pos, ImVec2 size) {
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(size);
    if (!ImGui::Begin(id, nullptr, flags)) return false;
    ImGui::InvisibleButton("handle", size);
    return true;
}

void endHandle() {
    ImGui::End();
    ImGui::PopStyleVar(3);
}

}  // namespace curvedit::ui
