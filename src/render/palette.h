// The canvas colours, all in one place: a dark theme that sits beside ImGui's dark style.
#pragma once
#include <cstdint>

namespace curvedit::render {

/// A straight (not premultiplied) colour, components in [0, 1].
struct Rgba {
    float r = 0, g = 0, b = 0, a = 1;
    bool operator==(const Rgba&) const = default;
};

/// 0xRRGGBB with an alpha.
constexpr Rgba rgb(std::uint32_t hex, float alpha = 1.0f) {
    return {static_cast<float>((hex >> 16) & 0xff) / 255.0f,
            static_cast<float>((hex >> 8) & 0xff) / 255.0f,
            static_cast<float>(hex & 0xff) / 255.0f, alpha};
}

constexpr Rgba withAlpha(Rgba c, float alpha) { return {c.r, c.g, c.b, alpha}; }

struct Palette {
    Rgba background;
    Rgba gridMinor;
    Rgba gridMajor;
    Rgba axisX;             ///< the line y = 0
    Rgba axisY;             ///< the line x = 0
    Rgba curve;             ///< an unselected curve
    Rgba curveSelected;
    Rgba controlPolygon;
    Rgba hullFill;          ///< translucent
    Rgba hullOutline;
    Rgba pointFill;
    Rgba pointOutline;
    Rgba pointHovered;
    Rgba pointSelected;
    Rgba handle;            ///< Hermite tangent and Bézier handles
    Rgba tessellationVertex;
};

/// Slate background, soft grid, sky-blue curves, amber selection, mint hull.
constexpr Palette kDarkPalette{
    .background = rgb(0x1b1e24),
    .gridMinor = rgb(0x262a32),
    .gridMajor = rgb(0x323845),
    .axisX = rgb(0x7a3f48),
    .axisY = rgb(0x3f6b4f),
    .curve = rgb(0x5fb3f0),
    .curveSelected = rgb(0xf2b450),
    .controlPolygon = rgb(0x8d96a8, 0.85f),
    .hullFill = rgb(0x56c8a8, 0.14f),
    .hullOutline = rgb(0x56c8a8, 0.55f),
    .pointFill = rgb(0xe8ebf0),
    .pointOutline = rgb(0x15171c),
    .pointHovered = rgb(0xffffff),
    .pointSelected = rgb(0xf2b450),
    .handle = rgb(0xc678dd),
    .tessellationVertex = rgb(0xe06c75),
};

}  // namespace curvedit::render
