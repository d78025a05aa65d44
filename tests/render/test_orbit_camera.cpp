// OrbitCamera: projection against hand-worked values, the pick and drag round trips, orbit limits.
#include "render/orbit_camera.h"

#include <gtest/gtest.h>

#include <vector>

namespace curvedit {
namespace {

using render::OrbitCamera;

OrbitCamera squareCamera() {
    OrbitCamera c;
    c.target = {1.0, 2.0, 0.5};
    c.yaw = glm::radians(30.0);
    c.pitch = glm::radians(20.0);
    c.distance = 6.0;
    c.fovY = glm::radians(40.0);
    c.viewportSize = {400.0, 300.0};
    return c;
}

TEST(OrbitCamera, EyeSitsAtDistanceAlongYawAndPitch) {
    OrbitCamera c;
    c.target = {0, 0, 0};
    c.yaw = 0.0;
    c.pitch = 0.0;
    c.distance = 5.0;
    EXPECT_NEAR(c.eye().x, 5.0, 1e-12);
    EXPECT_NEAR(c.eye().y, 0.0, 1e-12);
    EXPECT_NEAR(c.eye().z, 0.0, 1e-12);
    c.pitch = glm::radians(90.0 - 1e-9);
    EXPECT_NEAR(c.eye().z, 5.0, 1e-9);
    c.pitch = glm::radians(30.0);
    c.yaw = glm::radians(90.0);
    EXPECT_NEAR(c.eye().y, 5.0 * std::cos(glm::radians(30.0)), 1e-12);
    EXPECT_NEAR(c.eye().z, 2.5, 1e-12);
}

TEST(OrbitCamera, TargetProjectsToTheViewportCentreAtItsDistance) {
    const OrbitCamera c = squareCamera();
    const auto s = c.project(c.target);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->pixel.x, 200.0, 1e-9);
    EXPECT_NEAR(s->pixel.y, 150.0, 1e-9);
    EXPECT_NEAR(s->depth, 6.0, 1e-9);
}

TEST(OrbitCamera, ProjectionMatchesTheLensByHand) {
    // Eye on +x looking at the origin: world +y is screen right (forward x up), +z is screen up.
    OrbitCamera c;
    c.yaw = 0.0;
    c.pitch = 0.0;
    c.distance = 4.0;
    c.fovY = glm::radians(90.0);  // tan(45 deg) = 1: half the height spans `depth` world units
    c.viewportSize = {200.0, 100.0};
    const auto up = c.project({0.0, 0.0, 2.0});
    ASSERT_TRUE(up);
    EXPECT_NEAR(up->pixel.x, 100.0, 1e-9);
    EXPECT_NEAR(up->pixel.y, 50.0 - 50.0 * 2.0 / 4.0, 1e-9);
    const auto right = c.project({1.0, 1.0, 0.0});  // depth 3, one unit to the right
    ASSERT_TRUE(right);
    EXPECT_NEAR(right->depth, 3.0, 1e-9);
    // x is scaled by 1 / aspect: half the width (100 px) spans 2 * depth units.
    EXPECT_NEAR(right->pixel.x, 100.0 + 100.0 / 6.0, 1e-9);
    EXPECT_NEAR(right->pixel.y, 50.0, 1e-9);
    EXPECT_FALSE(c.project({5.0, 0.0, 0.0}));  // behind the eye
}

TEST(OrbitCamera, RayThroughAProjectedPointPassesThroughIt) {
    const OrbitCamera c = squareCamera();
    for (const glm::dvec3 p : {glm::dvec3(0.3, -1.2, 0.8), glm::dvec3(2.5, 3.0, -0.4), glm::dvec3(1, 2, 3)}) {
        const auto s = c.project(p);
        ASSERT_TRUE(s);
        const render::Ray ray = c.rayThrough(s->pixel);
        EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
        const double along = glm::dot(p - ray.origin, ray.direction);
        EXPECT_GT(along, 0.0);
        EXPECT_LT(glm::length(ray.origin + along * ray.direction - p), 1e-9);
    }
}

TEST(OrbitCamera, ViewPlaneDragKeepsDepthAndLandsUnderTheMouse) {
    const OrbitCamera c = squareCamera();
    const glm::dvec3 p{0.5, 1.5, 1.0};
    const auto s = c.project(p);
    ASSERT_TRUE(s);
    // Unmoved mouse: the point stays put.
    EXPECT_LT(glm::length(c.onViewPlane(s->pixel, p) - p), 1e-9);
    const glm::dvec2 moved = s->pixel + glm::dvec2(37.0, -21.0);
    const glm::dvec3 q = c.onViewPlane(moved, p);
    const auto sq = c.project(q);
    ASSERT_TRUE(sq);
    EXPECT_NEAR(sq->pixel.x, moved.x, 1e-7);
    EXPECT_NEAR(sq->pixel.y, moved.y, 1e-7);
    EXPECT_NEAR(glm::dot(q - p, c.forward()), 0.0, 1e-9);  // in the plane facing the camera
    EXPECT_GT(glm::length(q - p), 0.1);
}

TEST(OrbitCamera, PickFindsTheMarkerUnderTheMouseAndPrefersTheNearerOfTwo) {
    const OrbitCamera c = squareCamera();
    const std::vector<glm::dvec3> points{{0, 0, 0}, {2, 3, 1}, {1, 2, 0.5}};
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto s = c.project(points[i]);
        ASSERT_TRUE(s);
        EXPECT_EQ(c.pick(points, s->pixel + glm::dvec2(3.0, -2.0), 8.0), i);
    }
    const auto far = c.project(points[0]);
    EXPECT_FALSE(c.pick(points, far->pixel + glm::dvec2(9.0, 0.0), 8.0));
    // Two points on one ray: the one nearer the eye wins.
    const render::Ray ray = c.rayThrough({120.0, 80.0});
    const std::vector<glm::dvec3> stacked{ray.origin + 9.0 * ray.direction, ray.origin + 4.0 * ray.direction};
    EXPECT_EQ(c.pick(stacked, {120.0, 80.0}, 8.0), 1u);
}

TEST(OrbitCamera, OrbitClampsPitchAndZoomScalesTheDistance) {
    OrbitCamera c = squareCamera();
    const double yaw = c.yaw;
    c.orbitByPixels({100.0, 0.0});
    EXPECT_NEAR(c.yaw, yaw - 100.0 * 3.0 / 300.0, 1e-12);
    c.orbitByPixels({0.0, 1e5});
    EXPECT_NEAR(c.pitch, OrbitCamera::kMaxPitch, 1e-12);
    c.orbitByPixels({0.0, -1e6});
    EXPECT_NEAR(c.pitch, -OrbitCamera::kMaxPitch, 1e-12);
    c.zoomBySteps(2.0);
    EXPECT_NEAR(c.distance, 6.0 * 0.85 * 0.85, 1e-12);
    c.zoomBySteps(-2.0);
    EXPECT_NEAR(c.distance, 6.0, 1e-12);
}

TEST(OrbitCamera, PanMovesTheContentWithTheMouse) {
    OrbitCamera c = squareCamera();
    const glm::dvec3 p = c.target;  // any point at the target's depth follows exactly
    const auto before = c.project(p);
    c.panByPixels({25.0, -10.0});
    const auto after = c.project(p);
    ASSERT_TRUE(before && after);
    EXPECT_NEAR(after->pixel.x - before->pixel.x, 25.0, 1e-9);
    EXPECT_NEAR(after->pixel.y - before->pixel.y, -10.0, 1e-9);
}

TEST(OrbitCamera, FrameFitsASphereInsideTheView) {
    OrbitCamera c = squareCamera();
    c.frame({3.0, -1.0, 2.0}, 2.0);
    EXPECT_EQ(c.target, glm::dvec3(3.0, -1.0, 2.0));
    // Points on the sphere along the view's up and right axes stay inside the viewport.
    const glm::dmat4 v = c.view();
    const glm::dvec3 right{v[0][0], v[1][0], v[2][0]};
    const glm::dvec3 up{v[0][1], v[1][1], v[2][1]};
    for (const glm::dvec3 d : {right, -right, up, -up}) {
        const auto s = c.project(c.target + 2.0 * d);
        ASSERT_TRUE(s);
        EXPECT_GT(s->pixel.x, 0.0);
        EXPECT_LT(s->pixel.x, 400.0);
        EXPECT_GT(s->pixel.y, 0.0);
        EXPECT_LT(s->pixel.y, 300.0);
    }
}

TEST(OrbitCamera, FitBringsTheFarthestPointToTheRequestedFill) {
    OrbitCamera c = squareCamera();
    const std::vector<glm::dvec3> points{{-3, -3, 0}, {3, -3, 1}, {3, 3, -1}, {-3, 3, 0.5}, {0, 0, 2}};
    c.fit(points, 0.8);
    double extent = 0.0;
    for (const auto& p : points) {
        const auto s = c.project(p);
        ASSERT_TRUE(s);
        // As a fraction of the half-viewport, the larger of the two directions.
        extent = std::max({extent, std::abs(s->pixel.x / 200.0 - 1.0), std::abs(s->pixel.y / 150.0 - 1.0)});
    }
    EXPECT_NEAR(extent, 0.8, 1e-6);
    EXPECT_NEAR(c.target.x, 0.0, 1e-12);
    EXPECT_NEAR(c.target.z, 0.5, 1e-12);
    EXPECT_NEAR(c.yaw, glm::radians(30.0), 1e-12);  // the angles are kept
}

}  // namespace
}  // namespace curvedit
