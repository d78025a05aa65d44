// The GLFW input queue: callbacks append, apply() replays in order, one state change per frame.
#include "app/glfw_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cfloat>

namespace curvedit::app {

GlfwInputQueue& GlfwInputQueue::of(GLFWwindow* window) {
    return *static_cast<GlfwInputQueue*>(glfwGetWindowUserPointer(window));
}

void GlfwInputQueue::install(GLFWwindow* window) {
    glfwSetWindowUserPointer(window, this);
    glfwSetCursorPosCallback(window, onCursorPos);
    glfwSetCursorEnterCallback(window, onCursorEnter);
    glfwSetMouseButtonCallback(window, onMouseButton);
    glfwSetScrollCallback(window, onScroll);
    glfwSetKeyCallback(window, onKey);
    glfwSetCharCallback(window, onChar);
    glfwSetWindowFocusCallback(window, onFocus);
}

void GlfwInputQueue::onCursorPos(GLFWwindow* w, double x, double y) {
    of(w).m_events.push_back({Event::Kind::Move, x, y});
}
void GlfwInputQueue::onCursorEnter(GLFWwindow* w, int entered) {
    if (!entered) of(w).m_events.push_back({Event::Kind::Leave});
}
void GlfwInputQueue::onMouseButton(GLFWwindow* w, int button, int action, int) {
    if (button < 0 || button >= 5 || action == GLFW_REPEAT) return;
    of(w).m_events.push_back({Event::Kind::Button, 0, 0, button, action == GLFW_PRESS});
}
void GlfwInputQueue::onScroll(GLFWwindow* w, double dx, double dy) {
    of(w).m_events.push_back({Event::Kind::Scroll, dx, dy});
}
void GlfwInputQueue::onKey(GLFWwindow* w, int key, int, int action, int) {
    // Repeats are ImGui's own business (io.KeyRepeatDelay); only state changes are queued.
    if (key < 0 || key >= 512 || action == GLFW_REPEAT) return;
    of(w).m_events.push_back({Event::Kind::Key, 0, 0, key, action == GLFW_PRESS});
}
void GlfwInputQueue::onChar(GLFWwindow* w, unsigned int c) {
    Event e{Event::Kind::Char};
    e.character = c;
    of(w).m_events.push_back(e);
}
void GlfwInputQueue::onFocus(GLFWwindow* w, int focused) {
    of(w).m_events.push_back({Event::Kind::Focus, 0, 0, 0, focused != 0});
}

void GlfwInputQueue::apply(ImGuiIO& io) {
    bool changed = false;  // a button or key changed this frame: what follows waits
    while (!m_events.empty() && !changed) {
        const Event e = m_events.front();
        m_events.pop_front();
        switch (e.kind) {
            case Event::Kind::Move: m_mouseX = e.x; m_mouseY = e.y; break;
            case Event::Kind::Leave: m_mouseX = m_mouseY = -1e30; break;
            case Event::Kind::Button: changed = m_buttons[e.code] != e.down; m_buttons[e.code] = e.down; break;
            case Event::Kind::Key: changed = m_keys[e.code] != e.down; m_keys[e.code] = e.down; break;
            case Event::Kind::Scroll:
                io.MouseWheelH += static_cast<float>(e.x);
                io.MouseWheel += static_cast<float>(e.y);
                break;
            case Event::Kind::Char: io.AddInputCharacter(e.character); break;
            case Event::Kind::Focus:
                if (!e.down) {
                    // Keys released while another window had the focus never reach us.
                    for (bool& k : m_keys) k = false;
                    for (bool& b : m_buttons) b = false;
                }
                io.AddFocusEvent(e.down);
                break;
        }
    }
    // ImGui_ImplGlfw_NewFrame sampled the device state; the queued history replaces it.
    io.MousePos = m_mouseX < -1e29 ? ImVec2(-FLT_MAX, -FLT_MAX)
                                   : ImVec2(static_cast<float>(m_mouseX), static_cast<float>(m_mouseY));
    for (int b = 0; b < 5; ++b) io.MouseDown[b] = m_buttons[b];
    for (int k = 0; k < 512; ++k) io.KeysDown[k] = m_keys[k];
    io.KeyCtrl = m_keys[GLFW_KEY_LEFT_CONTROL] || m_keys[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = m_keys[GLFW_KEY_LEFT_SHIFT] || m_keys[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = m_keys[GLFW_KEY_LEFT_ALT] || m_keys[GLFW_KEY_RIGHT_ALT];
    io.KeySuper = m_keys[GLFW_KEY_LEFT_SUPER] || m_keys[GLFW_KEY_RIGHT_SUPER];
}

}  // namespace curvedit::app
