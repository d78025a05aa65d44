// Knot insertion (Boehm's algorithm) for B-splines and NURBS, and through it the exact
// decomposition of a spline into Bézier segments of its own degree.
//
// A B-spline of degree p with controls d_0..d_{n-1} on knots u_0..u_{n+p} gains a knot t
// (u_k <= t < u_{k+1}, t already of multiplicity s) without changing shape or parameter:
//     d'_i = d_i                                  i <= k-p
//     d'_i = a_i d_i + (1 - a_i) d_{i-1},         k-p+1 <= i <= k-s,   a_i = (t-u_i)/(u_{i+p}-u_i)
//     d'_i = d_{i-1}                              i >= k-s+1
// NURBS do the same in homogeneous coordinates (w x, w y, w), so weights are inserted too and
// stay positive (each new one is a convex combination of two old ones).
// Once every knot of the domain has multiplicity p, the span [u_j, u_{j+1}] has the knots
// a (p times), b (p times) around it, and its p+1 controls d_{j-p}..d_j are exactly the Bézier
// controls of that span.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/curve_spec.h"
#include "core/result.h"

#include <vector>

namespace curvedit::core {

/// A B-spline or NURBS in its raw form: knots and homogeneous controls (w x, w y, w).
/// For a polynomial B-spline every w is 1 and `rational` is false.
struct HomogeneousSpline {
    int degree = 0;
    std::vector<double> knots;  ///< controls.size() + degree + 1 non-decreasing values
    std::vector<Vec3> controls;
    bool rational = false;
};

/// The raw form of a B-spline or NURBS Curve, closed curves unwrapped (Curve::knots() and
/// Curve::effectivePoints()). Error for any other family.
Result<HomogeneousSpline> homogeneousSpline(const Curve& curve);
/// Back to a spec: type BSpline or NURBS, KnotKind::Explicit, closed = false.
CurveSpec toSpec(const HomogeneousSpline& spline);

/// How many knots equal t exactly (0 if t is not a knot).
int knotMultiplicity(const std::vector<double>& knots, double t);

/// Boehm's algorithm: inserts t `times` times into a B-spline or NURBS. The result describes
/// the identical curve with the identical parameter t (domain unchanged), as an explicit-knot
/// spec with `times` more controls. A closed curve comes back open, on its unwrapped controls
/// (still the same curve: its seam is simply no longer a special joint).
/// t: curve parameter, within Curve::domain() (ends included).
/// Errors: not a B-spline/NURBS; t not finite or outside the domain; times < 1; the resulting
/// multiplicity of t would exceed the degree p.
Result<CurveSpec> insertKnot(const Curve& curve, double t, int times = 1);

/// The same on the raw form, in place: each insertion adds one control. times = 0 is a no-op.
/// Errors: malformed spline (knot count), t outside [knots[p], knots[n]], times < 0, and the
/// multiplicity above p.
Status insertKnot(HomogeneousSpline& spline, double t, int times);

/// The exact Bézier segments of a B-spline or NURBS, of its own degree (rational for NURBS),
/// by inserting every knot of the domain up to multiplicity p: one segment per non-empty knot
/// span, covering that span's [t0, t1] of the curve parameter. The knot-insertion alternative
/// to Curve::bezierSegments() (which uses blossoms); both give the same segments. Since an
/// insertion only touches p controls, each span is refined within its own window of p+1
/// controls: O(n p^2) in all. Error: not a B-spline/NURBS.
Result<std::vector<BezierSegment>> bezierSegmentsByKnotInsertion(const Curve& curve);

}  // namespace curvedit::core
