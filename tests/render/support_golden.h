// Test support: screenshot goldens. Raw RGBA against tests/golden/<suite>/<name>.png, every
// channel of every pixel within 2 steps; on failure actual.png and diff.png go to the build dir.
#pragma once
#include "render/offscreen.h"

#include <gtest/gtest.h>

#include <string>

namespace curvedit::testing {

/// Per-channel steps a pixel may differ by (llvmpipe on older CPU feature sets moved a few
/// pixels by 1 step); one pixel over it fails the comparison.
inline constexpr int kGoldenTolerance = 2;

struct ImageDifference {
    std::size_t pixelsOver = 0;  ///< pixels with some channel off by more than the tolerance
    int largestDelta = 0;        ///< over all channels of all pixels
    render::Image diff;          ///< |delta| x 16 per channel, pixels over the tolerance in red
};

/// Compares two images of the same size (checked by the caller).
ImageDifference compareImages(const render::Image& expected, const render::Image& actual,
                              int tolerance = kGoldenTolerance);

/// Reads a PNG as RGBA8 (false when missing or unreadable).
bool readPng(const std::string& path, render::Image& out);
bool writePng(const std::string& path, const render::Image& image);

/// Compares `image` with tests/golden/<suite>/<name>.png. A missing golden fails. On failure
/// writes <build>/golden_output/<suite>/<name>/{actual,diff}.png and says how many pixels differ
/// and by how much. With UPDATE_GOLDENS=1 a failing or missing golden is rewritten instead (and
/// the check passes, saying so); matching goldens are never touched.
///   EXPECT_TRUE(matchesGolden("render", "scene", image));
::testing::AssertionResult matchesGolden(const std::string& suite, const std::string& name,
                                         const render::Image& image);

}  // namespace curvedit::testing
