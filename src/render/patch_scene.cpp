// The patch view's CPU-side scene: tessellation, isolines, floor grid and the default wave.
#include "render/patch_scene.h"

#include <algorithm>
#include <cmath>

namespace curvedit::render {

int isolinesPerPatch(int resolution) {
    for (int k : {4, 3, 2})
        if (resolution % k == 0) return k;
    return 1;
}

PatchScene buildPatchScene(const core::PatchGrid& grid, int resolution) {
    resolution = std::max(resolution, 1);
    PatchScene scene;
    scene.mesh = core::tessellateSurface(grid, resolution);

    // isoparameterLines lists the u = const lines first, then the v = const ones; every
    // perPatch-th of each run lies on a patch border.
    const int perPatch = isolinesPerPatch(resolution);
    auto lines = core::isoparameterLines(grid, perPatch, resolution);
    const std::size_t uLines = static_cast<std::size_t>(grid.patchesU() * perPatch + 1);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::size_t k = i < uLines ? i : i - uLines;
        auto& out = k % static_cast<std::size_t>(perPatch) == 0 ? scene.patchBorders : scene.isolines;
        out.push_back(std::move(lines[i]));
    }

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

    // A unit grid one unit beyond the controls on every side, a little below the lowest one, so
    // the surface casts its place on it in the reader's mind.
    const double x0 = std::floor(lo.x) - 1.0, x1 = std::ceil(hi.x) + 1.0;
    const double y0 = std::floor(lo.y) - 1.0, y1 = std::ceil(hi.y) + 1.0;
    const double z = lo.z - 0.25 * std::max(hi.z - lo.z, 1.0);
    const double span = std::max(x1 - x0, y1 - y0);
    const double step = span > 40.0 ? std::ceil(span / 40.0) : 1.0;  // at most ~40 lines a way
    for (double x = x0; x <= x1 + 1e-9; x += step) scene.floor.push_back({{x, y0, z}, {x, y1, z}});
    for (double y = y0; y <= y1 + 1e-9; y += step) scene.floor.push_back({{x0, y, z}, {x1, y, z}});
    return scene;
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
