// SVG's basic shapes as path data: each of rect (rounded corners too), circle, ellipse, line,
// polyline and polygon is, by SVG 2's definition, the same as a path with certain data, so the
// import turns them into that data and reads them like any <path>, transforms included.
#pragma once
#include "core/result.h"

#include <functional>
#include <string>
#include <string_view>

namespace curvedit::io {

/// rect, circle, ellipse, line, polyline or polygon.
bool isSvgBasicShape(std::string_view tag);

/// The element's attribute by name, or nullptr.
using SvgAttributeLookup = std::function<const std::string*(const char*)>;

/// The path data of a basic shape (SVG 2 "equivalent path"):
///  - rect: from (x + rx, y) clockwise on screen, with an elliptical arc at each rounded corner;
///    rx or ry alone (or the other auto, or negative) stands for both, each at most half its
///    side, and a side the corners use up has no line (SVG 2, 10.2);
///  - circle and ellipse: four quarter arcs from (cx + rx, cy), closed; an ellipse's absent,
///    auto or negative radius takes the other's value;
///  - line: M x1 y1 L x2 y2; polyline: the points joined; polygon: closed as well.
/// "" for a shape that draws nothing: a rect or ellipse without area, a circle of radius 0,
/// a polyline of fewer than two points (of an odd count of numbers the last is dropped). Error
/// for an attribute that is not a number or length, or one too large to stay finite:
/// "width=\"50%\": not a length (percentages are not supported)".
core::Result<std::string> svgBasicShapePathData(std::string_view tag, const SvgAttributeLookup& attribute);

}  // namespace curvedit::io
