// The patch view's CPU-side scene: tessellation, isolines, floor grid, local updates, and the
// default wave.
#include "render/patch_scene.h"

#include <algorithm>
#include <cmath>

namespace curvedit::render {
namespace {

// The patches, along one direction, whose 4x4 block holds control index `k`: patch p covers
// controls [p * stride, p * stride + 3].
std::pair<int, int> patchesHolding(int k, int stride, int patches) {
    const int first = std::max(0, (k - 3 + stride - 1) / stride);  // ceil((k - 3) / stride), k >= 0
    const int last = std::min(patches - 1, k / stride);
    return {first, last};
}

}  // namespace

int isolinesPerPatch(int resolution) {
    for (int k : {4, 3, 2})
        if (resolution % k == 0) return k;
    return 1;
}

PatchScene buildPatchScene(const core::PatchGrid& grid, int resolution) {
    resolution = std::max(resolution, 1);
    PatchScene scene;
    scene.resolution = resolution;
    scene.mesh = core::tessellateSurface(grid, resolution);

    // isoparameterLines lists the u = const lines first, then the v = const ones; every
    // perPatch-th of each run lies on a patch border.
    const int perPatch = isolinesPerPatch(resolution);
    auto lines = core::isoparameterLines(grid, perPatch, resolution);
    const std::size_t uLines = static_cast<std::size_t>(grid.patchesU() * perPatch + 1);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const bool uConstant = i < uLines;
        const std::size_t k = uConstant ? i : i - uLines;
        const IsolineKey key{uConstant, double(k) / perPatch};
        const bool border = k % static_cast<std::size_t>(perPatch) == 0;
        (border ? scene.patchBorders : scene.isolines).push_back(std::move(lines[i]));
        (border ? scene.borderKeys : scene.isolineKeys).push_back(key);
    }
    refreshPatchFloor(scene, grid);
    return scene;
}

VertexRange updatePatchScene(PatchScene& scene, const core::PatchGrid& grid, int row, int col) {
    const int res = scene.resolution;
    const int stride = grid.type() == core::PatchType::BSpline ? 1 : 3;
    const auto [pu0, pu1] = patchesHolding(col, stride, grid.patchesU());
    const auto [pv0, pv1] = patchesHolding(row, stride, grid.patchesV());
    if (pu0 > pu1 || pv0 > pv1) return {};
    // The reach in parameters, closed: shared border samples are recomputed too.
    const double u0 = pu0, u1 = pu1 + 1.0, v0 = pv0, v1 = pv1 + 1.0;

    // Mesh: the same sample grid and calls as core::tessellateSurface.
    const int nu = grid.patchesU() * res;
    const std::size_t rowLength = static_cast<std::size_t>(nu + 1);
    for (int iv = pv0 * res; iv <= (pv1 + 1) * res; ++iv)
        for (int iu = pu0 * res; iu <= (pu1 + 1) * res; ++iu) {
            const double u = double(iu) / res, v = double(iv) / res;
            const std::size_t i = static_cast<std::size_t>(iv) * rowLength + static_cast<std::size_t>(iu);
            scene.mesh.positions[i] = grid.point(u, v);
            scene.mesh.normals[i] = grid.normal(u, v);
        }

    // Isolines: the same samples as core::isoparameterLines, s / samples along the line.
    const auto update = [&](std::vector<std::vector<core::Vec3d>>& lines, const std::vector<IsolineKey>& keys) {
        for (std::size_t l = 0; l < lines.size(); ++l) {
            const IsolineKey& key = keys[l];
            const bool inReach = key.uConstant ? (key.value >= u0 && key.value <= u1)
                                               : (key.value >= v0 && key.value <= v1);
            if (!inReach) continue;
            const double lo = key.uConstant ? v0 : u0, hi = key.uConstant ? v1 : u1;
            for (int s = int(std::floor(lo * res)); s <= int(std::ceil(hi * res)); ++s) {
                if (s < 0 || static_cast<std::size_t>(s) >= lines[l].size()) continue;
                const double t = double(s) / res;
                lines[l][static_cast<std::size_t>(s)] = key.uConstant ? grid.point(key.value, t) : grid.point(t, key.value);
            }
        }
    };
    update(scene.isolines, scene.isolineKeys);
    update(scene.patchBorders, scene.borderKeys);

    const std::size_t first = static_cast<std::size_t>(pv0 * res) * rowLength;
    const std::size_t last = static_cast<std::size_t>((pv1 + 1) * res + 1) * rowLength;
    return {first, last - first};
}

void refreshPatchFloor(PatchScene& scene, const core::PatchGrid& grid) {
    core::Vec3d lo(0.0), hi(0.0);
    if (!grid.controls().empty()) {
        lo = hi = grid.controls().front();
        for (const auto& p : grid.controls()) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    scene.centre = 0.5 * (lo + hi);
    scene.radius = std::max(0.5 * glm::length(hi - lo), 1e-3);

    // A unit grid one unit beyond the controls on every side, a little below the lowest one: it
    // gives the eye a ground to read heights and the orbit against.
    scene.floor.clear();
    const double x0 = std::floor(lo.x) - 1.0, x1 = std::ceil(hi.x) + 1.0;
    const double y0 = std::floor(lo.y) - 1.0, y1 = std::ceil(hi.y) + 1.0;
    const double z = lo.z - 0.25 * std::max(hi.z - lo.z, 1.0);
    const double span = std::max(x1 - x0, y1 - y0);
    const double step = span > 40.0 ? std::ceil(span / 40.0) : 1.0;  // at most ~40 lines a way
    for (double x = x0; x <= x1 + 1e-9; x += step) scene.floor.push_back({{x, y0, z}, {x, y1, z}});
    for (double y = y0; y <= y1 + 1e-9; y += step) scene.floor.push_back({{x0, y, z}, {x1, y, z}});
}

core::Result<core::PatchGrid> wavePatchGrid(core::PatchType type, int rows, int cols) {
    std::vector<core::Vec3d> controls;
    controls.reserve(static_cast<std::size_t>(std::max(rows, 0) * std::max(cols, 0)));
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double x = cols > 1 ? -3.0 + 6.0 * c / (cols - 1) : 0.0;
            const double y = rows > 1 ? -3.0 + 6.0 * r / (rows - 1) : 0.0;
            const double z = 1.5 * std::sin(1.1 * x + 0.5) * std::cos(0.9 * y - 0.3) + 0.15 * x;
            controls.emplace_back(x, y, z);
        }
    return core::makePatchGrid(type, rows, cols, std::move(controls));
}

}  // namespace curvedit::render
