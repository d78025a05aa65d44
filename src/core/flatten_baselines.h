// The two baselines the adaptive flattener (flatten.h) is measured against: Wang's formula with
// uniform steps of u, and the lecture's recursive subdivision. Both guarantee the tolerance in
// both directions; they differ from the adaptive method in how many chords they spend.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/flatten.h"
#include "core/result.h"

#include <cstddef>
#include <span>

namespace curvedit::core {

/// Wang's formula: a polynomial segment of degree d split into n equal steps of u deviates from
/// its chords by at most  d (d-1) M / (8 n^2),  M = max_i |q_{i+2} - 2 q_{i+1} + q_i|, so
///     n = ceil(sqrt(d (d-1) M / (8 eps))).
/// Rational segments (no such formula in the literature we rely on) use the bound derived in
/// flatten_baselines.cpp: with c the centroid of the controls, R their largest distance from c,
/// M_h = max |second difference of w_i (q_i - c)|, M_w = max |second difference of w_i| and
/// w_min the smallest weight,  n = ceil(sqrt(d (d-1) (M_h + R M_w) / (8 eps w_min))).
/// tolerance > 0 in document units; returns at least 1, and 0 for a bad tolerance or segment.
std::size_t wangSegmentCount(const BezierSegment& segment, double tolerance);

/// Every segment in wangSegmentCount() equal steps of u; vertices at every joint.
/// Errors: as flatten() (bad tolerance, bad segments), or more than 1e8 chords.
Result<Polyline> flattenWang(std::span<const BezierSegment> segments, double tolerance);
Result<Polyline> flattenWang(const Curve& curve, double tolerance);

/// The lecture's recursive subdivision: split a segment at u = 1/2 until every control point of
/// the piece lies within eps of the segment from its first to its last control (then, by the
/// convex hull property, so does the piece), and emit that chord. Depth at most 40.
/// Errors: as flatten().
Result<Polyline> flattenSubdivision(std::span<const BezierSegment> segments, double tolerance);
Result<Polyline> flattenSubdivision(const Curve& curve, double tolerance);

}  // namespace curvedit::core
