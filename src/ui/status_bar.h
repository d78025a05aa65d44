// The status bar along the bottom: cursor position in document units, the selected curve's type
// and segment count, the tessellation tolerance, the tessellation view's chord counts of both
// methods while it is on, and the latest message (errors in red).
#pragma once
#include "ui/item_locator.h"
#include "core/vec.h"

#include <cstddef>
#include <optional>
#include <string>

namespace curvedit::ui {

struct StatusInfo {
    std::optional<core::Vec2> cursor;  ///< document units, when the mouse is over the canvas
    std::string curveType;             ///< "" when no curve is selected
    std::size_t segments = 0;          ///< segments of the selected curve
    std::size_t chords = 0;            ///< chords of its tessellation
    double tolerance = 0.0;            ///< document units
    double zoom = 1.0;                 ///< pixels per unit
    /// The Lecture tessellation view (when on): its tolerance and the chords of each method.
    struct Tessellation {
        float tolerancePx = 0.0f;
        std::size_t adaptive = 0, uniform = 0;
        bool uniformShown = false;
    };
    std::optional<Tessellation> tessellation;
    std::string message;
    bool messageIsError = false;
};

/// Draws the bar as a window docked at the bottom of the viewport; returns its height.
float drawStatusBar(const StatusInfo& info, ItemLocator& locator);

}  // namespace curvedit::ui
