// Bicubic patches: the matrix form against the tensor product of Cox-de Boor, corner
// interpolation of Bézier patches, C2 across B-spline patch boundaries, mesh shape.
#include "core/bspline_basis.h"
#include "core/curve.h"
#include "core/patch.h"

#include <gtest/gtest.h>

#include <random>

namespace curvedit::core {
namespace {

std::vector<Vec3d> randomGrid(std::mt19937& rng, int rows, int cols) {
    std::uniform_real_distribution<double> d(-1, 1);
    std::vector<Vec3d> g;
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) g.push_back(Vec3d(j * 100.0, i * 100.0, 60 * d(rng)));
    return g;
}

TEST(Patch, BSplinePatchIsTheTensorProductOfCoxDeBoor) {
    std::mt19937 rng(61);
    const int rows = 6, cols = 7;
    const auto g = makePatchGrid(PatchType::BSpline, rows, cols, randomGrid(rng, rows, cols));
    ASSERT_TRUE(g.ok());
    const auto ku = uniformKnots(cols, 3), kv = uniformKnots(rows, 3);
    for (double u : {0.0, 0.3, 1.0, 2.7, 4.0})
        for (double v : {0.0, 0.5, 1.9, 3.0}) {
            const auto bu = coxDeBoor(ku, 3, u + 3), bv = coxDeBoor(kv, 3, v + 3);
            Vec3d p(0.0);
            for (int i = 0; i < rows; ++i)
                for (int j = 0; j < cols; ++j) p += bv[i] * bu[j] * g->control(i, j);
            EXPECT_NEAR(glm::length(g->point(u, v) - p), 0.0, 1e-10) << u << "," << v;
        }
}

TEST(Patch, BezierPatchInterpolatesItsCorners) {
    std::mt19937 rng(67);
    const auto g = makePatchGrid(PatchType::Bezier, 7, 4, randomGrid(rng, 7, 4));
    ASSERT_TRUE(g.ok());
    EXPECT_EQ(g->patchesU(), 1);
    EXPECT_EQ(g->patchesV(), 2);
    EXPECT_NEAR(glm::length(g->point(0, 0) - g->control(0, 0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(g->point(1, 1) - g->control(3, 3)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(g->point(1, 2) - g->control(6, 3)), 0.0, 1e-12);
}

TEST(Patch, BSplinePatchesJoinWithC2) {
    std::mt19937 rng(71);
    const auto g = makePatchGrid(PatchType::BSpline, 5, 8, randomGrid(rng, 5, 8));
    ASSERT_TRUE(g.ok());
    const double h = 1e-4;
    for (double v : {0.2, 1.5}) {
        // Across u = 2 (a patch boundary): value, du and the second difference agree.
        const Vec3d a = g->du(2 - 1e-12, v), b = g->du(2, v);
        EXPECT_NEAR(glm::length(a - b), 0.0, 1e-8);
        const Vec3d left = (g->du(2, v) - g->du(2 - h, v)) / h, right = (g->du(2 + h, v) - g->du(2, v)) / h;
        EXPECT_NEAR(glm::length(left - right), 0.0, 1e-2);
    }
}

TEST(Patch, MeshAndIsolines) {
    std::mt19937 rng(73);
    const auto g = makePatchGrid(PatchType::BSpline, 4, 4, randomGrid(rng, 4, 4));
    ASSERT_TRUE(g.ok());
    const SurfaceMesh m = tessellateSurface(*g, 8);
    EXPECT_EQ(m.positions.size(), 81u);
    EXPECT_EQ(m.indices.size(), 8u * 8u * 6u);
    for (const auto& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    const auto lines = isoparameterLines(*g, 4, 16);
    EXPECT_EQ(lines.size(), 10u);
}

TEST(Patch, Validation) {
    EXPECT_EQ(makePatchGrid(PatchType::BSpline, 3, 4, std::vector<Vec3d>(12)).error().message,
              "a B-spline patch grid needs 4 to 64 controls per direction, got 3 x 4");
    EXPECT_FALSE(makePatchGrid(PatchType::Bezier, 5, 4, std::vector<Vec3d>(20)).ok());
    EXPECT_EQ(makePatchGrid(PatchType::BSpline, 4, 4, std::vector<Vec3d>(15)).error().message,
              "a 4 x 4 grid needs 16 controls, got 15");
    std::vector<Vec3d> g(16);
    g[5].z = NAN;
    EXPECT_EQ(makePatchGrid(PatchType::BSpline, 4, 4, g).error().message,
              "controls[1][1]: coordinates must be finite numbers");
}

}  // namespace
}  // namespace curvedit::core
