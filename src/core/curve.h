// A validated spline curve of any family, and what every family answers: p(t), p'(t), p''(t),
// its domain and segments, its basis functions, the local support of each control, and its exact
// Bézier segments.
//
// Parameterisation (t, the curve's own parameter):
//  - Polyline, Hermite, Catmull-Rom, composite Bézier: segment k on [k, k+1], domain [0, segments].
//  - B-spline and NURBS of degree p with knots u_0..u_{n+p}: domain [u_p, u_n]; t is the knot value.
//    Segments are the non-empty knot spans in the domain.
//
// Controls: the n points, and for Hermite also the n tangents. basis(t) returns one weight per
// control (Hermite: the n point weights, then the n tangent weights), so that
//     p(t) = sum_i basis_i(t) * control_i.
// For NURBS the weights are the rational basis R_i(t) = N_i(t) w_i / sum_j N_j(t) w_j.
//
// Out-of-domain t: point(), derivative() and basis() clamp t into the domain (documented, never
// NaN); the *Checked variants refuse it with an Error.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve_spec.h"
#include "core/result.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace curvedit::core {

class Curve {
public:
    const CurveSpec& spec() const { return m_spec; }
    CurveType type() const { return m_spec.type; }
    int degree() const;                 ///< polynomial degree of a segment (1 polyline, 3 Hermite/CR)
    const std::vector<Vec2>& points() const { return m_spec.points; }

    Interval domain() const { return m_domain; }
    std::size_t segmentCount() const { return m_segmentStarts.size(); }
    /// Parameter interval of segment k (k < segmentCount()).
    Interval segmentInterval(std::size_t k) const;
    /// Index of the segment containing t (t clamped; a joint belongs to the segment after it,
    /// the domain's end to the last segment).
    std::size_t segmentAt(double t) const;
    /// Parameter values of the inner joints between segments, in order. A closed curve's seam
    /// (domain().t1 meeting domain().t0) is not listed; closed() tells that it exists.
    std::vector<double> joints() const;
    bool closed() const { return m_spec.closed; }

    /// p(t) in document units; t clamped into domain().
    Vec2 point(double t) const;
    /// d^order p / dt^order for order 1 or 2 (document units per unit t^order); t clamped.
    /// At a joint this is the derivative from the right (from the left at the domain's end).
    Vec2 derivative(double t, int order = 1) const;
    /// Derivative evaluated on the given side of t: side < 0 from the left, > 0 from the right.
    Vec2 derivativeSided(double t, int order, int side) const;
    Result<Vec2> pointChecked(double t) const;

    /// Number of controls = basis functions: points, plus tangents for Hermite.
    std::size_t controlCount() const;
    /// Weight of every control at t (t clamped); see the header comment.
    std::vector<double> basis(double t) const;
    /// The parameter interval in which moving control i can change the curve (its local
    /// support), clamped to the domain. Families without local control give the whole domain.
    /// Closed curves may wrap: then the support is returned as the whole domain.
    Interval support(std::size_t control) const;
    /// Indices of the segments whose shape depends on control i, ascending (a closed curve's
    /// support may wrap, e.g. {0, 1, n-1}). At most degree()+1 segments for B-splines.
    std::vector<std::size_t> supportSegments(std::size_t control) const;

    /// Moves control i (a point, or for Hermite i >= n the tangent i-n) in O(1), keeping the
    /// wrapped copies of a closed curve in step. The knots and weights are unchanged, so the
    /// curve stays valid; refuses non-finite values and i >= controlCount().
    /// Only supportSegments(i) change shape: the incremental tessellation relies on it.
    Status moveControl(std::size_t control, Vec2 value);

    /// Segment k as an exact (rational) Bézier segment of degree degree(), over segmentInterval(k).
    /// Cost: O(degree^3) (B-splines: blossoms of the span), independent of the number of controls.
    BezierSegment bezierSegment(std::size_t k) const;
    /// All segments, in order.
    std::vector<BezierSegment> bezierSegments() const;

    /// B-spline and NURBS: the full knot vector actually used (after wrapping closed curves).
    const std::vector<double>& knots() const { return m_knots; }
    /// B-spline and NURBS: the controls the knot vector refers to, after wrapping a closed curve
    /// (the original points followed by the first `degree` ones again); others: points().
    std::vector<Vec2> effectivePoints() const;
    /// NURBS: the weights matching effectivePoints(); others: empty.
    std::vector<double> effectiveWeights() const;

private:
    friend Result<Curve> makeCurve(CurveSpec spec);
    Curve() = default;

    CurveSpec m_spec;
    Interval m_domain;
    std::vector<double> m_segmentStarts;  // t0 of each segment; segment k ends at the next start
    std::vector<double> m_knots;          // B-spline / NURBS (wrapped if closed)
    std::vector<std::size_t> m_spanOfSegment;  // B-spline: knot span index of each segment
};

/// Validates a spec and builds the curve. Errors name the offending control or knot, e.g.
///   "points[3] = (nan, 2): coordinates must be finite numbers"
///   "knots[5] = 2 < knots[4] = 3: knots must not decrease"
///   "B-spline of degree 3 needs at least 4 points, got 2"
///
/// Families and their rules:
///  - Polyline: >= 2 points (closed: >= 3, a last segment back to points[0]).
///  - Hermite: >= 2 points and exactly one tangent per point (closed: >= 2, wraps to points[0]).
///  - Bezier: degree d >= 1 and d*m+1 points for m >= 1 segments (closed: d*m points, m >= 1,
///    the last segment ending at points[0]); joints empty or one per inner joint (closed: m).
///  - CatmullRom: >= 2 points (closed: >= 3; endTangents ignored).
///  - BSpline: degree p >= 0 and n >= p+1 points; Clamped, Uniform or Explicit knots (n+p+1,
///    non-decreasing, finite, multiplicity <= p+1, non-empty domain). Closed: Uniform only, the
///    first p points wrap around (n >= p+1 and n >= 2).
///  - Nurbs: as BSpline, plus exactly n finite weights > 0.
Result<Curve> makeCurve(CurveSpec spec);

/// Controls that cannot change the curve: their basis function is zero on the whole domain.
/// Only an explicit knot vector makes such controls, when the domain [u_p, u_n] ends (or
/// starts) at a knot repeated so often that their spans [u_i, u_(i+p+1)) hold no piece of it,
/// e.g. 7 points of degree 3 on 0,0,0,0,1,1,1,1,2,2,2: points 4 to 6 lie beyond the domain's
/// end at 1. Ascending; usually empty.
std::vector<std::size_t> idleControls(const Curve& curve);
/// idleControls for a person: "P4-P6 have no effect: their basis functions are zero on the
/// whole domain [0, 1]" ("P2 has no effect: its ..."), or "" when every control counts.
std::string describeIdleControls(const Curve& curve);

/// The Cox-de Boor recurrence, straight from the lecture (0/0 taken as 0): N_{i,p}(t) for
/// i = 0..knots.size()-p-2. Reference implementation (O(n p^2)), also used by tests.
/// At the last knot the last non-empty span is used, so clamped curves reach their end point.
std::vector<double> coxDeBoor(const std::vector<double>& knots, int degree, double t);

}  // namespace curvedit::core
