// The lecture's pictures on the canvas (issue 6): the basis panel and its marker on the curve,
// the de Casteljau / de Boor construction at the panel's t, continuity badges, the curvature
// comb, the local-control tint of a drag, per-segment hulls with Catmull-Rom's hull exit, and the
// "Lecture" menu (split, knot insertion and degree elevation at t). The editor calls drawUi once
// a frame and paintCanvas while it draws the canvas.
#pragma once
#include "core/result.h"
#include "model/editor.h"
#include "render/camera.h"
#include "ui/basis_panel.h"
#include "ui/canvas.h"
#include "ui/item_locator.h"

#include <optional>
#include <string>

namespace curvedit::render {
class Renderer;
}

namespace curvedit::ui {

struct LectureOptions {
    bool construction = false;   ///< de Casteljau / de Boor levels at the panel's t
    bool continuity = false;     ///< a badge at every joint
    bool comb = false;           ///< the curvature comb
    bool supportTint = true;     ///< tint the part of the curve a dragged control can change
    bool segmentHulls = false;   ///< the hull of each segment's Bézier controls, and the hull exit
};

class LectureTools {
public:
    /// Teeth of the curvature comb reach this far (logical pixels) where the curvature is largest.
    static constexpr double kCombPixels = 60.0;
    static constexpr int kCombSamplesPerSegment = 24;

    explicit LectureTools(model::Editor& model);
    ~LectureTools();

    /// The "Lecture" menu (appended to the main menu bar), the basis panel over the bottom of
    /// `canvas` when `basisPanel` is on, and the text badges. Between NewFrame and Render; needs GL.
    void drawUi(core::Vec2 canvasMin, core::Vec2 canvasMax, const render::Camera2D& camera, bool basisPanel,
                ItemLocator& locator);
    /// The overlays on the canvas, after the editor's own drawing (between the renderer's
    /// beginFrame and endFrame). `dragged`: the handle being dragged, if any.
    void paintCanvas(render::Renderer& renderer, const render::Camera2D& camera, bool basisPanel,
                     const std::optional<Handle>& dragged) const;

    /// Height of the basis panel (ImGui units): the editor keeps it free below the canvas.
    static float panelHeight();

    LectureOptions& options() { return m_options; }
    BasisPanel& basisPanel() { return m_panel; }
    /// The panel's parameter t (of the selected curve).
    double parameter() const { return m_panel.parameter(); }
    /// What the last lecture action said (an error or what it did).
    const std::string& message() const { return m_message; }

    /// The menu's actions at the panel's t, on the selected curve.
    core::Status splitAtT();
    core::Status insertKnotAtT();
    core::Status elevateDegree();

private:
    const core::Curve* selectedCurve() const;
    void report(const core::Status& status, const std::string& success);
    void drawMenu(ItemLocator& locator);
    void drawBadges(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax) const;

    model::Editor& m_model;
    BasisPanel m_panel;
    LectureOptions m_options;
    std::string m_message;
};

}  // namespace curvedit::ui
