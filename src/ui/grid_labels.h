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

/// Labels come at least this far apart (pixels) where the lines allow it: closer, they crowd
/// the edges; much farther (a major line every 290 px at some zooms), a position has to be
/// counted out from the nearest one.
inline constexpr double kLeastLabelSpacing = 50.0;

/// The labels of the grid lines `step` units apart visible in the canvas [lo, hi] (screen
/// pixels, y down). x values sit right of their line, just above the bottom edge; y values
/// above their line, at the left edge. Lines closer than `leastSpacing` pixels, or too close
/// for their labels, are labelled every so many that the labelled step is round (1, 2, 2.5 or
/// 5 times a power of ten), none sits in the corner where the two rows meet, and no two labels
/// overlap.
/// lineHeight: the text's height in pixels.
std::vector<GridLabel> gridLabels(const render::Camera2D& camera, core::Vec2 lo, core::Vec2 hi, double step,
                                  TextWidth width, float lineHeight, double leastSpacing);

/// The canvas's labels: on the renderer's grid (render::gridSpacing's minor lines, so that every
/// label names a line that is drawn), kLeastLabelSpacing apart at least.
std::vector<GridLabel> canvasGridLabels(const render::Camera2D& camera, core::Vec2 lo, core::Vec2 hi, TextWidth width,
                                        float lineHeight);

/// A grid coordinate as its label reads: as many decimals as the step needs, no "-0".
std::string gridValueText(double value, double step);

/// Draws canvasGridLabels over the canvas [lo, hi], in ImGui's background list: above the
/// renderer's picture, below every window, each on a backing of the canvas's colour so that
/// the lines and curves under it do not cross its text. Needs a current ImGui frame.
void drawGridLabels(const render::Camera2D& camera, core::Vec2 lo, core::Vec2 hi);

}  // namespace curvedit::ui
