// The sizes of the rings drawn around control points, shared by the lecture's basis rings and
// the canvas's selection halo so that the halo always sits outside the ring.
#pragma once
#include "core/curve_spec.h"
#include "model/selection.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>

namespace curvedit::ui {

/// A control point's basis (or weight) ring, outer edge to outer edge, logical pixels.
inline constexpr float kRingDiameter = 17.0f;

/// A NURBS weight shows in its ring's size (sqrt: weights span orders of magnitude).
inline float weightRingDiameter(double weight) {
    return kRingDiameter * static_cast<float>(std::clamp(std::sqrt(weight), 0.6, 3.0));
}

/// The ring of control `ref` of a curve: a NURBS point's shows its weight, or the weight being
/// dragged (`preview`: point, weight) if it is that point's; every other control's is the plain one.
inline float ringDiameter(const core::CurveSpec& spec, model::ControlRef ref,
                          const std::optional<std::pair<std::size_t, double>>& preview) {
    if (spec.type != core::CurveType::Nurbs || ref.kind != model::ControlKind::Point || ref.index >= spec.weights.size())
        return kRingDiameter;
    const bool previewed = preview && preview->first == ref.index;
    return weightRingDiameter(previewed ? preview->second : spec.weights[ref.index]);
}

/// The selection halo around a point whose ring is `ring` wide: just outside it.
inline float selectionHaloDiameter(float ring) { return std::max(24.0f, ring + 7.0f); }

}  // namespace curvedit::ui
