// The geometric vocabulary of the core: points in document units, parameter intervals.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/geometric.hpp>
#include <cmath>

namespace curvedit::core {

/// A point or vector in document units (double precision; y grows upwards).
using Vec2 = glm::dvec2;
/// A homogeneous point (w*x, w*y, w), used by rational curves.
using Vec3 = glm::dvec3;

/// A closed parameter interval [t0, t1].
struct Interval {
    double t0 = 0.0;
    double t1 = 0.0;
    double length() const { return t1 - t0; }
    bool contains(double t) const { return t >= t0 && t <= t1; }
    bool operator==(const Interval&) const = default;
};

inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline bool isFinite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace curvedit::core
