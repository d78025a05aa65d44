// SVG export: segments (exact or fitted cubics), the picture's box, and the XML around them.
#include "io/svg_export.h"

#include "core/convert.h"
#include "core/number_format.h"
#include "io/file_io.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace curvedit::io {
namespace {

using core::BezierSegment;
using core::Vec2;

// ---------------------------------------------------------------------------------------------
// [SECTION] Cubic approximation of segments of higher degree or rational ones
// ---------------------------------------------------------------------------------------------

constexpr int kSamples = 16;
constexpr int kMaxDepth = 24;

/// The cubic Hermite interpolant of s over local [a, b]: same end points and end derivatives.
BezierSegment hermiteCubic(const BezierSegment& s, double a, double b) {
    const double scale = (s.t1 - s.t0) * (b - a);  // d/du_piece = d/dt * dt/du * du/du_piece
    const Vec2 p0 = core::evaluate(s, a), p3 = core::evaluate(s, b);
    const Vec2 d0 = core::derivative(s, a, 1) * scale, d1 = core::derivative(s, b, 1) * scale;
    const double t0 = s.t0 + a * (s.t1 - s.t0), t1 = s.t0 + b * (s.t1 - s.t0);
    return BezierSegment{{p0, p0 + d0 / 3.0, p3 - d1 / 3.0, p3}, {}, t0, t1};
}

double deviation(const BezierSegment& s, double a, double b, const BezierSegment& cubic) {
    double worst = 0.0;
    for (int i = 1; i < kSamples; ++i) {
        const double v = static_cast<double>(i) / kSamples;
        worst = std::max(worst, glm::length(core::evaluate(cubic, v) - core::evaluate(s, a + v * (b - a))));
    }
    return worst;
}

constexpr std::size_t kMaxPieces = 1'000'000;

void fit(const BezierSegment& s, double a, double b, double tolerance, int depth, std::vector<BezierSegment>& out) {
    if (out.size() > kMaxPieces) return;  // svgSegments reports it
    BezierSegment cubic = hermiteCubic(s, a, b);
    if (depth >= kMaxDepth || deviation(s, a, b, cubic) <= tolerance) {
        out.push_back(std::move(cubic));
        return;
    }
    const double m = (a + b) / 2.0;
    fit(s, a, m, tolerance, depth + 1, out);
    fit(s, m, b, tolerance, depth + 1, out);
}

// ---------------------------------------------------------------------------------------------
// [SECTION] Text
// ---------------------------------------------------------------------------------------------

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default:
                // Control characters are not allowed in XML 1.0 at all.
                if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') out += ' ';
                else out += c;
        }
    }
    return out;
}

std::string num(double x) { return core::formatNumber(x == 0.0 ? 0.0 : x); }

/// Maps document coordinates into the picture: x unchanged, y mirrored within the box.
struct Flip {
    double ySum;
    std::string operator()(Vec2 p) const { return num(p.x) + "," + num(ySum - p.y); }
};

/// Path data of consecutive segments: M where a segment does not start where the last ended.
/// eps: a gap up to this (rounding in the conversions) still counts as connected.
std::string pathData(const std::vector<BezierSegment>& segments, bool closed, const Flip& flip, double eps) {
    std::string d;
    Vec2 pen{NAN, NAN};
    for (const BezierSegment& s : segments) {
        const auto& p = s.points;
        if (!(glm::length(p.front() - pen) <= eps)) d += (d.empty() ? "M" : " M") + flip(p.front());
        switch (s.degree()) {
            case 0: d += " h0"; break;  // a dot (round caps) for piecewise constant B-splines
            case 1: d += " L" + flip(p[1]); break;
            default: d += " C" + flip(p[1]) + " " + flip(p[2]) + " " + flip(p[3]); break;
        }
        pen = p.back();
    }
    if (closed) d += " Z";
    return d;
}

const std::array<const char*, 8> kColours = {"#1f6fd1", "#d1431f", "#2a9d3c", "#8e44ad", "#c98a00", "#00838f", "#c2185b", "#5d4037"};

}  // namespace

core::Result<std::vector<BezierSegment>> svgSegments(const core::Curve& curve, double tolerance) {
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return core::makeError("the tolerance must be a finite number > 0");
    const int degree = curve.degree();
    if (degree == 0 || degree == 1) return curve.bezierSegments();
    // The exact route: every polynomial of degree <= 3 is a cubic Bézier (issue: through the core).
    if (auto exact = core::toCubicBezierSegments(curve); exact.ok()) return exact;
    std::vector<BezierSegment> out;
    for (const BezierSegment& s : curve.bezierSegments()) {
        // Below about 1e-12 of the coordinates, rounding is all that is left to fit.
        double size = 0.0;
        for (const Vec2 p : s.points) size = std::max({size, std::abs(p.x), std::abs(p.y)});
        fit(s, 0.0, 1.0, std::max(tolerance, 1e-12 * size), 0, out);
        if (out.size() > kMaxPieces)
            return core::makeError("more than " + std::to_string(kMaxPieces) + " cubic pieces needed for tolerance " +
                                   core::formatNumber(tolerance) + "; choose a larger one");
    }
    return out;
}

core::Result<std::string> exportSvg(const model::Document& doc, const SvgExportOptions& options) {
    struct Item {
        const model::CurveEntry* entry;
        std::vector<BezierSegment> segments;
        bool closed;
    };
    std::vector<Item> items;
    Vec2 lo{0.0, 0.0}, hi{options.canvasWidth, options.canvasHeight};
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const auto& entry = doc.curves[i];
        auto curve = core::makeCurve(entry.spec);
        if (!curve.ok()) return core::makeError("curves[" + std::to_string(i) + "] (" + entry.name + "): " + curve.error().message);
        auto segments = svgSegments(curve.value(), options.tolerance);
        if (!segments.ok()) return core::makeError("curves[" + std::to_string(i) + "] (" + entry.name + "): " + segments.error().message);
        // Bézier control points contain their segment (convex hull property): a safe box.
        for (const auto& s : segments.value())
            for (const Vec2 p : s.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
        if (options.controlPolygons || options.controlPoints)
            for (const Vec2 p : entry.spec.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
        items.push_back({&entry, std::move(segments.value()), curve->closed()});
    }
    const double width = hi.x - lo.x, height = hi.y - lo.y;
    if (!std::isfinite(width) || !std::isfinite(height)) return core::makeError("the curves reach beyond the range of numbers");
    const Flip flip{lo.y + hi.y};
    // Line widths in the picture's units, as the editor's are in pixels of a 1000-wide canvas.
    const double stroke = std::max(width, height) / 500.0;

    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
    svg += "<!-- curvedit export: document y points up, so y here is " + num(flip.ySum) +
           " - y; curves of degree <= 3 are exact, others within " + num(options.tolerance) + " units -->\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"";
    svg += " version=\"1.1\" width=\"" + num(width) + "\" height=\"" + num(height) + "\" viewBox=\"" + num(lo.x) + " " +
           num(lo.y) + " " + num(width) + " " + num(height) + "\">\n";
    if (options.controlPolygons) {
        svg += "  <g id=\"control-polygons\" class=\"curvedit-helper\" inkscape:groupmode=\"layer\" inkscape:label=\"Control polygons\" fill=\"none\" "
               "stroke=\"#9a9a9a\" stroke-width=\"" + num(stroke / 2) + "\" stroke-dasharray=\"" + num(stroke * 2) + "," + num(stroke * 2) + "\">\n";
        for (const Item& item : items) {
            const auto& s = item.entry->spec;
            std::string d;
            for (std::size_t k = 0; k < s.points.size(); ++k) d += (k == 0 ? "M" : " L") + flip(s.points[k]);
            if (s.closed && s.points.size() > 2) d += " Z";
            // Hermite tangents as handles of a third of their length (the Bézier handles).
            for (std::size_t k = 0; k < s.tangents.size() && k < s.points.size(); ++k)
                d += " M" + flip(s.points[k]) + " L" + flip(s.points[k] + s.tangents[k] / 3.0);
            svg += "    <path d=\"" + d + "\"/>\n";
        }
        svg += "  </g>\n";
    }
    svg += "  <g id=\"curves\" inkscape:groupmode=\"layer\" inkscape:label=\"Curves\" fill=\"none\" stroke-width=\"" +
           num(stroke) + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    for (std::size_t i = 0; i < items.size(); ++i) {
        const Item& item = items[i];
        svg += "    <path id=\"curve-" + std::to_string(i) + "\" inkscape:label=\"" + xmlEscape(item.entry->name) +
               "\" stroke=\"" + kColours[i % kColours.size()] + "\" d=\"" + pathData(item.segments, item.closed, flip, 1e-9 * std::max(width, height)) +
               "\"><title>" + xmlEscape(item.entry->name) + " (" + core::toString(item.entry->spec.type) + ")</title></path>\n";
    }
    svg += "  </g>\n";
    if (options.controlPoints) {
        svg += "  <g id=\"control-points\" class=\"curvedit-helper\" inkscape:groupmode=\"layer\" inkscape:label=\"Control points\" fill=\"#ffffff\" "
               "stroke=\"#333333\" stroke-width=\"" + num(stroke / 2) + "\">\n";
        for (const Item& item : items)
            for (const Vec2 p : item.entry->spec.points)
                svg += "    <circle cx=\"" + num(p.x) + "\" cy=\"" + num(flip.ySum - p.y) + "\" r=\"" + num(stroke * 2) + "\"/>\n";
        svg += "  </g>\n";
    }
    svg += "</svg>\n";
    return svg;
}

core::Status exportSvgFile(const model::Document& doc, const std::filesystem::path& path, const SvgExportOptions& options) {
    auto svg = exportSvg(doc, options);
    if (!svg.ok()) return core::makeError("cannot export " + path.string() + ": " + svg.error().message);
    return writeFileAtomically(path, svg.value());
}

}  // namespace curvedit::io
