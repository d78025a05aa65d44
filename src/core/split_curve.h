// Splitting a curve at a parameter t into the identical curve with one more joint there:
// de Casteljau for Bézier segments, knot insertion for B-splines, a new vertex for polylines.
//
// What "identical" means. The point set is the same to rounding (1e-15 relative). B-splines and
// NURBS also keep their parameter t exactly (knot insertion). The unit-segment families
// (polyline, composite Bézier) cannot: segment k on [k, k+1], split at t = k + u, becomes two
// unit segments, so t = k + s maps to k + s/u for s <= u and to k + 1 + (s-u)/(1-u) for s >= u,
// and later segments move up by one.
//
// Hermite and Catmull-Rom curves have no exact split in their own family: the two halves of
// segment k run at u and 1-u times the original speed, so the new point would need two tangents
// (u p'(t) and (1-u) p'(t)), and the tangents of p[k], p[k+1] would have to change for segment k
// but not for its neighbours (Catmull-Rom tangents are not even free). splitCurve refuses them;
// splitCurveAsBezier converts them to a composite cubic Bézier first, which splits exactly.
#pragma once
#include "core/convert.h"
#include "core/curve.h"
#include "core/result.h"

#include <utility>

namespace curvedit::core {

/// The same curve, in its own family, with a joint at t (curve parameter, within domain()).
///  - Bezier (single or composite, open or closed): the segment containing t is split by de
///    Casteljau; the new anchor gets the mode its handles have (Mirrored only where they are
///    equal, i.e. the split is at u = 1/2 or p'(t) = 0; Aligned otherwise). Existing modes are
///    kept, except that a Mirrored joint at either end of the split segment becomes Aligned:
///    the split shortens its handle on that side (by u, or 1 - u), so it is G1 and no longer
///    mirrored.
///  - BSpline / NURBS: t inserted until its multiplicity is the degree p (a C0 joint with a
///    Bézier-like anchor on the curve), domain ends included. The result is always the
///    explicit-knot open form, even if nothing needed inserting, so a closed curve always comes
///    back opened (knot_insertion.h). Degree 0 is already split at every knot.
///  - Polyline: the vertex p(t) is inserted.
/// For the unit-segment families, t at a domain end or at a joint returns the spec unchanged.
/// Errors: t not finite or outside the domain; Hermite and Catmull-Rom (see the header
/// comment: use splitCurveAsBezier).
Result<CurveSpec> splitCurve(const Curve& curve, double t);

/// As splitCurve, but Hermite and Catmull-Rom curves are first converted to a composite cubic
/// Bézier (toCompositeCubicBezier: segment k stays segment k, so t keeps its value) and split
/// there; the result is then a Bézier spec. Every other family is split as by splitCurve.
/// Errors: those of splitCurve for t.
Result<CurveSpec> splitCurveAsBezier(const Curve& curve, double t);

/// Cuts an open curve at t into two curves, the part before t and the part after it, each
/// exactly that piece of the original:
///  - BSpline / NURBS: t inserted to multiplicity p, then each side gets p+1 copies of t
///    (explicit knots); both keep the original parameter: domains [t0, t] and [t, t1].
///  - Bezier: the segment holding t is split (de Casteljau); the joint modes are shared out
///    (the joint at t, if t was one, becomes an end and its mode is dropped; a Mirrored joint
///    next to the cut becomes Aligned, as for splitCurve).
///  - Polyline: both parts get the vertex p(t).
///  - Hermite and Catmull-Rom: converted to a composite cubic Bézier first (they have no exact
///    split of their own, see above), so both parts are Bézier specs.
/// Unit-segment results start at t = 0 again (the split segment is stretched as for
/// splitCurve).
/// Errors: t not strictly inside the domain (one part would be empty); a closed curve (it has
/// one side only).
Result<std::pair<CurveSpec, CurveSpec>> cutCurve(const Curve& curve, double t);

}  // namespace curvedit::core
