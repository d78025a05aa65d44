// Outline and fan triangulation of convex hulls (see hull_mesh.h).
#include "core/hull_mesh.h"

#include "core/hull.h"

namespace curvedit::core {

std::vector<float> HullMesh::outlineStrip() const {
    std::vector<float> out;
    if (outline.empty()) return out;
    out.reserve(2 * (outline.size() + 1));
    for (Vec2 p : outline) out.push_back(static_cast<float>(p.x)), out.push_back(static_cast<float>(p.y));
    if (outline.size() > 1) out.push_back(out[0]), out.push_back(out[1]);
    return out;
}

std::vector<float> HullMesh::triangleList() const {
    std::vector<float> out;
    out.reserve(2 * triangles.size());
    for (std::uint32_t i : triangles)
        out.push_back(static_cast<float>(outline[i].x)), out.push_back(static_cast<float>(outline[i].y));
    return out;
}

HullMesh meshOfHull(std::span<const Vec2> hull) {
    HullMesh m;
    m.outline.assign(hull.begin(), hull.end());
    for (std::uint32_t i = 1; i + 1 < m.outline.size(); ++i) m.triangles.insert(m.triangles.end(), {0u, i, i + 1});
    return m;
}

HullMesh hullMesh(std::span<const Vec2> points) {
    const std::vector<Vec2> hull = convexHull(points);
    return meshOfHull(hull);
}

HullMesh controlHullMesh(const Curve& curve) { return hullMesh(curve.points()); }

std::vector<HullMesh> segmentHullMeshes(const Curve& curve, bool influence) {
    const std::vector<std::vector<Vec2>> hulls = influence ? segmentInfluenceHulls(curve) : segmentControlHulls(curve);
    std::vector<HullMesh> out;
    out.reserve(hulls.size());
    for (const auto& h : hulls) out.push_back(meshOfHull(h));
    return out;
}

}  // namespace curvedit::core
