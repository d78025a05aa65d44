// The edits of one curve as pure functions: old spec (or curve) in, new spec or an Error out.
// The Editor validates each result with core::makeCurve and records it as an undo step.
#pragma once
#include "core/curve.h"
#include "core/curve_spec.h"
#include "core/result.h"
#include "core/transform.h"
#include "model/selection.h"

#include <cstddef>
#include <string>
#include <vector>

namespace curvedit::model {

/// Resets the fields the spec's family ignores to their defaults (tangents of a non-Hermite,
/// joints of a non-Bézier, ...), so that what is edited is what a save and load give back.
core::CurveSpec normalized(core::CurveSpec spec);

/// Where an insertion cannot keep the shape: the curve changes between points `from` and `to`
/// of the new curve (going forward, round the seam of a closed one), or all of it. For a
/// Hermite they are the new point's neighbours, which keep their tangents.
struct ShapeChange {
    std::size_t from = 0, to = 0;
    bool whole = false;
    bool operator==(const ShapeChange&) const = default;
};

/// A point put on the curve at parameter t.
struct InsertedPoint {
    core::CurveSpec spec;
    std::size_t point = 0;  ///< index of the new point (B-splines: the control nearest to t)
    bool exact = false;     ///< whether the curve's shape is unchanged
    ShapeChange change;     ///< where not exact: what changes
};
/// Inserts a control at curve parameter t, strictly inside the domain:
///  - Polyline: the point p(t) between its neighbours (core::splitCurve). Exact.
///  - Bézier: de Casteljau split of the segment at t (core::splitCurve): a new anchor at p(t),
///    its joint aligned (mirrored at u = 1/2, where the handles come out equal); a mirrored
///    joint at either end of the segment becomes aligned (its handle there is shortened). Exact.
///  - Open B-spline/NURBS: Boehm knot insertion at t (core::insertKnot); the knots become
///    explicit. Exact. Error when t already has multiplicity p.
///  - Hermite: the point p(t) with tangent p'(t)/2 (the two halves of the segment each span
///    about half the parameter). Approximate: the curve passes through p(t), its neighbours keep
///    their tangents, so the two segments change a little.
///  - Catmull-Rom: the point p(t). Approximate: the curve passes through it.
///  - Closed B-spline/NURBS (uniform knots, which knot insertion would break): a control at p(t)
///    between the two middle controls of the span, weight the mean of theirs. Approximate.
/// Polylines, Béziers, Hermite and Catmull-Rom curves refuse t on an existing joint.
core::Result<InsertedPoint> insertPointAt(const core::Curve& curve, double t);

/// Why t is no place to insert at or cut: "t = 0 is an end of the curve's domain [0, 4]" (or
/// "is outside"); the caller adds what goes strictly inside.
std::string notInsideDomain(double t, core::Interval domain);

/// Adds p at the end of the point list: Bézier a straight segment to p (closed: p before the
/// seam, straight on to points[0]), Hermite with tangent p - last point, NURBS weight 1,
/// explicit knots one more at the end (end multiplicity kept, spacing 1).
core::Result<core::CurveSpec> appendPoint(const core::CurveSpec& spec, core::Vec2 p);

/// Removes points (indices into spec.points; duplicates and out-of-range ones ignored).
/// Hermite: with their tangents. NURBS: with their weights. Explicit knots lose one interior
/// knot per point (the middle knot of its support, kept inside the end groups).
/// Bézier: only anchors are removed, each with its d-1 nearest handles, merging the two segments
/// around it (a closed curve's first anchor moves the start to the next anchor).
/// Error when nothing removable is named (e.g. only Bézier handles).
core::Result<core::CurveSpec> deletePoints(const core::CurveSpec& spec,
                                           std::vector<std::size_t> points);

/// Some controls (valid refs of spec, at least one) through an affine map, the rest kept, as the
/// gizmo moves a selection of points: the grabbed controls and what a drag of them would carry
/// (a Bézier anchor its handles) through `map`, the partner handle of an aligned or mirrored
/// joint turned by the joint's rule (model/joints.h, mappedValues), and the tangent of every
/// grabbed Hermite point through the map's linear part (a tangent is a vector). A tangent
/// grabbed without its point moves its handle, drawn at p + m / tangentScale.
/// Error when a ref does not exist or the map is not finite.
core::Result<core::CurveSpec> transformControls(const core::CurveSpec& spec, const std::vector<ControlRef>& controls,
                                                const core::Affine2& map, double tangentScale = 1.0);

/// The same control points as another family, the family's other fields made to fit:
/// Hermite tangents (p[k+1]-p[k-1])/2 unless there is one per point already; Bézier keeps its
/// degree when the count fits, else one segment of degree n-1 (closed: degree 3, 2 or 1, the
/// largest dividing n); B-spline/NURBS degree min(degree, n-1); explicit knots kept only if
/// their count fits, else clamped (closed: uniform); NURBS weights kept if one per point,
/// else 1. The curve's shape changes: this reinterprets the points.
core::CurveSpec withType(const core::CurveSpec& spec, core::CurveType type);

/// Bézier, B-spline, NURBS only, degree >= 1. Bézier joint modes are reset to free when their count no
/// longer fits the new segment count. Explicit knots are made to fit the new degree: clamped
/// ends stay clamped (degree + 1 equal knots) and the interior knots are resampled along their
/// old spacing (piecewise linearly by index), so hand-spaced knots keep their distribution.
core::Result<core::CurveSpec> withDegree(const core::CurveSpec& spec, int degree);
/// Whether a degree change to `degree` would be taken (withDegree, then the curve's own
/// validation: a Bézier needs d m + 1 points, a B-spline degree + 1, explicit knots must still
/// fit); the error is the refusal's. O(points): the menus ask only while they are open.
core::Status degreeFits(const core::CurveSpec& spec, int degree);
/// The degrees from the family's lowest up to `most` that degreeFits (empty for families
/// without a degree).
std::vector<int> fittingDegrees(const core::CurveSpec& spec, int most);

/// B-spline, NURBS only. Explicit with no values starts from the knots the curve uses now.
core::Result<core::CurveSpec> withKnots(const core::Curve& curve, core::KnotKind kind,
                                        std::vector<double> knots);

/// NURBS only: all weights, or one of them.
core::Result<core::CurveSpec> withWeights(const core::CurveSpec& spec, std::vector<double> weights);
core::Result<core::CurveSpec> withWeight(const core::CurveSpec& spec, std::size_t i, double w);

/// Bézier only: the mode of joint j (joints.h numbering), then the joint made to obey it:
/// the handle after the joint follows the one before (see planJointEnforcement).
core::Result<core::CurveSpec> withJointMode(const core::CurveSpec& spec, std::size_t j,
                                            core::JointMode mode);

/// Opens or closes the curve. Bézier: closing drops a last point equal to the first, else adds
/// a straight closing segment; opening cuts at the seam (points[0] again at the end: the same
/// shape).
/// B-spline/NURBS: closing needs uniform knots, so the knots become uniform.
core::Result<core::CurveSpec> withClosed(const core::CurveSpec& spec, bool closed);

/// Catmull-Rom only.
core::Result<core::CurveSpec> withEndTangents(const core::CurveSpec& spec, core::EndTangents ends);

/// The same curve as another family, exactly (core conversions, convert.h), or an Error that
/// says why it cannot be:
///  - Bézier: B-splines by knot insertion at their own degree; other polynomial curves of
///    degree <= 3 as composite cubics.
///  - Hermite, Catmull-Rom: core::toHermite, core::toCatmullRom.
///  - B-spline: a uniform cubic where the curve is C2 (core::toUniformBSpline), else its
///    composite Bézier as a B-spline with knots of multiplicity d at the joints (exact for any
///    polynomial curve; a closed one is opened at its seam), then each joint's knot removed as
///    often as the curve allows (d - k left at a C^k joint: a Catmull-Rom gets double knots).
///    NURBS: only with equal weights.
///  - NURBS: the B-spline above with all weights 1.
///  - Polyline: curves of degree 1 only, through their segment ends.
core::Result<core::CurveSpec> convertedTo(const core::Curve& curve, core::CurveType type);

/// Whether two curves trace the same path alike: their points at 65 equal fractions of their
/// domains agree to 1e-9 of the larger one's size. (A type change that keeps the points keeps
/// the shape only in a few cases, B-spline to NURBS for one; this tells the user which.)
bool tracesAlike(const core::Curve& a, const core::Curve& b);

/// A composite Bézier spec as the B-spline of the same degree with a knot of multiplicity d at
/// each joint: exactly the same curve (closed curves come back open at points[0]).
core::Result<core::CurveSpec> bsplineFromBezier(const core::CurveSpec& bezier);

}  // namespace curvedit::model
