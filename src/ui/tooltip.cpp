#include "ui/tooltip.h"

#include <algorithm>
#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <string>

namespace curvedit::ui {

float tooltipWrapWidth(float windowWidth) { return std::clamp(windowWidth * 0.8f, 120.0f, 800.0f); }

std::string reflowedForWrapping(std::string text) {
    // Only a line that goes on in lower case goes on the same sentence: a capital after a line
    // without a full stop is as often a new line of its own ("got 4\nLecture > ...").
    for (std::size_t i = 1; i + 1 < text.size(); ++i) {
        if (text[i] != '\n' || text[i - 1] == '\n') continue;
        if (std::islower(static_cast<unsigned char>(text[i + 1]))) text[i] = ' ';
    }
    return text;
}

void tooltip(const char* format, ...) {
    va_list args;
    va_start(args, format);
    va_list copy;
    va_copy(copy, args);
    const int length = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    std::string text(static_cast<std::size_t>(std::max(length, 0)), '\0');
    if (length > 0) std::vsnprintf(text.data(), text.size() + 1, format, args);
    va_end(args);

    const float wrap = tooltipWrapWidth(ImGui::GetMainViewport()->Size.x);
    const float padding = ImGui::GetStyle().WindowPadding.x;
    ImGui::BeginTooltip();
    if (ImGui::CalcTextSize(text.c_str()).x <= wrap - padding) {
        ImGui::TextUnformatted(text.c_str());  // fits: as written, lines broken by hand kept
    } else {
        // In the tooltip's own coordinates (its text starts a padding in from its left edge).
        ImGui::PushTextWrapPos(wrap);
        ImGui::TextUnformatted(reflowedForWrapping(std::move(text)).c_str());
        ImGui::PopTextWrapPos();
    }
    ImGui::EndTooltip();
}

}  // namespace curvedit::ui
