// Whole-curve conversions between the lecture's representations: every polynomial curve to
// (cubic) Bézier segments and composite Bézier curves, and back to Hermite, uniform cubic
// B-spline or Catmull-Rom where that is exact.
//
// Parameter mapping. A composite Bézier has segment j on [j, j+1]; the conversions keep the
// segment order, so segment j of the result is segment j of the source (the source's
// Curve::segmentInterval(j), mapped affinely onto [j, j+1]). Families whose segments are
// already unit intervals starting at 0 (polyline, Hermite, Catmull-Rom, composite Bézier) keep
// their exact parameter; a uniform B-spline of degree p is shifted by p (its domain [p, n]
// starts at knot p: B-spline t is Bézier t - p); a B-spline on other knots is reparameterised
// span by span: the same point set, but handles that were C1 in t may become merely aligned
// (G1) in the unit parameter.
//
// Exactness checks (is the Bézier C1, C2, Catmull-Rom-like?) compare vectors to
// `relativeTolerance * controlScale(source)`, so that rounding (about 1e-15 relative) passes
// and a genuinely broken joint is reported with its index, its parameter and the jump.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/curve_spec.h"
#include "core/matrices.h"
#include "core/result.h"

#include <optional>
#include <utility>
#include <vector>

namespace curvedit::core {

/// Default relative tolerance of the exactness checks: far above rounding, far below any
/// visible break.
inline constexpr double kExactnessTolerance = 1e-9;

/// The size tolerances are relative to (document units): the larger of the control points'
/// bounding-box diagonal and their largest coordinate, with Hermite tangents / 3 (the Bézier
/// handles they become) counted as offsets. Never 0 (at least 1e-300).
double controlScale(const CurveSpec& spec);

/// The phantom points p[-1] and p[n] that give an open Catmull-Rom its end tangents, the
/// tangent at p[0] being (p[1] - p[-1]) / 2 like any other: Extrapolate puts p[-1] at
/// 2p[0] - p[1] (tangent p[1] - p[0]), Zero on p[1] (tangent 0). Nothing for a closed curve
/// (its neighbours wrap round), another family or fewer than 2 points.
std::optional<std::pair<Vec2, Vec2>> catmullRomPhantoms(const CurveSpec& spec);

/// The four controls of segment k of a Hermite, Catmull-Rom or uniform cubic B-spline curve in
/// that family's own basis (see matrices.h), closed curves wrapped and Catmull-Rom end
/// conditions turned into phantom points (Extrapolate: 2p[0]-p[1]; Zero: p[1], which makes
/// (p[1]-p[-1])/2 vanish). Error: another family, or a B-spline that is not uniform cubic.
/// k < curve.segmentCount() (Error otherwise).
Result<Controls4> segmentControls(const Curve& curve, std::size_t k);

/// Every polynomial curve of degree <= 3 as exact cubic Bézier segments, one per segment of
/// the curve, each covering the curve's own segmentInterval (so evaluate(seg, u) is
/// curve.point(t0 + u (t1 - t0)) exactly). Hermite, Catmull-Rom and uniform cubic B-splines go
/// through their geometry matrices (P_Bezier = M_Bezier^-1 M P); polylines, Bézier curves of
/// degree <= 3 and B-splines of degree <= 3 on any knots through Curve::bezierSegment and
/// degree elevation. NURBS qualify only if all weights are equal (then they are B-splines).
/// Errors: degree above 3; NURBS with unequal weights (rational: use Curve::bezierSegments).
Result<std::vector<BezierSegment>> toCubicBezierSegments(const Curve& curve);

/// How the handles at a composite Bézier anchor relate: `in` = anchor - previous point,
/// `out` = next point - anchor (document units), compared to eps (document units).
/// Mirrored if |in - out| <= eps (C1); Aligned if both are longer than eps, point the same
/// way and are parallel to eps (G1); Free otherwise.
JointMode jointModeOf(Vec2 in, Vec2 out, double eps);

/// A continuous sequence of polynomial Bézier segments of one degree d >= 1 as a composite
/// Bézier spec (closed: the last segment ends at the first point). Joint modes describe the
/// handles in the unit parameter: Mirrored where C1, Aligned where only G1 (collinear, same
/// direction, different lengths), Free otherwise (corners, and zero-length handles).
/// `scale` (document units, e.g. controlScale of the source) times relativeTolerance is the
/// absolute tolerance of the gap and joint checks. Segments' t0, t1 are ignored.
/// Errors: a negative or non-finite tolerance or scale; no segments, mixed degrees, degree 0,
/// rational segments with unequal weights, non-finite controls; a gap between segments
/// ("joint 2 (t = 2): the curve jumps by ..."); a result makeCurve refuses.
Result<CurveSpec> compositeBezierFromSegments(const std::vector<BezierSegment>& segments,
                                              bool closed, double scale,
                                              double relativeTolerance = kExactnessTolerance);

/// The curve as a composite cubic Bézier (type Bezier, degree 3), segment j of the result on
/// [j, j+1] being segment j of the source (see the header comment). Closed curves stay closed.
/// Joint modes as compositeBezierFromSegments classifies them, except that a Bézier source
/// (degree <= 3, elevated) keeps its own joint modes.
/// Errors: those of toCubicBezierSegments and compositeBezierFromSegments (a B-spline with a
/// knot of multiplicity p+1 inside its domain is discontinuous there, and so is degree 0).
Result<CurveSpec> toCompositeCubicBezier(const Curve& curve,
                                         double relativeTolerance = kExactnessTolerance);

/// Any polynomial curve as a composite Bézier of its own degree (polyline: 1; Hermite,
/// Catmull-Rom: 3; Bézier: returned as it is), B-splines of any degree p >= 1 by knot insertion
/// to full multiplicity (knot_insertion.h). Segment j of the result is segment j of the source.
/// Errors: NURBS (a composite Bézier spec has no weights: use Curve::bezierSegments or
/// bezierSegmentsByKnotInsertion for rational segments), degree 0, a discontinuous B-spline.
Result<CurveSpec> toCompositeBezier(const Curve& curve,
                                    double relativeTolerance = kExactnessTolerance);

/// Back to Hermite: the curve (any family toCompositeCubicBezier accepts) as a Hermite curve
/// with the same segments; tangent at point k = 3 (q1 - q0) of the segment starting there.
/// Exact whenever the curve is C1 at every joint, which Hermite, Catmull-Rom and cubic
/// B-splines always are. Error: a joint where the tangent jumps (a corner or a G1-only joint
/// of a composite Bézier): "joint 1 (t = 1): the tangent jumps from (..) to (..)", because a
/// Hermite curve has one tangent per point; a closed curve of one segment; those of
/// toCompositeCubicBezier.
Result<CurveSpec> toHermite(const Curve& curve, double relativeTolerance = kExactnessTolerance);

/// Back to a uniform cubic B-spline (open: m segments give m+3 points, KnotKind::Uniform;
/// closed: m points, closed). Segment j of the result (domain [3 + j, 4 + j]) is segment j of
/// the curve. Exact only if the curve is C2 with uniform spacing, i.e. its composite cubic
/// Bézier is C1 and C2 in the unit parameter at every joint.
/// Errors: the joint that breaks it and which derivative jumps by how much; a closed curve of
/// fewer than 4 segments (a closed cubic B-spline needs 4 points); those of
/// toCompositeCubicBezier.
Result<CurveSpec> toUniformBSpline(const Curve& curve,
                                   double relativeTolerance = kExactnessTolerance);

/// Back to Catmull-Rom: exact only if the composite cubic Bézier interpolates points p[k] at
/// its joints with tangent (p[k+1] - p[k-1]) / 2 there, and (open curves) the end tangents are
/// both zero (EndTangents::Zero) or both p[1]-p[0], p[n-1]-p[n-2] (EndTangents::Extrapolate).
/// Errors: a joint where the tangent jumps; the first point whose tangent does not match, or
/// the ends matching neither condition; a closed curve of fewer than 3 segments; those of
/// toCompositeCubicBezier.
Result<CurveSpec> toCatmullRom(const Curve& curve, double relativeTolerance = kExactnessTolerance);

}  // namespace curvedit::core
