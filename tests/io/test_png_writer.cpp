// PNG writing: pixels survive a round trip through the file exactly, rows from the top; bad
// sizes and unwritable paths are errors with messages.
#include "io/png_writer.h"

#include <stb_image.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace curvedit {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> gradient(int w, int h) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = rgba.data() + (y * w + x) * 4;
            p[0] = static_cast<std::uint8_t>(x * 17);
            p[1] = static_cast<std::uint8_t>(y * 40);
            p[2] = static_cast<std::uint8_t>((x * y) % 256);
            p[3] = static_cast<std::uint8_t>(255 - x);
        }
    return rgba;
}

TEST(PngWriter, RoundTripKeepsEveryByteAndRowOrder) {
    const int w = 13, h = 6;
    const auto rgba = gradient(w, h);
    const fs::path path = fs::path(CURVEDIT_BINARY_DIR) / "png_writer_roundtrip.png";
    ASSERT_TRUE(io::writePng(path, w, h, rgba).ok());

    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    const std::string file = bytes.str();
    ASSERT_GT(file.size(), 8u);
    EXPECT_EQ(file.substr(1, 3), "PNG");
    int rw = 0, rh = 0, channels = 0;
    unsigned char* back = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(file.data()),
                                                static_cast<int>(file.size()), &rw, &rh, &channels, 4);
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(rw, w);
    EXPECT_EQ(rh, h);
    EXPECT_TRUE(std::equal(rgba.begin(), rgba.end(), back));  // row 0 of the file is row 0 given
    stbi_image_free(back);
}

TEST(PngWriter, MismatchedSizesAreRefused) {
    const auto rgba = gradient(4, 4);
    auto wrong = io::encodePng(5, 4, rgba);
    ASSERT_FALSE(wrong);
    EXPECT_EQ(wrong.error().message, "cannot encode a 5x4 PNG from 64 bytes: RGBA8 needs 80");
    auto empty = io::encodePng(0, 4, {});
    ASSERT_FALSE(empty);
    EXPECT_NE(empty.error().message.find("at least 1x1"), std::string::npos);
}

TEST(PngWriter, UnwritablePathIsAnErrorNamingIt) {
    const auto rgba = gradient(2, 2);
    auto status = io::writePng("/nonexistent-folder/x.png", 2, 2, rgba);
    ASSERT_FALSE(status);
    EXPECT_NE(status.error().message.find("/nonexistent-folder/x.png"), std::string::npos)
        << status.error().message;
}

}  // namespace
}  // namespace curvedit
