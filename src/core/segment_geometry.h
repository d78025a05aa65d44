// One segment of a curve in the lecture's matrix form, p(u) = [u^3 u^2 u 1] M P, and the same
// segment in another cubic basis, P1 = M1^-1 M2 P2 (matrices.h has the matrices themselves).
//
// Which segments have such a form. Each cubic family of the lecture writes a segment with four
// of its controls and its own 4x4 M: a cubic Bézier its four points, a Hermite its two points
// and their tangents, a Catmull-Rom its two points and their neighbours (a phantom point past
// an open end), a uniform cubic B-spline four consecutive points. A B-spline segment has M_S
// exactly when the six knots around its span are equally spaced: every segment of a uniform
// vector, and the inner segments of a clamped one with enough points; the segments near a
// clamped end see repeated knots and have other blending functions. Then u is the span's own
// parameter, (t - u_j) / (u_{j+1} - u_j).
#pragma once
#include "core/curve.h"
#include "core/matrices.h"
#include "core/result.h"

#include <array>
#include <cstddef>
#include <string>

namespace curvedit::core {

struct SegmentGeometry {
    CubicBasis basis = CubicBasis::Bezier;
    Controls4 controls{};               ///< P, in the basis's order (matrices.h)
    std::array<std::string, 4> names;  ///< what each row of P is: "P3", "m3" (a Hermite tangent), "P-1 = 2P0-P1" (a phantom)
    Interval interval;                 ///< the segment's t: u = (t - t0) / (t1 - t0)
};

/// Segment k (< curve.segmentCount()) of a cubic Bézier, Hermite, Catmull-Rom or cubic
/// B-spline whose span has equally spaced knots around it (see above). A NURBS segment whose four
/// weights are equal is a B-spline segment (the weights cancel). Errors say why a segment has no 4x4 form: the family, the degree, a
/// rational segment, or the knots that are not equally spaced.
Result<SegmentGeometry> segmentGeometry(const Curve& curve, std::size_t k);

/// The row names of P in a basis, for the converted controls (which are points of no curve):
/// Bézier "b0".."b3", Hermite "p0", "p1", "m0", "m1" (as the editor names tangents), Catmull-Rom
/// "c0".."c3", B-spline "d0".."d3".
std::array<std::string, 4> controlRowNames(CubicBasis basis);

/// The lecture's name of a basis's matrix: "M_B", "M_H", "M_CR", "M_S".
const char* matrixName(CubicBasis basis);

}  // namespace curvedit::core
