// The affine gizmo: one tiny ImGui window per handle (so ImGui, not the canvas, owns its
// presses), maps built from where the drag started and where the mouse is now.
#include "ui/lecture_gizmo.h"

#include "ui/handle_window.h"
#include "ui/tooltip.h"

#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID: a cancelled handle lets go of the mouse

#include <cmath>

namespace curvedit::ui {

namespace {

struct PartInfo {
    GizmoPart part;
    const char* id;
    const char* label;  // locator path
    const char* tip;    // what dragging it does, shown on hover
};
constexpr PartInfo kParts[] = {
    {GizmoPart::Move, "##gizmo move", "Gizmo/Move", "move: a translation"},
    {GizmoPart::Rotate, "##gizmo rotate", "Gizmo/Rotate", "rotate about the centre"},
    {GizmoPart::Scale, "##gizmo scale", "Gizmo/Scale", "scale about the centre, the same both ways"},
    {GizmoPart::Shear, "##gizmo shear", "Gizmo/Shear", "shear sideways about the centre's horizontal"},
};

ImVec2 im(core::Vec2 v) { return ImVec2(static_cast<float>(v.x), static_cast<float>(v.y)); }

}  // namespace

core::Vec2 AffineGizmo::handleOffset(GizmoPart part) {
    const double r = kRadius;
    switch (part) {
        case GizmoPart::None:
        case GizmoPart::Move: return {0.0, 0.0};
        case GizmoPart::Rotate: return {r, 0.0};
        case GizmoPart::Scale: return {r * 0.7071, r * 0.7071};  // below right (screen y down)
        case GizmoPart::Shear: return {0.0, -r};                 // above
    }
    return {0.0, 0.0};
}

core::Affine2 AffineGizmo::mapFor(GizmoPart part, core::Vec2 p0, core::Vec2 p1) const {
    const core::Vec2 c = m_centre;
    switch (part) {
        case GizmoPart::None: return {};
        case GizmoPart::Move: return core::Affine2::translation(p1 - p0);
        case GizmoPart::Rotate: {
            const double angle = std::atan2(p1.y - c.y, p1.x - c.x) - std::atan2(p0.y - c.y, p0.x - c.x);
            return core::Affine2::rotation(angle, c);
        }
        case GizmoPart::Scale: {
            const double d0 = glm::length(p0 - c);
            const double f = d0 > 0.0 ? glm::length(p1 - c) / d0 : 1.0;
            return core::Affine2::scaling({f, f}, c);
        }
        case GizmoPart::Shear: {
            // Horizontal shear about the centre's line: x' = x + k (y - c.y), the handle following.
            const double h = p0.y - c.y;
            const double k = h != 0.0 ? (p1.x - p0.x) / h : 0.0;
            core::Affine2 a;
            a.linear[1][0] = k;  // column 1, row 0
            a.offset = {-k * c.y, 0.0};
            return a;
        }
    }
    return {};
}

void AffineGizmo::cancel() {
    if (m_active == GizmoPart::None) return;
    m_active = GizmoPart::None;
    m_preview.reset();
    ImGui::ClearActiveID();  // the handle's release then ends nothing
}

std::optional<core::Affine2> AffineGizmo::draw(core::Vec2 centre, const render::Camera2D& camera,
                                               ItemLocator& locator) {
    m_cancelledByEscape = m_active != GizmoPart::None && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
    if (m_cancelledByEscape) cancel();
    if (m_active == GizmoPart::None) m_centre = centre;
    const core::Vec2 c = camera.worldToScreen(m_centre);
    const ImGuiIO& io = ImGui::GetIO();
    const core::Vec2 mouse{io.MousePos.x, io.MousePos.y};
    std::optional<core::Affine2> commit;

    for (const PartInfo& info : kParts) {
        const core::Vec2 at = c + handleOffset(info.part);
        if (beginHandle(info.id, im(at - core::Vec2(kHandle * 0.5)), ImVec2(kHandle, kHandle))) {
            locator.recordLastItem(info.label);
            if (ImGui::IsItemActivated()) {
                m_active = info.part;
                m_centre = centre;
                m_pressWorld = camera.screenToWorld(mouse);
            }
            if (m_active == GizmoPart::None && ImGui::IsItemHovered())
                tooltip("%s (the curve is mapped exactly: affine invariance)", info.tip);
            if (m_active == info.part && ImGui::IsItemActive())
                m_preview = mapFor(info.part, m_pressWorld, camera.screenToWorld(mouse));
            if (m_active == info.part && ImGui::IsItemDeactivated()) {
                commit = m_preview;
                m_preview.reset();
                m_active = GizmoPart::None;
            }
        }
        endHandle();
    }

    // The look: a ring for rotation, a square for scale, a bar for shear, a cross for moving.
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const ImU32 colour = IM_COL32(198, 120, 221, 230), active = IM_COL32(242, 180, 80, 255);
    auto tint = [&](GizmoPart p) { return m_active == p ? active : colour; };
    const float h = kHandle * 0.5f;
    list->AddCircle(im(c), kRadius, IM_COL32(198, 120, 221, 90), 64, 1.0f);
    list->AddLine(im(c + core::Vec2(-h, 0)), im(c + core::Vec2(h, 0)), tint(GizmoPart::Move), 2.0f);
    list->AddLine(im(c + core::Vec2(0, -h)), im(c + core::Vec2(0, h)), tint(GizmoPart::Move), 2.0f);
    list->AddCircleFilled(im(c + handleOffset(GizmoPart::Rotate)), h * 0.8f, tint(GizmoPart::Rotate), 16);
    const core::Vec2 s = c + handleOffset(GizmoPart::Scale);
    list->AddRectFilled(im(s - core::Vec2(h * 0.75)), im(s + core::Vec2(h * 0.75)), tint(GizmoPart::Scale));
    const core::Vec2 sh = c + handleOffset(GizmoPart::Shear);
    list->AddRectFilled(im(sh - core::Vec2(h, h * 0.35)), im(sh + core::Vec2(h, h * 0.35)), tint(GizmoPart::Shear));
    if (m_active != GizmoPart::None) list->AddLine(im(c), im(mouse), active, 1.0f);
    return commit;
}

}  // namespace curvedit::ui
