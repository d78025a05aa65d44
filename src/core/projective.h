// Perspective (projective) maps of curves: the property that sets NURBS apart.
//
// A projective map of the plane is a 3x3 matrix H acting on homogeneous points (x, y, 1):
//     (X, Y, W) = H (x, y, 1),   image = (X/W, Y/W).
// A NURBS is a polynomial B-spline in homogeneous space with controls (w_i x_i, w_i y_i, w_i), so
// mapping those controls by H and projecting gives exactly the image of the curve, with new
// weights w_i' = w_i W_i. Polynomial curves are not closed under H (their image is rational), so
// they become NURBS. Affine maps (last row 0 0 1) keep the weights; they are the special case.
#pragma once
#include "core/curve.h"

#include <glm/mat3x3.hpp>

namespace curvedit::core {

/// H as a row-major 3x3 (h[row][col]); the image of (x, y) is (h0.(x,y,1), h1.(x,y,1)) / h2.(x,y,1).
struct Homography {
    double h[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec2 apply(Vec2 p) const;
    /// W = h2 . (x, y, 1): positive on the side of the horizon line the curve must stay on.
    double w(Vec2 p) const { return h[2][0] * p.x + h[2][1] * p.y + h[2][2]; }
};

/// Whether four corners in order make a convex quadrilateral (every turn the same way, none
/// straight): the perspective image of a rectangle is one, and a map onto any other shape folds
/// the plane (part of the rectangle would pass through infinity).
bool isConvexQuad(const Vec2 corners[4]);

/// The homography that maps the unit square's corners (0,0), (1,0), (1,1), (0,1) to the four
/// given points (a "perspective frame"); errors if three of them are collinear.
Result<Homography> homographyFromSquare(const Vec2 corners[4]);

/// The exact image of a curve under H, as a NURBS (Polyline, Bézier, Hermite, Catmull-Rom become
/// NURBS through their exact Bézier segments; B-splines and NURBS keep their knots).
/// Errors: a control point on or beyond the horizon (W <= 0), where the image is not a curve of
/// positive weights (it would pass through infinity).
Result<CurveSpec> projectCurve(const Curve& curve, const Homography& H);

/// What projecting the control points alone gives: the same NURBS as projectCurve but with the
/// weights the curve had (1 for polynomial curves). Not the image of the curve unless H is
/// affine; the lecture's contrast to the exact one. Errors: as projectCurve.
Result<CurveSpec> projectPointsKeepingWeights(const Curve& curve, const Homography& H);

}  // namespace curvedit::core
