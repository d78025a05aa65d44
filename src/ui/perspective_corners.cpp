// The perspective demo's corner handles (see perspective_corners.h).
#include "ui/perspective_corners.h"

#include "ui/handle_window.h"
#include "ui/keys.h"
#include "ui/tooltip.h"

#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID: a cancelled drag's release ends nothing

#include <string>

namespace curvedit::ui {
namespace {

ImVec2 im(core::Vec2 p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

}  // namespace

void PerspectiveCorners::cancel() {
    if (!m_active) return;
    m_active.reset();
    ImGui::ClearActiveID();
}

PerspectiveCorners::Step PerspectiveCorners::draw(std::array<core::Vec2, 4>& corners, const render::Camera2D& camera,
                                                  core::Vec2 canvasMin, core::Vec2 canvasMax, ItemLocator& locator) {
    Step step;
    m_cancelledByEscape = m_active && ImGui::IsKeyPressed(key::Escape, false);
    if (m_cancelledByEscape) {
        corners = m_pressCorners;
        cancel();
    }
    const ImGuiIO& io = ImGui::GetIO();
    const core::Vec2 mouse{io.MousePos.x, io.MousePos.y};
    const std::array<core::Vec2, 4> at = handlePositions(corners, camera);
    auto onCanvas = [&](core::Vec2 p) {
        return p.x >= canvasMin.x && p.x <= canvasMax.x && p.y >= canvasMin.y && p.y <= canvasMax.y;
    };
    for (std::size_t k = 0; k < 4; ++k) {
        if (!onCanvas(at[k]) && m_active != k) continue;
        const std::string id = "##perspective corner " + std::to_string(k);
        if (beginHandle(id.c_str(), im(at[k] - core::Vec2(kHandle * 0.5)), ImVec2(kHandle, kHandle))) {
            locator.recordLastItem("Canvas/perspective corner " + std::to_string(k));
            if (ImGui::IsItemActivated()) {
                m_active = k;
                m_pressCorners = corners;
                m_pressWorld = camera.screenToWorld(mouse);
            }
            if (!m_active && ImGui::IsItemHovered())
                tooltip("Drag the corner: another perspective. The curve stays the exact image (a NURBS) of\n"
                        "the curve before the demo; grey, its points projected alone, weights kept.");
            // The release frame's motion counts too (the button is no longer active then).
            if (m_active == k && (ImGui::IsItemActive() || ImGui::IsItemDeactivated())) {
                const core::Vec2 moved = m_pressCorners[k] + (camera.screenToWorld(mouse) - m_pressWorld);
                if (moved != corners[k]) step.moved = true;
                corners[k] = moved;
            }
            if (m_active == k && ImGui::IsItemDeactivated()) {
                m_active.reset();
                step.released = true;
            }
        }
        endHandle();
    }
    // Squares in the trapezoid's grey, amber while held, each on a short stalk from its corner.
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    list->PushClipRect(im(canvasMin), im(canvasMax), true);
    const float h = kHandle * 0.5f;
    const std::array<core::Vec2, 4> now = handlePositions(corners, camera);
    for (std::size_t k = 0; k < 4; ++k) {
        const ImU32 fill = m_active == k ? IM_COL32(242, 180, 80, 255) : IM_COL32(170, 176, 188, 235);
        list->AddLine(im(camera.worldToScreen(corners[k])), im(now[k]), IM_COL32(170, 176, 188, 160), 1.0f);
        list->AddRectFilled(im(now[k] - core::Vec2(h - 1.5)), im(now[k] + core::Vec2(h - 1.5)), fill);
        list->AddRect(im(now[k] - core::Vec2(h - 1.5)), im(now[k] + core::Vec2(h - 1.5)), IM_COL32(20, 22, 26, 255), 0.0f, 0, 1.25f);
    }
    list->PopClipRect();
    return step;
}

std::array<core::Vec2, 4> PerspectiveCorners::handlePositions(const std::array<core::Vec2, 4>& corners,
                                                              const render::Camera2D& camera) {
    // Out from the trapezoid's middle, kOffset past each corner: a corner is where the box's
    // corner maps, often a control point (the arch's first point is the box's corner), and a
    // handle on it would take that point's clicks.
    std::array<core::Vec2, 4> screen, out;
    core::Vec2 middle{0.0};
    for (std::size_t k = 0; k < 4; ++k) middle += (screen[k] = camera.worldToScreen(corners[k])) / 4.0;
    for (std::size_t k = 0; k < 4; ++k) {
        const core::Vec2 d = screen[k] - middle;
        const double l = glm::length(d);
        out[k] = screen[k] + (l > 0.0 ? d / l : core::Vec2(0.0, 1.0)) * static_cast<double>(kOffset);
    }
    return out;
}

}  // namespace curvedit::ui
