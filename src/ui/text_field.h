// Text fields that keep what was typed however they are left.
//
// ImGui writes a field's text back to the caller only while the field is active when drawn. A
// field is left before it is drawn by Tab (ImGui moves the focus first), by a click on or
// Shift+Tab to a field drawn before it, and by a shortcut that ends the edit first (Ctrl+S); it
// then reports the end of the edit with the text it was given, not the typed one. So each field
// being edited keeps its text as of the last frame here, by its ImGui id, and the end of the
// edit reads that.
#pragma once

#include <imgui.h>

#include <optional>
#include <string>

namespace curvedit::ui {

/// In an InputText callback with ImGuiInputTextFlags_CallbackAlways (ImGui calls it every frame
/// while the field is active): whether the edit of field `id` begins this frame, so that the
/// caller may replace the text first. A gap of a frame since the last rememberLiveText means the
/// field was left in between (also when it vanished while active, and so never said so).
bool editBegins(ImGuiID id);
/// Records the text the field holds now (call after any change made at editBegins).
void rememberLiveText(ImGuiID id, const ImGuiInputTextCallbackData& data);

/// After the field `id` was drawn and reported IsItemDeactivated: the text it held when it was
/// left, if it was being edited up to the frame before; forgets it either way.
std::optional<std::string> takeLiveText(ImGuiID id);

/// A one-line field for `text`, in the next item's width. Returns true, with text set, when an
/// edit ends (Enter, Tab, a click elsewhere, a shortcut) with other text than it began with;
/// Escape keeps the text.
bool textField(const char* id, std::string& text);

}  // namespace curvedit::ui
