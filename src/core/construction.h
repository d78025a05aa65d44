// The constructions behind evaluation, made visible: the intermediate polygons of de Casteljau's
// algorithm (Bézier) and of de Boor's algorithm (B-spline, NURBS) at one parameter value.
//
// de Casteljau at u: level 0 is the control polygon q_0..q_d; level r has d+1-r points
//     q_i^r = (1-u) q_i^{r-1} + u q_{i+1}^{r-1},
// and the single point of level d is the curve point. The first points of every level are the
// controls of the left half of a split at u, the last ones those of the right half.
//
// de Boor at t in span j of a degree-p B-spline: level 0 is P_{j-p}..P_j; level r has p+1-r points
//     d_i^r = (1-a) d_{i-1}^{r-1} + a d_i^{r-1},  a = (t - u_i) / (u_{i+p+1-r} - u_i).
// Rational curves run both in homogeneous coordinates; the points returned are projected.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"

#include <vector>

namespace curvedit::core {

/// The levels of a construction: levels[0] is the polygon the algorithm starts from, the last
/// level is the single curve point. Document units.
struct Construction {
    std::vector<std::vector<Vec2>> levels;
    double t = 0.0;  ///< the curve parameter it was built at
};

/// de Casteljau levels of one segment at local u (clamped into [0,1]).
Construction deCasteljauLevels(const BezierSegment& segment, double u);

/// The construction of the curve point at t (clamped into the domain): de Boor's for B-splines
/// and NURBS, de Casteljau's on the segment's exact Bézier form for every other family.
Construction constructionAt(const Curve& curve, double t);

}  // namespace curvedit::core
