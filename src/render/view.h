// What one frame looks through: the camera (logical pixels) and the framebuffer it lands in
// (device pixels, HiDPI scale). Pure math; the passes turn it into shader uniforms.
#pragma once
#include "render/camera.h"

#include <array>
#include <cmath>

namespace curvedit::render {

struct View {
    Camera2D camera;
    double pixelScale = 1.0;     ///< framebuffer pixels per logical pixel (2 on a HiDPI screen)
    int framebufferWidth = 1;    ///< the whole framebuffer, device pixels
    int framebufferHeight = 1;
    /// The document point that vertex coordinates are relative to: float32 vertices keep their
    /// precision near it (core::TessellatedCurve::origin; the canvas puts it near the document).
    core::Vec2 vertexOrigin{0.0, 0.0};

    /// Framebuffer coordinates (device pixels, origin bottom-left, y up as in GL) of a document
    /// point. Document y is up too, so this map is a uniform scale plus a shift.
    core::Vec2 worldToFramebuffer(core::Vec2 world) const {
        const core::Vec2 s = camera.worldToScreen(world) * pixelScale;
        return {s.x, framebufferHeight - s.y};
    }
    /// Device pixels per document unit.
    double framebufferZoom() const { return camera.zoom * pixelScale; }
    /// Document-unit tolerance for tessellating so that the error is `pixels` device pixels on
    /// screen (issue: 0.25 px), whatever the zoom and HiDPI scale.
    double tessellationTolerance(double pixels = 0.25) const { return pixels / framebufferZoom(); }
    /// Framebuffer position of the camera centre (where document point camera.center lands).
    core::Vec2 centerOnFramebuffer() const { return worldToFramebuffer(camera.center); }

    /// The canvas rectangle in framebuffer pixels, {x, y, width, height}, bottom-left origin,
    /// rounded to whole pixels (for glViewport and glScissor).
    std::array<int, 4> viewportRect() const {
        const double x0 = std::round(camera.viewportOrigin.x * pixelScale);
        const double x1 = std::round((camera.viewportOrigin.x + camera.viewportSize.x) * pixelScale);
        const double yTop = std::round(camera.viewportOrigin.y * pixelScale);
        const double yBottom =
            std::round((camera.viewportOrigin.y + camera.viewportSize.y) * pixelScale);
        return {static_cast<int>(x0), static_cast<int>(framebufferHeight - yBottom),
                static_cast<int>(x1 - x0), static_cast<int>(yBottom - yTop)};
    }
};

/// A view whose canvas is the whole framebuffer of width x height device pixels.
inline View fullView(core::Vec2 center, double zoom, int width, int height, double pixelScale = 1.0) {
    View v;
    v.pixelScale = pixelScale;
    v.framebufferWidth = width;
    v.framebufferHeight = height;
    v.camera.center = center;
    v.camera.zoom = zoom;
    v.camera.viewportOrigin = {0.0, 0.0};
    v.camera.viewportSize = {width / pixelScale, height / pixelScale};
    return v;
}

}  // namespace curvedit::render
