// A field for one number that shows it briefly and edits it exactly. ImGui's InputDouble edits
// the text it shows, so a field showing "412.3" for 412.3456 edited 412.3: a typed digit or a
// Tab through it lost the rest. Here the field shows formatFieldValue (7 digits) and, once the
// user clicks or tabs into it, holds the exact value (formatNumber), all selected, so typing
// replaces it and the arrow keys edit it whole.
#pragma once

#include <optional>
#include <string>

namespace curvedit::ui {

/// The field `id` (an ImGui label) for `value`, in the next item's width. Returns true, with
/// value set, when an edit ends (Enter, Tab, Shift+Tab, a click elsewhere) with text that reads
/// as another finite number; as in ImGui's InputDouble, "+10", "*2" and "/4" change the value
/// by that, and a typed comma is a decimal point. Escape, an empty field or text that is no
/// number keep the value; for text that is no number, takeUnreadableNumber() then says why.
bool exactNumberField(const char* id, double& value);

/// Why the last field edit that ended with text no number (or, in integerField, no whole
/// number) was not taken, e.g. "\"1e400\" is beyond what a number holds here": once, for the
/// caller to show (the fields keep their value without a word otherwise). nullopt if none.
std::optional<std::string> takeUnreadableNumber();

/// A whole number in the next item's width: the field as exactNumberField (an edit counts when
/// it ends, not at each key: "20" typed is not 2 first), then "-" and "+" buttons that step it
/// at once, laid out as ImGui's InputInt lays them out, all in one group (the last item).
/// Returns true, with value set, on a step or on an edit that ends with another whole number.
/// step, if given: -1 or +1 when a button stepped the value, 0 when it was typed.
bool integerField(const char* id, int& value, int* step = nullptr);

}  // namespace curvedit::ui
