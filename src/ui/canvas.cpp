// The canvas rules: what a press, a drag, a double-click, the wheel and the keys do.
#include "ui/canvas.h"

#include "core/nearest.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvedit::ui {

namespace {

constexpr int kLeft = 0;
constexpr int kMiddle = 2;
// A press on empty canvas that moves this far (pixels) draws a rubber band; less is a click.
constexpr double kBoxThreshold = 3.0;

}  // namespace

std::optional<Handle> CanvasController::pickHandle(const CanvasScene& scene, const render::Camera2D& camera,
                                                   core::Vec2 screen, const model::Selection& selection) const {
    std::optional<Handle> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const Handle& h : scene.handles) {
        double d = glm::length(camera.worldToScreen(h.world) - screen);
        if (d > m_settings.pointHitRadius) continue;
        // The selected curve's handles win ties and near-ties: they are what the user works on.
        if (selection.curve && *selection.curve == h.curve) d -= 0.5;
        // Of points at one place the last wins: it is drawn last, on top (its ring is the one
        // seen). A point still wins over a Hermite tangent handle lying on it (a zero tangent).
        const bool tie = d == bestDistance && best &&
                         !(best->control.kind == model::ControlKind::Point && h.control.kind == model::ControlKind::Tangent);
        if (d < bestDistance || tie) {
            bestDistance = d;
            best = h;
        }
    }
    return best;
}

std::optional<CurveHit> CanvasController::pickCurve(const CanvasScene& scene, const render::Camera2D& camera,
                                                    core::Vec2 screen) const {
    // Exact nearest points (core), with the radius converted to document units: a hit is the
    // same number of pixels away at every zoom, and an inserted point lies on the curve itself.
    const core::Vec2 world = camera.screenToWorld(screen);
    const double radius = camera.pixelsToWorld(m_settings.curveHitRadius);
    std::optional<CurveHit> best;
    for (std::size_t c = 0; c < scene.curves.size(); ++c) {
        if (!scene.curves[c]) continue;
        auto hit = core::nearestWithin(*scene.curves[c], world, radius);
        if (!hit) continue;
        const double pixels = hit->distance * camera.zoom;
        if (best && pixels >= best->distancePixels) continue;
        best = CurveHit{c, hit->t, hit->point, pixels};
    }
    return best;
}

const char* CanvasController::cancelGesture(CanvasTarget& target) {
    const char* what = nullptr;
    switch (m_mode) {
        case Mode::Pressed:
        case Mode::Dragging:
        case Mode::Nudging:
            // A press that has not moved yet is a click to be: cancelled, it moves nothing (what
            // the press selected stays selected).
            target.cancelDrag();
            what = "the move";
            break;
        case Mode::Weighting:
            target.cancelWeightDrag();
            what = "the weight change";
            break;
        case Mode::Boxing:
            what = "the selection box";
            break;
        case Mode::Idle:
        case Mode::Panning:
        case Mode::Cancelled:
            return nullptr;
    }
    m_mode = Mode::Cancelled;
    m_grabbed.reset();
    m_clickOnSelected = ClickOnSelected::Nothing;
    return what;
}

core::Vec2 CanvasController::snap(core::Vec2 world) const {
    const double g = m_settings.gridSpacing;
    if (!(g > 0.0) || !std::isfinite(g)) return world;
    return {std::round(world.x / g) * g, std::round(world.y / g) * g};
}

bool CanvasController::startPress(const CanvasInput& input, const CanvasScene& scene,
                                  const model::Selection& selection, const render::Camera2D& camera,
                                  CanvasTarget& target) {
    const core::Vec2 world = camera.screenToWorld(input.mouse);
    m_pressMouse = input.mouse;
    m_pressWorld = world;

    if (input.doubleClicked) {
        // The first click of the pair already selected the curve; the second inserts a point.
        if (auto hit = pickCurve(scene, camera, input.mouse); hit && !pickHandle(scene, camera, input.mouse, selection)) {
            target.insertPoint(hit->curve, hit->t);
            return true;
        }
    }
    if (input.ctrl && !pickHandle(scene, camera, input.mouse, selection)) {
        // No curve selected: the target starts a new one from this point.
        target.appendPoint(selection.curve.value_or(kNoCurve), input.shift ? snap(world) : world);
        return true;
    }
    if (auto handle = pickHandle(scene, camera, input.mouse, selection)) {
        if (input.alt && handle->control.kind == model::ControlKind::Point &&
            target.beginWeightDrag(handle->curve, handle->control.index)) {
            target.select(model::Selection{handle->curve, {handle->control}});
            m_grabbed = handle;
            m_weightMoved = false;
            m_mode = Mode::Weighting;
            return false;
        }
        std::vector<model::ControlRef> grabbed;
        const bool isPoint = handle->control.kind == model::ControlKind::Point;
        const bool sameCurve = selection.curve == handle->curve;
        const bool inSelection = sameCurve && selection.contains(handle->control);
        m_clickOnSelected = !inSelection ? ClickOnSelected::Nothing
                            : input.shift ? ClickOnSelected::Deselect
                            : selection.controls.size() > 1 ? ClickOnSelected::SelectOnly
                                                            : ClickOnSelected::Nothing;
        const bool pointsSelected =
            sameCurve && std::any_of(selection.controls.begin(), selection.controls.end(),
                                     [](const model::ControlRef& r) { return r.kind == model::ControlKind::Point; });
        if (input.shift && !isPoint && pointsSelected) {
            // A tangent handle joins no group (it moves alone, and a group's centre and moves
            // are of points): Shift keeps the points selected rather than trade them for it.
            m_clickOnSelected = ClickOnSelected::Nothing;
            target.explain("a tangent handle is selected alone: click it without Shift to move it");
            return false;
        }
        model::Selection grabbing = selection;
        if (input.shift && sameCurve && !inSelection && isPoint) {
            // Shift+click adds a point to the selection (and a drag then moves them all).
            grabbing.controls.push_back(handle->control);
            model::normalize(grabbing);
            target.select(grabbing);
        }
        if (isPoint && sameCurve && grabbing.contains(handle->control)) {
            // Dragging one of several selected points moves them all, as in every drawing tool;
            // tangent handles only ever move alone.
            for (const model::ControlRef& r : grabbing.controls) {
                if (r.kind == model::ControlKind::Point) grabbed.push_back(r);
            }
            // The grabbed handle leads (joint rules follow the first grabbed control).
            std::stable_partition(grabbed.begin(), grabbed.end(),
                                  [&](const model::ControlRef& r) { return r == handle->control; });
        } else {
            grabbed = {handle->control};
            target.select(model::Selection{handle->curve, {handle->control}});
        }
        m_grabbed = handle;
        m_mode = Mode::Pressed;
        target.beginDrag(handle->curve, grabbed);
        return false;
    }
    if (auto hit = pickCurve(scene, camera, input.mouse)) {
        target.select(model::Selection{hit->curve, {}});
        return false;
    }
    // Empty canvas: a rubber band, or on release without moving, a click that clears the selection.
    m_mode = Mode::Boxing;
    m_additive = input.shift;
    return false;
}

std::optional<std::pair<core::Vec2, core::Vec2>> CanvasController::selectionBox() const {
    if (m_mode != Mode::Boxing || glm::length(m_lastMouse - m_pressMouse) <= kBoxThreshold) return std::nullopt;
    return std::make_pair(glm::min(m_pressMouse, m_lastMouse), glm::max(m_pressMouse, m_lastMouse));
}

model::Selection CanvasController::boxSelection(const CanvasScene& scene, const render::Camera2D& camera,
                                                const model::Selection& selection) const {
    const auto box = selectionBox();
    if (!box) return m_additive ? selection : model::Selection{};
    // Points inside the box, per curve; the selection is of one curve: the selected one if the
    // box holds any of its points, else the one with the most points inside.
    std::vector<std::vector<model::ControlRef>> inside(scene.curves.size());
    for (const Handle& h : scene.handles) {
        if (h.control.kind != model::ControlKind::Point || h.curve >= inside.size()) continue;
        const core::Vec2 at = camera.worldToScreen(h.world);
        if (at.x >= box->first.x && at.x <= box->second.x && at.y >= box->first.y && at.y <= box->second.y)
            inside[h.curve].push_back(h.control);
    }
    std::optional<std::size_t> curve;
    if (selection.curve && *selection.curve < inside.size() && !inside[*selection.curve].empty()) {
        curve = selection.curve;
    } else {
        for (std::size_t c = 0; c < inside.size(); ++c) {
            if (!inside[c].empty() && (!curve || inside[c].size() > inside[*curve].size())) curve = c;
        }
    }
    if (!curve) return m_additive ? selection : model::Selection{};
    model::Selection out{curve, std::move(inside[*curve])};
    if (m_additive && selection.curve == curve) out.controls.insert(out.controls.end(), selection.controls.begin(), selection.controls.end());
    model::normalize(out);
    return out;
}

void CanvasController::update(const CanvasInput& input, const CanvasScene& scene,
                              const model::Selection& selection, render::Camera2D& camera,
                              CanvasTarget& target) {
    const core::Vec2 mouseDelta = input.mouse - m_lastMouse;
    m_lastMouse = input.mouse;
    // Whether a point was inserted or appended, or the selection deleted, this frame. (A drag's
    // end replaces its curve in place: the scene's pointers stay good.)
    bool edited = false;

    m_cancelled = input.escapePressed ? cancelGesture(target) : nullptr;
    m_deleteWaited = input.deletePressed && !selection.empty() && m_mode != Mode::Idle && m_mode != Mode::Panning;

    // Zoom about the cursor: the document point under it stays under it.
    if (input.mouseInside && input.wheel != 0.0f && m_mode != Mode::Dragging && m_mode != Mode::Weighting) {
        camera.zoomAbout(input.mouse, std::pow(m_settings.zoomStep, static_cast<double>(input.wheel)));
    }

    switch (m_mode) {
        case Mode::Idle:
            if (input.mouseInside && (input.pressed[kMiddle] || (input.space && input.pressed[kLeft]))) {
                m_mode = Mode::Panning;
                m_panButton = input.pressed[kMiddle] ? kMiddle : kLeft;
            } else if (input.mouseInside && input.pressed[kLeft]) {
                edited = startPress(input, scene, selection, camera, target);
            } else if (input.nudge != core::Vec2(0.0) && selection.curve) {
                // The arrow keys move the selected controls as a drag would, by whole pixels
                // at the current zoom, so a nudge means the same on screen at every zoom. The
                // drag lasts while an arrow is held: a held key's repeats are one undo step. A
                // curve selected without points moves whole, as Delete and the gizmo take it.
                std::vector<model::ControlRef> moved = selection.controls;
                if (moved.empty())
                    for (const Handle& h : scene.handles)
                        if (h.curve == *selection.curve && h.control.kind == model::ControlKind::Point) moved.push_back(h.control);
                if (!moved.empty()) {
                    target.beginDrag(*selection.curve, moved);
                    m_nudged = core::Vec2(0.0);
                    m_mode = Mode::Nudging;
                }
            }
            break;
        case Mode::Nudging:
            break;
        case Mode::Cancelled:
            if (!input.down[kLeft] && !input.nudgeHeld) m_mode = Mode::Idle;
            break;
        case Mode::Panning:
            camera.panByPixels(mouseDelta);
            if (!input.down[m_panButton]) m_mode = Mode::Idle;
            break;
        case Mode::Weighting: {
            // Only the vertical part counts (up is heavier); the point stays where it is.
            m_weightMoved = m_weightMoved || glm::length(input.mouse - m_pressMouse) > m_settings.dragThreshold;
            if (m_weightMoved) {
                const double up = m_pressMouse.y - input.mouse.y;
                target.updateWeightDrag(std::exp2(up / m_settings.weightDoublingPixels));
            }
            if (!input.down[kLeft]) {
                if (m_weightMoved) target.endWeightDrag(); else target.cancelWeightDrag();
                m_mode = Mode::Idle;
                m_grabbed.reset();
            }
            break;
        }
        case Mode::Boxing:
            if (!input.down[kLeft]) {
                target.select(boxSelection(scene, camera, selection));
                m_mode = Mode::Idle;
            }
            break;
        case Mode::Pressed:
        case Mode::Dragging: {
            if (m_mode == Mode::Pressed &&
                glm::length(input.mouse - m_pressMouse) > m_settings.dragThreshold) {
                m_mode = Mode::Dragging;
            }
            if (m_mode == Mode::Dragging && m_grabbed) {
                core::Vec2 handle = m_grabbed->world + (camera.screenToWorld(input.mouse) - m_pressWorld);
                if (input.shift) handle = snap(handle);
                target.updateDrag(handle - m_grabbed->world);
            }
            if (!input.down[kLeft]) {
                // A press that never moved is a click: it selected, and changes nothing.
                if (m_mode == Mode::Dragging) {
                    target.endDrag();
                } else {
                    target.cancelDrag();
                    if (m_grabbed && m_clickOnSelected == ClickOnSelected::Deselect) {
                        model::Selection fewer = selection;
                        std::erase(fewer.controls, m_grabbed->control);
                        target.select(fewer);
                    } else if (m_grabbed && m_clickOnSelected == ClickOnSelected::SelectOnly) {
                        target.select(model::Selection{m_grabbed->curve, {m_grabbed->control}});
                    }
                }
                m_clickOnSelected = ClickOnSelected::Nothing;
                m_mode = Mode::Idle;
                m_grabbed.reset();
            }
            break;
        }
    }

    if (m_mode == Mode::Nudging) {
        if (input.nudge != core::Vec2(0.0)) {
            m_nudged += core::Vec2(input.nudge.x, -input.nudge.y) / camera.zoom;
            target.updateDrag(m_nudged);
        }
        // Done when the arrows are released. Mouse buttons do nothing meanwhile (as keys do
        // nothing during a mouse drag): a click that ended it split one hold into two steps.
        if (!input.nudgeHeld) {
            target.endDrag();
            m_mode = Mode::Idle;
        }
    }

    if (m_mode == Mode::Idle && input.deletePressed && !selection.empty()) {
        target.deleteSelection();
        edited = true;
    }

    if (edited) {
        // The scene (handles, curve pointers into the model) was taken before an edit that may
        // have removed or added a curve (and moved the others): nothing is hovered until the
        // next frame takes a fresh one.
        m_hovered.reset();
        m_hoveredCurve.reset();
        return;
    }

    if (m_mode == Mode::Dragging || m_mode == Mode::Pressed || m_mode == Mode::Weighting) {
        m_hovered = m_grabbed;
        m_hoveredCurve.reset();
    } else if (input.mouseInside) {
        m_hovered = pickHandle(scene, camera, input.mouse, selection);
        m_hoveredCurve.reset();
        if (!m_hovered) {
            if (auto hit = pickCurve(scene, camera, input.mouse)) m_hoveredCurve = hit->curve;
        }
    } else {
        m_hovered.reset();
        m_hoveredCurve.reset();
    }
}

}  // namespace curvedit::ui
