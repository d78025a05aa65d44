// The editing session: commands become undo steps of curve ops; drags move controls live and
// are recorded once; observers hear of each change.
#include "model/editor.h"

#include "core/knot_insertion.h"
#include "core/number_format.h"
#include "model/curve_edits.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvedit::model {

using core::CurveSpec;
using core::Status;
using core::Vec2;

namespace {

constexpr std::uint64_t kNeverSaved = std::numeric_limits<std::uint64_t>::max();

std::string plural(std::size_t n, const char* one, const char* many) {
    return n == 1 ? std::string(one) : std::to_string(n) + " " + many;
}

Selection curveOnly(std::size_t i) { return Selection{i, {}}; }

}  // namespace

// ---- document -----------------------------------------------------------------------------

Status Editor::setDocument(Document doc, bool unsaved) {
    if (auto st = refuseDuringDrag(); !st) return st;
    std::vector<Slot> slots;
    slots.reserve(doc.curves.size());
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        auto curve = core::makeCurve(doc.curves[i].spec);
        if (!curve)
            return core::makeError("curves[" + std::to_string(i) + "] \"" + doc.curves[i].name +
                                   "\": " + curve.error().message);
        slots.push_back(Slot{m_nextId++, 0, std::move(curve.value())});
    }
    m_doc = std::move(doc);
    m_slots = std::move(slots);
    for (Slot& s : m_slots) s.revision = bump();
    m_history.clear();
    m_selection = Selection{};
    m_autosavedState = m_history.state();
    m_savedState = unsaved ? kNeverSaved : m_history.state();
    for (DocumentObserver* o : m_observers) o->documentReset();
    notifySelection();
    return core::Ok{};
}

std::optional<std::size_t> Editor::indexOf(CurveId id) const {
    for (std::size_t i = 0; i < m_slots.size(); ++i)
        if (m_slots[i].id == id) return i;
    return std::nullopt;
}

void Editor::addObserver(DocumentObserver* observer) {
    if (observer && std::find(m_observers.begin(), m_observers.end(), observer) == m_observers.end())
        m_observers.push_back(observer);
}

void Editor::removeObserver(DocumentObserver* observer) { std::erase(m_observers, observer); }

// ---- selection ------------------------------------------------------------------------------

void Editor::setSelection(Selection selection) {
    // A Hermite's tangent handle is selected and moved alone: among other controls only the
    // points stay (a group's centre and moves are of points).
    if (selection.controls.size() > 1)
        std::erase_if(selection.controls, [](const ControlRef& r) { return r.kind != ControlKind::Point; });
    normalize(selection);
    restrictTo(selection, m_doc);
    if (selection == m_selection) return;
    m_selection = std::move(selection);
    notifySelection();
}

void Editor::selectCurve(std::optional<std::size_t> curve) {
    if (curve == m_selection.curve) return;
    setSelection(Selection{curve, {}});
}

void Editor::selectControl(ControlRef ref, bool add) {
    if (!m_selection.curve) return;
    Selection s = m_selection;
    if (!add) s.controls.clear();
    s.controls.push_back(ref);
    setSelection(std::move(s));
}

void Editor::toggleControl(ControlRef ref) {
    if (!m_selection.curve) return;
    Selection s = m_selection;
    if (s.contains(ref)) std::erase(s.controls, ref);
    else s.controls.push_back(ref);
    setSelection(std::move(s));
}

void Editor::selectAll() {
    if (!m_selection.curve) return;
    const CurveSpec& spec = m_doc.curves[*m_selection.curve].spec;
    // Every point (a Bézier's handles are points too), as the rubber band takes them; a
    // Hermite's tangent handles are selected and moved alone.
    Selection s{m_selection.curve, {}};
    for (std::size_t i = 0; i < spec.points.size(); ++i) s.controls.push_back(pointRef(i));
    setSelection(std::move(s));
}

void Editor::clearSelection() { setSelection(Selection{}); }

void Editor::notifySelection() {
    for (DocumentObserver* o : m_observers) o->selectionChanged();
}

// ---- undo -------------------------------------------------------------------------------------

std::string Editor::undoLabel() const {
    const Edit* e = canUndo() ? m_history.nextUndo() : nullptr;
    return e ? e->label : std::string();
}

std::string Editor::redoLabel() const {
    const Edit* e = canRedo() ? m_history.nextRedo() : nullptr;
    return e ? e->label : std::string();
}

bool Editor::undo() {
    if (!canUndo()) return false;
    const Edit* edit = m_history.popUndo();
    for (auto op = edit->ops.rbegin(); op != edit->ops.rend(); ++op) apply(*op, false);
    setSelection(edit->selectionBefore);
    return true;
}

bool Editor::redo() {
    if (!canRedo()) return false;
    const Edit* edit = m_history.popRedo();
    for (const CurveOp& op : edit->ops) apply(op, true);
    setSelection(edit->selectionAfter);
    return true;
}

// ---- dirty state and autosave --------------------------------------------------------------------

bool Editor::isDirty() const {
    if (m_drag && m_drag->offset != Vec2(0.0)) return true;
    return m_history.state() != m_savedState;
}

void Editor::markSaved() {
    m_savedState = m_history.state();
    // The saved file holds this state too: nothing is left to recover.
    m_autosavedState = m_history.state();
}

bool Editor::needsAutosave() const { return !m_drag && m_history.state() != m_autosavedState; }

void Editor::markAutosaved() { m_autosavedState = m_history.state(); }

// ---- applying ops -----------------------------------------------------------------------------

CurveOp::Snapshot Editor::snapshot(std::size_t i) const {
    return CurveOp::Snapshot{m_doc.curves[i].name, m_doc.curves[i].extraJson, m_slots[i].curve};
}

CurveOp Editor::replaceOp(std::size_t i, core::Curve curve) const {
    CurveOp op;
    op.kind = CurveOp::Kind::Replace;
    op.index = i;
    op.before = snapshot(i);
    op.after = CurveOp::Snapshot{m_doc.curves[i].name, m_doc.curves[i].extraJson, std::move(curve)};
    return op;
}

void Editor::writeControls(std::size_t i, const std::vector<std::size_t>& controls,
                           const std::vector<Vec2>& values) {
    CurveSpec& spec = m_doc.curves[i].spec;
    core::Curve& curve = m_slots[i].curve;
    for (std::size_t k = 0; k < controls.size(); ++k) {
        setControlValue(spec, refOfCoreIndex(spec, controls[k]), values[k]);
        // Values were checked finite and indices come from a plan of this very curve, so this
        // cannot fail; the spec was written first either way.
        (void)curve.moveControl(controls[k], values[k]);
    }
    m_slots[i].revision = bump();
    for (DocumentObserver* o : m_observers) o->controlsMoved(i, controls);
}

void Editor::apply(const CurveOp& op, bool forward) {
    using Kind = CurveOp::Kind;
    const bool inserting = (op.kind == Kind::Insert) == forward;
    switch (op.kind) {
    case Kind::Replace: {
        const CurveOp::Snapshot& s = forward ? *op.after : *op.before;
        CurveEntry& entry = m_doc.curves[op.index];
        const bool shapeChanged = !sameSpec(entry.spec, s.curve.spec());
        entry = CurveEntry{s.name, s.curve.spec(), s.extraJson};
        m_slots[op.index].curve = s.curve;
        bump();
        if (shapeChanged) m_slots[op.index].revision = m_revision;
        for (DocumentObserver* o : m_observers) {
            if (shapeChanged) o->curveChanged(op.index);
            else o->curveRenamed(op.index);
        }
        return;
    }
    case Kind::Insert:
    case Kind::Remove: {
        const auto at = m_doc.curves.begin() + static_cast<std::ptrdiff_t>(op.index);
        if (inserting) {
            const CurveOp::Snapshot& s = op.kind == Kind::Insert ? *op.after : *op.before;
            m_doc.curves.insert(at, CurveEntry{s.name, s.curve.spec(), s.extraJson});
            m_slots.insert(m_slots.begin() + static_cast<std::ptrdiff_t>(op.index),
                           Slot{op.id, bump(), s.curve});
            for (DocumentObserver* o : m_observers) o->curveInserted(op.index);
        } else {
            m_doc.curves.erase(at);
            m_slots.erase(m_slots.begin() + static_cast<std::ptrdiff_t>(op.index));
            bump();
            for (DocumentObserver* o : m_observers) o->curveRemoved(op.index, op.id);
        }
        return;
    }
    case Kind::MoveControls:
        writeControls(op.index, op.controls, forward ? op.to : op.from);
        return;
    }
}

void Editor::record(Edit edit) { m_history.push(std::move(edit)); }

// ---- commands: plumbing -------------------------------------------------------------------------

Status Editor::refuseDuringDrag() const {
    if (m_drag) return core::makeError("a drag is in progress: finish it first");
    return core::Ok{};
}

Status Editor::checkCurve(std::size_t curve) const {
    if (auto st = refuseDuringDrag(); !st) return st;
    if (curve >= m_doc.curves.size())
        return core::makeError("curve " + std::to_string(curve) + " does not exist: the document has " +
                               plural(m_doc.curves.size(), "1 curve", "curves"));
    return core::Ok{};
}

Status Editor::commitSpec(std::size_t i, CurveSpec spec, std::string label,
                          std::optional<Selection> after) {
    if (auto st = checkCurve(i); !st) return st;
    if (sameSpec(spec, m_doc.curves[i].spec)) return core::Ok{};  // nothing to undo
    auto curve = core::makeCurve(std::move(spec));
    if (!curve) return curve.error();
    CurveOp op = replaceOp(i, std::move(curve.value()));
    Edit edit{std::move(label), {}, m_selection, {}, 0};
    apply(op, true);
    edit.ops.push_back(std::move(op));
    Selection sel = after.value_or(m_selection);
    normalize(sel);
    restrictTo(sel, m_doc);
    edit.selectionAfter = sel;
    setSelection(std::move(sel));
    record(std::move(edit));
    return core::Ok{};
}

Status Editor::setSpec(std::size_t curve, CurveSpec spec, std::string label) {
    return commitSpec(curve, std::move(spec), std::move(label));
}

// ---- moving controls --------------------------------------------------------------------------

Status Editor::beginDrag(std::size_t curve, std::vector<ControlRef> controls, double tangentScale) {
    if (auto st = checkCurve(curve); !st) return st;
    if (!std::isfinite(tangentScale) || tangentScale == 0.0)
        return core::makeError("the tangent scale must be a finite number other than 0");
    const CurveSpec& spec = m_doc.curves[curve].spec;
    for (const ControlRef& ref : controls)
        if (!isValid(spec, ref))
            return core::makeError(std::string(ref.kind == ControlKind::Point ? "point " : "tangent ") +
                                   std::to_string(ref.index) + " does not exist in curve " +
                                   std::to_string(curve));
    if (controls.empty()) return core::makeError("nothing to drag: no control selected");
    Drag drag;
    drag.curve = curve;
    drag.plan = planDrag(spec, controls);
    for (const DragPlan::Step& step : drag.plan.steps) drag.controls.push_back(step.control);
    drag.start = startValues(drag.plan, spec);
    drag.selection = m_selection;
    drag.tangentScale = tangentScale;
    m_drag = std::move(drag);
    return core::Ok{};
}

Status Editor::beginDragSelection(double tangentScale) {
    if (!m_selection.curve) return core::makeError("nothing to drag: no curve selected");
    return beginDrag(*m_selection.curve, m_selection.controls, tangentScale);
}

Status Editor::updateDrag(Vec2 offset) {
    if (!m_drag) return core::makeError("no drag in progress");
    if (!core::isFinite(offset)) return core::makeError("the drag offset must be finite");
    const std::size_t i = m_drag->curve;
    const std::vector<Vec2> values =
        dragValues(m_drag->plan, m_drag->start, m_doc.curves[i].spec, offset, m_drag->tangentScale);
    for (const Vec2& v : values) {
        if (!core::isFinite(v)) return core::makeError("the drag would move a control past the finite range");
        // The curve's own limit (makeCurve, Curve::moveControl): past it no document holds it.
        if (!core::withinCoordinateLimit(v))
            return core::makeError("a control would move to " + core::formatPoint(v) + ": " + core::kCoordinateLimitRule);
    }
    m_drag->offset = offset;
    m_drag->moved = true;
    writeControls(i, m_drag->controls, values);
    return core::Ok{};
}

Status Editor::endDrag() {
    if (!m_drag) return core::makeError("no drag in progress");
    Drag drag = std::move(*m_drag);
    m_drag.reset();
    const CurveSpec& spec = m_doc.curves[drag.curve].spec;
    CurveOp op;
    op.kind = CurveOp::Kind::MoveControls;
    op.index = drag.curve;
    std::size_t points = 0, tangents = 0, anchors = 0;
    const bool bezier = spec.type == core::CurveType::Bezier;
    for (std::size_t k = 0; k < drag.controls.size(); ++k) {
        const Vec2 now = controlValue(spec, refOfCoreIndex(spec, drag.controls[k]));
        if (now == drag.start[k]) continue;  // e.g. a follower whose leader did not turn
        op.controls.push_back(drag.controls[k]);
        op.from.push_back(drag.start[k]);
        op.to.push_back(now);
        (drag.controls[k] < spec.points.size() ? points : tangents) += 1;
        if (bezier && drag.controls[k] < spec.points.size() && isAnchor(spec, drag.controls[k])) ++anchors;
    }
    if (op.controls.empty()) return core::Ok{};
    std::string label = "Move ";
    if (bezier) {
        // Anchors take their handles along: "Move 2 anchors and 3 handles" for two selected
        // anchors (a bare "5 points" surprised the user who selected 2).
        const std::size_t handles = points - anchors;
        if (anchors > 0) label += plural(anchors, "anchor", "anchors");
        if (anchors > 0 && handles > 0) label += " and ";
        if (handles > 0) label += plural(handles, "handle", "handles");
    } else if (tangents == 0) {
        label += plural(points, "point", "points");
    } else if (points == 0) {
        label += plural(tangents, "tangent", "tangents");
    } else {
        label += std::to_string(points + tangents) + " controls";
    }
    record(Edit{std::move(label), {std::move(op)}, drag.selection, m_selection, 0});
    return core::Ok{};
}

void Editor::cancelDrag() {
    if (!m_drag) return;
    Drag drag = std::move(*m_drag);
    m_drag.reset();
    if (drag.moved) writeControls(drag.curve, drag.controls, drag.start);
}

std::vector<std::size_t> Editor::draggedControls() const {
    return m_drag ? m_drag->controls : std::vector<std::size_t>{};
}

Status Editor::moveControls(std::size_t curve, std::vector<ControlRef> controls, Vec2 offset) {
    if (!core::isFinite(offset)) return core::makeError("the offset must be finite");
    if (auto st = beginDrag(curve, std::move(controls)); !st) return st;
    if (auto st = updateDrag(offset); !st) {
        cancelDrag();
        return st;
    }
    return endDrag();
}

Status Editor::setControl(std::size_t curve, ControlRef ref, Vec2 value) {
    if (auto st = checkCurve(curve); !st) return st;
    if (!isValid(m_doc.curves[curve].spec, ref)) return beginDrag(curve, {ref});  // its error
    if (!core::isFinite(value)) return core::makeError("coordinates must be finite numbers");
    // A drag by the difference, so that the joint rules move what follows the control, and then
    // the control itself exactly as typed: old + (typed - old) is not the typed value in
    // floating point (1.1 came back 1.1000000000000227, 1e-12 next to 380 came back 0).
    if (auto st = beginDrag(curve, {ref}); !st) return st;
    if (auto st = updateDrag(value - controlValue(m_doc.curves[curve].spec, ref)); !st) {
        cancelDrag();
        return st;
    }
    if (!core::withinCoordinateLimit(value)) {
        cancelDrag();
        return core::makeError("a control would move to " + core::formatPoint(value) + ": " + core::kCoordinateLimitRule);
    }
    writeControls(curve, {coreIndex(m_doc.curves[curve].spec, ref)}, {value});
    return endDrag();
}

// ---- commands on one curve ------------------------------------------------------------------------

Status Editor::insertPointAt(std::size_t curve, double t, std::optional<ShapeChange>* change) {
    if (auto st = checkCurve(curve); !st) return st;
    auto inserted = model::insertPointAt(m_slots[curve].curve, t);
    if (!inserted) return inserted.error();
    if (change) *change = inserted->exact ? std::nullopt : std::optional(inserted->change);
    const std::size_t point = inserted->point;
    // On a Bézier the same curve with a new joint, from the Lecture menu or a double-click: de
    // Casteljau's subdivision, named as such.
    const bool subdivision = inserted->exact && inserted->spec.type == core::CurveType::Bezier;
    return commitSpec(curve, std::move(inserted.value().spec), subdivision ? "Subdivide" : "Insert point",
                      Selection{curve, {pointRef(point)}});
}

Status Editor::appendPoint(std::size_t curve, Vec2 p) {
    if (auto st = checkCurve(curve); !st) return st;
    const CurveSpec& old = m_doc.curves[curve].spec;
    auto spec = model::appendPoint(old, p);
    if (!spec) return spec.error();
    // The new point is the last one, except on a closed Bézier where handles follow it.
    const std::size_t point =
        old.type == core::CurveType::Bezier && old.closed ? old.points.size() : spec->points.size() - 1;
    return commitSpec(curve, std::move(spec.value()), "Append point", Selection{curve, {pointRef(point)}});
}

Status Editor::deletePoints(std::size_t curve, std::vector<std::size_t> points) {
    if (auto st = checkCurve(curve); !st) return st;
    const std::size_t count = points.size();
    auto spec = model::deletePoints(m_doc.curves[curve].spec, std::move(points));
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()),
                      "Delete " + plural(count, "point", "points"), curveOnly(curve));
}

Status Editor::deleteSelection(Deleted* deleted) {
    if (!m_selection.curve) return core::makeError("nothing to delete: no curve selected");
    const std::size_t curve = *m_selection.curve;
    if (auto st = checkCurve(curve); !st) return st;
    const CurveSpec& spec = m_doc.curves[curve].spec;
    const bool bezier = spec.type == core::CurveType::Bezier;
    std::vector<std::size_t> points;
    std::size_t anchors = 0;
    for (const ControlRef& ref : m_selection.controls) {
        if (ref.kind != ControlKind::Point) continue;
        points.push_back(ref.index);
        if (bezier && isAnchor(spec, ref.index)) ++anchors;
    }
    if (points.empty()) return core::makeError("nothing to delete: no point selected");
    const std::size_t asked = points.size(), before = spec.points.size();
    Status status = deletePoints(curve, std::move(points));
    if (status && deleted) {
        const std::size_t removed = before - m_doc.curves[curve].spec.points.size();
        *deleted = Deleted{asked, anchors, removed > anchors ? removed - anchors : 0};
        if (!bezier) deleted->handles = 0;
    }
    return status;
}

Status Editor::changeType(std::size_t curve, core::CurveType type, TypeChange how) {
    if (auto st = checkCurve(curve); !st) return st;
    const std::string name = core::displayName(type);
    if (how == TypeChange::KeepPoints)
        return commitSpec(curve, withType(m_doc.curves[curve].spec, type), "Change type to " + name);
    auto spec = convertedTo(m_slots[curve].curve, type);
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()), "Convert to " + name, curveOnly(curve));
}

Status Editor::setDegree(std::size_t curve, int degree) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = withDegree(m_doc.curves[curve].spec, degree);
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()), "Set degree " + std::to_string(degree));
}

Status Editor::setKnots(std::size_t curve, core::KnotKind kind, std::vector<double> knots) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = withKnots(m_slots[curve].curve, kind, std::move(knots));
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()), std::string("Set ") + core::toString(kind) + " knots");
}

Status Editor::setWeights(std::size_t curve, std::vector<double> weights) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = withWeights(m_doc.curves[curve].spec, std::move(weights));
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()), "Set weights");
}

Status Editor::setWeight(std::size_t curve, std::size_t point, double weight) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = withWeight(m_doc.curves[curve].spec, point, weight);
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()), "Set weight");
}

Status Editor::setJointMode(std::size_t curve, std::size_t joint, core::JointMode mode) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = withJointMode(m_doc.curves[curve].spec, joint, mode);
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()), std::string("Make joint ") + core::toString(mode));
}

Status Editor::setClosed(std::size_t curve, bool closed) {
    if (auto st = checkCurve(curve); !st) return st;
    // Closed off right after Closed on (nothing else changed since) gives back the curve as it
    // was, without the segment closing added: the switch goes back and forth. Any other opening
    // cuts at the seam and keeps the shape (withClosed).
    if (!closed && m_lastClosing && m_lastClosing->id == m_slots[curve].id && m_lastClosing->revision == m_revision) {
        core::CurveSpec open = std::move(m_lastClosing->open);
        m_lastClosing.reset();
        return commitSpec(curve, std::move(open), "Open curve");
    }
    core::CurveSpec before = m_doc.curves[curve].spec;
    auto spec = withClosed(before, closed);
    if (!spec) return spec.error();
    const std::uint64_t was = m_revision;
    Status status = commitSpec(curve, std::move(spec.value()), closed ? "Close curve" : "Open curve");
    if (status && closed && m_revision != was) m_lastClosing = Closing{m_slots[curve].id, m_revision, std::move(before)};
    return status;
}

Status Editor::setEndTangents(std::size_t curve, core::EndTangents ends) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = withEndTangents(m_doc.curves[curve].spec, ends);
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()), std::string("Set end tangents ") + core::toString(ends));
}

Status Editor::insertKnot(std::size_t curve, double t, int times) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = core::insertKnot(m_slots[curve].curve, t, times);
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()), "Insert knot", curveOnly(curve));
}

Status Editor::rename(std::size_t curve, std::string name) {
    if (auto st = checkCurve(curve); !st) return st;
    if (name.empty()) return core::makeError("a curve needs a name");
    if (name == m_doc.curves[curve].name) return core::Ok{};
    if (findCurve(m_doc, name) != m_doc.curves.size())
        return core::makeError("a curve named \"" + name + "\" exists already");
    CurveOp op;
    op.kind = CurveOp::Kind::Replace;
    op.index = curve;
    op.before = snapshot(curve);
    op.after = snapshot(curve);
    op.after->name = std::move(name);
    Edit edit{"Rename curve", {}, m_selection, m_selection, 0};
    apply(op, true);
    edit.ops.push_back(std::move(op));
    record(std::move(edit));
    return core::Ok{};
}

// ---- commands on the document ---------------------------------------------------------------------

CurveOp Editor::insertOp(std::size_t index, CurveEntry entry, core::Curve curve) {
    CurveOp op;
    op.kind = CurveOp::Kind::Insert;
    op.index = index;
    op.id = m_nextId++;
    op.after = CurveOp::Snapshot{uniqueCurveName(m_doc, entry.name.empty() ? "curve" : entry.name),
                                 std::move(entry.extraJson), std::move(curve)};
    return op;
}

Status Editor::addCurve(CurveEntry entry, std::optional<std::size_t> index) {
    if (auto st = refuseDuringDrag(); !st) return st;
    auto curve = core::makeCurve(entry.spec);
    if (!curve) return curve.error();
    const std::size_t at = std::min(index.value_or(m_doc.curves.size()), m_doc.curves.size());
    CurveOp op = insertOp(at, std::move(entry), std::move(curve.value()));
    Edit edit{"Add curve", {}, m_selection, curveOnly(at), 0};
    apply(op, true);
    edit.ops.push_back(std::move(op));
    setSelection(edit.selectionAfter);
    record(std::move(edit));
    return core::Ok{};
}

Status Editor::addCurves(std::vector<CurveEntry> entries, std::string label) {
    if (auto st = refuseDuringDrag(); !st) return st;
    if (entries.empty()) return core::makeError("no curves to add");
    // Every curve is made first, so that a bad one adds nothing.
    std::vector<core::Curve> curves;
    curves.reserve(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
        auto curve = core::makeCurve(entries[i].spec);
        if (!curve) return core::makeError("curve \"" + entries[i].name + "\": " + curve.error().message);
        curves.push_back(std::move(curve.value()));
    }
    const std::size_t first = m_doc.curves.size();
    Edit edit{std::move(label), {}, m_selection, curveOnly(first), 0};
    for (std::size_t i = 0; i < entries.size(); ++i) {
        CurveOp op = insertOp(m_doc.curves.size(), std::move(entries[i]), std::move(curves[i]));
        apply(op, true);  // applied one by one: each name is unique among those added before it
        edit.ops.push_back(std::move(op));
    }
    setSelection(edit.selectionAfter);
    record(std::move(edit));
    return core::Ok{};
}

Status Editor::deleteCurve(std::size_t curve) {
    if (auto st = checkCurve(curve); !st) return st;
    CurveOp op;
    op.kind = CurveOp::Kind::Remove;
    op.index = curve;
    op.id = m_slots[curve].id;
    op.before = snapshot(curve);
    Edit edit{"Delete curve", {}, m_selection, Selection{}, 0};
    apply(op, true);
    edit.ops.push_back(std::move(op));
    setSelection(edit.selectionAfter);
    record(std::move(edit));
    return core::Ok{};
}

}  // namespace curvedit::model
