// A handle of its own, above the canvas and the panels: a window that shows nothing (no
// decoration, background, padding, border or least size, and it takes no focus on appearing)
// holding one invisible button as large as itself. The affine gizmo's handles and the
// inspector's edge are such: the mouse takes them wherever they lie over other windows.
#pragma once
#include <imgui.h>

namespace curvedit::ui {

/// Begins the window `id` at pos with size (ImGui units) and submits its button: true when the
/// button is there this frame (ImGui's IsItem... functions then ask about it). Always followed
/// by endHandle().
bool beginHandle(const char* id, ImVec2 pos, ImVec2 size);
void endHandle();

}  // namespace curvedit::ui
