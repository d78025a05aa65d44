// `curvedit render FILE -o OUT.png`: the editor's frame drawn headless (EGL, offscreen framebuffer)
// and written as a PNG, exactly as the window would show it.
#pragma once
#include <filesystem>
#include <string>

namespace curvedit::app {

struct RenderOptions {
    std::filesystem::path input;
    std::filesystem::path output;
    int width = 1280;   ///< logical size, ImGui units
    int height = 800;
    float scale = 1.0f;  ///< framebuffer pixels per unit (2 = HiDPI); the PNG is width*scale wide
    bool canvasOnly = false;
    int frames = 4;      ///< frames run before the capture, so that ImGui's layout has settled
    /// Also print where each control is drawn, for scripts that click on them (e.g. with
    /// xdotool): "zoom Z", "canvas X0 Y0 X1 Y1", then "curve C point P screen X Y doc X Y" per
    /// point; screen positions in logical pixels from the top-left corner.
    bool printHandles = false;
};

/// Parses "WxH" (e.g. "1280x800") into width and height; false if malformed or out of range.
bool parseSize(const std::string& text, int& width, int& height);

/// Runs the command. Returns the exit code; errors (no GL, bad file, unwritable output) are
/// one line on stderr and exit 1.
int runRender(const RenderOptions& options);

}  // namespace curvedit::app
