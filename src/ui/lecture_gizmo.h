// The affine gizmo (issue 6 item 8): handles around the selected curve that move, rotate, scale
// and shear it. Each handle is a small ImGui item, so the canvas leaves its presses alone; the
// map is previewed while dragging and committed as one model command on release.
#pragma once
#include "core/transform.h"
#include "render/camera.h"
#include "ui/item_locator.h"

#include <optional>

namespace curvedit::ui {

enum class GizmoPart { None, Move, Rotate, Scale, Shear };

class AffineGizmo {
public:
    static constexpr float kRadius = 70.0f;  ///< logical pixels from the centre to the outer handles
    static constexpr float kHandle = 14.0f;  ///< handle size, logical pixels

    /// Draws the handles about `centre` (document units) and follows a drag. Returns the map to
    /// commit when a drag ends. Between NewFrame and Render.
    std::optional<core::Affine2> draw(core::Vec2 centre, const render::Camera2D& camera, ItemLocator& locator);

    /// Drops the drag going on, if any: nothing is committed (its release is not seen either).
    void cancel();
    /// Escape cancelled a drag in the last draw.
    bool cancelledByEscape() const { return m_cancelledByEscape; }
    /// The map of the drag going on, if any (document units).
    const std::optional<core::Affine2>& preview() const { return m_preview; }
    GizmoPart active() const { return m_active; }
    /// Where a handle is drawn (screen, ImGui units), for a centre at `centreScreen`.
    static core::Vec2 handleOffset(GizmoPart part);

private:
    core::Affine2 mapFor(GizmoPart part, core::Vec2 pressWorld, core::Vec2 nowWorld) const;

    GizmoPart m_active = GizmoPart::None;
    core::Vec2 m_centre{0.0};      // document units, fixed for the drag
    core::Vec2 m_pressWorld{0.0};
    std::optional<core::Affine2> m_preview;
    bool m_cancelledByEscape = false;
};

}  // namespace curvedit::ui
