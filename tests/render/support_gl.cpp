// Test support: one context per process, created on first use and kept until the process ends
// (ctest runs each test in its own process, so this is one context per test there).
#include "support_gl.h"

#include <cstdio>
#include <cstdlib>
#include <optional>

namespace curvedit::testing {
namespace {

std::optional<render::HeadlessContext> g_context;
std::string g_failure;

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
