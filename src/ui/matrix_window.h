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

#include <optional>
#include <string>

namespace curvedit::ui {

class MatrixWindow {
public:
    /// The window while *open (its close button clears it), for `curve` (none: it says so) at
    /// parameter t; it first appears at firstPos (ImGui units). Items are recorded under
    /// "Matrices/": "Matrices/to Bezier" and so on for the target's buttons.
    void draw(bool* open, const core::Curve* curve, double t, ImVec2 firstPos, ItemLocator& locator);

    /// The basis converted to (never the segment's own; the window picks another when it is).
    core::CubicBasis target() const { return m_target; }
    void setTarget(core::CubicBasis target) { m_target = target; }
    /// The segment of the last draw in its own basis, and converted; or why it has no 4x4 form.
    const std::optional<core::SegmentGeometry>& own() const { return m_own; }
    const std::optional<core::SegmentGeometry>& converted() const { return m_converted; }
    const std::string& refusal() const { return m_refusal; }

    /// The converted controls on the canvas (drawn between beginFrame and endFrame): a polygon
    /// through them, Hermite's tangents a third long (as the Bézier handles they make).
    void paint(render::Renderer& renderer, core::Vec2 origin) const;
    /// Their names beside them ("b0", "v1"), over the canvas.
    void label(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax) const;

    /// The converted controls' colour (0xRRGGBB): a teal apart from the purple of the
    /// equivalent Bézier controls and from the selection's amber.
    static constexpr std::uint32_t kColour = 0x4fd6be;

private:
    core::CubicBasis m_target = core::CubicBasis::Bezier;
    std::optional<core::SegmentGeometry> m_own, m_converted;
    std::string m_refusal;
};

}  // namespace curvedit::ui
