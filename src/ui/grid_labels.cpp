// Grid coordinates at the canvas edges (see grid_labels.h).
#include "ui/grid_labels.h"

#include "render/grid_pass.h"
#include "render/grid_spacing.h"
#include "render/palette.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace curvedit::ui {

namespace {

constexpr float kInset = 4.0f;    // from the canvas edge
constexpr float kLabelGap = 12.0f;  // between neighbouring labels, at least

// The fewest lines per label whose labels fit, when lines `step` units apart are `spacing`
// pixels apart, such that the labelled step is round: 1, 2, 2.5 or 5 times a power of ten (on
// lines 2 apart, every 5th: 10, not every 2nd: 4). need(every) gives the pixels labels on every
// `every`th line need between them. 0 when none is in reach.
template <class Need>
long long linesPerLabel(double step, double spacing, Need need) {
    if (!(spacing > 0.0) || !(step > 0.0)) return 0;
    for (double decade = std::pow(10.0, std::floor(std::log10(step))); decade <= step * 1e9; decade *= 10.0) {
        for (double b : {1.0, 2.0, 2.5, 5.0}) {
            const double every = b * decade / step;
            const double whole = std::round(every);
            if (whole < 1.0 || std::abs(every - whole) > 1e-9 * every) continue;  // not a multiple of the step
            const auto lines = static_cast<long long>(whole);
            if (whole * spacing >= need(lines)) return lines;
        }
    }
    return 0;
}

bool labelled(long long k, long long every) { return every > 0 && ((k % every) + every) % every == 0; }

}  // namespace

std::string gridValueText(double value, double step) {
    // The fewest decimals that write the step's multiples exactly: 0.2 and 2.5 need one.
    int decimals = 0;
    for (double scaled = step; decimals < 12 && std::abs(scaled - std::round(scaled)) > 1e-6 * scaled; scaled *= 10.0)
        ++decimals;
    if (std::abs(value) < 1e-9 * step) value = 0.0;  // no "-0"
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    return buf;
}

std::vector<GridLabel> gridLabels(const render::Camera2D& camera, core::Vec2 lo, core::Vec2 hi, double step,
                                  TextWidth width, float lineHeight, double leastSpacing) {
    std::vector<GridLabel> out;
    const double spacing = step * camera.zoom;
    if (!(step > 0.0) || !(spacing >= 1.0) || !(hi.x > lo.x) || !(hi.y > lo.y)) return out;
    const core::Vec2 bottomLeft = camera.screenToWorld({lo.x, hi.y}), topRight = camera.screenToWorld({hi.x, lo.y});
    const double k0x = std::ceil(bottomLeft.x / step), k1x = std::floor(topRight.x / step);
    const double k0y = std::ceil(bottomLeft.y / step), k1y = std::floor(topRight.y / step);
    // A line count this large means a zoom far past any grid on screen: nothing to label.
    if (!(k1x - k0x < 1e5 && k1y - k0y < 1e5)) return out;
    const double h = lineHeight;

    // y values along the left edge, above their lines, clear of the bottom row.
    const long long everyY = linesPerLabel(step, spacing, [&](long long) { return std::max(h + 6.0, leastSpacing); });
    float widestY = 0.0f;
    for (long long k = static_cast<long long>(k0y); k <= static_cast<long long>(k1y); ++k) {
        if (!labelled(k, everyY)) continue;
        const double sy = camera.worldToScreen({0.0, static_cast<double>(k) * step}).y;
        const double top = sy - h - 1.0;
        if (top < lo.y || sy > hi.y - 2.0 * h - kInset) continue;
        // The decimals of the labelled step: every 5th line of 0.2 reads "1", not "1.0".
        GridLabel label{{lo.x + kInset, top}, gridValueText(static_cast<double>(k) * step, step * everyY), false};
        const float w = width(label.text);
        if (lo.x + kInset + w > hi.x - kInset) continue;  // a canvas narrower than the label
        widestY = std::max(widestY, w);
        out.push_back(std::move(label));
    }

    // x values along the bottom, right of their lines, every line whose label the widest fits;
    // none in a canvas lower than their row.
    if (hi.y - h - kInset < lo.y) return out;
    // Each candidate step measured by its own labels, with its own decimals: the widest of
    // "-50499.8" (every 0.2) is narrower than of "-50499.75" (the lines' 0.05).
    const auto k0 = static_cast<long long>(k0x), k1 = static_cast<long long>(k1x);
    const long long everyX = linesPerLabel(step, spacing, [&](long long every) {
        float widest = 0.0f;
        for (long long k = k0 + ((every - k0 % every) % every); k <= k1; k += every)
            widest = std::max(widest, width(gridValueText(static_cast<double>(k) * step, step * static_cast<double>(every))));
        return std::max(static_cast<double>(widest + kLabelGap), leastSpacing);
    });
    const double left = lo.x + (widestY > 0.0f ? kInset + widestY + kLabelGap : kInset);
    for (long long k = k0; k <= k1; ++k) {
        if (!labelled(k, everyX)) continue;
        std::string text = gridValueText(static_cast<double>(k) * step, step * everyX);
        const double x = camera.worldToScreen({static_cast<double>(k) * step, 0.0}).x + 3.0;
        if (x < left || x + width(text) > hi.x - kInset) continue;
        out.push_back({{x, hi.y - h - kInset}, std::move(text), true});
    }
    return out;
}

std::vector<GridLabel> canvasGridLabels(const render::Camera2D& camera, core::Vec2 lo, core::Vec2 hi, TextWidth width,
                                        float lineHeight) {
    // The renderer's own spacing (GridPass draws with its style's).
    const double minor = render::gridSpacing(camera.zoom, render::GridStyle{}.minMinorSpacingPx).minor;
    return gridLabels(camera, lo, hi, minor, width, lineHeight, kLeastLabelSpacing);
}

void drawGridLabels(const render::Camera2D& camera, core::Vec2 lo, core::Vec2 hi) {
    auto measure = [](const std::string& text) { return ImGui::CalcTextSize(text.c_str()).x; };
    const float h = ImGui::GetTextLineHeight();
    const std::vector<GridLabel> labels = canvasGridLabels(camera, lo, hi, measure, h);
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    list->PushClipRect(ImVec2(static_cast<float>(lo.x), static_cast<float>(lo.y)),
                       ImVec2(static_cast<float>(hi.x), static_cast<float>(hi.y)));
    // Backings of the canvas's colour, mostly opaque: the axes, curves and points under a label
    // show through faintly instead of running through its digits.
    const render::Rgba bg = render::kDarkPalette.background;
    const ImU32 backing = ImGui::ColorConvertFloat4ToU32(ImVec4(bg.r, bg.g, bg.b, 0.8f));
    for (const GridLabel& label : labels) {
        const ImVec2 a(static_cast<float>(label.at.x) - 2.0f, static_cast<float>(label.at.y));
        list->AddRectFilled(a, ImVec2(a.x + measure(label.text) + 4.0f, a.y + h), backing, 2.0f);
    }
    // Lighter than the grid's lines, about 5.5:1 against the canvas, and quieter than the curves.
    const ImU32 colour = IM_COL32(140, 150, 168, 255);
    for (const GridLabel& label : labels)
        list->AddText(ImVec2(static_cast<float>(label.at.x), static_cast<float>(label.at.y)), colour, label.text.c_str());
    list->PopClipRect();
}

}  // namespace curvedit::ui
