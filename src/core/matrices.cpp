// Geometry matrices of the lecture, their products and inverses, and the P1 = M1^-1 M2 P2
// conversion of one cubic segment's controls.
#include "core/matrices.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace curvedit::core {

Matrix4 Matrix4::identity() {
    Matrix4 r;
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1.0;
    return r;
}

const char* toString(CubicBasis basis) {
    switch (basis) {
        case CubicBasis::Hermite: return "Hermite";
        case CubicBasis::Bezier: return "Bezier";
        case CubicBasis::CatmullRom: return "Catmull-Rom";
        case CubicBasis::UniformBSpline: return "uniform B-spline";
    }
    return "unknown";
}

namespace {

Matrix4 hermiteMatrix() {
    return {{{{2, -2, 1, 1}, {-3, 3, -2, -1}, {0, 0, 1, 0}, {1, 0, 0, 0}}}};
}

Matrix4 bezierMatrix() {
    return {{{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}}}};
}

// The lecture derives Catmull-Rom as Hermite with tangents (q[k+1] - q[k-1]) / 2; the product
// is written out so that the matrix is exact and does not depend on a multiplication.
Matrix4 catmullRomMatrix() {
    return {{{{-0.5, 1.5, -1.5, 0.5}, {1, -2.5, 2, -0.5}, {-0.5, 0, 0.5, 0}, {0, 1, 0, 0}}}};
}

Matrix4 bsplineMatrix() {
    const double s = 1.0 / 6.0;
    return {{{{-s, 3 * s, -3 * s, s}, {3 * s, -6 * s, 3 * s, 0}, {-3 * s, 0, 3 * s, 0},
              {s, 4 * s, s, 0}}}};
}

}  // namespace

Matrix4 geometryMatrix(CubicBasis basis) {
    switch (basis) {
        case CubicBasis::Hermite: return hermiteMatrix();
        case CubicBasis::Bezier: return bezierMatrix();
        case CubicBasis::CatmullRom: return catmullRomMatrix();
        case CubicBasis::UniformBSpline: return bsplineMatrix();
    }
    return Matrix4::identity();
}

Matrix2 polylineMatrix() { return {{{{-1, 1}, {1, 0}}}}; }

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

Controls4 multiply(const Matrix4& m, const Controls4& controls) {
    Controls4 r{};
    for (int i = 0; i < 4; ++i) {
        Vec2 s(0.0);
        for (int k = 0; k < 4; ++k) s += m.m[i][k] * controls[k];
        r[i] = s;
    }
    return r;
}

Result<Matrix4> inverse(const Matrix4& input) {
    Matrix4 a = input;
    Matrix4 inv = Matrix4::identity();
    double largest = 0.0;
    for (const auto& row : a.m)
        for (double v : row) {
            if (!std::isfinite(v)) return makeError("matrix has a non-finite entry: cannot invert");
            largest = std::max(largest, std::fabs(v));
        }
    for (int col = 0; col < 4; ++col) {
        // Partial pivoting: the largest remaining entry of the column keeps the error at rounding.
        int pivot = col;
        for (int r = col + 1; r < 4; ++r)
            if (std::fabs(a.m[r][col]) > std::fabs(a.m[pivot][col])) pivot = r;
        if (std::fabs(a.m[pivot][col]) <= 1e-14 * largest || largest == 0.0)
            return makeError("matrix is singular (column " + std::to_string(col) +
                             " has no usable pivot): cannot invert");
        std::swap(a.m[pivot], a.m[col]);
        std::swap(inv.m[pivot], inv.m[col]);
        const double p = a.m[col][col];
        for (int j = 0; j < 4; ++j) {
            a.m[col][j] /= p;
            inv.m[col][j] /= p;
        }
        for (int r = 0; r < 4; ++r) {
            if (r == col) continue;
            const double f = a.m[r][col];
            if (f == 0.0) continue;
            for (int j = 0; j < 4; ++j) {
                a.m[r][j] -= f * a.m[col][j];
                inv.m[r][j] -= f * inv.m[col][j];
            }
        }
    }
    return inv;
}

Matrix4 conversionMatrix(CubicBasis to, CubicBasis from) {
    if (to == from) return Matrix4::identity();
    // Every geometry matrix has a nonzero determinant, so value() is safe here; the tests
    // check each inverse against the identity.
    const Result<Matrix4> inv = inverse(geometryMatrix(to));
    return multiply(inv.value(), geometryMatrix(from));
}

Controls4 convertControls(const Controls4& controls, CubicBasis from, CubicBasis to) {
    return multiply(conversionMatrix(to, from), controls);
}

std::array<double, 4> basisWeights(CubicBasis basis, double u) {
    const Matrix4 m = geometryMatrix(basis);
    const double t[4] = {u * u * u, u * u, u, 1.0};
    std::array<double, 4> b{};
    for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) b[j] += t[k] * m.m[k][j];
    return b;
}

Vec2 evaluateCubic(CubicBasis basis, const Controls4& controls, double u) {
    const std::array<double, 4> b = basisWeights(basis, u);
    Vec2 p(0.0);
    for (int j = 0; j < 4; ++j) p += b[j] * controls[j];
    return p;
}

Vec2 derivativeCubic(CubicBasis basis, const Controls4& controls, double u) {
    const Matrix4 m = geometryMatrix(basis);
    const double dt[4] = {3.0 * u * u, 2.0 * u, 1.0, 0.0};
    Vec2 p(0.0);
    for (int j = 0; j < 4; ++j) {
        double b = 0.0;
        for (int k = 0; k < 4; ++k) b += dt[k] * m.m[k][j];
        p += b * controls[j];
    }
    return p;
}

Vec2 evaluateLinear(Vec2 p0, Vec2 p1, double u) {
    const Matrix2 m = polylineMatrix();
    // [u 1] M gives the two basis weights (1-u, u).
    const double b0 = u * m.m[0][0] + m.m[1][0];
    const double b1 = u * m.m[0][1] + m.m[1][1];
    return b0 * p0 + b1 * p1;
}

}  // namespace curvedit::core
