#include "ui/number_field.h"

#include "core/number_format.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <charconv>
#include <cmath>
#include <string>

namespace curvedit::ui {

namespace {

// The field being edited and its text as of the last frame. The first frame of an edit swaps
// the shown text for the exact one. ImGui calls the callback every frame while a field is
// active, so a gap of a frame means the field was left (also when it vanished while active, and
// so never reported leaving). The text is kept because a field left by a click on another
// widget (the canvas takes the mouse first) is no longer active when it is drawn, and ImGui
// then hands back the shown text, not the typed one.
struct Editing {
    ImGuiID id = 0;
    int lastFrame = -2;
    std::string text;
};
Editing g_editing;

struct FieldText {
    ImGuiID id;
    std::string exact;
};

int swapInExact(ImGuiInputTextCallbackData* data) {
    const FieldText& field = *static_cast<const FieldText*>(data->UserData);
    const int frame = ImGui::GetFrameCount();
    const bool begins = g_editing.id != field.id || g_editing.lastFrame + 1 < frame;
    if (begins) {
        data->DeleteChars(0, data->BufTextLen);
        data->InsertChars(0, field.exact.c_str());
        data->SelectAll();
    }
    g_editing.id = field.id;
    g_editing.lastFrame = frame;
    g_editing.text.assign(data->Buf, static_cast<std::size_t>(data->BufTextLen));
    return 0;
}

// The number the text names, if it is all one finite number (spaces around it allowed).
bool parse(const std::string& text, double& out) {
    const std::size_t first = text.find_first_not_of(' ');
    if (first == std::string::npos) return false;
    const std::size_t last = text.find_last_not_of(' ');
    const char* begin = text.data() + first;
    const char* end = text.data() + last + 1;
    if (*begin == '+') ++begin;  // from_chars reads no plus sign; a typed one is harmless
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (ec != std::errc() || ptr != end || !std::isfinite(v)) return false;
    out = v;
    return true;
}

}  // namespace

bool exactNumberField(const char* id, double& value) {
    FieldText field{ImGui::GetID(id), core::formatNumber(value)};
    // Shown while the field is idle; while it is edited ImGui keeps its own text and writes it
    // back here every frame.
    std::string text = core::formatFieldValue(value);
    ImGui::InputText(id, &text, ImGuiInputTextFlags_CharsScientific | ImGuiInputTextFlags_CallbackAlways, swapInExact,
                     &field);
    if (!ImGui::IsItemDeactivated()) return false;
    const bool ours = g_editing.id == field.id && g_editing.lastFrame + 1 >= ImGui::GetFrameCount();
    const std::string typedText = ours ? g_editing.text : text;
    g_editing = {};
    // Escape: ImGui gives back the text shown when the edit began, and nothing is committed.
    if (!ImGui::IsItemDeactivatedAfterEdit() || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) return false;
    double typed = 0.0;
    if (!parse(typedText, typed) || typed == value) return false;
    value = typed;
    return true;
}

}  // namespace curvedit::ui
