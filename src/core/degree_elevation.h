// Degree elevation: the same curve, with the same parameter, written with one degree more
// (more controls, the same shape), for Bézier curves and for B-splines and NURBS.
//
// Bézier: a segment of degree d is exactly one of degree d+1 with
//     q'_i = i/(d+1) q_{i-1} + (1 - i/(d+1)) q_i,   i = 0..d+1,
// so every segment of a composite curve is elevated on its own. Each end handle shrinks by the
// same factor d/(d+1) on both sides of a joint, so joint modes stay valid and are kept.
//
// B-spline / NURBS of degree p: the curve is a spline of degree p+1 on the knots of the domain
// with every interior multiplicity raised by one (same continuity C^(p-m) at each knot) and
// clamped ends. Its controls come from the blossom (polar form): with f the blossom of the
// degree-p piece of a span, the degree-(p+1) blossom is
//     F(a_1..a_{p+1}) = 1/(p+1) sum_i f(a_1..a_{i-1}, a_{i+1}..a_{p+1}),
// and control k is F at the knots u'_{k+1}..u'_{k+p+1} of the new vector, taken on any span
// of its support. NURBS do this in homogeneous coordinates; the new weights are convex
// combinations of the old ones, so they stay positive.
#pragma once
#include "core/curve.h"
#include "core/result.h"

namespace curvedit::core {

/// The same curve `times` degrees higher, in its own family, with the same parameter t:
///  - Bezier (single or composite, open or closed): each segment elevated; joints kept.
///  - BSpline / NURBS: explicit knots, clamped at the domain's ends; closed curves come back
///    open on their unwrapped controls (the identical curve).
/// times = 0 returns the spec unchanged.
/// Errors: times < 0; other families (polyline, Hermite and Catmull-Rom have a fixed degree:
/// convert them with toCompositeCubicBezier first).
Result<CurveSpec> elevateDegree(const Curve& curve, int times = 1);

}  // namespace curvedit::core
