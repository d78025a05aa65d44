// Test support: the one headless llvmpipe context a test process draws with.
#pragma once
#include "render/headless_context.h"
#include "render/offscreen.h"
#include "render/renderer.h"

#include <optional>

#include <gtest/gtest.h>

namespace curvedit::testing {

/// Base for tests that touch GL. SetUp forces Mesa's software rasteriser (LIBGL_ALWAYS_SOFTWARE,
/// GALLIUM_DRIVER=llvmpipe) before the first context is made, and fails the test loudly when no
/// context can be made or GL_RENDERER is not llvmpipe: goldens are only valid on llvmpipe.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    static render::HeadlessContext& context();
};

/// A GlTest with a Renderer and an offscreen target, both released before the context.
class RendererTest : public GlTest {
protected:
    void SetUp() override;
    void TearDown() override;
    render::Renderer& renderer() { return *m_renderer; }
    /// A 4x MSAA target of this size, made on first use (and again when the size changes), bound.
    render::OffscreenTarget& target(int width, int height);

private:
    std::optional<render::Renderer> m_renderer;
    std::optional<render::OffscreenTarget> m_target;
};

}  // namespace curvedit::testing
