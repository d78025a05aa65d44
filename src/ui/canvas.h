// Canvas interaction: turns the mouse and keys over the canvas into camera moves, selection and
// edits. Pure logic over plain inputs (no ImGui, no GL), so every rule here is testable directly
// and the editor feeds it from ImGui's IO.
#pragma once
#include "core/curve.h"
#include "core/vec.h"
#include "model/selection.h"
#include "render/camera.h"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace curvedit::ui {

/// The mouse and keys as the canvas sees them this frame (screen = ImGui logical pixels).
struct CanvasInput {
    core::Vec2 mouse{0, 0};
    bool mouseInside = false;  ///< over the canvas and not over a panel or popup
    bool down[3] = {false, false, false};       ///< left, right, middle held
    bool pressed[3] = {false, false, false};    ///< went down this frame
    bool released[3] = {false, false, false};   ///< went up this frame
    bool doubleClicked = false;                 ///< left, this frame
    float wheel = 0.0f;
    bool ctrl = false, shift = false, alt = false;
    bool space = false;           ///< held (Space+drag pans)
    bool deletePressed = false;   ///< Delete or Backspace, and no text field has the keyboard
    bool escapePressed = false;   ///< Escape, and no text field or popup has the keyboard
    /// The arrow keys' presses this frame (key repeat included) in screen pixels, x right and y
    /// down: 1 per press, 10 with Shift. Zero while a text field or a widget has the keyboard.
    core::Vec2 nudge{0, 0};
    bool nudgeHeld = false;       ///< an arrow key is down (a nudge lasts while one is held)
};

/// Something that can be grabbed: a point, a Hermite tangent handle, drawn at `screen`.
struct Handle {
    std::size_t curve = 0;
    model::ControlRef control;
    core::Vec2 world{0, 0};  ///< where it is drawn, document units
};

/// What the canvas can hit, rebuilt by the editor when the document changes.
struct CanvasScene {
    std::vector<Handle> handles;
    std::vector<const core::Curve*> curves;  ///< one per document curve (owned by the model)
};

inline constexpr std::size_t kNoCurve = static_cast<std::size_t>(-1);

/// What the canvas asks of the document. The editor turns these into model commands.
class CanvasTarget {
public:
    virtual ~CanvasTarget() = default;
    virtual void select(const model::Selection& selection) = 0;
    /// A drag of these controls of one curve starts (one undo step until endDrag).
    virtual void beginDrag(std::size_t curve, const std::vector<model::ControlRef>& controls) = 0;
    /// The grabbed handle is now at `handleWorld`; `offset` is the total move of every grabbed
    /// point since beginDrag (tangent handles: the move of the handle).
    virtual void updateDrag(core::Vec2 offset) = 0;
    virtual void endDrag() = 0;
    virtual void cancelDrag() = 0;
    /// Alt+drag on a point: its weight changes instead of its place, one undo step until
    /// endWeightDrag. False when the point has no weight (not a NURBS): then it moves as usual.
    virtual bool beginWeightDrag(std::size_t curve, std::size_t point) = 0;
    /// The weight is now the one at the start times `factor` (> 0).
    virtual void updateWeightDrag(double factor) = 0;
    virtual void endWeightDrag() = 0;
    virtual void cancelWeightDrag() = 0;
    /// Inserts a point on curve `curve` at its parameter t.
    virtual void insertPoint(std::size_t curve, double t) = 0;
    /// Appends a point at `world` to the end of curve `curve` (kNoCurve: no curve is selected,
    /// the point starts a new curve).
    virtual void appendPoint(std::size_t curve, core::Vec2 world) = 0;
    virtual void deleteSelection() = 0;
    /// A gesture that changes nothing, and why, for the status bar.
    virtual void explain(const std::string& notice) = 0;
};

/// Tuning, in logical pixels so that picking feels the same at every zoom.
struct CanvasSettings {
    double pointHitRadius = 8.0;
    double curveHitRadius = 6.0;
    double dragThreshold = 0.0;    ///< a press turns into a drag after moving this far
    double zoomStep = 1.15;        ///< zoom factor per wheel notch
    double gridSpacing = 0.0;      ///< snap step, document units (0: no snapping)
    /// An Alt+drag this far up doubles the weight (down halves it): multiplicative, so the weight
    /// stays positive and feels the same at 0.1 as at 10.
    double weightDoublingPixels = 100.0;
};

/// The point of a curve nearest to the mouse: its parameter, position and distance in pixels.
struct CurveHit {
    std::size_t curve = 0;
    double t = 0.0;
    core::Vec2 world{0, 0};
    double distancePixels = 0.0;
};

class CanvasController {
public:
    /// One frame: zoom, pan, hover, click, drag. `selection` is the document's current selection.
    void update(const CanvasInput& input, const CanvasScene& scene, const model::Selection& selection,
                render::Camera2D& camera, CanvasTarget& target);

    /// The handle under the mouse (or being dragged), for highlighting.
    std::optional<Handle> hovered() const { return m_hovered; }
    /// The curve under the mouse when no handle is.
    std::optional<std::size_t> hoveredCurve() const { return m_hoveredCurve; }
    /// A handle is being dragged: moved, or (Alt) its weight changed.
    bool dragging() const { return m_mode == Mode::Dragging || (m_mode == Mode::Weighting && m_weightMoved); }
    /// An Alt+drag is changing a weight.
    bool weighting() const { return m_mode == Mode::Weighting; }
    bool panning() const { return m_mode == Mode::Panning; }
    /// No gesture in hand: no drag, pan, rubber band or nudge, and no button held after a cancel.
    bool idle() const { return m_mode == Mode::Idle; }
    /// Arrow keys are moving the selected controls (one undo step while an arrow is held).
    bool nudging() const { return m_mode == Mode::Nudging; }
    /// What Escape cancelled this frame ("the move", "the weight change", "the selection box"),
    /// if it cancelled a gesture: the editor then says so and does not also clear the selection.
    const char* cancelled() const { return m_cancelled; }
    /// Delete was pressed during a gesture (a press, drag, rubber band or nudge, or with the
    /// button still held after a cancel) this frame, and so did nothing.
    bool deleteWaited() const { return m_deleteWaited; }
    /// The rubber band being dragged out on empty canvas (screen corners), if any.
    std::optional<std::pair<core::Vec2, core::Vec2>> selectionBox() const;
    CanvasSettings& settings() { return m_settings; }
    const CanvasSettings& settings() const { return m_settings; }

    /// Nearest handle within the hit radius, preferring the selected curve's when two overlap.
    std::optional<Handle> pickHandle(const CanvasScene& scene, const render::Camera2D& camera,
                                     core::Vec2 screen, const model::Selection& selection) const;
    /// Nearest curve within the hit radius.
    std::optional<CurveHit> pickCurve(const CanvasScene& scene, const render::Camera2D& camera,
                                      core::Vec2 screen) const;
    /// p rounded to the nearest grid point (when snapping is possible).
    core::Vec2 snap(core::Vec2 world) const;

private:
    // Cancelled: Escape ended a gesture; the button or arrows still held start nothing until
    // they are released.
    enum class Mode { Idle, Pressed, Dragging, Panning, Weighting, Boxing, Nudging, Cancelled };
    // Escape during a drag, an Alt+drag, a rubber band or a nudge: everything goes back to how
    // it was before the gesture. Returns what was cancelled, or nullptr.
    const char* cancelGesture(CanvasTarget& target);
    /// The press's action; true when it edited the document (inserted or appended a point).
    bool startPress(const CanvasInput& input, const CanvasScene& scene, const model::Selection& selection,
                    const render::Camera2D& camera, CanvasTarget& target);
    // What the rubber band selects on release (the current selection kept or cleared when it holds no point).
    model::Selection boxSelection(const CanvasScene& scene, const render::Camera2D& camera,
                                  const model::Selection& selection) const;

    CanvasSettings m_settings;
    Mode m_mode = Mode::Idle;
    int m_panButton = -1;
    core::Vec2 m_lastMouse{0, 0};
    core::Vec2 m_pressWorld{0, 0};
    core::Vec2 m_pressMouse{0, 0};
    std::optional<Handle> m_grabbed;
    // What a press on a point already selected does when it turns out to be a click (no drag):
    // Shift takes the point out of the selection; a plain click on one of several selected points
    // makes it the only one (the press kept them all, in case it became a drag of all of them).
    enum class ClickOnSelected { Nothing, Deselect, SelectOnly };
    ClickOnSelected m_clickOnSelected = ClickOnSelected::Nothing;
    bool m_additive = false;  // Shift held when the rubber band started: it adds to the selection
    bool m_weightMoved = false;  // the Alt+drag left its press point (else it was a click)
    core::Vec2 m_nudged{0, 0};   // the arrow keys' move so far, document units
    const char* m_cancelled = nullptr;
    bool m_deleteWaited = false;
    std::optional<Handle> m_hovered;
    std::optional<std::size_t> m_hoveredCurve;
};

}  // namespace curvedit::ui
