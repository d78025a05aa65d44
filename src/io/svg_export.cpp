// SVG export: segments (exact, elliptical arcs, or fitted cubics), the picture's box, and the XML
// around them.
#include "io/svg_export.h"

#include "core/bernstein_poly.h"
#include "core/convert.h"
#include "core/number_format.h"
#include "core/rounding_noise.h"
#include "io/file_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <optional>

namespace curvedit::io {
namespace {

using core::BezierSegment;
using core::Status;
using core::Vec2;

// ---------------------------------------------------------------------------------------------
// [SECTION] Cubic approximation of segments of higher degree or rational ones
// ---------------------------------------------------------------------------------------------

constexpr int kSamples = 16;
constexpr int kMaxDepth = 24;
constexpr int kProofDepth = 6;  // halvings of one fit's error in its proof (64 pieces at most)

/// The cubic Hermite interpolant of s over local [a, b]: same end points and end derivatives.
BezierSegment hermiteCubic(const BezierSegment& s, double a, double b) {
    const double scale = (s.t1 - s.t0) * (b - a);  // d/du_piece = d/dt * dt/du * du/du_piece
    const Vec2 p0 = core::evaluate(s, a), p3 = core::evaluate(s, b);
    const Vec2 d0 = core::derivative(s, a, 1) * scale, d1 = core::derivative(s, b, 1) * scale;
    const double t0 = s.t0 + a * (s.t1 - s.t0), t1 = s.t0 + b * (s.t1 - s.t0);
    return BezierSegment{{p0, p0 + d0 / 3.0, p3 - d1 / 3.0, p3}, {}, t0, t1};
}

// The largest distance at a few parameters: a quick verdict on fits that are plainly too far.
double sampledDeviation(const BezierSegment& s, double a, double b, const BezierSegment& cubic) {
    double worst = 0.0;
    for (int i = 1; i < kSamples; ++i) {
        const double v = static_cast<double>(i) / kSamples;
        worst = std::max(worst, glm::length(core::evaluate(cubic, v) - core::evaluate(s, a + v * (b - a))));
    }
    return worst;
}

// The error of a fit as a vector polynomial over a fraction dividing it: e = E / W with
// E = (cubic W - h) in Bernstein form (h the piece's homogeneous controls) and W > 0.
struct FitError {
    std::vector<double> ex, ey, w;
};

// de Casteljau on coefficients: the halves of f over [0, 1/2] and [1/2, 1].
void halve(std::vector<double> f, std::vector<double>& left, std::vector<double>& right) {
    const std::size_t n = f.size();
    left.assign(n, 0.0);
    right.assign(n, 0.0);
    for (std::size_t level = 0; level < n; ++level) {
        left[level] = f[0];
        right[n - 1 - level] = f[n - 1 - level];
        for (std::size_t i = 0; i + 1 < n - level; ++i) f[i] = 0.5 * (f[i] + f[i + 1]);
    }
}

// Whether |e| <= tolerance on the whole piece, proven: the vector polynomial E lies in the
// convex hull of its Bernstein coefficients and W is at least its smallest coefficient, so
//     |e(v)| <= max_k |E_k| / min_j W_j.
// Where that is too loose the piece is halved (branch and bound, to `depth` more levels); a
// middle value already beyond the tolerance ends the search: then the fit is not good enough.
bool provenWithin(const FitError& f, double tolerance, int depth) {
    double emax = 0.0, wmin = HUGE_VAL;
    for (std::size_t k = 0; k < f.ex.size(); ++k) emax = std::max(emax, std::hypot(f.ex[k], f.ey[k]));
    for (const double w : f.w) wmin = std::min(wmin, w);
    if (!(wmin > 0.0)) return false;
    // The coefficients carry rounding of a few units in the last place of the controls' size.
    if (emax * (1.0 + 1e-12) <= tolerance * wmin) return true;
    const double mx = core::bernsteinValue(f.ex, 0.5), my = core::bernsteinValue(f.ey, 0.5);
    if (depth == 0 || std::hypot(mx, my) > tolerance * core::bernsteinValue(f.w, 0.5)) return false;
    FitError left, right;
    halve(f.ex, left.ex, right.ex);
    halve(f.ey, left.ey, right.ey);
    halve(f.w, left.w, right.w);
    return provenWithin(left, tolerance, depth - 1) && provenWithin(right, tolerance, depth - 1);
}

// Whether the cubic is within tolerance of s over local [a, b], everywhere (not only at samples).
bool fitWithin(const BezierSegment& s, double a, double b, const BezierSegment& cubic, double tolerance) {
    if (sampledDeviation(s, a, b, cubic) > tolerance) return false;
    BezierSegment piece = s;
    if (b < 1.0) piece = core::split(piece, b).first;
    if (a > 0.0) piece = core::split(piece, a / b).second;
    const core::HomogeneousPolys h = core::homogeneousPolys(piece);
    const core::HomogeneousPolys c = core::homogeneousPolys(cubic);
    const std::vector<double> ones(4, 1.0);  // 1 as a cubic: lifts h to degree d + 3
    FitError f;
    f.w = core::bernsteinProduct(h.w, ones);
    const auto cw = [&](const std::vector<double>& cubicCoord, const std::vector<double>& hCoord) {
        std::vector<double> e = core::bernsteinProduct(cubicCoord, h.w);
        const std::vector<double> lifted = core::bernsteinProduct(hCoord, ones);
        for (std::size_t k = 0; k < e.size(); ++k) e[k] -= lifted[k];
        return e;
    };
    f.ex = cw(c.x, h.x);
    f.ey = cw(c.y, h.y);
    return provenWithin(f, tolerance, kProofDepth);
}

constexpr std::size_t kMaxPieces = 1'000'000;

Status fit(const BezierSegment& s, double a, double b, double tolerance, int depth, std::vector<BezierSegment>& out) {
    if (out.size() > kMaxPieces) return core::Ok{};  // svgSegments reports it
    BezierSegment cubic = hermiteCubic(s, a, b);
    if (fitWithin(s, a, b, cubic, tolerance)) {
        out.push_back(std::move(cubic));
        return core::Ok{};
    }
    if (depth >= kMaxDepth)
        return core::makeError("no cubic within tolerance " + core::formatNumber(tolerance) + " of the curve near t = " +
                               core::formatNumber(s.t0 + a * (s.t1 - s.t0)) + "; choose a larger one");
    const double m = (a + b) / 2.0;
    if (Status st = fit(s, a, m, tolerance, depth + 1, out); !st) return st;
    return fit(s, m, b, tolerance, depth + 1, out);
}

// ---------------------------------------------------------------------------------------------
// [SECTION] Conic arcs
// ---------------------------------------------------------------------------------------------

// A rational quadratic Bezier segment's shape depends on its weights only through
// w = w1 / sqrt(w0 w2): an ellipse's arc for w < 1, a parabola's for w = 1, a hyperbola's above.
double conicWeight(const BezierSegment& s) { return s.weights[1] / std::sqrt(s.weights[0] * s.weights[2]); }

// Shoulder weights written as SVG arcs. Near 1 the ellipse grows without bound around a short
// arc (its radii ~ 1 / (1 - w)), and a reader's centre from the endpoints and radii loses the
// digits the arc needs; near 0 it flattens onto its chord. Outside, the segment is fitted like the
// hyperbolas (within the tolerance). [0.01, 0.999] takes every arc from about 1 degree to 179.
constexpr double kLeastArcWeight = 0.01, kMostArcWeight = 0.999;

/// An SVG elliptical arc: radii, the x radius's direction and the turning sense.
struct SvgArc {
    double rx = 0.0, ry = 0.0, rotationDegrees = 0.0;
    bool sweep = false;
};

// The ellipse through the arc P0 P2 whose tangents meet at P1, with shoulder weight w < 1, in
// closed form (no solve, so no loss of digits near w = 0 or 1). Its centre is
// C = (M - w^2 P1) / (1 - w^2), M the chord's middle, and the shoulder point S (u = 1/2) and the
// chord give two conjugate semi-diameters:
//     f = S - C = w (P1 - M) / (1 - w^2),   g = (P2 - P0) / (2 sqrt(1 - w^2))
// (P0, P2 = C + w f -+ sqrt(1 - w^2) g). As complex numbers, C + f cos s + g sin s is
// C + a e^(is) + b e^(-is) with a = (f - i g) / 2, b = (f + i g) / 2: the semi-axes are
// |a| + |b| and | |a| - |b| | (= |f x g| / (|a| + |b|), the form without cancellation), the major
// axis at angle (arg a + arg b) / 2. One segment turns by less than half a turn (its tangents
// meet at P1), so the arc is never the large one. No arc (nullopt) where the triangle is flat.
std::optional<SvgArc> ellipticArc(Vec2 p0, Vec2 p1, Vec2 p2, double w) {
    const double turn = core::cross(p1 - p0, p2 - p1);
    const double size = std::max(glm::length(p1 - p0), glm::length(p2 - p1));
    if (!(std::abs(turn) > 1e-9 * size * size)) return std::nullopt;
    const double oneMinus = (1.0 - w) * (1.0 + w);
    const Vec2 f = w * (p1 - 0.5 * (p0 + p2)) / oneMinus;
    const Vec2 g = (p2 - p0) / (2.0 * std::sqrt(oneMinus));
    const std::complex<double> a = 0.5 * std::complex<double>(f.x + g.y, f.y - g.x);  // (f - i g) / 2
    const std::complex<double> b = 0.5 * std::complex<double>(f.x - g.y, f.y + g.x);  // (f + i g) / 2
    SvgArc arc;
    arc.rx = std::abs(a) + std::abs(b);
    arc.ry = std::abs(core::cross(f, g)) / arc.rx;
    arc.rotationDegrees = 0.5 * (std::arg(a) + std::arg(b)) * (180.0 / M_PI);
    if (!(arc.rx > 0.0 && arc.ry > 0.0) || !std::isfinite(arc.rx) || !std::isfinite(arc.rotationDegrees)) return std::nullopt;
    arc.sweep = turn > 0.0;  // the positive-angle sense, from +x towards +y
    // A circle's axes point anywhere (rounding picks one): written without a turn.
    if (std::abs(arc.rx - arc.ry) <= 1e-9 * arc.rx) arc.ry = arc.rx, arc.rotationDegrees = 0.0;
    return arc;
}

// A segment written as one SVG arc, exactly.
bool isEllipticArc(const BezierSegment& s) {
    if (s.degree() != 2 || !s.rational()) return false;
    const double w = conicWeight(s);
    return w >= kLeastArcWeight && w <= kMostArcWeight && ellipticArc(s.points[0], s.points[1], s.points[2], w).has_value();
}

// A rational quadratic with w = 1 is a parabola's arc: the same points as the polynomial
// quadratic of its controls (at other parameters), so SVG's Q writes it exactly.
bool isParabolicArc(const BezierSegment& s) {
    return s.degree() == 2 && s.rational() && std::abs(conicWeight(s) - 1.0) <= 1e-12;
}

// A segment whose controls lie on the chord from its first to its last, in order, is that chord
// (a Bézier curve, rational or not, is monotone along a line where its controls are: the
// variation diminishing property), to within how far they lie off it: 1e-12 of its size.
bool isStraight(const BezierSegment& s) {
    const auto& p = s.points;
    if (p.size() < 3) return false;
    const Vec2 chord = p.back() - p.front();
    const double length2 = glm::dot(chord, chord);
    if (!(length2 > 0.0)) return false;
    double along = 0.0;
    for (const Vec2 q : p) {
        const double here = glm::dot(q - p.front(), chord) / length2;
        if (here < along || here > 1.0 + 1e-12) return false;
        if (std::abs(core::cross(chord, q - p.front())) > 1e-12 * length2) return false;
        along = here;
    }
    return true;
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
    Vec2 pen{NAN, NAN}, start{NAN, NAN};
    std::size_t lastLine = std::string::npos;  // where the last command starts, if it is an L
    for (const BezierSegment& s : segments) {
        const auto& p = s.points;
        if (!(glm::length(p.front() - pen) <= eps)) {
            d += (d.empty() ? "M" : " M") + flip(p.front());
            start = p.front();
        }
        lastLine = std::string::npos;
        if (s.degree() == 1 || isStraight(s)) {
            lastLine = d.size();
            d += " L" + flip(p.back());
        } else if (s.degree() == 0) {
            d += " h0";  // a dot (round caps) for piecewise constant B-splines
        } else if (s.degree() == 2 && (!s.rational() || isParabolicArc(s))) {
            d += " Q" + flip(p[1]) + " " + flip(p[2]);
        } else if (s.degree() == 2) {
            // svgSegments keeps only arcs that ellipticArc takes. The flip mirrors the arc: its
            // axes turn the other way, and so does the arc. Radii and angle go back on the
            // decimals their rounding came from (a circle of 250 read 250.00000000000006).
            const SvgArc arc = ellipticArc(p[0], p[1], p[2], conicWeight(s)).value();
            auto clean = [](double x) { return num(core::withoutRoundingNoise(x)); };
            d += " A" + clean(arc.rx) + "," + clean(arc.ry) + " " + clean(-arc.rotationDegrees) + " 0 " +
                 (arc.sweep ? "0 " : "1 ") + flip(p[2]);
        } else {
            d += " C" + flip(p[1]) + " " + flip(p[2]) + " " + flip(p[3]);
        }
        pen = p.back();
    }
    // Z draws the line back to the start: a closed curve's last line there is said once, by Z.
    // (Only closed curves get Z: an open one whose ends meet would import back closed, with a
    // point fewer.)
    if (closed) {
        if (lastLine != std::string::npos && glm::length(pen - start) <= eps) d.erase(lastLine);
        d += " Z";
    }
    return d;
}

const std::array<const char*, 8> kColours = {"#1f6fd1", "#d1431f", "#2a9d3c", "#8e44ad", "#c98a00", "#00838f", "#c2185b", "#5d4037"};

}  // namespace

core::Result<std::vector<BezierSegment>> svgSegments(const core::Curve& curve, double tolerance) {
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return core::makeError("the tolerance must be a finite number > 0");
    const int degree = curve.degree();
    if (degree == 0 || degree == 1) return curve.bezierSegments();
    std::vector<BezierSegment> out;
    if (degree == 2) {
        // Quadratics as they are (SVG's Q), and the arcs of ellipses and parabolas too (SVG's A
        // and Q): all exact. Hyperbolas, and ellipses outside the arc weights, are fitted below.
        std::vector<BezierSegment> segments = curve.bezierSegments();
        bool allExact = true;
        for (BezierSegment& s : segments) {
            if (s.rational() && core::equalWeights(s.weights)) s.weights.clear();
            allExact = allExact && (!s.rational() || isEllipticArc(s) || isParabolicArc(s));
        }
        if (allExact) return segments;
    }
    // The exact route: every polynomial of degree <= 3 is a cubic Bézier (issue: through the core).
    if (auto exact = core::toCubicBezierSegments(curve); exact.ok()) return exact;
    for (const BezierSegment& s : curve.bezierSegments()) {
        if (isEllipticArc(s) || isParabolicArc(s) || isStraight(s)) {
            out.push_back(s);
            continue;
        }
        // Below about 1e-12 of the coordinates, rounding is all that is left to fit.
        double size = 0.0;
        for (const Vec2 p : s.points) size = std::max({size, std::abs(p.x), std::abs(p.y)});
        if (core::Status st = fit(s, 0.0, 1.0, std::max(tolerance, 1e-12 * size), 0, out); !st) return st.error();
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
    Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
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
    if (items.empty()) lo = hi = Vec2(0.0);
    if (!std::isfinite(hi.x - lo.x) || !std::isfinite(hi.y - lo.y))
        return core::makeError("the curves reach beyond the range of numbers");
    // The picture: the editor's canvas grown to hold the curves, as the editor frames them. A
    // document that does not meet the canvas (far from the origin) or is a small speck in it
    // gets a picture of its own, its box and a margin; else its lines would be as wide as the
    // distance from the origin, or too thin to see.
    const Vec2 canvas{options.canvasWidth, options.canvasHeight};
    const Vec2 size = hi - lo;
    const bool meetsCanvas = lo.x <= canvas.x && lo.y <= canvas.y && hi.x >= 0.0 && hi.y >= 0.0;
    const bool speck = !items.empty() && size.x < canvas.x / 20.0 && size.y < canvas.y / 20.0;
    if (meetsCanvas && !speck) {
        lo = glm::min(lo, Vec2(0.0));
        hi = glm::max(hi, canvas);
    } else {
        const double margin = 0.05 * std::max({size.x, size.y, 1e-12});
        lo -= Vec2(margin);
        hi += Vec2(margin);
    }
    const double width = hi.x - lo.x, height = hi.y - lo.y;
    // The page's displayed size: the picture's units as pixels, except that a small one is shown
    // 1000 pixels across (the viewBox keeps the document's units either way).
    const double display = std::max(width, height) < 100.0 ? 1000.0 / std::max(width, height) : 1.0;
    const Flip flip{lo.y + hi.y};
    // Line widths in the picture's units, as the editor's are in pixels of a 1000-wide canvas.
    const double stroke = std::max(width, height) / 500.0;

    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
    svg += "<!-- curvedit export: document y points up, so y here is " + num(flip.ySum) +
           " - y; polynomial curves of degree <= 3 and conic arcs of ellipses and parabolas are exact, others within " + num(options.tolerance) + " units -->\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"";
    svg += " version=\"1.1\" width=\"" + num(width * display) + "\" height=\"" + num(height * display) + "\" viewBox=\"" + num(lo.x) + " " +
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
