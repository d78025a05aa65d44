// The headless EGL context and the offscreen target: version, MSAA, clear colour, readback order.
#include "support_gl.h"

#include "render/offscreen.h"

#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>

namespace curvedit {
namespace {

using testing::GlTest;

TEST_F(GlTest, ContextIsGl33CoreOnLlvmpipe) {
    EXPECT_GE(epoxy_gl_version(), 33);
    EXPECT_TRUE(epoxy_is_desktop_gl());
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT) << "profile mask " << mask;
    EXPECT_NE(context().renderer().find("llvmpipe"), std::string::npos) << context().renderer();
    EXPECT_NE(context().version().find("Core Profile"), std::string::npos) << context().version();
}

TEST_F(GlTest, OffscreenTargetGetsFourSamplesAndClearsToAColour) {
    auto target = render::OffscreenTarget::create(64, 32, 4);
    ASSERT_TRUE(target) << target.error().message;
    EXPECT_EQ(target->samples(), 4);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const render::Image image = target->read();
    ASSERT_EQ(image.width, 64);
    ASSERT_EQ(image.height, 32);
    ASSERT_EQ(image.rgba.size(), 64u * 32u * 4u);
    const std::uint8_t* p = image.pixel(10, 20);
    EXPECT_EQ(p[0], 51);
    EXPECT_EQ(p[1], 102);
    EXPECT_EQ(p[2], 153);
    EXPECT_EQ(p[3], 255);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GlTest, ReadbackRowsStartAtTheTop) {
    for (int samples : {1, 4}) {
        auto target = render::OffscreenTarget::create(16, 8, samples);
        ASSERT_TRUE(target) << target.error().message;
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        // GL's y grows upwards: the top two rows of the picture are GL rows 6 and 7.
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 6, 16, 2);
        glClearColor(1, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        const render::Image image = target->read();
        EXPECT_EQ(image.pixel(3, 0)[0], 255) << "samples " << samples;
        EXPECT_EQ(image.pixel(3, 1)[0], 255) << "samples " << samples;
        EXPECT_EQ(image.pixel(3, 2)[0], 0) << "samples " << samples;
        EXPECT_EQ(image.pixel(3, 7)[0], 0) << "samples " << samples;
    }
}

TEST_F(GlTest, SingleSampleRequestGetsNoMultisampling) {
    auto target = render::OffscreenTarget::create(8, 8, 1);
    ASSERT_TRUE(target) << target.error().message;
    EXPECT_EQ(target->samples(), 1);
}

TEST_F(GlTest, BadSizesAreErrors) {
    auto empty = render::OffscreenTarget::create(0, 10);
    ASSERT_FALSE(empty);
    EXPECT_NE(empty.error().message.find("0x10"), std::string::npos) << empty.error().message;
    auto huge = render::OffscreenTarget::create(1 << 20, 4);
    ASSERT_FALSE(huge);
    EXPECT_NE(huge.error().message.find("GL_MAX_RENDERBUFFER_SIZE"), std::string::npos)
        << huge.error().message;
}

TEST(HeadlessContextDeathTest, NoEglDriverGivesAClearError) {
    // In a fresh process (threadsafe style re-runs this test alone), with glvnd pointed at no
    // vendor, there is no EGL implementation: create() must say so and not crash.
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/none.json", 1);
            setenv("__EGL_VENDOR_LIBRARY_DIRS", "/nonexistent", 1);
            auto created = render::HeadlessContext::create();
            if (created) std::_Exit(3);
            std::fprintf(stderr, "%s\n", created.error().message.c_str());
            std::_Exit(1);
        },
        ::testing::ExitedWithCode(1), "no headless OpenGL: ");
}

}  // namespace
}  // namespace curvedit
