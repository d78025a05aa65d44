// What the 3D patch view shows of a PatchGrid, computed on the CPU: the mesh, isoparameter lines
// split into patch borders and interior lines, a floor grid under it, and the framing sphere.
#pragma once
#include "core/patch.h"

#include <vector>

namespace curvedit::render {

struct PatchScene {
    core::SurfaceMesh mesh;
    std::vector<std::vector<core::Vec3d>> isolines;      ///< interior isoparameter lines
    std::vector<std::vector<core::Vec3d>> patchBorders;  ///< lines at integer u or v
    std::vector<std::vector<core::Vec3d>> floor;         ///< a unit grid below the controls
    core::Vec3d centre{0.0};                             ///< of the controls' bounding box
    double radius = 1.0;                                 ///< half its diagonal
};

/// Isolines per patch for a mesh resolution: 4, 3, 2 or 1, whichever divides it, so that every
/// isoline runs along mesh edges and never dips behind the facets.
int isolinesPerPatch(int resolution);

/// Everything but the floor depends on the controls; the floor on their bounding box only.
PatchScene buildPatchScene(const core::PatchGrid& grid, int resolution);

/// The default surface: rows x cols controls spread evenly over [-3, 3] x [-3, 3] with heights
/// from a gentle standing wave, the same shape whatever the size. Sizes must suit the type.
core::Result<core::PatchGrid> wavePatchGrid(core::PatchType type, int rows, int cols);

}  // namespace curvedit::render
