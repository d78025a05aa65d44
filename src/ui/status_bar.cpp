// The status bar window.
#include "ui/status_bar.h"

#include "core/number_format.h"
#include "ui/tooltip.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace curvedit::ui {
namespace {

constexpr float kGap = 24.0f;  // between the bar's fields
const ImVec4 kDrawnColour(0.596f, 0.765f, 0.475f, 1.0f);  // 0x98c379, the tessellation view's drawn line
const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);

// The selected curve's summary: with the tessellation view on, its two methods instead of the
// canvas's own chords (the point is how many more chords uniform steps need for the same
// tolerance), the one drawn in the colour of its line on the canvas.
struct CurveField {
    char head[160] = "";
    char adaptive[48] = "";
    char uniform[48] = "";
    bool disabled = false;
    // The short form, for narrow windows: the two counts alone, or the family alone ("no curve
    // selected" has none).
    std::string shortHead;
    bool brief = false;

    explicit CurveField(const StatusInfo& info) {
        const std::string segments = core::counted(info.segments, "segment");
        shortHead = info.curveType;
        if (!info.curveType.empty() && info.tessellation) {
            const StatusInfo::Tessellation& t = *info.tessellation;
            // In units too, as the canvas's own tolerance beside it is: 0.25 px is not 0.25 units.
            std::snprintf(head, sizeof head, "%s, %s; at %.2f px (%.3g units):", info.curveType.c_str(),
                          segments.c_str(), t.tolerancePx, t.toleranceUnits);
            std::snprintf(adaptive, sizeof adaptive, "adaptive %zu,", t.adaptive);
            std::snprintf(uniform, sizeof uniform, "uniform %zu", t.uniform);
        } else if (!info.curveType.empty()) {
            std::snprintf(head, sizeof head, "%s, %s, %s", info.curveType.c_str(), segments.c_str(),
                          core::counted(info.chords, "chord").c_str());
        } else {
            std::snprintf(head, sizeof head, "no curve selected");
            shortHead = head;
            disabled = true;
        }
    }
    float width(bool shortForm) const {
        const float spacing = ImGui::GetStyle().ItemSpacing.x;
        float w = shortForm && adaptive[0] ? -spacing : ImGui::CalcTextSize(shortForm ? shortHead.c_str() : head).x;
        if (adaptive[0]) w += spacing + ImGui::CalcTextSize(adaptive).x + spacing + ImGui::CalcTextSize(uniform).x;
        return w;
    }
    void draw(const StatusInfo& info) const {
        if (disabled) {
            ImGui::TextDisabled("%s", head);
            return;
        }
        if (!adaptive[0]) {
            ImGui::TextUnformatted(brief ? shortHead.c_str() : head);
            return;
        }
        if (!brief) {
            ImGui::TextUnformatted(head);
            ImGui::SameLine();
        }
        const bool uniformShown = info.tessellation->uniformShown;
        if (uniformShown) ImGui::TextUnformatted(adaptive);
        else ImGui::TextColored(kDrawnColour, "%s", adaptive);
        ImGui::SameLine();
        if (uniformShown) ImGui::TextColored(kDrawnColour, "%s", uniform);
        else ImGui::TextUnformatted(uniform);
    }
};

// Which fields fit beside the message (if any): the tolerance goes to its short form first
// (the zoom alone), then the fields go in the order tolerance, cursor (whose room may take the
// zoom back), then the curve's goes to its short form, then it goes. A field is shown whole or
// not at all: cut at the window's edge, "zoom 0.23 px/unit" read "zoom 0.23".
struct Layout {
    bool cursor = true, curve = true, tolerance = true, shortTolerance = false, shortCurve = false;
};
Layout layoutFor(float avail, float cursorW, float curveW, float shortCurveW, float toleranceW, float shortToleranceW,
                 float messageW) {
    Layout l;
    auto need = [&] {
        float w = messageW;
        const float tolerance = l.shortTolerance ? shortToleranceW : toleranceW;
        const float curve = l.shortCurve ? shortCurveW : curveW;
        for (auto [shown, width] : {std::pair{l.cursor, cursorW}, {l.curve, curve}, {l.tolerance, tolerance}})
            if (shown) w += width + kGap;
        return w - (messageW > 0.0f ? 0.0f : kGap);  // no gap after the last field
    };
    if (need() > avail) l.shortTolerance = true;
    if (need() > avail) l.tolerance = false;
    if (need() > avail) {
        l.cursor = false;
        // The cursor's room may take the zoom again.
        l.tolerance = true;
        if (need() > avail) l.tolerance = false;
    }
    if (need() > avail) l.shortCurve = true;
    if (need() > avail && messageW > 0.0f) l.curve = false;  // the curve's field stays if alone
    return l;
}

}  // namespace

std::string cursorText(const std::optional<core::Vec2>& cursor, double zoom, double reach) {
    const int decimals = std::isfinite(zoom) && zoom > 1.0 ? std::min(9, static_cast<int>(std::ceil(std::log10(zoom)))) : 0;
    char buf[160];
    const int width = std::clamp(std::isfinite(reach) ? std::snprintf(buf, sizeof buf, "%.*f", decimals, -std::abs(reach)) : 0, 9, 40);
    if (!cursor) {
        std::snprintf(buf, sizeof buf, "x %*s  y %*s", width, "-", width, "-");  // as wide: nothing shifts
        return buf;
    }
    // A coordinate that rounds to zero reads 0, not -0.
    const double unit = std::pow(10.0, -decimals);
    const auto shown = [&](double v) { return std::abs(v) < 0.5 * unit ? 0.0 : v; };
    std::snprintf(buf, sizeof buf, "x %*.*f  y %*.*f", width, decimals, shown(cursor->x), width, decimals, shown(cursor->y));
    return buf;
}

StatusBarResult drawStatusBar(const StatusInfo& info, ItemLocator& locator) {
    StatusBarResult result;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    result.height = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y;
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - result.height));
    ImGui::SetNextWindowSize(ImVec2(vp->Size.x, result.height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f, ImGui::GetStyle().WindowPadding.y * 0.5f));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("##status", nullptr, flags)) {
        ImGui::AlignTextToFramePadding();
        const std::string cursorField = cursorText(info.cursor, info.zoom, info.reach);
        const char* cursor = cursorField.c_str();
        char tolerance[96];
        std::snprintf(tolerance, sizeof tolerance, "tolerance %.3g units  zoom %.3g px/unit", info.tolerance, info.zoom);
        const char* zoomOnly = std::strstr(tolerance, "zoom");
        // The Lecture's tessellation view has a tolerance of its own, in pixels, and its chords
        // are what the canvas shows then (the curve drawn faint): the canvas's tolerance beside
        // it read as a contradiction ("at 0.25 px (0.332 units)" ... "tolerance 0.25 units").
        const char* toleranceField = info.tessellation ? zoomOnly : tolerance;
        CurveField curve(info);
        const float messageW = info.message.empty() ? 0.0f : ImGui::CalcTextSize(info.message.c_str()).x;
        const Layout layout = layoutFor(ImGui::GetContentRegionAvail().x, ImGui::CalcTextSize(cursor).x,
                                        curve.width(false), curve.width(true), ImGui::CalcTextSize(toleranceField).x,
                                        ImGui::CalcTextSize(zoomOnly).x, messageW);
        curve.brief = layout.shortCurve;
        bool first = true;
        auto next = [&] {
            if (!first) ImGui::SameLine(0, kGap);
            first = false;
        };
        if (layout.cursor) {
            next();
            if (info.cursor) ImGui::TextUnformatted(cursor);
            else ImGui::TextDisabled("%s", cursor);
            locator.recordLastItem("Status/Cursor");
        }
        if (layout.curve) {
            next();
            const ImVec2 start = ImGui::GetCursorScreenPos();
            curve.draw(info);
            locator.record("Status/Curve", {start, ImGui::GetItemRectMax()});
        }
        if (layout.tolerance) {
            next();
            ImGui::TextUnformatted(layout.shortTolerance ? zoomOnly : toleranceField);
            locator.recordLastItem("Status/Tolerance");
        }
        if (!info.message.empty()) {
            next();
            const bool clipped = messageW > ImGui::GetContentRegionAvail().x;
            ImVec4 colour = info.messageIsError ? kErrorColour : ImGui::GetStyleColorVec4(ImGuiCol_Text);
            colour.w *= std::clamp(info.messageAlpha, 0.0f, 1.0f);
            ImGui::TextColored(colour, "%s", info.message.c_str());
            locator.recordLastItem("Status/Message");
            // By the rectangle: the bar never comes to the front, so ImGui's window under the
            // mouse may be another.
            const bool hovered = ImGui::IsMouseHoveringRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
            result.messageDismissed = hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
            if (hovered) {
                // All of a message that is cut at the window's edge, and how to put it away.
                ImGui::BeginTooltip();
                if (clipped) {
                    ImGui::PushTextWrapPos(tooltipWrapWidth(vp->Size.x));  // wrapped inside the window
                    ImGui::TextUnformatted(info.message.c_str());
                    ImGui::PopTextWrapPos();
                    locator.recordLastItem("Status/Message in full");
                }
                ImGui::TextDisabled("click to dismiss");
                ImGui::EndTooltip();
            }
        }
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
    return result;
}

}  // namespace curvedit::ui
