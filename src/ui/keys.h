// Key codes the ui layer reads from io.KeysDown[] (ImGui 1.86 keeps keys in the backend's own
// numbering). We use GLFW's values so that the GLFW backend and the test driver mean the same key.
#pragma once

struct ImGuiIO;

namespace curvedit::ui::key {

// Printable keys are their upper-case ASCII code, as in GLFW.
constexpr int Space = 32;
constexpr int A = 'A', C = 'C', N = 'N', O = 'O', S = 'S', V = 'V', X = 'X', Y = 'Y', Z = 'Z';
constexpr int Num0 = '0', Equal = '=', Minus = '-';
constexpr int B = 'B', D = 'D', F = 'F', G = 'G', H = 'H', I = 'I';
// Function keys, as GLFW_KEY_*.
constexpr int Escape = 256, Enter = 257, Tab = 258, Backspace = 259, Insert = 260, Delete = 261;
constexpr int Right = 262, Left = 263, Down = 264, Up = 265, PageUp = 266, PageDown = 267;
constexpr int Home = 268, End = 269, KeypadEnter = 335;
constexpr int LeftShift = 340, LeftControl = 341, LeftAlt = 342, LeftSuper = 343;
constexpr int RightShift = 344, RightControl = 345, RightAlt = 346, RightSuper = 347;

/// Fills io.KeyMap for ImGui's own widgets (text fields, navigation) with the codes above,
/// exactly as the GLFW backend does; the headless driver needs it, the window gets it from GLFW.
void installKeyMap(ImGuiIO& io);

}  // namespace curvedit::ui::key
