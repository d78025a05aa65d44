// The continuity class at every joint of a curve (and at the seam of a closed one), measured
// from the one-sided derivatives: C0, C1, C2 (parametric) and G1 (geometric).
//
// Parametric continuity Cn compares the derivatives p^(k)(t-) and p^(k)(t+), k <= n, as vectors.
// Geometric continuity G1 compares only the direction of travel, and G2 the curvature too
// (cross(p', p'') / |p'|^3, which does not depend on the speed: an exact NURBS circle is C1 at
// its joints but G2, curvature 1/r on both sides). The lecture's point is that neither kind
// implies the other:
//  - C1 but not G1: p'(t) = 0 on both sides. The derivatives agree (both vanish) but the curve
//    halts, and it may leave in another direction than it came (a cusp). The direction of travel
//    is then that of the first non-vanishing derivative; on a Bézier segment this is the
//    direction to the first control point that differs from the end point, which is what is used
//    here (exact, and it needs no sampling).
//  - G1 but not C1: the direction matches but the length of p' jumps (aligned handles of
//    different lengths).
//
// Tolerances are relative to the size of the curve, so that the verdict does not change when the
// drawing is scaled. With S the diagonal of the control points' bounding box (1 if they all
// coincide) and h the mean parameter length of the two segments meeting at the joint, a jump
// counts as zero when it is at most
//     relative * S                                  for positions,
//     relative * max(S / h, |p'(t-)|, |p'(t+)|)        for first derivatives,
//     relative * max(S / h^2, |p''(t-)|, |p''(t+)|)    for second derivatives
// (the derivatives' own size enters so that rounding in a huge p' cannot break C1); the curve
// "halts" on a side where |p'| <= relative * S / h; and two directions of travel count as equal
// when they differ by at most `angle` radians; curvatures count as equal when they differ by at
// most relative * max(|kappa(t-)|, |kappa(t+)|, 1 / S).
#pragma once
#include "core/curve.h"
#include "core/vec.h"

#include <cstddef>
#include <string>
#include <vector>

namespace curvedit::core {

/// A negative or non-finite value is replaced by its default.
struct ContinuityTolerances {
    double relative = 1e-9;  ///< see the header comment; rounding is ~1e-15, edits are far coarser
    double angle = 1e-8;     ///< radians
};

/// What was measured at one joint. All jumps are magnitudes of (right side - left side).
struct JointContinuity {
    double t = 0.0;             ///< the joint's parameter (the seam: domain().t1, meeting t0)
    bool seam = false;          ///< the seam of a closed curve (last segment into the first)
    std::size_t leftSegment = 0;   ///< segment ending at the joint
    std::size_t rightSegment = 0;  ///< segment starting at the joint
    Vec2 point{0.0, 0.0};       ///< p(t+), where a UI badge goes

    double positionJump = 0.0;          ///< |p(t+) - p(t-)|, document units
    double firstDerivativeJump = 0.0;   ///< |p'(t+) - p'(t-)|, document units per unit t
    double secondDerivativeJump = 0.0;  ///< |p''(t+) - p''(t-)|, document units per unit t^2
    double leftSpeed = 0.0;             ///< |p'(t-)|
    double rightSpeed = 0.0;            ///< |p'(t+)|
    /// Angle between the arriving and the leaving direction of travel, radians in [0, pi]
    /// (0: smooth, pi: the curve turns back). pi when a side has no direction at all.
    double tangentAngle = 0.0;
    /// |p'(t+)| / |p'(t-)|; 1 when both sides halt, +infinity when only the left side halts.
    double tangentLengthRatio = 1.0;

    bool halts = false;           ///< p' vanishes (within tolerance) on at least one side
    bool tangentDefined = true;   ///< both sides have a direction (false only for a segment
                                  ///< collapsed to a point)
    bool c0 = false;  ///< positions agree
    bool c1 = false;  ///< C0 and first derivatives agree
    bool c2 = false;  ///< C1 and second derivatives agree
    bool g1 = false;  ///< C0 and the directions of travel agree
    /// |kappa(t+) - kappa(t-)|, the jump of the signed curvature cross(p', p'') / |p'|^3
    /// (1 / document units); 0 where a side halts (no curvature to speak of).
    double curvatureJump = 0.0;
    bool g2 = false;  ///< G1, neither side halts, and the curvatures agree
};

/// The joints in order of t (curve.joints()), then the seam if the curve is closed. Polylines,
/// composite Bézier curves, Hermite and Catmull-Rom have a joint at every inner integer t,
/// B-splines at every inner knot that bounds a non-empty span. A curve of one open segment has
/// none. Cn includes C0: a degree 0 B-spline (piecewise constant) jumps, so its joints are gaps
/// although its derivatives (all zero) agree.
std::vector<JointContinuity> analyzeContinuity(const Curve& curve, ContinuityTolerances tol = {});

/// A compact badge: "C2", "C1", "G2" or "G1" (G2/G1 not C1), "C0" (a corner), "gap" (not even
/// C0), with " G2" appended to C1 when the curvature agrees too (C1 G2: the circle's joints),
/// " !G1" appended when C1 or C2 holds but the direction flips or is undefined (the curve halts
/// at a cusp), and " halt" when it holds G1 while halting (p' = 0, the curve stops and goes on).
std::string continuityLabel(const JointContinuity& j);

/// What the badge means at this joint, in the lecture's words, a few lines for a tooltip: which
/// derivatives agree, what jumps and by how much, and for G1/G2 and !G1 what that says about
/// the shape (e.g. "C1: p and p' agree at the joint; p'' jumps by 414, so not C2.\nG2: the
/// curvature agrees on both sides (1/r = 0.004): only the speed changes.").
std::string explainContinuity(const JointContinuity& j);

/// One line for `curvedit check`, e.g.
/// "t=2 C1 !G1: dp=0 dp'=0 dp''=12 dk=0 angle=none (halts)".
std::string describeContinuity(const JointContinuity& j);

}  // namespace curvedit::core
