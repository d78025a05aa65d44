// The status bar along the bottom: cursor position in document units, the selected curve's type
// and segment count, the tessellation tolerance, the tessellation view's chord counts of both
// methods while it is on, and the latest message (errors in red).
//
// A message is what the user must read now, so when the bar is too narrow for everything it
// takes the room of the other fields for as long as it is shown: first of the tolerance and
// zoom, then of the cursor position, then of the curve's summary. Only then is it cut, with all
// of it in a tooltip on hover. The editor shows a notice for a few seconds and an error until
// it is clicked or replaced (editor.h), so the fields come back.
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
    /// The largest |coordinate| on the canvas (its corners), document units: the cursor field is
    /// as wide as its values anywhere in view, so that nothing shifts as the mouse moves.
    double reach = 0.0;
    /// The Lecture tessellation view (when on): its tolerance and the chords of each method.
    struct Tessellation {
        float tolerancePx = 0.0f;
        double toleranceUnits = 0.0;  ///< the same tolerance in document units
        std::size_t adaptive = 0, uniform = 0;
        bool uniformShown = false;
    };
    std::optional<Tessellation> tessellation;
    std::string message;         ///< "" when no message is shown
    bool messageIsError = false;
    float messageAlpha = 1.0f;   ///< below 1 while a notice fades out
};

struct StatusBarResult {
    float height = 0.0f;            ///< of the bar, ImGui units
    bool messageDismissed = false;  ///< the message was clicked
};

/// The cursor field: "x 123.45  y -6.78", with the decimals that tell one pixel from the next at
/// `zoom` px per unit (none at 1 px per unit or less, up to 9), each coordinate as wide as -reach
/// with those decimals and at least 9, so that the field keeps its width as the mouse moves over
/// a view whose coordinates reach `reach`; "-" without a cursor, as wide.
std::string cursorText(const std::optional<core::Vec2>& cursor, double zoom, double reach = 0.0);

/// Draws the bar as a window docked at the bottom of the viewport. Records the items it draws
/// in the locator: Status/Cursor, Status/Curve, Status/Tolerance, Status/Message and, while its
/// tooltip is up, Status/Message in full.
StatusBarResult drawStatusBar(const StatusInfo& info, ItemLocator& locator);

}  // namespace curvedit::ui
