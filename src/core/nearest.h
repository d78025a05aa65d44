// The point of a curve nearest to a given point: for picking, and for inserting a control point
// where the user clicked on the curve.
//
// Method (certain, not sampled): on each Bézier segment the distance |s(u) - p| is smallest at
// an end of the segment or where s(u) - p is perpendicular to s'(u). That condition is a
// polynomial equation in u (degree 2d-1, or 3d-1 for rational segments), solved for all its roots
// in [0, 1] by Bernstein subdivision (bernstein_poly.h), so loops, cusps (s' = 0) and several
// equally near points cannot hide the global minimum. Segments whose control box is farther than
// the best distance so far are skipped (the segment lies inside its control box); the nearest
// boxes are solved first.
// Accuracy: t to ~1e-14 of the segment's parameter length at a simple minimum; the distance to
// rounding (~1e-15 relative to the coordinates). Ties go to the smallest t.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/result.h"
#include "core/vec.h"

#include <cstddef>
#include <optional>

namespace curvedit::core {

struct NearestPoint {
    double t = 0.0;           ///< curve parameter of the nearest point (in the curve's domain)
    double u = 0.0;           ///< the same as local parameter in [0, 1] of the segment
    std::size_t segment = 0;  ///< index of that segment (0 for nearestOnSegment)
    Vec2 point{0.0, 0.0};     ///< the curve point at t, document units
    double distance = 0.0;    ///< |point - query|, document units
};

/// Nearest point of one segment (u in [0, 1], t in [s.t0, s.t1]) to a finite p.
NearestPoint nearestOnSegment(const BezierSegment& s, Vec2 p);

/// Nearest point of the whole curve to p. Error if p is not finite ("query point (nan, 0) ...").
Result<NearestPoint> nearestPoint(const Curve& curve, Vec2 p);

/// For picking: the nearest point if it lies within `radius` (document units, inclusive) of p,
/// else nothing. Segments whose control box is farther than the radius (or than the best hit so
/// far) are never solved, so a miss far from the curve costs one box test per segment. A
/// non-finite p or a negative or NaN radius finds nothing; an infinite radius is nearestPoint.
std::optional<NearestPoint> nearestWithin(const Curve& curve, Vec2 p, double radius);

/// After an edit that keeps a curve's points but may change its parameter (conversion to another
/// family, a split that stretches a unit segment), the parameter on `after` of the point that was
/// at t on `before`, so that a marker stays where it was. Tried in order, each checked to reach
/// that point within 1e-9 of the curves' size:
///  - t itself (knot insertion and degree elevation keep the parameter);
///  - the same local u in the same segment, where both have as many segments (a conversion maps
///    segment k to segment k, affinely);
///  - the nearest point of `after` (a split point, now an end).
/// Where none reaches it (the curve itself changed), t clamped into after's domain.
double followParameter(const Curve& before, double t, const Curve& after);

}  // namespace curvedit::core
