// The editing session of one document: the document with a validated core::Curve per entry,
// the selection, the undo history, the live drag, dirty and autosave state, and observers.
// Every change goes through a command here; a command that would make an invalid curve is
// refused with makeCurve's Error and changes nothing.
#pragma once
#include "core/curve.h"
#include "core/result.h"
#include "model/curve_edits.h"
#include "model/document.h"
#include "model/history.h"
#include "model/joints.h"
#include "model/selection.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace curvedit::core {
struct Affine2;  // core/transform.h
}

namespace curvedit::model {

/// Told about every change, so that caches (tessellations, panels) update only what changed.
/// Indices are positions in Document::curves after the change. Callbacks must not edit.
class DocumentObserver {
public:
    virtual ~DocumentObserver() = default;
    /// The whole document was replaced (setDocument): rebuild everything.
    virtual void documentReset() {}
    virtual void curveInserted(std::size_t /*index*/) {}
    virtual void curveRemoved(std::size_t /*index*/, CurveId /*id*/) {}
    /// Anything of the curve's spec may have changed (type, knots, point count...).
    virtual void curveChanged(std::size_t /*index*/) {}
    /// Only the name changed: the shape did not.
    virtual void curveRenamed(std::size_t /*index*/) {}
    /// Only these controls (core indices) moved; type, counts, knots and weights are unchanged,
    /// so only Curve::supportSegments of each changed shape. Sent on every drag update and by
    /// undo/redo of moves.
    virtual void controlsMoved(std::size_t /*index*/, std::span<const std::size_t> /*controls*/) {}
    virtual void selectionChanged() {}
};

/// How changeType treats the curve.
enum class TypeChange {
    KeepPoints,  ///< same control points read as the new family (the shape changes)
    Convert,     ///< the same curve in the new family, exactly (core conversions), or an Error
};

class Editor {
public:
    Editor() = default;

    // ---- document ----------------------------------------------------------------------
    /// Replaces the document (after a load) once every curve validates; clears the history.
    /// `unsaved`: the document is not what is on disk (a recovered autosave), so it is dirty.
    /// Error (and nothing changes): "curves[2] \"arch\": <makeCurve's message>".
    core::Status setDocument(Document doc, bool unsaved = false);
    const Document& document() const { return m_doc; }
    std::size_t curveCount() const { return m_doc.curves.size(); }
    const CurveEntry& entry(std::size_t i) const { return m_doc.curves[i]; }
    /// The validated curve of entry i (its spec() equals entry(i).spec).
    const core::Curve& curve(std::size_t i) const { return m_slots[i].curve; }
    CurveId curveId(std::size_t i) const { return m_slots[i].id; }
    /// Index of the curve with this id, if it still exists.
    std::optional<std::size_t> indexOf(CurveId id) const;
    /// Changes whenever curve i's spec changes (any command, drag update, undo, redo; not a
    /// rename). Values are unique over the session, so (id, revision) names one shape.
    std::uint64_t curveRevision(std::size_t i) const { return m_slots[i].revision; }
    /// Changes with every change to the document (names included).
    std::uint64_t revision() const { return m_revision; }

    void addObserver(DocumentObserver* observer);
    void removeObserver(DocumentObserver* observer);

    // ---- selection (not undo steps, but every undo step restores its selection) --------
    const Selection& selection() const { return m_selection; }
    /// Replaces the selection (normalized; what does not exist is dropped, and so is a tangent
    /// handle among other controls: it is selected alone).
    void setSelection(Selection selection);
    void selectCurve(std::optional<std::size_t> curve);
    /// Selects one control of the selected curve; `add` keeps the others (shift-click).
    void selectControl(ControlRef ref, bool add = false);
    /// Toggles one control of the selected curve (ctrl-click).
    void toggleControl(ControlRef ref);
    /// Every point of the selected curve (a Bézier's handles too; not a Hermite's tangent
    /// handles, which are selected alone), as a rubber band over the whole curve.
    void selectAll();
    void clearSelection();

    // ---- undo -----------------------------------------------------------------------------
    bool canUndo() const { return !m_drag && m_history.canUndo(); }
    bool canRedo() const { return !m_drag && m_history.canRedo(); }
    /// Label of what undo/redo would do, "" if nothing.
    std::string undoLabel() const;
    std::string redoLabel() const;
    /// False (and nothing happens) when there is nothing to undo or a drag is going on.
    bool undo();
    bool redo();
    const History& history() const { return m_history; }

    // ---- dirty state and autosave -----------------------------------------------------------
    /// Modified since the last save (undoing back to the saved state makes it clean again).
    bool isDirty() const;
    /// The document as it is now has been written to its file.
    void markSaved();
    /// Modified since the last autosave (or save), and not in the middle of a drag.
    bool needsAutosave() const;
    /// The document as it is now has been written to the recovery file.
    void markAutosaved();

    // ---- moving controls --------------------------------------------------------------------
    /// A drag of controls of one curve: begin once, update every frame with the total offset
    /// from where the drag began (so nothing drifts), end once: one undo step. Joint modes and
    /// the other rules of DragPlan hold throughout. A dragged Hermite tangent changes by
    /// offset * tangentScale: a UI that draws the tangent handle at p + m/3 passes 3, so that
    /// points and tangent handles dragged together all follow the mouse.
    /// Errors: a drag already going on, no such curve, no or invalid controls, a non-finite or
    /// zero tangentScale.
    core::Status beginDrag(std::size_t curve, std::vector<ControlRef> controls,
                           double tangentScale = 1.0);
    /// The selected controls of the selected curve.
    core::Status beginDragSelection(double tangentScale = 1.0);
    /// Error for a non-finite offset (the controls keep their last position) or no drag.
    core::Status updateDrag(core::Vec2 offset);
    /// Records the drag as one undo step ("Move 3 points"); nothing if it moved nothing.
    core::Status endDrag();
    /// Puts everything back where the drag began; no undo step.
    void cancelDrag();
    bool dragging() const { return m_drag.has_value(); }
    /// The controls the current drag moves (core indices), including handles that follow.
    std::vector<std::size_t> draggedControls() const;

    /// The same as a whole drag, in one call (arrow-key nudges, scripted edits).
    core::Status moveControls(std::size_t curve, std::vector<ControlRef> controls, core::Vec2 offset);
    /// Puts one control at a value (the inspector's fields), keeping joint constraints.
    core::Status setControl(std::size_t curve, ControlRef ref, core::Vec2 value);

    // ---- commands on one curve (see curve_edits.h for what each does per family) ------------
    /// Inserts a control at curve parameter t and selects it; `change` (if given) gets what
    /// changed of the shape (InsertedPoint::change), none where it stayed the same.
    core::Status insertPointAt(std::size_t curve, double t, std::optional<ShapeChange>* change = nullptr);
    core::Status appendPoint(std::size_t curve, core::Vec2 p);
    core::Status deletePoints(std::size_t curve, std::vector<std::size_t> points);
    /// What a deletion took: the points asked for and, of a Bézier, the anchors among them and
    /// the handles that went with them (the segments around an anchor merge).
    struct Deleted {
        std::size_t points = 0, anchors = 0, handles = 0;
    };
    /// Deletes the selected points (Hermite tangents and Bézier handles are not deletable);
    /// `deleted` (if given) gets what went.
    core::Status deleteSelection(Deleted* deleted = nullptr);
    core::Status changeType(std::size_t curve, core::CurveType type, TypeChange how);
    core::Status setDegree(std::size_t curve, int degree);
    /// Explicit with no values starts from the knots in use.
    core::Status setKnots(std::size_t curve, core::KnotKind kind, std::vector<double> knots = {});
    core::Status setWeights(std::size_t curve, std::vector<double> weights);
    core::Status setWeight(std::size_t curve, std::size_t point, double weight);
    core::Status setJointMode(std::size_t curve, std::size_t joint, core::JointMode mode);
    core::Status setClosed(std::size_t curve, bool closed);
    core::Status setEndTangents(std::size_t curve, core::EndTangents ends);
    /// Knot insertion (core::insertKnot): exact; `times` copies of t.
    core::Status insertKnot(std::size_t curve, double t, int times = 1);
    core::Status rename(std::size_t curve, std::string name);
    /// Cuts the curve in two at t, exactly (split_edits.h): the first piece keeps the curve's
    /// place and name, the second follows it as "<name> 2"; a closed polyline or Bézier is
    /// opened at t instead.
    core::Status splitCurve(std::size_t curve, double t);
    /// Degree elevation (core::elevateDegree): the same curve `times` degrees higher. Bézier,
    /// B-spline, NURBS only.
    core::Status elevateDegree(std::size_t curve, int times = 1);
    /// Replaces the spec outright (e.g. a spec built by a tool); the generic command.
    core::Status setSpec(std::size_t curve, core::CurveSpec spec, std::string label);

    // ---- commands on the document ---------------------------------------------------------
    /// Inserts a curve at `index` (end if past it) and selects it. An empty or taken name is
    /// made unique ("curve", "curve 2", ...).
    core::Status addCurve(CurveEntry entry, std::optional<std::size_t> index = std::nullopt);
    /// Appends curves as one undo step named `label` ("Paste 2 curves", "Import SVG") and
    /// selects the first of them; names are made unique as addCurve does. All or nothing: a
    /// curve makeCurve refuses adds none (the error names it). Error for an empty list.
    core::Status addCurves(std::vector<CurveEntry> entries, std::string label);
    core::Status deleteCurve(std::size_t curve);
    /// Maps the curves (indices; duplicates ignored) by an affine map: one undo step.
    /// Exact: points A p + b, Hermite tangents A v, everything else kept (core::transformSpec).
    core::Status transformCurves(std::vector<std::size_t> curves, const core::Affine2& map);
    /// Some controls of one curve through an affine map (model::transformControls), one undo step.
    core::Status transformControls(std::size_t curve, std::vector<ControlRef> controls, const core::Affine2& map,
                                   double tangentScale = 1.0);

private:
    struct Slot {
        CurveId id = 0;
        std::uint64_t revision = 0;
        core::Curve curve;
    };
    struct Drag {
        std::size_t curve = 0;
        DragPlan plan;
        std::vector<std::size_t> controls;  // core index of each plan step
        std::vector<core::Vec2> start;      // value of each at the start
        core::Vec2 offset{0.0};
        double tangentScale = 1.0;
        bool moved = false;                 // some update wrote the controls
        Selection selection;                // when the drag began
    };

    core::Status checkCurve(std::size_t curve) const;
    core::Status refuseDuringDrag() const;
    /// Validates a new spec for curve i and records it as one undo step (no step if unchanged).
    core::Status commitSpec(std::size_t i, core::CurveSpec spec, std::string label,
                            std::optional<Selection> after = std::nullopt);
    /// Applies an op forwards or backwards and tells the observers.
    void apply(const CurveOp& op, bool forward);
    /// The op that inserts `entry` (its curve made already) at `index`, under a unique name.
    CurveOp insertOp(std::size_t index, CurveEntry entry, core::Curve curve);
    void record(Edit edit);
    void writeControls(std::size_t i, const std::vector<std::size_t>& controls,
                       const std::vector<core::Vec2>& values);
    CurveOp::Snapshot snapshot(std::size_t i) const;
    /// The op that replaces curve i's shape by `curve`, keeping its name and extra JSON.
    CurveOp replaceOp(std::size_t i, core::Curve curve) const;
    void notifySelection();
    std::uint64_t bump() { return ++m_revision; }

    Document m_doc;
    std::vector<Slot> m_slots;  // parallel to m_doc.curves
    Selection m_selection;
    History m_history;
    std::optional<Drag> m_drag;
    std::vector<DocumentObserver*> m_observers;
    std::uint64_t m_revision = 0;
    // The last setClosed(true) that changed a curve: which, at what revision, and the spec before.
    struct Closing {
        CurveId id = 0;
        std::uint64_t revision = 0;
        core::CurveSpec open;
    };
    std::optional<Closing> m_lastClosing;
    CurveId m_nextId = 1;
    std::uint64_t m_savedState = 0;      // History::state() when last saved
    std::uint64_t m_autosavedState = 0;  // History::state() when last autosaved
};

}  // namespace curvedit::model
