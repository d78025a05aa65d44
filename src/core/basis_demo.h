// "Seeing the basis functions" (the lecture): lay the controls out so that the curve is a
// straight, constant-speed line, x(t) = a + s t and y(t) = y0, then lift one control straight up
// by h. Because the curve is linear in its controls, y(t) = y0 + h b_i(t): the curve now traces
// the basis function of control i.
//
// Constant speed needs linear precision: controls at the Greville abscissae
//     x_i = (u_{i+1} + ... + u_{i+p}) / p
// for B-splines and NURBS (with all weights 1 — rational weights would bend the parameter), at
// j + i/d along segment j for Bézier, at i for polyline and Catmull-Rom, at i with tangents (s, 0)
// for Hermite. Catmull-Rom's extrapolated end tangents keep the speed constant to the ends.
#pragma once
#include "core/curve.h"

namespace curvedit::core {

struct BasisDemoLayout {
    double x0 = 0.0;      ///< x of the domain's start (document units)
    double width = 1000;  ///< x span of the domain (document units, > 0)
    double y0 = 0.0;      ///< height of the line
    double lift = 300;    ///< how far the chosen control is lifted (document units)
};

/// The spec of `curve` with its controls laid on the constant-speed line and control `lifted`
/// raised by layout.lift (for Hermite, lifted < n lifts a point, lifted >= n a tangent; NURBS
/// weights are reset to 1). Everything else (type, degree, knots, closed) is kept. Errors: no
/// such control; a closed curve (a loop cannot be a straight line); width <= 0 or not finite.
Result<CurveSpec> basisDemoSpec(const Curve& curve, std::size_t lifted, const BasisDemoLayout& layout);

}  // namespace curvedit::core
