// SVG path data ("M 10 10 C 20 20, 40 20, 50 10 Z"): a strict parser into absolute segments, and
// the exact geometry of its elliptical arcs (as rational quadratic Bézier pieces, or as cubics
// within a tolerance). The grammar is SVG 1.1, section 8.3.
#pragma once
#include "core/bezier_segment.h"
#include "core/result.h"
#include "core/vec.h"

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace curvedit::io {

/// One drawing command, made absolute, with its start point; S and T are turned into C and Q
/// with the reflected control point, H and V into L.
struct PathSegment {
    enum class Kind { Line, Quadratic, Cubic, Arc };
    Kind kind = Kind::Line;
    /// Line: [0] start, [1] end. Quadratic: [0..2]. Cubic: [0..3]. Arc: [0] start, [1] end.
    std::array<core::Vec2, 4> points{};
    core::Vec2 radii{0.0, 0.0};  ///< Arc: rx, ry as written (corrected when converted)
    double rotationDegrees = 0.0;  ///< Arc: x-axis-rotation
    bool largeArc = false;
    bool sweep = false;

    core::Vec2 start() const { return points[0]; }
    core::Vec2 end() const;
};

/// A run of connected segments from one moveto. Closed: it ended with Z; a closing straight line
/// back to the start is then present as its last segment unless the path already ended there.
struct Subpath {
    std::vector<PathSegment> segments;
    bool closed = false;
};

/// Reads one SVG number ("-1.5e3", ".5", "+2") at pos, which it advances past the number; no
/// leading white space. False (pos unchanged) if none starts there or it is out of range.
bool readSvgNumber(std::string_view text, std::size_t& pos, double& value);

/// Parses path data. Subpaths without a drawing command (a lone "M x y") are dropped. Errors name
/// the byte offset: "path data at offset 17: expected a number after 'C', found 'x'", and
/// numbers out of range (1e999).
/// maxSegments bounds the work (and the memory) a hostile input can ask for.
core::Result<std::vector<Subpath>> parsePathData(std::string_view data, std::size_t maxSegments = 1'000'000);

/// The arc as rational quadratic Bézier pieces of at most 90 degrees (exact: weights cos(a/2)).
/// Radii too small are scaled up as SVG F.6.6 says; a zero radius gives one straight degree-1
/// piece and equal end points no piece at all.
std::vector<core::BezierSegment> arcToRationalQuadratics(const PathSegment& arc);

/// The arc as cubic Bézier pieces, each within tolerance (document units, > 0) of the true arc.
std::vector<core::BezierSegment> arcToCubics(const PathSegment& arc, double tolerance);

}  // namespace curvedit::io
