// Signed curvature of a curve, and the curvature comb a UI draws along it.
//
//     kappa(t) = cross(p'(t), p''(t)) / |p'(t)|^3      (units: 1 / document units)
//
// Positive where the curve turns left (counter-clockwise), negative where it turns right; a
// circle of radius r run counter-clockwise has kappa = 1/r everywhere. The sign and value do not
// depend on the parameterisation, only on the direction of travel.
//
// Where the curve halts (p'(t) = 0, e.g. at a cusp or at doubled control points) curvature is
// undefined; these functions then return 0. "Halts" means |p'| <= 1e-12 times the size of the
// segment's control polygon (its control box diagonal) per unit of t on that segment, a speed
// that rounding alone can produce. Just outside that threshold curvature can be very large (it
// tends to infinity at a cusp), but it is always finite.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/vec.h"

#include <vector>

namespace curvedit::core {

/// Curvature of one segment at local u in [0, 1] (not clamped), with derivatives taken on that
/// segment (so at a joint each side gives its own value). 0 where the segment halts.
double curvature(const BezierSegment& s, double u);

/// Curvature of the curve at t (clamped into the domain; at a joint, the segment after it).
double curvature(const Curve& curve, double t);

/// One tooth of a curvature comb: a line from `base` (on the curve) to `tip`.
struct CombTooth {
    double t = 0.0;          ///< curve parameter of the base
    Vec2 base{0.0, 0.0};     ///< p(t)
    Vec2 tip{0.0, 0.0};      ///< base - n(t) * kappa(t) * scale, n the left unit normal
    double curvature = 0.0;  ///< kappa(t)
};

/// Teeth at `samplesPerSegment` + 1 evenly spaced u on every segment, both ends included (so a
/// joint has two teeth, one per side, which shows a curvature jump). The tip is drawn on the
/// outer side of the bend (away from the centre of curvature), of length |kappa| * scale
/// (scale in document units squared: length = scale / radius). samplesPerSegment is clamped to
/// [1, 10000]; a non-finite scale is taken as 0. Teeth where the curve halts have zero length.
std::vector<CombTooth> curvatureComb(const Curve& curve, int samplesPerSegment, double scale);

}  // namespace curvedit::core
