// An offscreen render target: RGBA8 colour with depth-stencil, 4x MSAA when the driver offers it,
// resolved into a single-sample framebuffer for readback as top-down RGBA8 rows.
#pragma once
#include "core/result.h"
#include "render/gl_objects.h"

#include <cstdint>
#include <vector>

namespace curvedit::render {

/// Pixels read back from GL: width*height*4 bytes, RGBA8, row 0 is the top of the picture.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;

    const std::uint8_t* pixel(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
};

class OffscreenTarget {
public:
    /// width, height in framebuffer pixels (>= 1). samples is a request: clamped to GL_MAX_SAMPLES,
    /// and 1 (or less) means no multisampling. Errors carry the framebuffer status.
    static core::Result<OffscreenTarget> create(int width, int height, int samples = 4);
    /// The largest width or height create() accepts in the current context (GL_MAX_RENDERBUFFER_SIZE).
    static int largestSize();

    /// Binds the framebuffer to draw into (both read and draw targets) with a full viewport.
    void bind() const;
    /// Resolves the samples (if any) and reads the picture back; leaves this target bound, with
    /// the scissor test off (a resolving blit is clipped by it).
    Image read() const;

    int width() const { return m_width; }
    int height() const { return m_height; }
    /// The sample count actually granted (1 without MSAA).
    int samples() const { return m_samples; }
    /// The framebuffer that drawing goes to (the multisampled one when there is one).
    GLuint drawFramebuffer() const { return m_msaaFbo ? m_msaaFbo.get() : m_resolveFbo.get(); }

private:
    OffscreenTarget() = default;

    int m_width = 0;
    int m_height = 0;
    int m_samples = 1;
    Framebuffer m_msaaFbo;              // empty when samples == 1
    Renderbuffer m_msaaColor;
    Renderbuffer m_depthStencil;        // multisampled when m_msaaFbo exists
    Framebuffer m_resolveFbo;
    Renderbuffer m_resolveColor;
};

}  // namespace curvedit::render
