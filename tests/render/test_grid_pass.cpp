// GridPass: crisp one-pixel lines at the spacing gridSpacing() picks, also far from the origin
// and at HiDPI scale (views here keep the axes out of sight; the scene test checks them).
#include "support_gl.h"
#include "support_pixels.h"

namespace curvedit {
namespace {

using namespace testing;
namespace r = render;

const r::Palette& pal = r::kDarkPalette;

class GridPassTest : public RendererTest {
protected:
    // Draws the grid for a view of 240 x 80 logical pixels and returns row `y` (device pixels),
    // classified: 'b' background, 'm' minor line, 'M' major line, '?' anything else.
    std::string row(core::Vec2 center, double zoom, double scale, int y) {
        const r::View v = r::fullView(center, zoom, static_cast<int>(240 * scale),
                                      static_cast<int>(80 * scale), scale);
        r::OffscreenTarget& t = target(v.framebufferWidth, v.framebufferHeight);
        renderer().beginFrame(v);
        renderer().drawGrid();
        renderer().endFrame();
        const r::Image image = t.read();
        std::string out;
        for (int x = 0; x < image.width; ++x) {
            const auto p = pixelAt(image, x, y);
            out += pixelNear(p, bytesOf(pal.background), 0) ? 'b'
                   : pixelNear(p, bytesOf(pal.gridMinor), 0) ? 'm'
                   : pixelNear(p, bytesOf(pal.gridMajor), 0) ? 'M'
                                                             : '?';
        }
        return out;
    }
};

// Positions of character c in s.
std::vector<int> positions(const std::string& s, char c) {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(s.size()); ++i)
        if (s[i] == c) out.push_back(i);
    return out;
}

TEST_F(GridPassTest, LinesAreCrispAndEvenlySpacedFarFromTheOrigin) {
    // 20 px per unit: minor lines every unit (20 px), major every 5 units (100 px). The row at
    // y = 7 lies between horizontal lines. The centre is far away and not on a grid line.
    const std::string s = row({12345.3, -6789.55}, 20.0, 1.0, 7);
    EXPECT_EQ(positions(s, '?'), std::vector<int>{}) << s;  // nothing half-blended
    const auto minor = positions(s, 'm');
    const auto major = positions(s, 'M');
    ASSERT_EQ(minor.size() + major.size(), 12u) << s;
    ASSERT_EQ(major.size(), 3u) << s;
    std::vector<int> all(minor);
    all.insert(all.end(), major.begin(), major.end());
    std::sort(all.begin(), all.end());
    for (std::size_t i = 1; i < all.size(); ++i) EXPECT_EQ(all[i] - all[i - 1], 20) << s;
    EXPECT_EQ(major[1] - major[0], 100);
    // x = 12345.3 is the centre column 120: the line x = 12345 is 6 px to its left, and
    // 12345 is a multiple of 5, so it is major.
    EXPECT_EQ(major[1], 114) << s;
}

TEST_F(GridPassTest, ScaleTwoKeepsTheSpacingInLogicalPixels) {
    const std::string one = row({100.37, 50.21}, 20.0, 1.0, 7);
    const std::string two = row({100.37, 50.21}, 20.0, 2.0, 14);
    EXPECT_EQ(positions(two, '?'), std::vector<int>{}) << two;
    // Widths are logical pixels too: a 1 px line is two device columns at scale 2.
    const auto m1 = positions(one, 'm'), m2 = positions(two, 'm');
    ASSERT_FALSE(m1.empty());
    EXPECT_EQ(m2.size(), 2 * m1.size());
    EXPECT_EQ(m2[2] - m2[0], 40);  // pairs of columns, 40 device px apart
    EXPECT_EQ(m2[1] - m2[0], 1);
}

TEST_F(GridPassTest, ZoomingOutCoarsensTheGrid) {
    // At 3 px per unit a unit grid would be 3 px apart; gridSpacing picks 5 units (15 px).
    const std::string s = row({1000.5, 1000.5}, 3.0, 1.0, 7);
    auto lines = positions(s, 'm');
    const auto major = positions(s, 'M');
    lines.insert(lines.end(), major.begin(), major.end());
    std::sort(lines.begin(), lines.end());
    ASSERT_GE(lines.size(), 10u) << s;
    for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(lines[i] - lines[i - 1], 15) << s;
}

}  // namespace
}  // namespace curvedit
