// Tooltips that stay inside the window. ImGui sizes a tooltip to its longest line, so a long
// explanation in a small window ran off its edge; these wrap at 80% of the window's width (at
// most 800 px). A text that fits is shown as written; one that must wrap is reflowed first, so
// that lines broken by hand for a wide window do not leave ragged stubs in a narrow one.
#pragma once
#include <imgui.h>

#include <string>

namespace curvedit::ui {

/// ImGui::SetTooltip, wrapped to the window (call it where SetTooltip would be called).
void tooltip(const char* format, ...) IM_FMTARGS(1);

/// The width at which tooltip text wraps in a window of this width.
float tooltipWrapWidth(float windowWidth);

/// text with its hand-made line breaks inside sentences turned into spaces: a break goes where
/// the next line starts in lower case (the sentence goes on), and stays everywhere else (a new
/// sentence or line, a list item, a blank line).
std::string reflowedForWrapping(std::string text);

}  // namespace curvedit::ui
