// Test support: the one headless llvmpipe context a test process draws with.
#pragma once
#include "render/headless_context.h"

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

}  // namespace curvedit::testing
