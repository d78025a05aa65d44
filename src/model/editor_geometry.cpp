// Editor commands built on core's whole-curve geometry: cutting at t, degree elevation and
// affine maps.
#include "core/degree_elevation.h"
#include "core/transform.h"
#include "model/curve_edits.h"
#include "model/editor.h"
#include "model/split_edits.h"

#include <algorithm>

namespace curvedit::model {

using core::Status;

Status Editor::splitCurve(std::size_t curve, double t) {
    if (auto st = checkCurve(curve); !st) return st;
    auto pieces = cutAt(m_slots[curve].curve, t);
    if (!pieces) return pieces.error();
    auto first = core::makeCurve(std::move(pieces->first));
    if (!first) return first.error();
    std::optional<core::Curve> second;
    if (pieces->second) {
        auto made = core::makeCurve(std::move(*pieces->second));
        if (!made) return made.error();
        second = std::move(made.value());
    }
    const CurveEntry& entry = m_doc.curves[curve];
    Edit edit{second ? "Split curve" : "Open curve at point", {}, m_selection, Selection{curve, {}}, 0};
    edit.ops.push_back(replaceOp(curve, std::move(first.value())));
    if (second) {
        CurveOp insert;
        insert.kind = CurveOp::Kind::Insert;
        insert.index = curve + 1;
        insert.id = m_nextId++;
        insert.after = CurveOp::Snapshot{uniqueCurveName(m_doc, entry.name + " 2"), entry.extraJson,
                                         std::move(*second)};
        edit.ops.push_back(std::move(insert));
    }
    for (const CurveOp& op : edit.ops) apply(op, true);
    setSelection(edit.selectionAfter);
    record(std::move(edit));
    return core::Ok{};
}

Status Editor::elevateDegree(std::size_t curve, int times) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = core::elevateDegree(m_slots[curve].curve, times);
    if (!spec) return spec.error();
    return commitSpec(curve, std::move(spec.value()),
                      times == 1 ? "Elevate degree" : "Elevate degree by " + std::to_string(times),
                      Selection{curve, {}});
}

Status Editor::transformCurves(std::vector<std::size_t> curves, const core::Affine2& map) {
    std::sort(curves.begin(), curves.end());
    curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
    if (curves.empty()) return core::makeError("no curve to transform");
    Edit edit{curves.size() == 1 ? "Transform curve" : "Transform " + std::to_string(curves.size()) + " curves",
              {}, m_selection, m_selection, 0};
    // Everything is validated before anything changes.
    for (std::size_t i : curves) {
        if (auto st = checkCurve(i); !st) return st;
        auto mapped = core::transformSpec(m_doc.curves[i].spec, map);
        if (!mapped) return mapped.error();
        auto curve = core::makeCurve(std::move(mapped.value()));
        if (!curve) return curve.error();
        if (sameSpec(curve->spec(), m_doc.curves[i].spec)) continue;  // the identity
        edit.ops.push_back(replaceOp(i, std::move(curve.value())));
    }
    if (edit.ops.empty()) return core::Ok{};
    for (const CurveOp& op : edit.ops) apply(op, true);
    record(std::move(edit));
    return core::Ok{};
}

Status Editor::transformControls(std::size_t curve, std::vector<ControlRef> controls, const core::Affine2& map,
                                 double tangentScale) {
    if (auto st = checkCurve(curve); !st) return st;
    auto spec = model::transformControls(m_doc.curves[curve].spec, controls, map, tangentScale);
    if (!spec) return spec.error();
    const std::size_t n = controls.size();
    return commitSpec(curve, std::move(spec.value()), n == 1 ? "Transform point" : "Transform " + std::to_string(n) + " points");
}

}  // namespace curvedit::model
