// Coordinates on the canvas's grid: the value of each major line where it meets the canvas's
// bottom edge (x) and left edge (y), so that a position can be read off the picture, not only
// off the status bar's cursor field.
#pragma once
#include "core/vec.h"
#include "render/camera.h"

#include <string>
#include <vector>

namespace curvedit::ui {

struct GridLabel {
    core::Vec2 at{0.0, 0.0};  ///< top-left corner of the text, screen pixels
    std::string text;         ///< the line's coordinate ("-250", "0.5")
    bool vertical = false;    ///< a vertical line's x (along the bottom), else a horizontal line's y
};

/// How wide a label's text is on screen (the font's measure, or a fixed advance in tests).
using TextWidth = float (*)(const std::string&);

/// The labels of the major lines `major` units apart visible in the canvas [lo, hi] (screen
/// pixels, y down). x values sit right of their line, just above the bottom edge; y values
/// above their line, at the left edge. Lines too close for their labels are labelled every
/// 2nd, 5th, 10th, ... (always one of the same round steps), none sits in the corner where the
/// two rows meet, and no two labels overlap. lineHeight: the text's height in pixels.
std::vector<GridLabel> gridLabels(const render::Camera2D& camera, core::Vec2 lo, core::Vec2 hi, double major,
                                  TextWidth width, float lineHeight);

/// A grid coordinate as its label reads: as many decimals as the step needs, no "-0".
std::string gridValueText(double value, double step);

/// Draws the labels of the grid that the renderer draws for this camera (render::gridSpacing's
/// major lines) over the canvas [lo, hi], in ImGui's background list: above the renderer's
/// picture, below every window. Needs a current ImGui frame.
void drawGridLabels(const render::Camera2D& camera, core::Vec2 lo, core::Vec2 hi);

}  // namespace curvedit::ui
