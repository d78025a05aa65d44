// SVG import: every <path> and basic shape (rect, circle, ellipse, line, polyline, polygon) of
// an SVG file becomes curves, one per subpath: straight runs as polylines, the rest as
// composite cubic Béziers, arcs exactly as NURBS or as cubics.
#pragma once
#include "core/result.h"
#include "io/svg_path.h"
#include "model/document.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace curvedit::io {

struct SvgImportOptions {
    /// true: a subpath with an elliptical arc becomes one NURBS (exact: rational quadratic arc
    /// pieces, other pieces degree-elevated, full-multiplicity inner knots). false: arcs become
    /// cubic Béziers within tolerance and the subpath a composite Bézier.
    bool arcsAsNurbs = true;
    double tolerance = 0.01;  ///< document units; only for arcs as cubics
};

/// One subpath as a curve spec, its coordinates taken as they are (no transform, no flip).
core::Result<core::CurveSpec> curveFromSubpath(const Subpath& subpath, const SvgImportOptions& options);

/// Parses an SVG document: <path d> elements and basic shapes (as the paths SVG 2 defines them
/// to be, svg_shapes.h) outside <defs> and similar non-rendered containers
/// (and outside the class="curvedit-helper" layers of our own export: control polygons),
/// with the transform attributes of the path and its ancestors applied, and y flipped so that
/// the picture keeps its look with the document's y axis pointing up (y_doc = minY + maxY - y
/// of the viewBox; without one, of height, else of the paths' own extent). Curves are named after
/// the element's inkscape:label or id, else its kind and number ("circle 2"). Errors name the
/// source, the line and the element: "in.svg:12: path 'logo': path data at offset 17: expected
/// a number after 'C', found 'x'", "in.svg:3: rect 'rect 1': width="50%": not a length
/// (percentages are not supported)".
core::Result<model::Document> importSvg(std::string_view svg, const std::string& sourceName,
                                        const SvgImportOptions& options = {});

/// Reads (at most 256 MiB) and imports an SVG file.
core::Result<model::Document> importSvgFile(const std::filesystem::path& path, const SvgImportOptions& options = {});

}  // namespace curvedit::io
