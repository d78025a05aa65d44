// Knot removal, the inverse of knot insertion (knot_insertion.h): the knots carry a B-spline's
// continuity, and a knot can go wherever the curve is smoother than the knot vector says.
//
// Removing one occurrence of an interior knot t (multiplicity s) from a B-spline of degree p
// asks for the controls q that, with t inserted again, give back the controls d. Insertion
// writes p - s' controls (s' = s - 1, the multiplicity left), the equations
//     d_i = a_i q_i + (1 - a_i) q_{i-1},   k-p+1 <= i <= k-s',   a_i = (t - u_i) / (u_{i+p} - u_i)
// on the reduced knots u, from p - s' - 1 unknowns q (the controls outside that window stay).
// One equation too many: the knot is removable exactly when all of them hold, that is when the curve is
// C^(p-s+1) at t, one order smoother than multiplicity s promises. The unknowns are solved
// from both ends towards the middle (Tiller's scheme, which keeps the divisions by a_i and
// 1 - a_i away from small values), then the removal is checked by inserting t again.
// NURBS work the same in homogeneous coordinates.
#pragma once
#include "core/knot_insertion.h"
#include "core/result.h"

namespace curvedit::core {

/// Removes one occurrence of the interior knot t (knots[p] < t < knots[n], a knot) from
/// `spline` if the curve stays the same to `tolerance` (each homogeneous control, inserted back,
/// within it of the old one). Returns whether it did; `spline` is unchanged otherwise.
bool removeKnot(HomogeneousSpline& spline, double t, double tolerance);

/// Every interior knot removed as many times as the curve allows (to `tolerance`): at a joint
/// where the curve is C^k, the multiplicity left is p - k (or none at all where it is C^p or
/// smoother there, as inside a span). The same curve and the same parameter.
void removeRemovableKnots(HomogeneousSpline& spline, double tolerance);

}  // namespace curvedit::core
