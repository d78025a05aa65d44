// One ImGui context configured the same way everywhere (window, `curvedit render`, tests):
// no imgui.ini, the built-in font rasterised for the scale, and curvedit's theme.
#pragma once

namespace curvedit::ui {

/// How the screen is scaled. content: the monitor's content scale (1 on a classic screen, 2 on a
/// HiDPI one); framebuffer: framebuffer pixels per ImGui unit (2 on macOS Retina, else 1).
struct UiScale {
    float content = 1.0f;
    float framebuffer = 1.0f;
    bool operator==(const UiScale&) const = default;
};

/// Creates and configures the current ImGui context. Call destroyImGui() to end it.
void createImGui(UiScale scale);
/// Re-applies style sizes and rebuilds the font atlas for a new scale (the renderer backend must
/// then recreate its font texture: ImGui_ImplOpenGL3_DestroyFontsTexture/CreateFontsTexture).
void applyUiScale(UiScale scale);
void destroyImGui();

}  // namespace curvedit::ui
