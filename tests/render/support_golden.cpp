// Test support: golden comparison, diff pictures and UPDATE_GOLDENS, with stb for PNG files.
#include "support_golden.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>


namespace curvedit::testing {
namespace {

namespace fs = std::filesystem;

// The PNG codec comes from Debian's libstb.so.0, opened at run time: the render tests link only
// curvedit_render (tests/CMakeLists.txt), and the linker's --as-needed would drop a library that
// is only weakly referenced. Opening it here works whatever the test links.
struct StbApi {
    decltype(&stbi_load) load = nullptr;
    decltype(&stbi_image_free) imageFree = nullptr;
    decltype(&stbi_write_png) writePng = nullptr;
};

const StbApi* stb() {
    static const StbApi api = [] {
        StbApi a;
        void* lib = dlopen("libstb.so.0", RTLD_NOW | RTLD_LOCAL);
        if (lib == nullptr) return a;
        a.load = reinterpret_cast<decltype(&stbi_load)>(dlsym(lib, "stbi_load"));
        a.imageFree = reinterpret_cast<decltype(&stbi_image_free)>(dlsym(lib, "stbi_image_free"));
        a.writePng = reinterpret_cast<decltype(&stbi_write_png)>(dlsym(lib, "stbi_write_png"));
        return a;
    }();
    return api.load && api.imageFree && api.writePng ? &api : nullptr;
}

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
    if (stb() == nullptr) return false;
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stb()->load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) return false;
    out.width = w;
    out.height = h;
    out.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
    stb()->imageFree(data);
    return true;
}

bool writePng(const std::string& path, const render::Image& image) {
    if (stb() == nullptr) return false;
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    return stb()->writePng(path.c_str(), image.width, image.height, 4, image.rgba.data(),
                          image.width * 4) != 0;
}

::testing::AssertionResult matchesGolden(const std::string& suite, const std::string& name,
                                         const render::Image& image) {
    if (stb() == nullptr)
        return ::testing::AssertionFailure()
               << "cannot load libstb.so.0 (Debian package libstb0) to read and write PNG files";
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
