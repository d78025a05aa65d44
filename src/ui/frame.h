// One frame of the editor in a fixed order, the same for the window, `curvedit render` and tests:
// ImGui new frame, build the UI, canvas drawn by the renderer, ImGui's draw data on top.
#pragma once

namespace curvedit::ui {

class Editor;

/// Where the frame is drawn: a framebuffer (0: the window's) of width x height device pixels,
/// pixelScale device pixels per ImGui unit.
struct FrameTarget {
    int width = 1;
    int height = 1;
    float pixelScale = 1.0f;
    unsigned framebuffer = 0;
};

/// Runs one frame. The platform part (io.DisplaySize, DeltaTime, mouse and keys) is already set,
/// by ImGui_ImplGlfw_NewFrame or by the headless runner. Needs ImGui's OpenGL3 backend initialised.
void runFrame(Editor& editor, const FrameTarget& target);

}  // namespace curvedit::ui
