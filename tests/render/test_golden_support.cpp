// The golden comparison itself: the tolerance is 2 steps with no pixel over, a moved pixel
// fails with its count and delta, failures leave actual.png and diff.png, a missing golden fails.
#include "support_golden.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace curvedit {
namespace {

using namespace testing;
namespace fs = std::filesystem;

// An 8 x 8 picture: a diagonal gradient with one white pixel at (5, 2).
render::Image checker() {
    render::Image image{8, 8, std::vector<std::uint8_t>(8 * 8 * 4)};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* p = image.rgba.data() + (y * 8 + x) * 4;
            p[0] = static_cast<std::uint8_t>(30 * x);
            p[1] = static_cast<std::uint8_t>(30 * y);
            p[2] = 90;
            p[3] = 255;
        }
    std::uint8_t* white = image.rgba.data() + (2 * 8 + 5) * 4;
    white[0] = white[1] = white[2] = 255;
    return image;
}

class GoldenSupport : public ::testing::Test {
protected:
    void SetUp() override { unsetenv("UPDATE_GOLDENS"); }
};

TEST_F(GoldenSupport, TwoStepsPassThreeFail) {
    const render::Image a = checker();
    render::Image b = a;
    b.rgba[(3 * 8 + 3) * 4 + 1] += 2;
    ImageDifference d = compareImages(a, b);
    EXPECT_EQ(d.pixelsOver, 0u);
    EXPECT_EQ(d.largestDelta, 2);
    b.rgba[(3 * 8 + 3) * 4 + 1] += 1;
    b.rgba[(6 * 8 + 1) * 4 + 3] -= 40;
    d = compareImages(a, b);
    EXPECT_EQ(d.pixelsOver, 2u);
    EXPECT_EQ(d.largestDelta, 40);
    // The diff shows pixels over the tolerance in red, and |delta| x 16 elsewhere.
    const std::uint8_t* over = d.diff.pixel(3, 3);
    EXPECT_EQ((std::array<int, 4>{over[0], over[1], over[2], over[3]}), (std::array<int, 4>{255, 0, 0, 255}));
    const std::uint8_t* same = d.diff.pixel(0, 0);
    EXPECT_EQ((std::array<int, 4>{same[0], same[1], same[2], same[3]}), (std::array<int, 4>{0, 0, 0, 255}));
}

TEST_F(GoldenSupport, TheCommittedGoldenMatchesAndIsNotRewritten) {
    const fs::path golden = fs::path(CURVEDIT_SOURCE_DIR) / "tests/golden/render/golden_selftest.png";
    ASSERT_TRUE(fs::exists(golden)) << golden;
    const auto before = fs::last_write_time(golden);
    setenv("UPDATE_GOLDENS", "1", 1);
    EXPECT_TRUE(matchesGolden("render", "golden_selftest", checker()));
    unsetenv("UPDATE_GOLDENS");
    EXPECT_EQ(fs::last_write_time(golden), before);
}

TEST_F(GoldenSupport, AMovedPixelFailsAndLeavesActualAndDiffPictures) {
    render::Image moved = checker();
    // The white pixel moves one to the right: two pixels differ, by up to 255 - 150 = 105.
    std::copy_n(moved.pixel(4, 2), 4, moved.rgba.begin() + (2 * 8 + 5) * 4);
    moved.rgba[(2 * 8 + 6) * 4 + 0] = moved.rgba[(2 * 8 + 6) * 4 + 1] = moved.rgba[(2 * 8 + 6) * 4 + 2] = 255;
    const auto result = matchesGolden("render", "golden_selftest", moved);
    ASSERT_FALSE(result);
    const std::string message = result.message();
    EXPECT_NE(message.find("2 of 64 pixels differ by more than 2"), std::string::npos) << message;
    EXPECT_NE(message.find("largest delta 195"), std::string::npos) << message;
    const fs::path out = fs::path(CURVEDIT_BINARY_DIR) / "golden_output/render/golden_selftest";
    render::Image actual, diff;
    ASSERT_TRUE(readPng((out / "actual.png").string(), actual));
    ASSERT_TRUE(readPng((out / "diff.png").string(), diff));
    EXPECT_EQ(actual.rgba, moved.rgba);
    EXPECT_EQ(diff.pixel(6, 2)[0], 255);
    EXPECT_EQ(diff.pixel(6, 2)[1], 0);
    // A later pass clears the stale pictures.
    EXPECT_TRUE(matchesGolden("render", "golden_selftest", checker()));
    EXPECT_FALSE(fs::exists(out / "actual.png"));
}

TEST_F(GoldenSupport, AMissingGoldenFails) {
    const auto result = matchesGolden("render", "no_such_golden", checker());
    ASSERT_FALSE(result);
    EXPECT_NE(std::string(result.message()).find("missing"), std::string::npos) << result.message();
    EXPECT_FALSE(fs::exists(fs::path(CURVEDIT_SOURCE_DIR) / "tests/golden/render/no_such_golden.png"));
}

TEST_F(GoldenSupport, ADifferentSizeFails) {
    render::Image small{4, 4, std::vector<std::uint8_t>(64, 0)};
    const auto result = matchesGolden("render", "golden_selftest", small);
    ASSERT_FALSE(result);
    EXPECT_NE(std::string(result.message()).find("is 8x8, the picture is 4x4"), std::string::npos)
        << result.message();
}

}  // namespace
}  // namespace curvedit
