// The 2D camera: document units (y up) <-> screen pixels (y down, origin at the window's top-left,
// as GLFW and ImGui report the mouse). Pure math, no GL: the ui uses it for picking and zooming.
#pragma once
#include "core/vec.h"

#include <glm/common.hpp>

#include <algorithm>

namespace curvedit::render {

/// Looks at `center` with `zoom` screen pixels per document unit, through a viewport rectangle
/// given in logical screen pixels (the canvas, which need not fill the window).
struct Camera2D {
    core::Vec2 center{0.0, 0.0};      ///< document point shown at the viewport's centre
    double zoom = 1.0;                ///< logical pixels per document unit (> 0)
    core::Vec2 viewportOrigin{0, 0};  ///< top-left corner of the canvas, logical pixels
    core::Vec2 viewportSize{1, 1};    ///< canvas width and height, logical pixels

    // Zoom is clamped so that the round trip world->screen->world stays meaningful in double.
    static constexpr double kMinZoom = 1e-6;
    static constexpr double kMaxZoom = 1e6;
    /// This view's own upper limit, at most kMaxZoom: the editor lowers it to where float32
    /// vertices of the document's coordinates still land within a fraction of a pixel.
    double maxZoom = kMaxZoom;

    core::Vec2 viewportCenter() const { return viewportOrigin + 0.5 * viewportSize; }
    /// z within [kMinZoom, maxZoom] (a maxZoom below kMinZoom counts as kMinZoom).
    double limited(double z) const { return std::clamp(z, kMinZoom, std::max(kMinZoom, maxZoom)); }

    core::Vec2 worldToScreen(core::Vec2 world) const {
        const core::Vec2 d = (world - center) * zoom;
        return viewportCenter() + core::Vec2(d.x, -d.y);
    }
    core::Vec2 screenToWorld(core::Vec2 screen) const {
        const core::Vec2 d = screen - viewportCenter();
        return center + core::Vec2(d.x, -d.y) / zoom;
    }
    /// A length in pixels as document units (e.g. a pick radius that is the same at every zoom).
    double pixelsToWorld(double pixels) const { return pixels / zoom; }

    /// Multiplies the zoom by `factor` keeping the document point under `cursor` (screen pixels)
    /// where it is on screen.
    void zoomAbout(core::Vec2 cursor, double factor) {
        const core::Vec2 anchor = screenToWorld(cursor);
        zoom = limited(zoom * factor);
        // Solve worldToScreen(anchor) == cursor for the new centre.
        const core::Vec2 d = cursor - viewportCenter();
        center = anchor - core::Vec2(d.x, -d.y) / zoom;
    }
    /// Moves the view by a screen-space drag of `delta` pixels: the content follows the mouse.
    void panByPixels(core::Vec2 delta) { center -= core::Vec2(delta.x, -delta.y) / zoom; }

    /// Shows the document box [lo, hi] whole, centred, leaving `marginPixels` on every side, or
    /// a fifth of the viewport's smaller side where that is less (a small window's view is not
    /// all margin).
    void fit(core::Vec2 lo, core::Vec2 hi, double marginPixels) {
        center = 0.5 * (lo + hi);
        const core::Vec2 extent = glm::max(hi - lo, core::Vec2(1e-9));
        const double margin = std::min(marginPixels, 0.2 * std::min(viewportSize.x, viewportSize.y));
        const core::Vec2 room = glm::max(viewportSize - 2.0 * margin, core::Vec2(1.0));
        zoom = limited(std::min(room.x / extent.x, room.y / extent.y));
    }
};

}  // namespace curvedit::render
