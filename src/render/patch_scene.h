// What the 3D patch view shows of a PatchGrid, computed on the CPU: the mesh, isoparameter lines
// split into patch borders and interior lines, a floor grid under it, and the framing box. A moved
// control updates only the part of it that the control can reach (local control keeps drags live).
#pragma once
#include "core/patch.h"

#include <cstddef>
#include <vector>

namespace curvedit::render {

/// Which isoparameter line a polyline is: u = value (running along v) or v = value.
struct IsolineKey {
    bool uConstant = true;
    double value = 0.0;
};

struct PatchScene {
    int resolution = 1;  ///< mesh quads per patch and direction; isolines sample as finely
    core::SurfaceMesh mesh;
    std::vector<std::vector<core::Vec3d>> isolines;      ///< interior isoparameter lines
    std::vector<IsolineKey> isolineKeys;                 ///< parallel to isolines
    std::vector<std::vector<core::Vec3d>> patchBorders;  ///< lines at integer u or v
    std::vector<IsolineKey> borderKeys;
    std::vector<std::vector<core::Vec3d>> floor;         ///< a unit grid below the controls
    core::Vec3d centre{0.0};                             ///< of the controls' bounding box
    double radius = 1.0;                                 ///< half its diagonal
};

/// Isolines per patch for a mesh resolution: 4, 3, 2 or 1, whichever divides it, so that every
/// isoline runs along mesh edges and never dips behind the facets.
int isolinesPerPatch(int resolution);

/// The whole scene (mesh as core::tessellateSurface makes it).
PatchScene buildPatchScene(const core::PatchGrid& grid, int resolution);

/// The mesh vertices [first, first + count) that an update rewrote (whole rows of the mesh).
struct VertexRange {
    std::size_t first = 0;
    std::size_t count = 0;
};

/// After control (row, col) of `grid` moved: recomputes the mesh vertices and isoline samples in
/// the patches it weighs on, exactly as buildPatchScene would (the same evaluations, so the same
/// bits). The floor and the framing box stay, so the ground does not shift under a drag.
VertexRange updatePatchScene(PatchScene& scene, const core::PatchGrid& grid, int row, int col);

/// The floor grid and framing box for the controls as they are now.
void refreshPatchFloor(PatchScene& scene, const core::PatchGrid& grid);

/// The default surface: rows x cols controls spread evenly over [-3, 3] x [-3, 3] with heights
/// from a gentle standing wave, the same shape whatever the size. Sizes must suit the type.
core::Result<core::PatchGrid> wavePatchGrid(core::PatchType type, int rows, int cols);

}  // namespace curvedit::render
