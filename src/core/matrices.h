// The lecture's geometry matrices: every cubic segment is p(u) = [u^3 u^2 u 1] M P, and the
// controls of one representation convert to another's by P1 = M1^-1 M2 P2.
//
// A cubic segment is written in the power basis T(u) = [u^3 u^2 u 1], u in [0, 1] the local
// parameter of the segment. Its geometry matrix M (4x4, rows = coefficients of u^3, u^2, u, 1;
// columns = basis functions) and its four controls P (one Vec2 per row) give
//     p(u) = T(u) M P.
// The controls of each basis, in order:
//     Hermite          p0, p1, v0, v1      (end points, end tangents in document units per unit u)
//     Bezier           q0, q1, q2, q3      (the control polygon)
//     CatmullRom       q[k-1], q[k], q[k+1], q[k+2]   (segment k runs from q[k] to q[k+1])
//     UniformBSpline   p[k-1], p[k], p[k+1], p[k+2]   (uniform knots, factor 1/6)
// Since every M here is invertible, any two represent the same set of cubics and
//     P1 = M1^-1 M2 P2    gives    T M1 P1 = T M2 P2    for every u.
// The linear segment (polyline) has its own 2x2 matrix, [u 1] [[-1 1] [1 0]] [p0 p1].
#pragma once
#include "core/result.h"
#include "core/vec.h"

#include <array>

namespace curvedit::core {

/// A 4x4 matrix written the way the lecture writes it: m[row][column] (row-major, unlike
/// glm::dmat4, whose first index is the column).
struct Matrix4 {
    std::array<std::array<double, 4>, 4> m{};

    static Matrix4 identity();
    double operator()(int row, int column) const { return m[row][column]; }
    bool operator==(const Matrix4&) const = default;
};

/// A 2x2 matrix, m[row][column]; only the polyline needs one.
struct Matrix2 {
    std::array<std::array<double, 2>, 2> m{};
};

/// The four controls of one cubic segment, in the order of its basis (see the header comment).
using Controls4 = std::array<Vec2, 4>;

/// The cubic representations of the lecture.
enum class CubicBasis {
    Hermite,
    Bezier,
    CatmullRom,
    UniformBSpline,
};

const char* toString(CubicBasis);

/// The geometry matrix M of a basis, entries exactly as in the lecture (B-spline: with its 1/6).
Matrix4 geometryMatrix(CubicBasis basis);
/// The polyline's [[-1 1] [1 0]]: p(u) = [u 1] M [p0 p1].
Matrix2 polylineMatrix();

/// a * b (4x4 times 4x4).
Matrix4 multiply(const Matrix4& a, const Matrix4& b);
/// M P: each result row is a weighted sum of the controls (units of the controls).
Controls4 multiply(const Matrix4& m, const Controls4& controls);
/// The inverse by Gauss-Jordan elimination with partial pivoting. Exact to rounding (about
/// 1e-16 relative) for the well-conditioned geometry matrices.
/// Error: "matrix is singular ..." if a pivot is below 1e-14 times the largest entry, or if an
/// entry is not finite.
Result<Matrix4> inverse(const Matrix4& m);

/// The conversion matrix M_to^-1 M_from, so that P_to = conversionMatrix(to, from) P_from.
/// Never fails: every geometry matrix above is invertible.
Matrix4 conversionMatrix(CubicBasis to, CubicBasis from);
/// The controls in basis `to` of the same cubic segment as `controls` in basis `from`
/// (document units; tangents in units per unit u).
Controls4 convertControls(const Controls4& controls, CubicBasis from, CubicBasis to);

/// The four basis functions b(u) = T(u) M at u (the weights of the four controls); any finite
/// u is accepted (the polynomial is simply extended outside [0, 1]).
std::array<double, 4> basisWeights(CubicBasis basis, double u);
/// p(u) = T(u) M P in document units; u as for basisWeights.
Vec2 evaluateCubic(CubicBasis basis, const Controls4& controls, double u);
/// p'(u) = T'(u) M P with respect to the local u (document units per unit u).
Vec2 derivativeCubic(CubicBasis basis, const Controls4& controls, double u);
/// The polyline: p(u) = [u 1] M [p0 p1] = (1-u) p0 + u p1.
Vec2 evaluateLinear(Vec2 p0, Vec2 p1, double u);

}  // namespace curvedit::core
