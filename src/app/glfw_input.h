// GLFW events queued and handed to ImGui 1.86 one change per frame. 1.86 reads mouse buttons and
// keys as states sampled once a frame, so a fast click or a Ctrl+Q typed within one frame (as
// X input often delivers them) would be lost; this queue keeps every press and release.
#pragma once

#include <deque>

struct GLFWwindow;
struct ImGuiIO;

namespace curvedit::app {

class GlfwInputQueue {
public:
    /// Installs the GLFW callbacks on window (ImGui's GLFW backend must be initialised without
    /// its own callbacks). One queue per window; it must outlive the window's event processing.
    void install(GLFWwindow* window);
    /// Applies queued events to io: every mouse move up to the next button or key change, then
    /// that one change; the rest waits for the next frame. Call after ImGui_ImplGlfw_NewFrame.
    void apply(ImGuiIO& io);
    /// Events are still waiting: the loop must run another frame instead of sleeping.
    bool pending() const { return !m_events.empty(); }

private:
    struct Event {
        enum class Kind { Move, Leave, Button, Key, Scroll, Char, Focus } kind;
        double x = 0, y = 0;
        int code = 0;       // button or key
        bool down = false;  // button/key state, or focus gained
        unsigned character = 0;
    };
    static GlfwInputQueue& of(GLFWwindow* window);
    static void onCursorPos(GLFWwindow* window, double x, double y);
    static void onCursorEnter(GLFWwindow* window, int entered);
    static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
    static void onScroll(GLFWwindow* window, double dx, double dy);
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onChar(GLFWwindow* window, unsigned int c);
    static void onFocus(GLFWwindow* window, int focused);

    std::deque<Event> m_events;
    double m_mouseX = -1e30, m_mouseY = -1e30;  // -FLT_MAX-like: no mouse until it enters
    bool m_buttons[5] = {};
    bool m_keys[512] = {};
};

}  // namespace curvedit::app
