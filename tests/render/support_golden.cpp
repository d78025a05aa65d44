// Test support: golden comparison, diff pictures and UPDATE_GOLDENS, with stb for PNG files.
#include "support_golden.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

// The render tests link libstb only once tests/CMakeLists.txt links curvedit_stb into them.
// Until then these resolve to null and the golden check fails with that message, instead of
// breaking the link of every render test. (ui tests get libstb through curvedit_io already.)
#pragma weak stbi_load
#pragma weak stbi_image_free
#pragma weak stbi_write_png

namespace curvedit::testing {
namespace {

namespace fs = std::filesystem;

bool haveStb() { return &stbi_load != nullptr && &stbi_write_png != nullptr; }

bool updateRequested() {
    const char* v = std::getenv("UPDATE_GOLDENS");
    return v != nullptr && std::string(v) == "1";
}

}  // namespace

ImageDifference compareImages(const render::Image& expected, const render::Image& actual,
                              int tolerance) {
    ImageDifference d;
    d.diff.width = actual.width;
    d.diff.height = actual.height;
    d.diff.rgba.assign(actual.rgba.size(), 0);
    const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        int worst = 0;
        for (std::size_t c = 0; c < 4; ++c) {
            const int delta = std::abs(int(expected.rgba[4 * i + c]) - int(actual.rgba[4 * i + c]));
            worst = std::max(worst, delta);
            if (c < 3) d.diff.rgba[4 * i + c] = static_cast<std::uint8_t>(std::min(255, delta * 16));
        }
        d.diff.rgba[4 * i + 3] = 255;
        d.largestDelta = std::max(d.largestDelta, worst);
        if (worst > tolerance) {
            ++d.pixelsOver;
            d.diff.rgba[4 * i + 0] = 255;
            d.diff.rgba[4 * i + 1] = 0;
            d.diff.rgba[4 * i + 2] = 0;
        }
    }
    return d;
}

bool readPng(const std::string& path, render::Image& out) {
    if (!haveStb()) return false;
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) return false;
    out.width = w;
    out.height = h;
    out.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(data);
    return true;
}

bool writePng(const std::string& path, const render::Image& image) {
    if (!haveStb()) return false;
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    return stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(),
                          image.width * 4) != 0;
}

::testing::AssertionResult matchesGolden(const std::string& suite, const std::string& name,
                                         const render::Image& image) {
    if (!haveStb())
        return ::testing::AssertionFailure()
               << "PNG support (libstb) is not linked into this test: tests/CMakeLists.txt must "
                  "link curvedit_stb into the render tests";
    const std::string relative = "tests/golden/" + suite + "/" + name + ".png";
    const std::string goldenPath = std::string(CURVEDIT_SOURCE_DIR) + "/" + relative;
    const fs::path outDir = fs::path(CURVEDIT_BINARY_DIR) / "golden_output" / suite / name;
    std::error_code ec;
    fs::remove_all(outDir, ec);  // stale pictures from an earlier failure would mislead

    render::Image golden;
    std::string problem;
    if (!readPng(goldenPath, golden)) {
        problem = "golden " + relative + " is missing or unreadable";
    } else if (golden.width != image.width || golden.height != image.height) {
        problem = "golden " + relative + " is " + std::to_string(golden.width) + "x" +
                  std::to_string(golden.height) + ", the picture is " +
                  std::to_string(image.width) + "x" + std::to_string(image.height);
    } else {
        const ImageDifference d = compareImages(golden, image);
        if (d.pixelsOver == 0) return ::testing::AssertionSuccess();
        problem = "golden " + relative + ": " + std::to_string(d.pixelsOver) + " of " +
                  std::to_string(image.width * image.height) + " pixels differ by more than " +
                  std::to_string(kGoldenTolerance) + " (largest delta " +
                  std::to_string(d.largestDelta) + ")";
        writePng((outDir / "diff.png").string(), d.diff);
    }

    if (updateRequested()) {
        if (!writePng(goldenPath, image))
            return ::testing::AssertionFailure() << problem << "; cannot write " << goldenPath;
        std::cout << "[ UPDATED  ] " << problem << " -> rewrote " << relative << "\n";
        return ::testing::AssertionSuccess();
    }
    writePng((outDir / "actual.png").string(), image);
    return ::testing::AssertionFailure()
           << problem << "; wrote " << (outDir / "actual.png").string()
           << (fs::exists(outDir / "diff.png") ? " and " + (outDir / "diff.png").string() : "")
           << " (UPDATE_GOLDENS=1 rewrites failing goldens)";
}

}  // namespace curvedit::testing
