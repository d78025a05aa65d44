// The GLFW window and the editor's event loop, in the order of Dear ImGui's examples:
// poll (or wait), new frame, build the UI, render, swap; cleanup in reverse.
#include "app/window_glfw.h"

#include "app/glfw_input.h"

#include "io/autosave.h"
#include "io/recent_files.h"
#include "io/view_preferences.h"
#include "ui/editor.h"
#include "ui/frame.h"
#include "ui/imgui_setup.h"
#include "ui/move_cursor.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>

namespace curvedit::app {

namespace {

void printGlfwError(int code, const char* message) {
    std::fprintf(stderr, "curvedit: GLFW error 0x%x: %s\n", code, message);
}

ui::UiScale scaleOf(GLFWwindow* window) {
    float cx = 1.0f, cy = 1.0f;
    glfwGetWindowContentScale(window, &cx, &cy);
    int ww = 0, wh = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window, &ww, &wh);
    glfwGetFramebufferSize(window, &fw, &fh);
    float fb = ww > 0 && fw > 0 ? static_cast<float>(fw) / static_cast<float>(ww) : 1.0f;
    return {cx > 0.0f ? cx : 1.0f, fb};
}

// ImGui settles layout changes (a menu opening, a popup appearing) over a couple of frames, so a
// few frames follow every event before the loop sleeps again.
constexpr int kFramesAfterEvent = 3;

// Set by GLFW when the window's contents were lost (mapped, exposed, resized): the events that
// polling processes in the middle of the active frames must still lead to fresh frames.
bool g_refreshRequested = false;
void requestRefresh(GLFWwindow*) { g_refreshRequested = true; }

// A stop signal (SIGTERM from a logout or `kill`, SIGINT from a terminal, SIGHUP when it
// closes), taken in the loop: the handler only notes it, as a handler may do nothing more.
volatile std::sig_atomic_t g_stopSignal = 0;
void noteStopSignal(int signal) { g_stopSignal = signal; }
constexpr int kStopSignals[] = {SIGTERM, SIGINT, SIGHUP};
const char* signalName(int signal) { return signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT" : "SIGHUP"; }
// The idle wait wakes at least this often (seconds) to see whether a signal came: GLFW's wait
// goes on through one.
constexpr double kSignalPollInterval = 0.25;

// Once: a second signal of the kind takes its default action, so that an editor whose loop is
// stuck still stops. SA_RESTART: the autosave's writes are not cut short by one.
void installStopHandlers() {
    struct sigaction action {};
    action.sa_handler = noteStopSignal;
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigemptyset(&action.sa_mask);
    for (int signal : kStopSignals) sigaction(signal, &action, nullptr);
}

// The window's logical size: as asked, but never larger than the monitor's work area (a
// 1280x800 window on a 1366x768 laptop would hide the status bar below the screen's edge).
// GLFW_SCALE_TO_MONITOR multiplies the logical size by the content scale, hence the division.
void fitToWorkArea(int& width, int& height) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    if (!monitor) return;
    int x = 0, y = 0, w = 0, h = 0;
    glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
    float sx = 1.0f, sy = 1.0f;
    glfwGetMonitorContentScale(monitor, &sx, &sy);
    if (w <= 0 || h <= 0 || !(sx > 0.0f) || !(sy > 0.0f)) return;
    // A little room for the title bar and borders a window manager adds.
    constexpr float kShare = 0.95f;
    width = std::max(1, std::min(width, static_cast<int>(kShare * static_cast<float>(w) / sx)));
    height = std::max(1, std::min(height, static_cast<int>(kShare * static_cast<float>(h) / sy)));
}

}  // namespace

int runWindow(const WindowOptions& options) {
    glfwSetErrorCallback(printGlfwError);
    if (!glfwInit()) {
        std::fprintf(stderr,
                     "curvedit: cannot open a window (no display?); `curvedit render FILE -o OUT.png` "
                     "works without one\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    int width = options.width, height = options.height;
    fitToWorkArea(width, height);
    GLFWwindow* window = glfwCreateWindow(width, height, "curvedit", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "curvedit: cannot create a window with an OpenGL 3.3 core context\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.vsync ? 1 : 0);
    glfwSetWindowRefreshCallback(window, requestRefresh);
    // A new size or scale is redrawn as a refresh is (the idle wait looks for these).
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { requestRefresh(w); });
    glfwSetWindowContentScaleCallback(window, [](GLFWwindow* w, float, float) { requestRefresh(w); });

    ui::UiScale scale = scaleOf(window);
    ui::createImGui(scale);
    // Our queue takes GLFW's input events (ImGui 1.86 would drop presses shorter than a frame).
    GlfwInputQueue input;
    ImGui_ImplGlfw_InitForOpenGL(window, false);
    input.install(window);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    // The pan cursor (move_cursor.h), made for the window's content scale (again when it moves
    // to a screen of another scale).
    auto makeMoveCursor = [](float contentScale) {
        const ui::CursorImage image = ui::moveCursorImage(contentScale);
        GLFWimage pixels{image.size, image.size, const_cast<unsigned char*>(image.rgba.data())};
        return glfwCreateCursor(&pixels, image.hot, image.hot);  // GLFW copies the pixels
    };
    GLFWcursor* moveCursor = makeMoveCursor(scale.content);

    int exitCode = 0;
    {
        ui::Editor editor;
        if (auto status = editor.keepRecentFilesIn(io::recentFilesPath()); !status)
            std::fprintf(stderr, "curvedit: recent files: %s\n", status.error().message.c_str());
        if (auto status = editor.keepViewPreferencesIn(io::viewPreferencesPath()); !status)
            std::fprintf(stderr, "curvedit: view preferences: %s\n", status.error().message.c_str());
        if (options.file) {
            if (auto status = editor.openFileAtStart(*options.file); !status) {
                std::fprintf(stderr, "curvedit: %s\n", status.error().message.c_str());
            }
        } else {
            editor.openBuiltInSample();
            editor.offerUntitledRecovery();
        }
        // The dialog may sit behind other windows or on a display nobody watches: say it where
        // scripts and logs see it too.
        if (const auto& offer = editor.recoveryOffer())
            std::fprintf(stderr, "curvedit: found %s; the editor offers to recover them\n",
                         io::describeRecovery(*offer).c_str());
        std::string title = editor.windowTitle();
        glfwSetWindowTitle(window, title.c_str());

        installStopHandlers();
        int framesLeft = kFramesAfterEvent;
        while (!editor.quitConfirmed()) {
            if (framesLeft > 0 || input.pending()) {
                glfwPollEvents();
            } else {
                // Idle: no redraw until the user does something (input, a refresh, a close
                // request), or an autosave or the status bar's notice falls due. The wait is
                // cut into slices so that a stop signal is seen soon; a slice that ends with
                // none of these draws nothing.
                const double until = editor.secondsUntilDue();
                const double due = glfwGetTime() + (until >= 0.0 ? until : 0.0) + 0.01;  // NaN: now
                for (;;) {
                    glfwWaitEventsTimeout(std::clamp(due - glfwGetTime(), 1e-3, kSignalPollInterval));
                    if (g_stopSignal || input.pending() || g_refreshRequested || glfwWindowShouldClose(window) ||
                        glfwGetTime() >= due)
                        break;
                }
                framesLeft = kFramesAfterEvent;
            }
            if (const int signal = g_stopSignal) {
                const std::string line = editor.stopForSignal(signalName(signal), 128 + signal);
                std::fprintf(stderr, "curvedit: %s\n", line.c_str());
                break;
            }
            --framesLeft;
            if (g_refreshRequested) {
                g_refreshRequested = false;
                framesLeft = kFramesAfterEvent;
            }
            if (glfwWindowShouldClose(window)) {
                // The editor decides: it may first ask about unsaved changes.
                glfwSetWindowShouldClose(window, GLFW_FALSE);
                editor.requestQuit();
                framesLeft = kFramesAfterEvent;
            }
            if (ui::UiScale now = scaleOf(window); !(now == scale)) {
                scale = now;
                ui::applyUiScale(scale);
                ImGui_ImplOpenGL3_DestroyFontsTexture();
                ImGui_ImplOpenGL3_CreateFontsTexture();
                if (GLFWcursor* rescaled = makeMoveCursor(scale.content)) {
                    if (moveCursor) glfwDestroyCursor(moveCursor);  // (the window falls back to the arrow)
                    moveCursor = rescaled;
                }
            }
            int fbWidth = 0, fbHeight = 0;
            glfwGetFramebufferSize(window, &fbWidth, &fbHeight);
            if (fbWidth == 0 || fbHeight == 0) continue;  // minimised: nothing to draw

            ImGui_ImplGlfw_NewFrame();
            // The backend has just set the cursor the last frame asked for, the arrow for
            // "resize all" under GLFW 3.3: ours replaces it (glfwSetCursor is the backend's
            // way too, each frame, so nothing flickers between them).
            if (moveCursor && ImGui::GetMouseCursor() == ImGuiMouseCursor_ResizeAll) glfwSetCursor(window, moveCursor);
            input.apply(ImGui::GetIO());
            if (input.pending()) framesLeft = kFramesAfterEvent;
            ui::runFrame(editor, {fbWidth, fbHeight, ImGui::GetIO().DisplayFramebufferScale.x, 0});
            glfwSwapBuffers(window);
            if (editor.windowTitle() != title) {
                title = editor.windowTitle();
                glfwSetWindowTitle(window, title.c_str());
            }
        }
        exitCode = editor.exitCode();
    }

    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    if (moveCursor) glfwDestroyCursor(moveCursor);
    ui::destroyImGui();
    glfwDestroyWindow(window);
    glfwTerminate();
    // Stopped by a signal: once the changes are kept and the window is gone, die of it as the
    // sender expects (a shell running the editor sees the signal, not an exit status).
    if (const int signal = g_stopSignal) {
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
    return exitCode;
}

}  // namespace curvedit::app
