// Axis-aligned bounding boxes: the loose box of a segment's controls (which always contains the
// segment) and the tight box of the curve itself, from the roots of its derivative.
//
// Tight box: a coordinate of a segment takes its extreme values at the segment's ends or where
// its derivative vanishes. For a polynomial segment of degree d the derivative is the hodograph,
// a Bézier of degree d-1, and its roots are found exactly (to ~1e-15 in u, see bernstein_poly.h);
// for a rational segment x(u) = X(u)/W(u) the roots of X'W - XW' (degree 2d-1) are used. An
// extremum is flat, so an error e in u moves the box by ~e^2: both cases are exact to rounding
// (better than 1e-12 relative to the curve's size).
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/vec.h"

#include <span>

namespace curvedit::core {

/// A closed axis-aligned box [min.x, max.x] x [min.y, max.y] in document units. Never empty:
/// every function below returns a box that contains at least one point.
struct BoundingBox {
    Vec2 min{0.0, 0.0};
    Vec2 max{0.0, 0.0};

    /// The box of one point.
    static BoundingBox of(Vec2 p) { return {p, p}; }
    /// Grows the box to contain p.
    void include(Vec2 p);
    void include(const BoundingBox& b);
    Vec2 size() const { return max - min; }
    /// Length of the diagonal: the "size" used for relative tolerances.
    double diagonal() const { return glm::length(max - min); }
    bool contains(Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
    /// Euclidean distance from p to the box (0 inside or on it).
    double distanceTo(Vec2 p) const;
    bool operator==(const BoundingBox&) const = default;
};

/// Box of a list of points; a single point (0, 0) box for an empty list. Non-finite points are
/// skipped.
BoundingBox controlBox(std::span<const Vec2> points);
/// Box of a segment's control points. It contains the whole segment because the (rational)
/// Bernstein weights are non-negative and sum to 1.
BoundingBox controlBox(const BezierSegment& s);

/// The tight box of a segment over u in [0, 1] (document units); see the header comment.
BoundingBox boundingBox(const BezierSegment& s);
/// The tight box of the whole curve over its domain: the union of its segments' tight boxes.
BoundingBox boundingBox(const Curve& c);

}  // namespace curvedit::core
