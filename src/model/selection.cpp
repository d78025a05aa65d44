// Control references and selection bookkeeping (numbering shared with core's control indices).
#include "model/selection.h"

#include <algorithm>

namespace curvedit::model {

std::size_t controlCount(const core::CurveSpec& spec) {
    return spec.points.size() + (spec.type == core::CurveType::Hermite ? spec.tangents.size() : 0);
}

bool isValid(const core::CurveSpec& spec, ControlRef ref) {
    if (ref.kind == ControlKind::Point) return ref.index < spec.points.size();
    return spec.type == core::CurveType::Hermite && ref.index < spec.tangents.size();
}

std::size_t coreIndex(const core::CurveSpec& spec, ControlRef ref) {
    return ref.kind == ControlKind::Point ? ref.index : spec.points.size() + ref.index;
}

ControlRef refOfCoreIndex(const core::CurveSpec& spec, std::size_t index) {
    const std::size_t n = spec.points.size();
    return index < n ? pointRef(index) : tangentRef(index - n);
}

core::Vec2 controlValue(const core::CurveSpec& spec, ControlRef ref) {
    return ref.kind == ControlKind::Point ? spec.points[ref.index] : spec.tangents[ref.index];
}

void setControlValue(core::CurveSpec& spec, ControlRef ref, core::Vec2 value) {
    if (ref.kind == ControlKind::Point) spec.points[ref.index] = value;
    else spec.tangents[ref.index] = value;
}

bool Selection::contains(ControlRef ref) const {
    return std::binary_search(controls.begin(), controls.end(), ref);
}

void normalize(Selection& selection) {
    std::sort(selection.controls.begin(), selection.controls.end());
    selection.controls.erase(std::unique(selection.controls.begin(), selection.controls.end()),
                             selection.controls.end());
    if (!selection.curve) selection.controls.clear();
}

void restrictTo(Selection& selection, const Document& doc) {
    if (selection.curve && *selection.curve >= doc.curves.size()) selection.curve.reset();
    if (!selection.curve) {
        selection.controls.clear();
        return;
    }
    const core::CurveSpec& spec = doc.curves[*selection.curve].spec;
    std::erase_if(selection.controls, [&](ControlRef r) { return !isValid(spec, r); });
}

}  // namespace curvedit::model
