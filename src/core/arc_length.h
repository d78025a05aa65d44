// Arc length of a curve or of a parameter range, to a requested accuracy.
//
// Method: the length is the integral of the speed |p'(t)| dt. Each Bézier segment (inside the
// range) is integrated by adaptive Gauss-Legendre quadrature of 10 points: an interval is split in
// two until the two halves agree with the whole to within its share of the accuracy (halved at each
// split), which bounds the error of the sum of halves conservatively (for smooth speed the error
// is far below the bound). Cusps (p' = 0, where the speed has a kink) only cost deeper splits.
// The accuracy is shared between segments in proportion to their parameter length.
//
// Accuracy: an absolute bound in document units, finite and > 0. A request below the rounding
// floor, 1e-14 times the length of the control polygon, is raised to that floor.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/result.h"
#include "core/vec.h"

namespace curvedit::core {

/// Length (document units) of one segment over t in [s.t0, s.t1], to within `accuracy`
/// (taken as the floor described above when smaller, or when not positive and finite).
double arcLength(const BezierSegment& s, double accuracy);

/// Length of the whole curve over its domain, to within `accuracy` (document units).
/// Error if the accuracy is not a finite number > 0.
Result<double> arcLength(const Curve& curve, double accuracy);

/// Length of the curve between t = range.t0 and t = range.t1, to within `accuracy`.
/// Errors: accuracy not finite and > 0; a non-finite t; t outside domain(); range.t1 < range.t0.
Result<double> arcLength(const Curve& curve, Interval range, double accuracy);

/// The parameter t at which the arc length from domain().t0 reaches `length` (document units,
/// 0 <= length <= arcLength(curve)), such that the length up to t is within `accuracy` of the
/// request. For spacing marks evenly along the curve. Errors: accuracy as above; length
/// negative, non-finite or beyond the curve's length (by more than the accuracy).
Result<double> parameterAtLength(const Curve& curve, double length, double accuracy);

}  // namespace curvedit::core
