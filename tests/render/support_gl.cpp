// Test support: one context per process, created on first use and kept until the process ends
// (ctest runs each test in its own process, so this is one context per test there).
#include "support_gl.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdio>
#include <cstdlib>
#include <optional>

namespace curvedit::testing {
namespace {

std::optional<render::HeadlessContext> g_context;
std::string g_failure;

// Marks every loaded shared object (Mesa's EGL vendor, its DRI driver, LLVM) as never to be
// unloaded. When the context is torn down at exit, Mesa would otherwise dlclose its driver, and
// LeakSanitizer (the ASan build) then reports the driver's last allocations as leaks it cannot
// attribute to any module. Keeping the context alive instead leaves llvmpipe's threads running,
// which makes LeakSanitizer fail now and then.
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

void GlTest::SetUp() {
    if (!g_context && g_failure.empty()) {
        // Mesa reads these when the display is initialised, so they must come first.
        setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
        setenv("GALLIUM_DRIVER", "llvmpipe", 1);
        auto created = render::HeadlessContext::create();
        if (!created) {
            g_failure = created.error().message;
        } else {
            g_context.emplace(std::move(created).value());
            pinLoadedLibraries();
            const std::string renderer = g_context->renderer();
            if (renderer.find("llvmpipe") == std::string::npos)
                g_failure = "GL_RENDERER is \"" + renderer +
                            "\", not llvmpipe: pixel goldens are only valid on llvmpipe";
        }
    }
    ASSERT_TRUE(g_failure.empty()) << g_failure;
}

render::HeadlessContext& GlTest::context() { return *g_context; }

void RendererTest::SetUp() {
    GlTest::SetUp();
    if (HasFatalFailure()) return;
    auto created = render::Renderer::create();
    ASSERT_TRUE(created) << created.error().message;
    m_renderer.emplace(std::move(created).value());
}

void RendererTest::TearDown() {
    m_target.reset();
    m_renderer.reset();
}

render::OffscreenTarget& RendererTest::target(int width, int height) {
    if (!m_target || m_target->width() != width || m_target->height() != height) {
        m_target.reset();
        auto created = render::OffscreenTarget::create(width, height, 4);
        // Without GL objects nothing below can run; stop the test here, loudly.
        if (!created) {
            std::fprintf(stderr, "cannot make an offscreen target: %s\n",
                         created.error().message.c_str());
            std::abort();
        }
        m_target.emplace(std::move(created).value());
    }
    m_target->bind();
    return *m_target;
}

}  // namespace curvedit::testing
