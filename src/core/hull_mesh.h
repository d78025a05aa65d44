// Convex hulls as the renderer draws them: an outline (a closed line loop) and triangles for a
// translucent fill, from the hulls of hull.h.
//
// A convex polygon v_0..v_{n-1} (counter-clockwise) is filled exactly by the fan of triangles
// (v_0, v_i, v_{i+1}), i = 1..n-2, all counter-clockwise, with no overlaps: their areas add up to
// the polygon's. Hulls of one or two points (all controls equal or collinear) have an outline
// and no triangles.
#pragma once
#include "core/curve.h"
#include "core/vec.h"

#include <cstdint>
#include <span>
#include <vector>

namespace curvedit::core {

struct HullMesh {
    std::vector<Vec2> outline;            ///< hull vertices, CCW, document units (convexHull)
    std::vector<std::uint32_t> triangles; ///< indices into outline, three per triangle, CCW

    /// float32 (x, y) pairs of the outline as a line strip, closed (the first vertex repeated at
    /// the end); one point gives one pair, none gives none.
    std::vector<float> outlineStrip() const;
    /// float32 (x, y) pairs, three vertices per triangle (for glDrawArrays(GL_TRIANGLES)).
    std::vector<float> triangleList() const;
};

/// The mesh of a convex polygon as convexHull() returns it (CCW, no collinear vertices); other
/// polygons give a fan that need not fill them.
HullMesh meshOfHull(std::span<const Vec2> hull);

/// The hull of the points (non-finite points ignored) as a mesh.
HullMesh hullMesh(std::span<const Vec2> points);

/// The hull of all of a curve's control points (points(); Hermite tangents are not points).
HullMesh controlHullMesh(const Curve& curve);

/// Per segment k: the hull of bezierSegment(k)'s controls (which contains the segment), or with
/// influence = true the hull of the curve's controls that shape segment k (segmentInfluenceHulls).
std::vector<HullMesh> segmentHullMeshes(const Curve& curve, bool influence = false);

}  // namespace curvedit::core
