// The picture of the pan cursor, a four-way arrow. ImGui asks for its "resize all" cursor
// while the canvas pans, but GLFW 3.3 (Debian 12's) has no such standard cursor and the ImGui
// backend shows the plain arrow for it: the window makes this one instead (GLFW 3.3 takes
// custom cursors as RGBA pixels).
#pragma once
#include <cstdint>
#include <vector>

namespace curvedit::ui {

struct CursorImage {
    int size = 0;                     ///< width = height, pixels
    int hot = 0;                      ///< the hot spot, at (hot, hot): the middle
    std::vector<std::uint8_t> rgba;   ///< size * size pixels, rows from the top
};

/// A white four-way arrow outlined in black on a transparent ground, 21 px across at scale 1
/// (scale: the display's content scale, 1 to 4, rounded to whole pixels per unit).
CursorImage moveCursorImage(float scale);

}  // namespace curvedit::ui
