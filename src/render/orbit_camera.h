// The 3D patch view's camera: orbits a target point (yaw, pitch, distance, z up) with a
// perspective lens. Pure math in double, no GL: the ui picks and drags control points with it.
#pragma once
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>

namespace curvedit::render {

/// A half-line from `origin` along the unit vector `direction`.
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
};

/// Where a world point lands: screen pixels (x right, y down, origin at the viewport's top-left,
/// as ImGui reports the mouse) and its distance along the viewing direction.
struct ScreenPoint {
    glm::dvec2 pixel{0.0};
    double depth = 0.0;  ///< > 0 in front of the eye
};

struct OrbitCamera {
    glm::dvec3 target{0.0};       ///< the point orbited and looked at
    double yaw = glm::radians(-55.0);   ///< about +z, from +x towards +y, of the eye's direction
    double pitch = glm::radians(28.0);  ///< above the xy plane
    double distance = 10.0;       ///< eye to target (> 0)
    double fovY = glm::radians(35.0);
    glm::dvec2 viewportSize{1.0, 1.0};  ///< logical pixels

    // Pitch stops short of the poles, where lookAt's up vector would be parallel to the view.
    static constexpr double kMaxPitch = 1.5533430342749532;  // 89 degrees
    static constexpr double kMinDistance = 1e-3;
    static constexpr double kMaxDistance = 1e6;

    bool operator==(const OrbitCamera&) const = default;

    /// Unit vector from the target towards the eye.
    glm::dvec3 backward() const {
        return {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
    }
    glm::dvec3 eye() const { return target + distance * backward(); }
    /// Unit viewing direction (eye towards target).
    glm::dvec3 forward() const { return -backward(); }

    double aspect() const { return viewportSize.y > 0.0 ? viewportSize.x / viewportSize.y : 1.0; }
    // Clip planes follow the distance so depth precision stays where the scene is.
    double nearPlane() const { return distance * 0.02; }
    double farPlane() const { return distance * 50.0; }

    glm::dmat4 view() const { return glm::lookAt(eye(), target, glm::dvec3(0.0, 0.0, 1.0)); }
    glm::dmat4 projection() const { return glm::perspective(fovY, aspect(), nearPlane(), farPlane()); }
    glm::dmat4 viewProjection() const { return projection() * view(); }

    /// nullopt for a point at or behind the eye plane.
    std::optional<ScreenPoint> project(const glm::dvec3& world) const {
        const glm::dvec4 clip = viewProjection() * glm::dvec4(world, 1.0);
        if (clip.w <= 1e-12) return std::nullopt;
        const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
        return ScreenPoint{{(ndc.x * 0.5 + 0.5) * viewportSize.x, (0.5 - ndc.y * 0.5) * viewportSize.y},
                           clip.w};  // a perspective w is the distance along -z of the view
    }

    /// The ray from the eye through a screen pixel.
    Ray rayThrough(const glm::dvec2& pixel) const {
        const glm::dvec2 ndc{pixel.x / viewportSize.x * 2.0 - 1.0, 1.0 - pixel.y / viewportSize.y * 2.0};
        const glm::dmat4 inv = glm::inverse(viewProjection());
        const auto unproject = [&](double z) {
            const glm::dvec4 p = inv * glm::dvec4(ndc, z, 1.0);
            return glm::dvec3(p) / p.w;
        };
        return {eye(), glm::normalize(unproject(1.0) - unproject(-1.0))};
    }

    /// Where the ray through `pixel` meets the plane through `anchor` facing the camera: a dragged
    /// point stays at its depth and follows the mouse exactly.
    glm::dvec3 onViewPlane(const glm::dvec2& pixel, const glm::dvec3& anchor) const {
        const Ray ray = rayThrough(pixel);
        const glm::dvec3 n = forward();
        const double denom = glm::dot(ray.direction, n);
        if (std::abs(denom) < 1e-12) return anchor;  // cannot happen for rays inside the lens
        return ray.origin + ray.direction * (glm::dot(anchor - ray.origin, n) / denom);
    }

    /// Turns the view by a mouse drag: `delta` pixels; a drag across the viewport's height turns it
    /// by about half a turn.
    void orbitByPixels(const glm::dvec2& delta) {
        const double radiansPerPixel = 3.0 / std::max(viewportSize.y, 1.0);
        yaw -= delta.x * radiansPerPixel;
        pitch = std::clamp(pitch + delta.y * radiansPerPixel, -kMaxPitch, kMaxPitch);
    }
    /// Moves the target in the view plane so that the content follows the mouse.
    void panByPixels(const glm::dvec2& delta) {
        const double worldPerPixel = 2.0 * distance * std::tan(fovY * 0.5) / std::max(viewportSize.y, 1.0);
        const glm::dmat4 v = view();
        const glm::dvec3 right{v[0][0], v[1][0], v[2][0]};
        const glm::dvec3 up{v[0][1], v[1][1], v[2][1]};
        target += (-delta.x * right + delta.y * up) * worldPerPixel;
    }
    /// Wheel steps: positive zooms in, each step by 15%.
    void zoomBySteps(double steps) {
        distance = std::clamp(distance * std::pow(0.85, steps), kMinDistance, kMaxDistance);
    }
    /// Looks at a sphere (centre, radius) so that it fills the view with a little margin.
    void frame(const glm::dvec3& centre, double radius) {
        target = centre;
        const double halfFov = 0.5 * std::min(fovY, 2.0 * std::atan(std::tan(fovY * 0.5) * aspect()));
        distance = std::clamp(std::max(radius, 1e-6) / std::sin(halfFov), kMinDistance, kMaxDistance);
    }

    /// The middle of `points`' bounding box and half its diagonal (at least 1e-6; radius 1 about
    /// the origin for no points): the sphere fit() starts from, and the scale zoom limits go by.
    struct Sphere {
        glm::dvec3 centre{0.0};
        double radius = 1.0;
    };
    static Sphere boxSphere(std::span<const glm::dvec3> points) {
        if (points.empty()) return {};
        glm::dvec3 lo = points.front(), hi = points.front();
        for (const auto& p : points) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        return {0.5 * (lo + hi), std::max(0.5 * glm::length(hi - lo), 1e-6)};
    }

    /// Looks at the middle of `points`' bounding box from the current angles, as close as it can
    /// while every point stays within `fill` (0..1] of the way from the centre to the viewport's
    /// edges. A tighter fit than frame(): the view fills with what is there, not with its sphere.
    void fit(std::span<const glm::dvec3> points, double fill = 0.9) {
        if (points.empty()) return;
        const Sphere sphere = boxSphere(points);
        const double radius = sphere.radius;
        frame(sphere.centre, radius);  // everything inside: an upper bound on the distance
        // The extent on screen shrinks as the eye backs away, so bisect the distance.
        const auto extent = [&](double d) {
            OrbitCamera probe = *this;
            probe.distance = d;
            const glm::dmat4 vp = probe.viewProjection();
            double e = 0.0;
            for (const auto& p : points) {
                const glm::dvec4 c = vp * glm::dvec4(p, 1.0);
                if (c.w <= 1e-12) return std::numeric_limits<double>::infinity();
                e = std::max({e, std::abs(c.x / c.w), std::abs(c.y / c.w)});
            }
            return e;
        };
        double tooClose = radius * 1e-3, fits = distance;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (tooClose + fits);
            (extent(mid) > fill ? tooClose : fits) = mid;
        }
        distance = std::clamp(fits, kMinDistance, kMaxDistance);
    }

    /// The point whose marker is under `pixel`: the nearest on screen within `radiusPx`, the one
    /// nearest the eye when markers overlap (within 1 px of each other's distance). nullopt if none.
    std::optional<std::size_t> pick(std::span<const glm::dvec3> points, const glm::dvec2& pixel,
                                    double radiusPx) const {
        std::optional<std::size_t> best;
        double bestDistance = std::numeric_limits<double>::infinity();
        double bestDepth = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto s = project(points[i]);
            if (!s) continue;
            const double d = glm::length(s->pixel - pixel);
            if (d > radiusPx) continue;
            const bool closer = d < bestDistance - 1.0;
            const bool tieButNearer = d <= bestDistance + 1.0 && s->depth < bestDepth;
            if (closer || tieButNearer) {
                best = i;
                bestDistance = d;
                bestDepth = s->depth;
            }
        }
        return best;
    }
};

}  // namespace curvedit::render
