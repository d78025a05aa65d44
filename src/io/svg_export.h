// SVG 1.1 export: each curve as one <path>, exact (L, Q and C commands through the core
// conversion) for polynomial curves of degree <= 3 and (A commands) for degree-2 NURBS made of
// arcs of ellipses, cubic Béziers within a stated tolerance for the others.
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/result.h"
#include "model/document.h"

#include <filesystem>
#include <string>
#include <vector>

namespace curvedit::io {

struct SvgExportOptions {
    double tolerance = 0.01;      ///< document units: how far approximated curves may stray
    bool controlPolygons = false;  ///< a layer with each curve's control polygon (and tangents)
    bool controlPoints = false;    ///< a layer with a dot at each control point
    /// The editor's canvas, inside the picture so that it frames the curves as the editor does;
    /// curves beyond it widen the picture. A document that does not meet it, or is a speck in it
    /// (under 1/20 of it both ways), gets a picture of its own box with a 5% margin instead.
    double canvasWidth = 1000.0;
    double canvasHeight = 700.0;
};

/// The curve as Bézier segments SVG can write: exact for polynomial curves of degree <= 3
/// (quadratic curves keep their quadratic segments: Q) and for rational quadratic segments that
/// are arcs of ellipses or parabolas (kept rational: written A and Q), linear for polylines and
/// degree 1, and segments whose controls lie in order on their chord are kept (written L); the
/// other segments are cubics within tolerance: each piece is the cubic
/// Hermite interpolant of the curve over a parameter interval (halved until it fits), and its
/// fit is proven, not sampled: the error cubic - curve at the same parameter is E/W with E a
/// vector polynomial in Bernstein form, so |error| <= max |E_k| / min W_j (convex hulls),
/// tightened by halving E and W. Since every curve point has a piece point at the same
/// parameter within tolerance (and back), the distance is bounded in both directions.
/// Degree 0 B-splines come back as degree-0 segments (single points). A tolerance below 1e-12 of
/// the coordinates is raised to that (rounding); more than 1,000,000 pieces, or a piece that
/// cannot be proven after 24 halvings, is an error.
core::Result<std::vector<core::BezierSegment>> svgSegments(const core::Curve& curve, double tolerance);

/// The whole document as an SVG file's text. The y axis is flipped (SVG's points down) so that
/// the picture looks as in the editor: y_svg = y0 + y1 - y for the picture's box [y0, y1].
core::Result<std::string> exportSvg(const model::Document& doc, const SvgExportOptions& options = {});

/// exportSvg written atomically to path.
core::Status exportSvgFile(const model::Document& doc, const std::filesystem::path& path,
                           const SvgExportOptions& options = {});

}  // namespace curvedit::io
