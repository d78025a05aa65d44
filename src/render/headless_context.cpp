// EGL surfaceless context creation through epoxy (which loads libEGL and the GL entry points).
#include "render/headless_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <dlfcn.h>
#include <link.h>

#include <cstdio>
#include <cstring>
#include <utility>

namespace curvedit::render {
namespace {

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        // Whole words only: EGL_KHR_context must not match EGL_KHR_context_flush_control.
        const bool startOk = p == list || p[-1] == ' ';
        const bool endOk = p[n] == ' ' || p[n] == '\0';
        if (startOk && endOk) return true;
    }
    return false;
}

core::Error eglError(const std::string& what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
    return core::makeError("no headless OpenGL: " + what + " (EGL error " + code + ")");
}

// Marks every shared object loaded so far (Mesa's EGL vendor library, its DRI driver, LLVM) as
// never to be unloaded. eglTerminate would otherwise dlclose the driver, and LeakSanitizer (the
// ASan build, tests and `curvedit render` alike) then reports the driver's last allocations as
// leaks it cannot attribute to any module. A process makes one such context; keeping the driver
// mapped until exit costs nothing.
void pinLoadedLibraries() {
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            if (info->dlpi_name != nullptr && info->dlpi_name[0] != '\0')
                dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
}

}  // namespace

core::Result<HeadlessContext> HeadlessContext::create() {
    // epoxy resolves EGL lazily; without libEGL.so.1 it would abort on first use, so ask first.
    if (!epoxy_has_egl()) return core::makeError("no headless OpenGL: libEGL could not be loaded");

    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExts, "EGL_EXT_platform_base") ||
        !hasExtension(clientExts, "EGL_MESA_platform_surfaceless"))
        return core::makeError(
            "no headless OpenGL: EGL lacks EGL_MESA_platform_surfaceless (is Mesa installed?)");

    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) return eglError("eglGetPlatformDisplayEXT(surfaceless) failed");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return eglError("eglInitialize failed");

    // From here on, every failure must terminate the display again.
    auto fail = [display](const std::string& what) {
        core::Error e = eglError(what);
        eglTerminate(display);
        return e;
    };
    const char* displayExts = eglQueryString(display, EGL_EXTENSIONS);
    for (const char* ext : {"EGL_KHR_no_config_context", "EGL_KHR_surfaceless_context",
                            "EGL_KHR_create_context"}) {
        if (!hasExtension(displayExts, ext)) return fail(std::string("EGL display lacks ") + ext);
    }
    if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API) failed");

    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION, 3,
        EGL_CONTEXT_MINOR_VERSION, 3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_NONE,
    };
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) return fail("eglCreateContext(GL 3.3 core) failed");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        return fail("eglMakeCurrent(surfaceless) failed");
    }

    HeadlessContext result(display, context);
    pinLoadedLibraries();
    if (epoxy_gl_version() < 33)
        return core::makeError("no headless OpenGL: context is GL " + result.version() +
                               ", need 3.3 core");
    return result;
}

HeadlessContext::HeadlessContext(HeadlessContext&& other) noexcept
    : m_display(std::exchange(other.m_display, nullptr)),
      m_context(std::exchange(other.m_context, nullptr)) {}

HeadlessContext& HeadlessContext::operator=(HeadlessContext&& other) noexcept {
    if (this != &other) {
        release();
        m_display = std::exchange(other.m_display, nullptr);
        m_context = std::exchange(other.m_context, nullptr);
    }
    return *this;
}

HeadlessContext::~HeadlessContext() { release(); }

void HeadlessContext::release() {
    if (m_display == nullptr) return;
    eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (m_context != nullptr) eglDestroyContext(m_display, m_context);
    eglTerminate(m_display);
    m_display = nullptr;
    m_context = nullptr;
}

std::string HeadlessContext::renderer() const {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "";
}

std::string HeadlessContext::version() const {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return s ? s : "";
}

}  // namespace curvedit::render
