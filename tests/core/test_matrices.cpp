// Geometry matrices: their basis functions against closed forms, their inverses, and the
// P1 = M1^-1 M2 P2 conversion against pointwise evaluation.
#include "core/curve.h"
#include "core/matrices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace curvedit::core {
namespace {

constexpr CubicBasis kAll[] = {CubicBasis::Hermite, CubicBasis::Bezier, CubicBasis::CatmullRom,
                               CubicBasis::UniformBSpline};

Controls4 randomControls(std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-100.0, 100.0);
    Controls4 c;
    for (Vec2& p : c) p = Vec2(d(rng), d(rng));
    return c;
}

double maxAbsDifference(const Matrix4& a, const Matrix4& b) {
    double e = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) e = std::max(e, std::fabs(a(i, j) - b(i, j)));
    return e;
}

TEST(Matrices, BezierBasisIsBernstein) {
    for (double u = 0.0; u <= 1.0; u += 0.0625) {
        const auto b = basisWeights(CubicBasis::Bezier, u);
        const double v = 1.0 - u;
        EXPECT_NEAR(b[0], v * v * v, 1e-15);
        EXPECT_NEAR(b[1], 3 * u * v * v, 1e-15);
        EXPECT_NEAR(b[2], 3 * u * u * v, 1e-15);
        EXPECT_NEAR(b[3], u * u * u, 1e-15);
    }
}

TEST(Matrices, BSplineBasisMatchesLectureBlendingPolynomials) {
    for (double u = 0.0; u <= 1.0; u += 0.0625) {
        const auto b = basisWeights(CubicBasis::UniformBSpline, u);
        EXPECT_NEAR(b[0], std::pow(1 - u, 3) / 6, 1e-15);
        EXPECT_NEAR(b[1], (3 * u * u * u - 6 * u * u + 4) / 6, 1e-15);
        EXPECT_NEAR(b[2], (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, 1e-15);
        EXPECT_NEAR(b[3], u * u * u / 6, 1e-15);
    }
}

TEST(Matrices, HermiteBasisInterpolatesEndsAndTangents) {
    std::mt19937 rng(11);
    const Controls4 c = randomControls(rng);  // p0, p1, v0, v1
    const Vec2 a = evaluateCubic(CubicBasis::Hermite, c, 0.0);
    const Vec2 b = evaluateCubic(CubicBasis::Hermite, c, 1.0);
    const Vec2 da = derivativeCubic(CubicBasis::Hermite, c, 0.0);
    const Vec2 db = derivativeCubic(CubicBasis::Hermite, c, 1.0);
    EXPECT_NEAR(glm::length(a - c[0]), 0.0, 1e-13);
    EXPECT_NEAR(glm::length(b - c[1]), 0.0, 1e-13);
    EXPECT_NEAR(glm::length(da - c[2]), 0.0, 1e-13);
    EXPECT_NEAR(glm::length(db - c[3]), 0.0, 1e-13);
    // The lecture: the point columns sum to [0 0 0 1]^T, the tangent columns to 0.
    for (double u = -0.5; u <= 1.5; u += 0.125) {
        const auto w = basisWeights(CubicBasis::Hermite, u);
        EXPECT_NEAR(w[0] + w[1], 1.0, 1e-14);
    }
}

TEST(Matrices, PointBasesSumToOne) {
    for (CubicBasis basis : {CubicBasis::Bezier, CubicBasis::CatmullRom, CubicBasis::UniformBSpline})
        for (double u = -1.0; u <= 2.0; u += 0.125) {
            const auto w = basisWeights(basis, u);
            EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-13) << toString(basis) << " u=" << u;
        }
}

// The lecture builds Bézier and Catmull-Rom from Hermite by a constraint matrix of tangents.
TEST(Matrices, BezierAndCatmullRomAreHermiteWithDerivedTangents) {
    const Matrix4 bezierToHermite{{{{1, 0, 0, 0}, {0, 0, 0, 1}, {-3, 3, 0, 0}, {0, 0, -3, 3}}}};
    EXPECT_EQ(multiply(geometryMatrix(CubicBasis::Hermite), bezierToHermite),
              geometryMatrix(CubicBasis::Bezier));
    const Matrix4 crToHermite{
        {{{0, 1, 0, 0}, {0, 0, 1, 0}, {-0.5, 0, 0.5, 0}, {0, -0.5, 0, 0.5}}}};
    EXPECT_EQ(multiply(geometryMatrix(CubicBasis::Hermite), crToHermite),
              geometryMatrix(CubicBasis::CatmullRom));
    // And conversionMatrix(Hermite, Bezier) recovers the constraint matrix itself.
    EXPECT_LT(maxAbsDifference(conversionMatrix(CubicBasis::Hermite, CubicBasis::Bezier),
                               bezierToHermite),
              1e-14);
}

TEST(Matrices, InverseTimesMatrixIsIdentity) {
    for (CubicBasis basis : kAll) {
        const Matrix4 m = geometryMatrix(basis);
        const Result<Matrix4> inv = inverse(m);
        ASSERT_TRUE(inv.ok()) << toString(basis);
        EXPECT_LT(maxAbsDifference(multiply(*inv, m), Matrix4::identity()), 1e-14);
        EXPECT_LT(maxAbsDifference(multiply(m, *inv), Matrix4::identity()), 1e-14);
    }
}

TEST(Matrices, InverseOfSingularMatrixIsAnError) {
    Matrix4 m = geometryMatrix(CubicBasis::Bezier);
    m.m[2] = m.m[1];  // two equal rows
    const Result<Matrix4> inv = inverse(m);
    ASSERT_FALSE(inv.ok());
    EXPECT_NE(inv.error().message.find("singular"), std::string::npos);
}

TEST(Matrices, InverseOfNonFiniteMatrixIsAnError) {
    Matrix4 m = Matrix4::identity();
    m.m[0][3] = std::nan("");
    EXPECT_FALSE(inverse(m).ok());
}

TEST(Matrices, ConversionPreservesEveryPoint) {
    std::mt19937 rng(2024);
    for (int trial = 0; trial < 20; ++trial) {
        const Controls4 c = randomControls(rng);
        for (CubicBasis from : kAll)
            for (CubicBasis to : kAll) {
                const Controls4 d = convertControls(c, from, to);
                for (int i = 0; i <= 64; ++i) {
                    const double u = i / 64.0;
                    const Vec2 a = evaluateCubic(from, c, u);
                    const Vec2 b = evaluateCubic(to, d, u);
                    EXPECT_LT(glm::length(a - b), 1e-12 * 100)
                        << toString(from) << " -> " << toString(to) << " u=" << u;
                }
            }
    }
}

TEST(Matrices, ConversionRoundTripsToTheSameControls) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        const Controls4 c = randomControls(rng);
        for (CubicBasis from : kAll)
            for (CubicBasis to : kAll) {
                const Controls4 back = convertControls(convertControls(c, from, to), to, from);
                for (int i = 0; i < 4; ++i)
                    EXPECT_LT(glm::length(back[i] - c[i]), 1e-12 * 100)
                        << toString(from) << " <-> " << toString(to);
            }
    }
}

TEST(Matrices, DerivativeMatchesFiniteDifference) {
    std::mt19937 rng(5);
    const Controls4 c = randomControls(rng);
    const double h = 1e-6;
    for (CubicBasis basis : kAll)
        for (double u = 0.1; u < 1.0; u += 0.2) {
            const Vec2 fd =
                (evaluateCubic(basis, c, u + h) - evaluateCubic(basis, c, u - h)) / (2 * h);
            EXPECT_LT(glm::length(derivativeCubic(basis, c, u) - fd), 1e-6) << toString(basis);
        }
}

TEST(Matrices, PolylineMatrixIsLinearInterpolation) {
    const Vec2 a(1.0, -2.0), b(4.0, 6.0);
    for (double u = 0.0; u <= 1.0; u += 0.25) {
        const Vec2 p = evaluateLinear(a, b, u);
        EXPECT_NEAR(p.x, a.x + u * (b.x - a.x), 1e-15);
        EXPECT_NEAR(p.y, a.y + u * (b.y - a.y), 1e-15);
    }
}

// The lecture's 1/6 matrix is the uniform cubic B-spline of Cox-de Boor on the knot span
// [k, k+1] of the knots 0, 1, 2, ...: segment k uses p[k-3] .. p[k].
TEST(Matrices, BSplineMatrixAgreesWithCoxDeBoor) {
    std::vector<double> knots;
    for (int i = 0; i <= 10; ++i) knots.push_back(i);  // 7 basis functions of degree 3
    for (int k = 3; k <= 6; ++k)
        for (double u = 0.0; u < 1.0; u += 0.125) {
            const std::vector<double> n = coxDeBoor(knots, 3, k + u);
            const auto b = basisWeights(CubicBasis::UniformBSpline, u);
            for (int j = 0; j < 4; ++j) EXPECT_NEAR(n[k - 3 + j], b[j], 1e-14) << k << " " << u;
        }
}

}  // namespace
}  // namespace curvedit::core
