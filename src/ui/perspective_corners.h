// The perspective demo's trapezoid as four handles on the canvas: dragging a corner reshapes
// the map from the box, and the curve follows as the exact image (a NURBS) of the curve it was
// before the demo, beside the points projected alone. Perspective invariance to touch: every
// shape of the trapezoid is another perspective, and the NURBS image stays exact in each.
#pragma once
#include "core/vec.h"
#include "render/camera.h"
#include "ui/item_locator.h"

#include <array>
#include <optional>

namespace curvedit::ui {

class PerspectiveCorners {
public:
    static constexpr float kHandle = 12.0f;  ///< logical pixels
    static constexpr float kOffset = 17.0f;  ///< a handle's centre past its corner, outwards (logical pixels)
    /// Where the handles are drawn (screen, ImGui units): each kOffset out from the trapezoid's
    /// middle past its corner.
    static std::array<core::Vec2, 4> handlePositions(const std::array<core::Vec2, 4>& corners,
                                                     const render::Camera2D& camera);

    /// What a draw saw: a corner moved this frame, the drag ended (the mouse let go).
    struct Step {
        bool moved = false;
        bool released = false;
    };
    /// A handle by each corner (document units; the trapezoid's order), recorded as
    /// "Canvas/perspective corner 0" .. 3. While one is held it follows the mouse in `corners`.
    /// Escape drops the drag (cancelledByEscape; corners then as they were before it).
    /// Handles whose place is outside the canvas [canvasMin, canvasMax] are left out: they would
    /// lie under a panel and take its clicks.
    Step draw(std::array<core::Vec2, 4>& corners, const render::Camera2D& camera, core::Vec2 canvasMin,
              core::Vec2 canvasMax, ItemLocator& locator);
    bool dragging() const { return m_active.has_value(); }
    bool cancelledByEscape() const { return m_cancelledByEscape; }
    /// Drops the drag going on: its release will end nothing.
    void cancel();

private:
    std::optional<std::size_t> m_active;
    std::array<core::Vec2, 4> m_pressCorners{};
    core::Vec2 m_pressWorld{0.0};
    bool m_cancelledByEscape = false;
};


}  // namespace curvedit::ui
