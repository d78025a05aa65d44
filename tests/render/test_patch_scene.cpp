// PatchScene: the local update after a control moves gives the very bits a full rebuild gives,
// and touches only the mesh rows the control can reach; isoline keys; the floor under the controls.
#include "render/patch_scene.h"

#include <gtest/gtest.h>

namespace curvedit {
namespace {

void expectSameScene(const render::PatchScene& a, const render::PatchScene& b) {
    ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
    for (std::size_t i = 0; i < a.mesh.positions.size(); ++i) {
        ASSERT_EQ(a.mesh.positions[i], b.mesh.positions[i]) << "vertex " << i;
        ASSERT_EQ(a.mesh.normals[i], b.mesh.normals[i]) << "normal " << i;
    }
    EXPECT_EQ(a.isolines, b.isolines);
    EXPECT_EQ(a.patchBorders, b.patchBorders);
}

struct Case {
    core::PatchType type;
    int rows, cols, resolution;
};

TEST(PatchScene, LocalUpdateMatchesAFullRebuildBitForBit) {
    for (const Case c : {Case{core::PatchType::BSpline, 6, 6, 12}, Case{core::PatchType::BSpline, 9, 5, 6},
                         Case{core::PatchType::Bezier, 7, 10, 8}, Case{core::PatchType::Bezier, 4, 4, 5}}) {
        auto grid = render::wavePatchGrid(c.type, c.rows, c.cols);
        ASSERT_TRUE(grid) << grid.error().message;
        render::PatchScene scene = render::buildPatchScene(*grid, c.resolution);
        // Corners, borders, the middle, and (Bézier) a control shared by two patches.
        for (auto [r, k] : {std::pair{0, 0}, {c.rows - 1, c.cols - 1}, {c.rows / 2, c.cols / 2}, {0, 3}, {3, 1}}) {
            if (r >= c.rows || k >= c.cols) continue;
            const std::vector<core::Vec3d> before = scene.mesh.positions;
            grid.value().setControl(r, k, grid->control(r, k) + core::Vec3d(0.3, -0.2, 0.9));
            const render::VertexRange range = render::updatePatchScene(scene, *grid, r, k);
            SCOPED_TRACE(::testing::Message() << (c.type == core::PatchType::BSpline ? "B-spline " : "Bezier ")
                                              << c.rows << "x" << c.cols << " control " << r << "," << k);
            expectSameScene(scene, render::buildPatchScene(*grid, c.resolution));
            // Every vertex that changed lies in the range reported.
            for (std::size_t i = 0; i < before.size(); ++i)
                if (before[i] != scene.mesh.positions[i]) {
                    EXPECT_GE(i, range.first);
                    EXPECT_LT(i, range.first + range.count);
                }
        }
    }
}

TEST(PatchScene, ACornerOfABigGridReachesOnlyItsCorner) {
    auto grid = render::wavePatchGrid(core::PatchType::BSpline, 16, 16);
    ASSERT_TRUE(grid);
    render::PatchScene scene = render::buildPatchScene(*grid, 8);
    grid.value().setControl(0, 0, core::Vec3d(-4, -4, 2));
    const render::VertexRange range = render::updatePatchScene(scene, *grid, 0, 0);
    // P[0][0] weighs on patch (0, 0) alone: mesh rows 0..8 of 13 * 8 + 1 = 105.
    EXPECT_EQ(range.first, 0u);
    EXPECT_EQ(range.count, 9u * 105u);
}

TEST(PatchScene, BordersAndIsolinesAreKeyedByTheirParameter) {
    auto grid = render::wavePatchGrid(core::PatchType::BSpline, 6, 7);  // 4 x 3 patches
    ASSERT_TRUE(grid);
    const render::PatchScene scene = render::buildPatchScene(*grid, 12);  // 4 isolines a patch
    ASSERT_EQ(scene.patchBorders.size(), scene.borderKeys.size());
    ASSERT_EQ(scene.isolines.size(), scene.isolineKeys.size());
    EXPECT_EQ(scene.patchBorders.size(), 5u + 4u);  // u = 0..4, v = 0..3
    EXPECT_EQ(scene.isolines.size(), 4u * 3u + 3u * 3u);
    for (std::size_t i = 0; i < scene.patchBorders.size(); ++i) {
        const auto& key = scene.borderKeys[i];
        EXPECT_EQ(key.value, std::floor(key.value));
        const auto& first = scene.patchBorders[i].front();
        const auto expected = key.uConstant ? grid->point(key.value, 0.0) : grid->point(0.0, key.value);
        EXPECT_EQ(first, expected);
    }
}

TEST(PatchScene, FloorLiesBelowEveryControl) {
    auto grid = render::wavePatchGrid(core::PatchType::Bezier, 7, 7);
    ASSERT_TRUE(grid);
    const render::PatchScene scene = render::buildPatchScene(*grid, 6);
    ASSERT_FALSE(scene.floor.empty());
    double lowest = 1e9;
    for (const auto& p : grid->controls()) lowest = std::min(lowest, p.z);
    for (const auto& line : scene.floor)
        for (const auto& p : line) EXPECT_LT(p.z, lowest);
    EXPECT_EQ(render::isolinesPerPatch(12), 4);
    EXPECT_EQ(render::isolinesPerPatch(9), 3);
    EXPECT_EQ(render::isolinesPerPatch(10), 2);
    EXPECT_EQ(render::isolinesPerPatch(7), 1);
}

}  // namespace
}  // namespace curvedit
