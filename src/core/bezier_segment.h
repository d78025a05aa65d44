// The common exact form of every curve: a sequence of (rational) Bézier segments.
//
// Every family of the lecture is, piece by piece, a polynomial or rational polynomial, and every
// such piece is exactly a Bézier segment of its own degree (the lecture's P1 = M1^-1 M2 P2, or
// knot insertion to full multiplicity for B-splines). Evaluation, tessellation, bounding boxes,
// nearest points and continuity are written once, here, on that form.
//
// A segment of degree d has d+1 control points q_0..q_d and, if rational, d+1 positive weights:
//     s(u) = sum_i w_i q_i B_i,d(u) / sum_i w_i B_i,d(u),   u in [0, 1],
//     B_i,d(u) = C(d, i) u^i (1-u)^(d-i)   (the Bernstein polynomials; they sum to 1).
// The segment covers the curve parameter interval [t0, t1]: u = (t - t0) / (t1 - t0).
#pragma once
#include "core/vec.h"

#include <utility>
#include <vector>

namespace curvedit::core {

struct BezierSegment {
    std::vector<Vec2> points;     ///< d+1 control points (document units)
    std::vector<double> weights;  ///< empty: polynomial; else d+1 positive weights
    double t0 = 0.0;              ///< curve parameter at u = 0
    double t1 = 1.0;              ///< curve parameter at u = 1

    int degree() const { return static_cast<int>(points.size()) - 1; }
    bool rational() const { return !weights.empty(); }
    Interval interval() const { return {t0, t1}; }
    /// Local parameter u in [0,1] of the curve parameter t (not clamped).
    double localU(double t) const { return t1 > t0 ? (t - t0) / (t1 - t0) : 0.0; }
};

/// All weights equal, to rounding (1e-14 of the largest), or none: the segment is a polynomial,
/// the same curve at the same parameters with its weights dropped.
bool equalWeights(const std::vector<double>& weights);

/// Point at local u in [0,1], by de Casteljau (stable at any degree; degree 30 included).
/// Rational segments are evaluated in homogeneous coordinates.
Vec2 evaluate(const BezierSegment& s, double u);

/// Derivative of the given order (1 or 2) with respect to the *curve* parameter t, at local u.
/// For rational segments the quotient rule is applied to the homogeneous derivatives.
/// Returns (0,0) for orders above the degree of a polynomial segment.
Vec2 derivative(const BezierSegment& s, double u, int order);

/// The Bernstein polynomials B_i,d(u), i = 0..d, by the triangular recurrence (no factorials).
std::vector<double> bernstein(int degree, double u);

/// de Casteljau subdivision at local u in (0,1): two segments that together are exactly s,
/// covering [t0, t(u)] and [t(u), t1].
std::pair<BezierSegment, BezierSegment> split(const BezierSegment& s, double u);

/// The same curve one degree higher (exact): q'_i = i/(d+1) q_{i-1} + (1 - i/(d+1)) q_i,
/// in homogeneous coordinates for rational segments.
BezierSegment elevate(const BezierSegment& s);

}  // namespace curvedit::core
