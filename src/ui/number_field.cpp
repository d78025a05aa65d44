#include "ui/number_field.h"

#include "core/number_format.h"
#include "ui/text_field.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

namespace curvedit::ui {

namespace {

struct FieldText {
    ImGuiID id;
    const double* value;
};

int editCallback(ImGuiInputTextCallbackData* data) {
    if (data->EventFlag == ImGuiInputTextFlags_CallbackCharFilter) {
        // ImGui's CharsScientific set, and a decimal comma (as many keyboards type it) as a point:
        // that flag would drop the comma before this callback sees it ("1,5" read 15).
        if (data->EventChar == ',') data->EventChar = '.';
        const ImWchar c = data->EventChar;
        const bool kept = (c >= '0' && c <= '9') || c == '.' || c == '+' || c == '-' || c == '*' || c == '/' ||
                          c == 'e' || c == 'E';
        return kept ? 0 : 1;
    }
    const FieldText& field = *static_cast<const FieldText*>(data->UserData);
    if (editBegins(field.id)) {
        // The edit begins: the exact value, all selected, so that typing replaces it.
        const std::string exact = core::formatNumber(*field.value);
        data->DeleteChars(0, data->BufTextLen);
        data->InsertChars(0, exact.c_str());
        data->SelectAll();
    }
    rememberLiveText(field.id, *data);
    return 0;
}

std::optional<std::string>& unreadable() {
    static std::optional<std::string> why;
    return why;
}

// The value the text names: a number, or as ImGui's InputDouble read it, "+10", "*2" or "/4"
// applied to the value as it was (any other leading character is the number's own sign).
// Otherwise false, and `why` says what is wrong with the text (empty for an empty one).
bool parse(const std::string& text, double value, double& out, std::string& why) {
    if (text.empty()) return false;
    const char op = text[0] == '+' || text[0] == '*' || text[0] == '/' ? text[0] : 0;
    const char* begin = text.data() + (op ? 1 : 0);
    const char* end = text.data() + text.size();
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    const std::string quoted = "\"" + text + "\"";
    if (ec == std::errc::result_out_of_range && ptr == end) {
        why = quoted + " is beyond what a number holds here (about 1.8e308 at most)";
        return false;
    }
    if (ec != std::errc() || ptr != end) {
        why = quoted + " is not a number";
        return false;
    }
    if (op == '+') v = value + v;
    if (op == '*') v = value * v;
    if (op == '/') v = v != 0.0 ? value / v : HUGE_VAL;
    if (!std::isfinite(v)) {
        why = quoted + " gives no finite number";
        return false;
    }
    out = v;
    return true;
}

}  // namespace

bool exactNumberField(const char* id, double& value) {
    const FieldText field{ImGui::GetID(id), &value};
    // Shown while the field is idle; while it is edited ImGui keeps its own text and writes it
    // back here every frame.
    std::string text = core::formatFieldValue(value);
    ImGui::InputText(id, &text,
                     ImGuiInputTextFlags_CallbackAlways | ImGuiInputTextFlags_CallbackCharFilter,
                     editCallback, const_cast<FieldText*>(&field));
    if (!ImGui::IsItemDeactivated()) return false;
    // The typed text, also where the field was left before it was drawn (text_field.h).
    const std::string typed = takeLiveText(field.id).value_or(text);
    // Escape: ImGui gives back the text shown when the edit began, and nothing is committed.
    if (!ImGui::IsItemDeactivatedAfterEdit() || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) return false;
    double v = 0.0;
    std::string why;
    if (!parse(typed, value, v, why)) {
        if (!why.empty()) unreadable() = why;
        return false;
    }
    if (v == value) return false;
    value = v;
    return true;
}

std::optional<std::string> takeUnreadableNumber() { return std::exchange(unreadable(), std::nullopt); }

bool integerField(const char* id, int& value, int* step) {
    if (step) *step = 0;
    ImGui::PushID(id);
    ImGui::BeginGroup();
    const float button = ImGui::GetFrameHeight(), gap = ImGui::GetStyle().ItemInnerSpacing.x;
    ImGui::SetNextItemWidth(std::max(1.0f, ImGui::CalcItemWidth() - 2.0f * (button + gap)));
    bool changed = false;
    double typed = value;
    if (exactNumberField("##value", typed)) {
        if (typed != std::round(typed)) {
            unreadable() = core::formatNumber(typed) + " is not a whole number";
        } else if (std::abs(typed) >= 1e9) {
            unreadable() = core::formatNumber(typed) + " is beyond what this field takes (under a billion)";
        } else {
            value = static_cast<int>(typed);
            changed = true;
        }
    }
    ImGui::SameLine(0.0f, gap);
    if (ImGui::Button("-", ImVec2(button, button))) {
        --value, changed = true;
        if (step) *step = -1;
    }
    ImGui::SameLine(0.0f, gap);
    if (ImGui::Button("+", ImVec2(button, button))) {
        ++value, changed = true;
        if (step) *step = 1;
    }
    ImGui::EndGroup();
    ImGui::PopID();
    return changed;
}

}  // namespace curvedit::ui
