// Lecture > Geometry matrices: the segment under the basis panel's t written the way the lecture
// writes it, p(u) = [u^3 u^2 u 1] M P, its matrix and its controls as numbers; and the same
// segment in another cubic basis, P1 = M1^-1 M2 P2: the conversion matrix, the converted
// controls (drawn on the canvas too) and the point at u computed both ways, equal.
#pragma once
#include "core/curve.h"
#include "core/segment_geometry.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "ui/item_locator.h"

#include <imgui.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace curvedit::ui {

class MatrixWindow {
public:
    /// The window while *open (its close button clears it), for `curve` (none: it says so) at
    /// parameter t (clamped into the curve's domain); its top right corner first appears at
    /// firstTopRight (ImGui units). Items are recorded under "Matrices/": "Matrices/to Bezier"
    /// and so on for the target's buttons, "Matrices/previous segment" and "Matrices/next
    /// segment" for the steppers. Returns the t a stepper asks for (the middle of the segment
    /// before or after), if one was clicked.
    std::optional<double> draw(bool* open, const core::Curve* curve, double t, ImVec2 firstTopRight, ItemLocator& locator);

    /// The basis converted to: the one picked, or where that is the segment's own, another
    /// (the pick is kept for the next segment that allows it).
    core::CubicBasis target() const { return m_shownTarget; }
    void setTarget(core::CubicBasis target) { m_target = m_shownTarget = target; }
    /// The segment of the last draw in its own basis, and converted; or why it has no 4x4 form.
    const std::optional<core::SegmentGeometry>& own() const { return m_own; }
    const std::optional<core::SegmentGeometry>& converted() const { return m_converted; }
    const std::string& refusal() const { return m_refusal; }
    /// The segment's own parameter u at t in the last draw, in [0, 1].
    double u() const { return m_u; }

    /// The converted controls on the canvas (drawn between beginFrame and endFrame): a polygon
    /// through them, Hermite's tangents a third long (as the Bézier handles they make).
    void paint(render::Renderer& renderer, core::Vec2 origin) const;
    /// Their names beside them ("b0", "v1"), over the canvas.
    void label(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax) const;

    /// The converted controls' colour (0xRRGGBB): a teal apart from the purple of the
    /// equivalent Bézier controls and from the selection's amber.
    static constexpr std::uint32_t kColour = 0x4fd6be;

private:
    // Where the converted controls are drawn and labelled: Hermite's tangents as the tips of
    // handles a third as long (the Bézier handles they make), the others at the controls.
    std::array<core::Vec2, 4> markedPoints() const;

    core::CubicBasis m_target = core::CubicBasis::Bezier;       // the user's pick
    core::CubicBasis m_shownTarget = core::CubicBasis::Bezier;  // what the last draw converted to
    std::optional<core::SegmentGeometry> m_own, m_converted;
    std::string m_refusal;
    double m_u = 0.0;
};

}  // namespace curvedit::ui
