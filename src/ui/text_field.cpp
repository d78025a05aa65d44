#include "ui/text_field.h"

#include <imgui_stdlib.h>

#include <unordered_map>

namespace curvedit::ui {

namespace {

// Two fields are edited in one frame when the focus moves from one to the other.
struct LiveText {
    int lastFrame = -2;
    std::string text;
};
std::unordered_map<ImGuiID, LiveText> g_live;

bool editedLastFrame(const LiveText& live) { return live.lastFrame + 1 >= ImGui::GetFrameCount(); }

int rememberAlways(ImGuiInputTextCallbackData* data) {
    rememberLiveText(*static_cast<const ImGuiID*>(data->UserData), *data);
    return 0;
}

}  // namespace

bool editBegins(ImGuiID id) {
    const auto it = g_live.find(id);
    return it == g_live.end() || !editedLastFrame(it->second);
}

void rememberLiveText(ImGuiID id, const ImGuiInputTextCallbackData& data) {
    LiveText& live = g_live[id];
    live.lastFrame = ImGui::GetFrameCount();
    live.text.assign(data.Buf, static_cast<std::size_t>(data.BufTextLen));
}

std::optional<std::string> takeLiveText(ImGuiID id) {
    const auto it = g_live.find(id);
    if (it == g_live.end()) return std::nullopt;
    std::optional<std::string> text;
    if (editedLastFrame(it->second)) text = std::move(it->second.text);
    g_live.erase(it);  // this field's only: another may be the one just entered
    return text;
}

bool textField(const char* id, std::string& text) {
    const ImGuiID key = ImGui::GetID(id);
    std::string shown = text;
    ImGui::InputText(id, &shown, ImGuiInputTextFlags_CallbackAlways, rememberAlways, const_cast<ImGuiID*>(&key));
    if (!ImGui::IsItemDeactivated()) return false;
    const std::optional<std::string> typed = takeLiveText(key);
    // Escape: ImGui gives back the text shown when the edit began, and nothing is committed.
    if (!ImGui::IsItemDeactivatedAfterEdit() || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) return false;
    const std::string& result = typed ? *typed : shown;
    if (result == text) return false;
    text = result;
    return true;
}

}  // namespace curvedit::ui
