// The pan cursor's picture: a four-way arrow, white outlined in black, symmetric about its hot
// spot in the middle, at whole pixels per unit of the content scale.
#include "ui/move_cursor.h"

#include <gtest/gtest.h>

#include <array>

namespace curvedit::testing {
namespace {

enum class Px { Clear, White, Black, Other };

Px at(const ui::CursorImage& c, int x, int y) {
    const std::uint8_t* p = &c.rgba[static_cast<std::size_t>(y * c.size + x) * 4];
    if (p[3] == 0) return Px::Clear;
    if (p[3] == 255 && p[0] == 255 && p[1] == 255 && p[2] == 255) return Px::White;
    if (p[3] == 255 && p[0] == 0 && p[1] == 0 && p[2] == 0) return Px::Black;
    return Px::Other;
}

TEST(MoveCursor, AFourWayArrowOutlinedInBlackAboutItsMiddle) {
    for (const float scale : {1.0f, 2.0f, 1.4f, 9.0f}) {
        const ui::CursorImage c = ui::moveCursorImage(scale);
        const int unit = scale > 4.0f ? 4 : static_cast<int>(scale + 0.5f);
        ASSERT_EQ(c.size, 21 * unit) << scale;
        ASSERT_EQ(c.hot, c.size / 2);
        ASSERT_EQ(c.rgba.size(), static_cast<std::size_t>(c.size * c.size * 4));
        const int n = c.size - 1, m = c.hot;
        EXPECT_EQ(at(c, m, m), Px::White) << "the hot spot is on the figure";
        int white = 0;
        for (int y = 0; y < c.size; ++y) {
            for (int x = 0; x < c.size; ++x) {
                const Px p = at(c, x, y);
                ASSERT_NE(p, Px::Other) << x << ", " << y;
                // Symmetric in both axes and the diagonal: the same in every direction.
                EXPECT_EQ(p, at(c, n - x, y));
                EXPECT_EQ(p, at(c, x, n - y));
                EXPECT_EQ(p, at(c, y, x));
                if (p != Px::White) continue;
                ++white;
                // No white pixel touches the clear ground or the picture's edge: the outline is
                // whole.
                ASSERT_TRUE(x > 0 && y > 0 && x < n && y < n) << x << ", " << y;
                for (const auto& [dx, dy] : std::array<std::pair<int, int>, 4>{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}})
                    EXPECT_NE(at(c, x + dx, y + dy), Px::Clear) << x << ", " << y;
            }
        }
        // The arms reach out to the tips, near the edges; the corners stay clear.
        EXPECT_EQ(at(c, m, 2 * unit), Px::White) << "the up arrow's tip";
        EXPECT_EQ(at(c, 2 * unit, m), Px::White) << "the left arrow's tip";
        EXPECT_EQ(at(c, 3 * unit, 3 * unit), Px::Clear);
        EXPECT_EQ(at(c, m - 5 * unit, m - 5 * unit), Px::Clear) << "between the arms";
        EXPECT_GT(white, 60 * unit * unit);
        EXPECT_LT(white, 140 * unit * unit);
    }
}

}  // namespace
}  // namespace curvedit::testing
