// Cutting a curve at a parameter, exactly, open or closed, on top of core's cutCurve and
// splitCurve (split_curve.h).
#pragma once
#include "core/curve.h"
#include "core/curve_spec.h"
#include "core/result.h"

#include <optional>

namespace curvedit::model {

struct CutPieces {
    core::CurveSpec first;                 ///< from the start to p(t) (or the whole opened loop)
    std::optional<core::CurveSpec> second; ///< from p(t) to the end; none for an opened loop
};

/// Cuts the curve at parameter t (strictly inside the domain), keeping its shape exactly:
///  - open curves: core::cutCurve, two curves meeting at p(t) (Hermite and Catmull-Rom come
///    back as composite cubic Béziers, their own families cannot end at an arbitrary t);
///  - closed polyline, Bézier (and closed Hermite, Catmull-Rom as Bézier): one open curve that
///    starts and ends at p(t);
///  - closed B-spline, NURBS: two open pieces (knot insertion unwraps the loop first).
/// Errors: t not inside the domain; degree 0 B-splines.
core::Result<CutPieces> cutAt(const core::Curve& curve, double t);

}  // namespace curvedit::model
