// Convex hulls of control points, and whether a curve stays inside the hull of its controls.
//
// The lecture's convex hull property: where every basis function is non-negative and they sum to
// 1, each curve point is a convex combination of the controls, so the curve lies inside their
// hull (Bézier, B-splines, NURBS with positive weights, polylines). Catmull-Rom has negative basis
// values and may leave it; checkCurveInHull measures by how much and where.
//
// Orientation tolerance. convexHull decides left turns with the determinant
//     det = (b-a).x (c-a).y - (b-a).y (c-a).x,
// counting a turn as left only when det exceeds 1e-15 times |(b-a).x (c-a).y| + |(b-a).y (c-a).x|.
// That margin is above the worst rounding error of det in double precision (Shewchuk's bound,
// about 3.3e-16 times the same sum), so every turn that is decided by more than rounding is decided
// right; turns inside the margin are taken as collinear and their middle point is dropped. The hull
// may thus miss a vertex that lies within ~1e-15 (relative to the coordinates) of a hull edge.
#pragma once
#include "core/curve.h"
#include "core/vec.h"

#include <optional>
#include <span>
#include <vector>

namespace curvedit::core {

/// The convex hull of the points, counter-clockwise, starting at the lowest-x (then lowest-y)
/// point, without repeated or collinear vertices. Degenerate inputs: no points -> empty; all
/// points equal -> that single point; all points collinear -> the two extreme points.
/// Non-finite points are ignored. Cost O(n log n).
std::vector<Vec2> convexHull(std::span<const Vec2> points);

/// Euclidean distance (document units) from p to the convex polygon `hull` as returned by
/// convexHull (a point, a segment or a CCW polygon): 0 inside or on it. An empty hull gives 0.
double distanceToHull(std::span<const Vec2> hull, Vec2 p);
/// The point of that polygon (inside included) nearest to p: p itself inside or on it, else a
/// point of its boundary. An empty hull gives p.
Vec2 closestPointOfHull(std::span<const Vec2> hull, Vec2 p);

/// The answer of checkCurveInHull. All t are curve parameters in the curve's domain.
struct HullContainment {
    std::vector<Vec2> hull;  ///< hull of the curve's control points (convexHull of points())
    bool inside = true;      ///< no curve point lies more than `tolerance` outside the hull
    /// The largest distance (document units) of a curve point from the hull, and a t where it is
    /// reached (one of them when several maxima are equal to rounding). 0 and domain().t0 when
    /// the curve is exactly inside. Reported even when it is below the tolerance.
    double maxOutsideDistance = 0.0;
    double maxOutsideT = 0.0;
    /// The smallest t at which the curve is more than `tolerance` outside the hull (where a UI
    /// puts its marker), found by bisection to ~1e-16 of its segment's parameter length; empty
    /// when inside.
    std::optional<double> firstExitT;
};

/// Whether the curve stays within `tolerance` (document units; negative or non-finite taken as
/// 0) of the convex hull of its control points (points() only: Hermite tangents are vectors, not
/// points, so a Hermite curve is compared with the hull of its positions). Exact up to root
/// finding: on each Bézier segment the crossings of the hull's tolerance offset (lines parallel
/// to the edges, circles around the vertices) and the critical points of the distance to edges
/// and vertices are the roots of Bernstein polynomials (bernstein_poly.h). A segment whose own
/// Bézier controls all lie within tolerance is inside without further work (the offset hull is
/// convex). Suggested tolerance: 1e-9 times the size of the curve, for rounding.
HullContainment checkCurveInHull(const Curve& curve, double tolerance);

/// For each segment k (in order): the hull of the control points of bezierSegment(k). A
/// Bézier segment always lies inside it. For a UI overlay.
std::vector<std::vector<Vec2>> segmentControlHulls(const Curve& curve);

/// For each segment k (in order): the hull of the curve's control points (points()) that
/// influence segment k, i.e. those i whose supportSegments(i) contains k. For a UI overlay
/// (e.g. the 4 points around each cubic B-spline segment).
std::vector<std::vector<Vec2>> segmentInfluenceHulls(const Curve& curve);

}  // namespace curvedit::core
