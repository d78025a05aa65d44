// Bicubic surface patches (the lecture's last slide): a grid of 3D control points P_ij and
//     p(u, v) = sum_i sum_j b_i(u) b_j(v) P_ij = u^T M P M^T v
// with u = [u^3 u^2 u 1], M the 4x4 geometry matrix of the family (uniform cubic B-spline:
// C2 and approximating; Bézier: interpolates its corners). A grid of rows x cols controls gives
// (rows-3) x (cols-3) overlapping B-spline patches — one 4x4 block per patch, so a 4x4 grid's
// single patch spans only the middle ninth of its control net, as the lecture notes — or
// ((rows-1)/3) x ((cols-1)/3) Bézier patches sharing their boundary rows.
// Parameters: u along columns (index j), v along rows (index i), patch (a, b) on [a, a+1] x [b, b+1].
#pragma once
#include "core/result.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace curvedit::core {

using Vec3d = glm::dvec3;

enum class PatchType { BSpline, Bezier };

class PatchGrid {
public:
    PatchType type() const { return m_type; }
    int rows() const { return m_rows; }
    int cols() const { return m_cols; }
    const Vec3d& control(int row, int col) const { return m_points[static_cast<std::size_t>(row * m_cols + col)]; }
    void setControl(int row, int col, Vec3d p) { m_points[static_cast<std::size_t>(row * m_cols + col)] = p; }
    const std::vector<Vec3d>& controls() const { return m_points; }

    /// Parameter domain [0, patchesU] x [0, patchesV].
    int patchesU() const;
    int patchesV() const;

    /// p(u, v), u in [0, patchesU()], v in [0, patchesV()] (clamped).
    Vec3d point(double u, double v) const;
    /// Partial derivatives dp/du and dp/dv at (u, v).
    Vec3d du(double u, double v) const;
    Vec3d dv(double u, double v) const;
    /// Unit normal du x dv (zero vector where the patch is degenerate).
    Vec3d normal(double u, double v) const;

private:
    friend Result<PatchGrid> makePatchGrid(PatchType, int, int, std::vector<Vec3d>);
    Vec3d evaluate(double u, double v, int du, int dv) const;

    PatchType m_type = PatchType::BSpline;
    int m_rows = 0, m_cols = 0;
    std::vector<Vec3d> m_points;  // row-major
};

/// A grid of rows x cols controls (row-major). B-spline: 4..64 in each direction. Bézier: 3k+1
/// in each direction (4, 7, 10, 13, 16, ...). Errors name the bad size or the non-finite control.
Result<PatchGrid> makePatchGrid(PatchType type, int rows, int cols, std::vector<Vec3d> controls);

/// A triangle mesh of the surface: per-vertex positions and normals, and triangles as indices.
struct SurfaceMesh {
    std::vector<Vec3d> positions;
    std::vector<Vec3d> normals;
    std::vector<unsigned> indices;  ///< 3 per triangle, counter-clockwise seen from the normal
};

/// Samples every patch on a (resolution+1)^2 grid (resolution >= 1, per patch and direction).
SurfaceMesh tessellateSurface(const PatchGrid& grid, int resolution);

/// Isoparameter lines: for each integer and `perPatch`-fractional u (and v), a polyline of
/// `samples` points per patch along the other parameter.
std::vector<std::vector<Vec3d>> isoparameterLines(const PatchGrid& grid, int perPatch, int samples);

}  // namespace curvedit::core
