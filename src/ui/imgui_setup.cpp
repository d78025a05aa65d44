// The ImGui context, style and font shared by every way of running the editor.
#include "ui/imgui_setup.h"

#include "ui/keys.h"

#include <imgui.h>

namespace curvedit::ui {

namespace {

// A calm dark theme: neutral greys so that the coloured curves and markers carry the attention.
void applyTheme(ImGuiStyle& style) {
    ImGui::StyleColorsDark(&style);
    style.WindowRounding = 4.0f;
    style.FrameRounding = 3.0f;
    style.PopupRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.ScrollbarRounding = 3.0f;
    style.WindowBorderSize = 1.0f;
    style.FrameBorderSize = 0.0f;
    style.WindowPadding = ImVec2(8, 8);
    style.ItemSpacing = ImVec2(8, 5);
    ImVec4* c = style.Colors;
    // Opaque: a modal dialog (the file dialog, the unsaved-changes question) is a window, and
    // the curve showed through it; menus and tooltips too.
    c[ImGuiCol_WindowBg] = ImVec4(0.11f, 0.12f, 0.14f, 1.0f);
    c[ImGuiCol_PopupBg] = ImVec4(0.13f, 0.14f, 0.16f, 1.0f);
    // Behind a modal dialog the window darkens (the dark theme's default greyed it lighter,
    // so the dialog hardly stood out from it).
    c[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.5f);
    c[ImGuiCol_MenuBarBg] = ImVec4(0.16f, 0.17f, 0.20f, 1.0f);
    c[ImGuiCol_TitleBg] = ImVec4(0.14f, 0.15f, 0.18f, 1.0f);
    c[ImGuiCol_TitleBgActive] = ImVec4(0.18f, 0.20f, 0.25f, 1.0f);
    c[ImGuiCol_FrameBg] = ImVec4(0.20f, 0.22f, 0.26f, 1.0f);
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.26f, 0.29f, 0.35f, 1.0f);
    c[ImGuiCol_FrameBgActive] = ImVec4(0.30f, 0.34f, 0.42f, 1.0f);
    c[ImGuiCol_Header] = ImVec4(0.24f, 0.34f, 0.50f, 0.70f);
    c[ImGuiCol_HeaderHovered] = ImVec4(0.28f, 0.42f, 0.62f, 0.85f);
    c[ImGuiCol_HeaderActive] = ImVec4(0.30f, 0.46f, 0.70f, 1.0f);
    c[ImGuiCol_Button] = ImVec4(0.24f, 0.30f, 0.40f, 1.0f);
    c[ImGuiCol_ButtonHovered] = ImVec4(0.30f, 0.40f, 0.56f, 1.0f);
    c[ImGuiCol_ButtonActive] = ImVec4(0.34f, 0.46f, 0.66f, 1.0f);
    c[ImGuiCol_CheckMark] = ImVec4(0.45f, 0.70f, 1.0f, 1.0f);
    c[ImGuiCol_SliderGrab] = ImVec4(0.40f, 0.60f, 0.90f, 1.0f);
    c[ImGuiCol_Separator] = ImVec4(0.28f, 0.30f, 0.34f, 1.0f);
    // What is off must look off: at ImGui's 0.6 a disabled button ("Split at t" at the domain's
    // ends) looked nearly like a live one on this dark theme, and greyed menu items nearly white.
    style.DisabledAlpha = 0.4f;
}

void buildFont(ImGuiIO& io, UiScale scale) {
    io.Fonts->Clear();
    ImFontConfig config;
    // The built-in font (deterministic, no files); rasterised at the content scale so that text
    // stays sharp on HiDPI screens, then drawn back at ImGui's logical size.
    config.SizePixels = 13.0f * scale.content;
    config.OversampleH = 1;
    config.OversampleV = 1;
    config.PixelSnapH = true;
    io.Fonts->AddFontDefault(&config);
    io.Fonts->Build();
    io.FontGlobalScale = 1.0f / scale.framebuffer;
}

}  // namespace

void createImGui(UiScale scale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // layouts must not depend on a file left over from a previous run
    io.LogFilename = nullptr;
    // No keyboard navigation: Space pans the canvas and arrows are free for the editor; text
    // fields still take keys while they are active.
    key::installKeyMap(io);
    applyUiScale(scale);
}

void applyUiScale(UiScale scale) {
    ImGuiStyle style;
    applyTheme(style);
    // Sizes are in ImGui units; they grow when a unit is smaller than the content scale asks.
    style.ScaleAllSizes(scale.content / scale.framebuffer);
    ImGui::GetStyle() = style;
    buildFont(ImGui::GetIO(), scale);
}

void destroyImGui() { ImGui::DestroyContext(); }

}  // namespace curvedit::ui
