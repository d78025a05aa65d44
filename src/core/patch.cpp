// Tensor-product bicubic patches by the lecture's matrix form u^T M P M^T v.
#include "core/patch.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvedit::core {
namespace {

// Rows of M in the power basis [t^3 t^2 t 1] (the lecture's matrices).
constexpr double kBSpline[4][4] = {{-1 / 6.0, 3 / 6.0, -3 / 6.0, 1 / 6.0},
                                   {3 / 6.0, -6 / 6.0, 3 / 6.0, 0},
                                   {-3 / 6.0, 0, 3 / 6.0, 0},
                                   {1 / 6.0, 4 / 6.0, 1 / 6.0, 0}};
constexpr double kBezier[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};

// b(t) = T(t) M, or its derivative T'(t) M: the four blending weights of one direction.
void blend(const double (&M)[4][4], double t, int derivative, double out[4]) {
    double T[4];
    if (derivative == 0) { T[0] = t * t * t; T[1] = t * t; T[2] = t; T[3] = 1; }
    else { T[0] = 3 * t * t; T[1] = 2 * t; T[2] = 1; T[3] = 0; }
    for (int c = 0; c < 4; ++c) {
        out[c] = 0;
        for (int r = 0; r < 4; ++r) out[c] += T[r] * M[r][c];
    }
}

// Splits a global parameter into (patch index, local parameter), clamped to the domain.
std::pair<int, double> locate(double s, int patches) {
    s = std::clamp(std::isfinite(s) ? s : 0.0, 0.0, double(patches));
    const int k = std::min(int(std::floor(s)), patches - 1);
    return {k, s - k};
}

}  // namespace

int PatchGrid::patchesU() const { return m_type == PatchType::BSpline ? m_cols - 3 : (m_cols - 1) / 3; }
int PatchGrid::patchesV() const { return m_type == PatchType::BSpline ? m_rows - 3 : (m_rows - 1) / 3; }

Vec3d PatchGrid::evaluate(double u, double v, int du, int dv) const {
    const auto [pu, lu] = locate(u, patchesU());
    const auto [pv, lv] = locate(v, patchesV());
    const auto& M = m_type == PatchType::BSpline ? kBSpline : kBezier;
    const int stride = m_type == PatchType::BSpline ? 1 : 3;
    double bu[4], bv[4];
    blend(M, lu, du, bu);
    blend(M, lv, dv, bv);
    Vec3d p(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) p += bv[i] * bu[j] * control(pv * stride + i, pu * stride + j);
    return p;
}

Vec3d PatchGrid::point(double u, double v) const { return evaluate(u, v, 0, 0); }
Vec3d PatchGrid::du(double u, double v) const { return evaluate(u, v, 1, 0); }
Vec3d PatchGrid::dv(double u, double v) const { return evaluate(u, v, 0, 1); }

Vec3d PatchGrid::normal(double u, double v) const {
    const Vec3d n = glm::cross(du(u, v), dv(u, v));
    const double len = glm::length(n);
    return len > 0.0 ? n / len : Vec3d(0.0);
}

Result<PatchGrid> makePatchGrid(PatchType type, int rows, int cols, std::vector<Vec3d> controls) {
    const auto sizeOk = [&](int s) {
        if (s < 4 || s > 64) return false;
        return type == PatchType::BSpline || (s - 1) % 3 == 0;
    };
    const char* what = type == PatchType::BSpline ? "a B-spline patch grid needs 4 to 64 controls per direction"
                                                  : "a Bézier patch grid needs 3k+1 (4, 7, 10, ...) controls per direction, at most 64";
    if (!sizeOk(rows) || !sizeOk(cols))
        return makeError(std::string(what) + ", got " + std::to_string(rows) + " x " + std::to_string(cols));
    if (controls.size() != static_cast<std::size_t>(rows * cols))
        return makeError("a " + std::to_string(rows) + " x " + std::to_string(cols) + " grid needs " +
                         std::to_string(rows * cols) + " controls, got " + std::to_string(controls.size()));
    for (std::size_t i = 0; i < controls.size(); ++i)
        if (!std::isfinite(controls[i].x) || !std::isfinite(controls[i].y) || !std::isfinite(controls[i].z))
            return makeError("controls[" + std::to_string(i / cols) + "][" + std::to_string(i % cols) +
                             "]: coordinates must be finite numbers");
    PatchGrid g;
    g.m_type = type;
    g.m_rows = rows;
    g.m_cols = cols;
    g.m_points = std::move(controls);
    return g;
}

SurfaceMesh tessellateSurface(const PatchGrid& grid, int resolution) {
    resolution = std::max(resolution, 1);
    const int nu = grid.patchesU() * resolution, nv = grid.patchesV() * resolution;
    SurfaceMesh mesh;
    mesh.positions.reserve(static_cast<std::size_t>((nu + 1) * (nv + 1)));
    for (int iv = 0; iv <= nv; ++iv)
        for (int iu = 0; iu <= nu; ++iu) {
            const double u = double(iu) / resolution, v = double(iv) / resolution;
            mesh.positions.push_back(grid.point(u, v));
            mesh.normals.push_back(grid.normal(u, v));
        }
    const auto at = [&](int iu, int iv) { return static_cast<unsigned>(iv * (nu + 1) + iu); };
    for (int iv = 0; iv < nv; ++iv)
        for (int iu = 0; iu < nu; ++iu) {
            mesh.indices.insert(mesh.indices.end(), {at(iu, iv), at(iu + 1, iv), at(iu + 1, iv + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(iu, iv), at(iu + 1, iv + 1), at(iu, iv + 1)});
        }
    return mesh;
}

std::vector<std::vector<Vec3d>> isoparameterLines(const PatchGrid& grid, int perPatch, int samples) {
    perPatch = std::max(perPatch, 1);
    samples = std::max(samples, 2);
    std::vector<std::vector<Vec3d>> lines;
    const int PU = grid.patchesU(), PV = grid.patchesV();
    for (int a = 0; a <= PU * perPatch; ++a) {
        const double u = double(a) / perPatch;
        std::vector<Vec3d> line;
        for (int s = 0; s <= PV * samples; ++s) line.push_back(grid.point(u, double(s) / samples));
        lines.push_back(std::move(line));
    }
    for (int b = 0; b <= PV * perPatch; ++b) {
        const double v = double(b) / perPatch;
        std::vector<Vec3d> line;
        for (int s = 0; s <= PU * samples; ++s) line.push_back(grid.point(double(s) / samples, v));
        lines.push_back(std::move(line));
    }
    return lines;
}

}  // namespace curvedit::core
