#include "ui/move_cursor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace curvedit::ui {

namespace {

// The white figure, in units of the 21 px picture about its middle: a plus of two shafts 3 px
// thick with an arrowhead 7 px wide at the base and 4 px long at each end, its tips a pixel
// inside the picture so that the outline goes round them. dx, dy >= 0 (the
// figure is symmetric in both axes and in the diagonal).
bool inFigure(double dx, double dy) {
    constexpr double kReach = 9.0, kHead = 4.0, kHalfBase = 3.5, kHalfShaft = 1.5;
    auto arm = [&](double along, double across) {
        if (along > kReach) return false;
        if (along >= kReach - kHead) return across <= kHalfBase * (kReach - along) / kHead;  // the head
        return across <= kHalfShaft;                                                          // the shaft
    };
    return arm(dx, dy) || arm(dy, dx);
}

}  // namespace

CursorImage moveCursorImage(float scale) {
    const int unit = std::clamp(static_cast<int>(std::lround(scale)), 1, 4);
    CursorImage image;
    image.size = 21 * unit;
    image.hot = image.size / 2;
    image.rgba.assign(static_cast<std::size_t>(image.size * image.size) * 4, 0);
    // A pixel is white where its centre is in the figure, black where one of its neighbours'
    // is (within one unit) and it is not: an outline that keeps the arrow readable on any ground.
    auto inside = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= image.size || y >= image.size) return false;
        const double c = 0.5 * (image.size - 1);
        return inFigure(std::abs(x - c) / unit, std::abs(y - c) / unit);
    };
    for (int y = 0; y < image.size; ++y) {
        for (int x = 0; x < image.size; ++x) {
            std::uint8_t* px = &image.rgba[static_cast<std::size_t>(y * image.size + x) * 4];
            bool edge = false;
            for (int ny = -unit; ny <= unit && !edge; ++ny)
                for (int nx = -unit; nx <= unit && !edge; ++nx) edge = inside(x + nx, y + ny);
            if (inside(x, y)) {
                px[0] = px[1] = px[2] = 255, px[3] = 255;
            } else if (edge) {
                px[0] = px[1] = px[2] = 0, px[3] = 255;
            }
        }
    }
    return image;
}

}  // namespace curvedit::ui
