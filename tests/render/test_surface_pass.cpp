// SurfacePass on llvmpipe: the default wave patch against its golden, checked by numbers too
// (surface at the centre, background in the corners), the two sides' colours, the x-ray net.
#include "support_gl.h"
#include "support_golden.h"

#include "render/patch_scene.h"
#include "render/surface_pass.h"
#include "render/texture_target.h"

#include <epoxy/gl.h>

#include <cstdlib>

namespace curvedit {
namespace {

using testing::GlTest;

constexpr int kWidth = 480;
constexpr int kHeight = 360;

struct Rendered {
    render::Image image;
    render::OrbitCamera camera;
};

render::OrbitCamera framedCamera(const core::PatchGrid& grid) {
    render::OrbitCamera camera;
    camera.viewportSize = {kWidth, kHeight};
    camera.fit(grid.controls(), 0.88);  // as the patch view frames it
    return camera;
}

// Draws `grid` (default camera, framed) into a fresh 4x MSAA target.
Rendered renderGrid(const core::PatchGrid& grid, const render::SurfaceStyle& style = {},
                    render::NetMarks marks = {}, const render::OrbitCamera* camera = nullptr) {
    auto pass = render::SurfacePass::create();
    EXPECT_TRUE(pass) << pass.error().message;
    auto target = render::OffscreenTarget::create(kWidth, kHeight, 4);
    EXPECT_TRUE(target) << target.error().message;
    const render::PatchScene scene = render::buildPatchScene(grid, 12);
    pass->setScene(scene);
    pass->setNet(grid.controls(), grid.rows(), grid.cols());
    Rendered out{{}, camera ? *camera : framedCamera(grid)};
    target->bind();
    pass->draw(out.camera, {kWidth, kHeight, 1.0f, true}, style, marks);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    out.image = target->read();
    return out;
}

core::PatchGrid defaultGrid() {
    auto grid = render::wavePatchGrid(core::PatchType::BSpline, 6, 6);
    EXPECT_TRUE(grid) << grid.error().message;
    return grid.value();
}

std::array<int, 3> rgbAt(const render::Image& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

bool near(std::array<int, 3> a, render::Rgba c, int tolerance) {
    const int e[3] = {int(c.r * 255 + 0.5f), int(c.g * 255 + 0.5f), int(c.b * 255 + 0.5f)};
    for (int i = 0; i < 3; ++i)
        if (std::abs(a[i] - e[i]) > tolerance) return false;
    return true;
}

// Blue dominates on the front (du x dv) side, red on the warm back side.
bool looksFront(std::array<int, 3> c) { return c[2] > c[0] + 30 && c[2] > 60; }
bool looksBack(std::array<int, 3> c) { return c[0] > c[2] + 30 && c[0] > 60; }

TEST_F(GlTest, DefaultPatchMatchesItsGolden) {
    const core::PatchGrid grid = defaultGrid();
    const Rendered r = renderGrid(grid);
    EXPECT_TRUE(testing::matchesGolden("patch", "default", r.image));

    // Around the surface point p(1.5, 1.5) (the middle of the domain) the front colour shows, but
    // for the lines of the net and the isolines drawn over it...
    const auto mid = r.camera.project(grid.point(1.5, 1.5));
    ASSERT_TRUE(mid);
    int front = 0;
    for (int dy = -4; dy <= 4; ++dy)
        for (int dx = -4; dx <= 4; ++dx)
            front += looksFront(rgbAt(r.image, int(mid->pixel.x) + dx, int(mid->pixel.y) + dy));
    EXPECT_GT(front, 81 / 2);
    // ...and the corners are the plain background.
    const render::Rgba bg = render::SurfaceStyle{}.background;
    for (auto [x, y] : {std::pair{1, 1}, {kWidth - 2, 1}, {1, kHeight - 2}, {kWidth - 2, kHeight - 2}})
        EXPECT_TRUE(near(rgbAt(r.image, x, y), bg, 0)) << "corner " << x << "," << y;
}

TEST_F(GlTest, BezierPatchMatchesItsGoldenAndPassesThroughItsCorners) {
    auto grid = render::wavePatchGrid(core::PatchType::Bezier, 7, 7);  // 2 x 2 Bézier patches
    ASSERT_TRUE(grid) << grid.error().message;
    const Rendered r = renderGrid(*grid);
    EXPECT_TRUE(testing::matchesGolden("patch", "bezier", r.image));
    // A Bézier patch interpolates its corner controls: with the net hidden, the pixel under each
    // corner (a step inside) is surface.
    render::SurfaceStyle style;
    style.showNet = false;
    style.showFloor = false;
    const Rendered bare = renderGrid(*grid, style);
    for (auto [row, col] : {std::pair{0, 0}, {0, 6}, {6, 0}, {6, 6}, {3, 3}}) {
        const core::Vec3d p = grid->control(row, col);
        EXPECT_LT(glm::length(grid->point(col / 3.0, row / 3.0) - p), 1e-12);
        const auto towardsMiddle = bare.camera.project(grid->point(1.0 + (col / 3.0 - 1.0) * 0.97,
                                                                   1.0 + (row / 3.0 - 1.0) * 0.97));
        ASSERT_TRUE(towardsMiddle);
        const auto c = rgbAt(bare.image, int(towardsMiddle->pixel.x), int(towardsMiddle->pixel.y));
        EXPECT_FALSE(near(c, style.background, 6)) << "corner " << row << "," << col;
    }
}

TEST_F(GlTest, HiDpiDoublesThePixelsNotTheScene) {
    // The same view at pixel scale 2 into a target twice the size: a marker covers four times
    // the pixels, and the surface lands at the doubled positions.
    const core::PatchGrid grid = defaultGrid();
    auto pass = render::SurfacePass::create();
    ASSERT_TRUE(pass) << pass.error().message;
    pass->setScene(render::buildPatchScene(grid, 12));
    pass->setNet(grid.controls(), grid.rows(), grid.cols());
    const render::OrbitCamera camera = framedCamera(grid);  // logical 480 x 360
    std::array<render::Image, 2> images;
    for (int scale : {1, 2}) {
        auto target = render::OffscreenTarget::create(kWidth * scale, kHeight * scale, 4);
        ASSERT_TRUE(target) << target.error().message;
        pass->draw(camera, {kWidth * scale, kHeight * scale, float(scale), true}, {}, {});
        images[scale - 1] = target->read();
    }
    const render::Rgba bg = render::SurfaceStyle{}.background;
    const auto countNonBackground = [&](const render::Image& image) {
        std::size_t n = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) n += !near(rgbAt(image, x, y), bg, 3);
        return n;
    };
    const double ratio = double(countNonBackground(images[1])) / double(countNonBackground(images[0]));
    EXPECT_NEAR(ratio, 4.0, 0.4);
    const auto mid = camera.project(grid.point(1.5, 1.5));
    ASSERT_TRUE(mid);
    int front = 0;
    for (int dy = -4; dy <= 4; ++dy)
        for (int dx = -4; dx <= 4; ++dx)
            front += looksFront(rgbAt(images[1], int(2 * mid->pixel.x) + dx, int(2 * mid->pixel.y) + dy));
    EXPECT_GT(front, 81 / 2);
}

TEST_F(GlTest, SurfaceCoversThePixelsItProjectsTo) {
    const core::PatchGrid grid = defaultGrid();
    render::SurfaceStyle style;
    style.showNet = false;
    style.showIsolines = false;
    style.showFloor = false;
    const Rendered r = renderGrid(grid, style);
    // Sample the surface at parameters away from isolines; each lands on a lit, non-background pixel.
    int covered = 0, samples = 0;
    for (double u = 0.2; u < 3.0; u += 0.55)
        for (double v = 0.2; v < 3.0; v += 0.55) {
            const auto s = r.camera.project(grid.point(u, v));
            ASSERT_TRUE(s);
            // The flat facets stand a fraction of a pixel off the true surface at a silhouette:
            // the pixel or one of its neighbours must be covered.
            bool hit = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    hit = hit || !near(rgbAt(r.image, int(s->pixel.x) + dx, int(s->pixel.y) + dy),
                                       style.background, 6);
            ++samples;
            covered += hit;
            EXPECT_TRUE(hit) << "p(" << u << ", " << v << ") at " << s->pixel.x << "," << s->pixel.y;
        }
    EXPECT_EQ(covered, samples);
    // Nothing is drawn far outside the framed sphere.
    EXPECT_TRUE(near(rgbAt(r.image, 3, kHeight / 2), style.background, 0));
}

TEST_F(GlTest, FrontAndBackSidesGetTheirOwnColours) {
    // A flat 4x4 B-spline grid in z = 0: du x dv is +z, so from above we see the front, from
    // below the back.
    std::vector<core::Vec3d> controls;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) controls.emplace_back(c - 1.5, r - 1.5, 0.0);
    auto grid = core::makePatchGrid(core::PatchType::BSpline, 4, 4, controls);
    ASSERT_TRUE(grid) << grid.error().message;
    render::SurfaceStyle style;
    style.showNet = false;
    style.showFloor = false;
    style.showIsolines = false;
    render::OrbitCamera camera;
    camera.viewportSize = {kWidth, kHeight};
    camera.distance = 3.0;
    camera.pitch = glm::radians(50.0);
    const auto above = rgbAt(renderGrid(*grid, style, {}, &camera).image, kWidth / 2, kHeight / 2);
    EXPECT_TRUE(looksFront(above)) << above[0] << "," << above[1] << "," << above[2];
    camera.pitch = glm::radians(-50.0);
    const auto below = rgbAt(renderGrid(*grid, style, {}, &camera).image, kWidth / 2, kHeight / 2);
    EXPECT_TRUE(looksBack(below)) << below[0] << "," << below[1] << "," << below[2];
}

TEST_F(GlTest, MarkersShowHoverAndSelectionAndHiddenOnesAreFaint) {
    const core::PatchGrid grid = defaultGrid();
    render::SurfaceStyle style;
    style.showFloor = false;
    const render::NetMarks marks{.hovered = 2, .selected = 8};  // near the camera, in sight
    const Rendered r = renderGrid(grid, style, marks);
    const auto at = [&](int index) {
        const auto s = r.camera.project(grid.controls()[static_cast<std::size_t>(index)]);
        EXPECT_TRUE(s);
        return rgbAt(r.image, int(s->pixel.x), int(s->pixel.y));
    };
    // Selected: the amber fill; hovered: white.
    const auto selected = at(marks.selected);
    const auto hovered = at(marks.hovered);
    EXPECT_GT(selected[0], selected[2] + 40) << selected[0] << "," << selected[1] << "," << selected[2];
    EXPECT_GT(hovered[0] + hovered[1] + hovered[2], 3 * 120);
    // Some control lies under the surface as seen from the default camera: x-ray makes it fainter
    // than one in front, but it still differs from the surface colour around it.
    int brightest = 0, faintest = 255 * 3;
    for (int i = 0; i < grid.rows() * grid.cols(); ++i) {
        if (i == marks.hovered || i == marks.selected) continue;
        const auto c = at(i);
        brightest = std::max(brightest, c[0] + c[1] + c[2]);
        faintest = std::min(faintest, c[0] + c[1] + c[2]);
    }
    EXPECT_GT(brightest, 3 * 200);
    EXPECT_LT(faintest, 3 * 180);
}

TEST_F(GlTest, TextureTargetResolvesIntoATexture) {
    auto target = render::TextureTarget::create(64, 48, 4);
    ASSERT_TRUE(target) << target.error().message;
    target->bind();
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    target->resolve();
    std::vector<std::uint8_t> pixels(64 * 48 * 4);
    glBindTexture(GL_TEXTURE_2D, target->texture());
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    EXPECT_EQ(pixels[0], 51);
    EXPECT_EQ(pixels[1], 102);
    EXPECT_EQ(pixels[2], 153);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GlTest, UploadsAreCountedAndShrinkingReusesStorage) {
    auto pass = render::SurfacePass::create();
    ASSERT_TRUE(pass) << pass.error().message;
    const core::PatchGrid grid = defaultGrid();
    pass->setScene(render::buildPatchScene(grid, 8));
    pass->setNet(grid.controls(), grid.rows(), grid.cols());
    EXPECT_EQ(pass->triangleCount(), 2u * 24u * 24u);  // 3x3 patches at 8x8 quads each
    EXPECT_EQ(pass->netPointCount(), 36u);
    EXPECT_EQ(pass->segmentCount(render::SurfaceLines::PatchBorders), 2u * 4u * 24u);
    pass->setScene(render::buildPatchScene(grid, 2));
    EXPECT_EQ(pass->triangleCount(), 2u * 6u * 6u);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace curvedit
