// The desktop window: GLFW 3.3 with an OpenGL 3.3 core context, Dear ImGui's GLFW and OpenGL3
// backends, and an event loop that sleeps while nothing happens.
#pragma once
#include <filesystem>
#include <optional>

namespace curvedit::app {

struct WindowOptions {
    /// Logical size (screen coordinates), scaled by the monitor's content scale; made smaller
    /// where the monitor's work area is (to 95% of it).
    int width = 1280;
    int height = 800;
    std::optional<std::filesystem::path> file;  ///< document to open; none: the built-in sample
    bool vsync = true;
};

/// Opens the window and runs the editor until it quits. Returns the process exit code
/// (1 with a message on stderr when no window or GL 3.3 context can be had).
int runWindow(const WindowOptions& options);

}  // namespace curvedit::app
