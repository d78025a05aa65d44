// The sizes of the rings drawn around control points, shared by the lecture's basis rings and
// the canvas's selection halo so that the halo always sits outside the ring.
#pragma once
#include <algorithm>
#include <cmath>

namespace curvedit::ui {

/// A control point's basis (or weight) ring, outer edge to outer edge, logical pixels.
inline constexpr float kRingDiameter = 17.0f;

/// A NURBS weight shows in its ring's size (sqrt: weights span orders of magnitude).
inline float weightRingDiameter(double weight) {
    return kRingDiameter * static_cast<float>(std::clamp(std::sqrt(weight), 0.6, 3.0));
}

/// The selection halo around a point whose ring is `ring` wide: just outside it.
inline float selectionHaloDiameter(float ring) { return std::max(24.0f, ring + 7.0f); }

}  // namespace curvedit::ui
