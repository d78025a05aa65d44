// The headless GL context: EGL on Mesa's surfaceless platform, no window, no display server.
// Tests, `curvedit render` and CI draw into an offscreen framebuffer through it.
#pragma once
#include "core/result.h"

#include <string>

namespace curvedit::render {

/// An OpenGL 3.3+ core context made current on the creating thread, with no default surface
/// (draw into an OffscreenTarget). Move-only; the destructor releases and terminates EGL.
class HeadlessContext {
public:
    /// Creates and makes current a GL 3.3 core context via EGL_MESA_platform_surfaceless,
    /// EGL_KHR_no_config_context and EGL_KHR_surfaceless_context. Every missing piece comes back
    /// as an Error naming it (e.g. no libEGL, no Mesa surfaceless platform, GL below 3.3).
    static core::Result<HeadlessContext> create();

    HeadlessContext(HeadlessContext&& other) noexcept;
    HeadlessContext& operator=(HeadlessContext&& other) noexcept;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    ~HeadlessContext();

    /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string renderer() const;
    /// GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6".
    std::string version() const;

private:
    HeadlessContext(void* display, void* context) : m_display(display), m_context(context) {}
    void release();

    // EGLDisplay and EGLContext are opaque pointers; kept as void* so this header needs no EGL.
    void* m_display = nullptr;
    void* m_context = nullptr;
};

}  // namespace curvedit::render
