// Offscreen framebuffer creation, MSAA resolve and readback.
#include "render/offscreen.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

namespace curvedit::render {
namespace {

Renderbuffer makeStorage(GLenum format, int samples, int width, int height) {
    Renderbuffer rb = makeRenderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, rb.get());
    if (samples > 1)
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    else
        glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return rb;
}

// The size goes in the message: an incomplete attachment under the size limit is nearly always
// one the driver could not allocate (16000 x 16000 at 4 samples is 4 GB), and the user can act
// on the size, not on the status code.
core::Status checkComplete(const char* which, int width, int height, int samples) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return core::Ok{};
    char text[200];
    std::snprintf(text, sizeof text,
                  "offscreen %s framebuffer of %d x %d pixels (%d sample%s) could not be made (status 0x%04x%s)",
                  which, width, height, samples, samples == 1 ? "" : "s", status,
                  status == GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT ? ": too large for the driver? try a smaller size" : "");
    return core::makeError(text);
}

}  // namespace

int OffscreenTarget::largestSize() {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    return static_cast<int>(maxSize);
}

core::Result<OffscreenTarget> OffscreenTarget::create(int width, int height, int samples) {
    if (width < 1 || height < 1)
        return core::makeError("offscreen target size " + std::to_string(width) + "x" +
                               std::to_string(height) + " must be at least 1x1");
    GLint maxSize = 0, maxSamples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (width > maxSize || height > maxSize)
        return core::makeError("offscreen target size " + std::to_string(width) + "x" +
                               std::to_string(height) + " exceeds GL_MAX_RENDERBUFFER_SIZE " +
                               std::to_string(maxSize));

    OffscreenTarget t;
    t.m_width = width;
    t.m_height = height;
    t.m_samples = std::clamp(samples, 1, std::max(1, static_cast<int>(maxSamples)));

    t.m_resolveFbo = makeFramebuffer();
    t.m_resolveColor = makeStorage(GL_RGBA8, 1, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, t.m_resolveFbo.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              t.m_resolveColor.get());

    if (t.m_samples > 1) {
        if (auto s = checkComplete("resolve", width, height, 1); !s) return s.error();
        t.m_msaaFbo = makeFramebuffer();
        t.m_msaaColor = makeStorage(GL_RGBA8, t.m_samples, width, height);
        t.m_depthStencil = makeStorage(GL_DEPTH24_STENCIL8, t.m_samples, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, t.m_msaaFbo.get());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  t.m_msaaColor.get());
    } else {
        t.m_depthStencil = makeStorage(GL_DEPTH24_STENCIL8, 1, width, height);
    }
    // The stencil is what FillPass uses to fill a union of polygons exactly once.
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              t.m_depthStencil.get());
    if (auto s = checkComplete(t.m_samples > 1 ? "multisampled" : "colour", width, height, t.m_samples); !s)
        return s.error();
    t.bind();
    return t;
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer());
    glViewport(0, 0, m_width, m_height);
}

Image OffscreenTarget::read() const {
    if (m_msaaFbo) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, m_msaaFbo.get());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolveFbo.get());
        glDisable(GL_SCISSOR_TEST);  // the blit is clipped by the scissor box otherwise
        glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_resolveFbo.get());
    Image image;
    image.width = m_width;
    image.height = m_height;
    const std::size_t rowBytes = static_cast<std::size_t>(m_width) * 4;
    std::vector<std::uint8_t> bottomUp(rowBytes * m_height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    // GL rows start at the bottom; pictures and PNG files start at the top.
    image.rgba.resize(bottomUp.size());
    for (int y = 0; y < m_height; ++y)
        std::memcpy(image.rgba.data() + rowBytes * y, bottomUp.data() + rowBytes * (m_height - 1 - y),
                    rowBytes);
    bind();
    return image;
}

}  // namespace curvedit::render
