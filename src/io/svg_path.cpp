// SVG path data parsing (SVG 1.1 section 8.3 grammar) and the elliptical arc conversion of
// implementation note F.6 (endpoint to center parameterisation, out-of-range radii).
#include "io/svg_path.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

namespace curvedit::io {
namespace {

using core::Vec2;

// ---------------------------------------------------------------------------------------------
// [SECTION] Parser
// ---------------------------------------------------------------------------------------------

/// Thrown inside this file only, caught in parsePathData.
struct ParseFailure {
    std::size_t offset;
    std::string what;
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

class PathParser {
public:
    PathParser(std::string_view d, std::size_t maxSegments) : m_d(d), m_maxSegments(maxSegments) {}

    std::vector<Subpath> parse() {
        skipSpaces();
        if (m_pos == m_d.size()) return {};
        if (m_d[m_pos] != 'M' && m_d[m_pos] != 'm') fail("path data must start with a moveto (M or m)");
        char command = 0;
        while (skipSpaces(), m_pos < m_d.size()) {
            const char c = m_d[m_pos];
            if (std::string_view("MmLlHhVvCcSsQqTtAaZz").find(c) != std::string_view::npos) {
                command = c;
                ++m_pos;
            } else if (!startsNumber()) {
                fail(std::string("unexpected '") + printable(c) + "'; expected a command letter (MLHVCSQTAZ) or a number");
            } else if (command == 0 || command == 'Z' || command == 'z') {
                fail("a number without a command (Z takes no numbers)");
            }
            m_command = command;  // a letter, or the same command again with new numbers
            run(command);
            // After a moveto, further coordinate pairs are implicit linetos.
            if (command == 'M') command = 'L';
            if (command == 'm') command = 'l';
            m_previous = command;
            skipSpaces();
            if (m_pos < m_d.size() && m_d[m_pos] == ',') {
                ++m_pos;
                skipSpaces();
                if (m_pos == m_d.size() || !startsNumber()) fail("expected a number after ','");
            }
        }
        std::vector<Subpath> drawn;
        for (Subpath& s : m_subpaths)
            if (!s.segments.empty()) drawn.push_back(std::move(s));
        return drawn;
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw ParseFailure{m_pos, what}; }

    static std::string printable(char c) {
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x20 && u < 0x7f) return std::string(1, c);
        char buffer[8];
        std::snprintf(buffer, sizeof buffer, "\\x%02x", u);
        return buffer;
    }

    void skipSpaces() {
        while (m_pos < m_d.size() && isSpace(m_d[m_pos])) ++m_pos;
    }

    bool startsNumber() const {
        const char c = m_d[m_pos];
        return isDigit(c) || c == '.' || c == '-' || c == '+';
    }

    /// Whitespace and at most one comma between two numbers of one command.
    void separator() {
        skipSpaces();
        if (m_pos < m_d.size() && m_d[m_pos] == ',') {
            ++m_pos;
            skipSpaces();
        }
    }

    double number() {
        separator();
        const std::size_t start = m_pos;
        double value = 0.0;
        if (readSvgNumber(m_d, m_pos, value)) return value;
        if (m_pos < m_d.size() && startsNumber()) {
            std::size_t end = start + 1;
            while (end < m_d.size() && (isDigit(m_d[end]) || std::string_view(".eE+-").find(m_d[end]) != std::string_view::npos)) ++end;
            fail("the number " + std::string(m_d.substr(start, end - start)) + " is malformed or out of range");
        }
        fail(m_pos < m_d.size() ? "expected a number after '" + printable(m_command) + "', found '" + printable(m_d[m_pos]) + "'"
                                : "the path data ends where a number of '" + printable(m_command) + "' was expected");
    }

    /// Arc flags are one character each and may be written without separators ("a5 5 0 015 5").
    bool flag() {
        separator();
        if (m_pos < m_d.size() && (m_d[m_pos] == '0' || m_d[m_pos] == '1')) return m_d[m_pos++] == '1';
        fail("expected an arc flag, 0 or 1");
    }

    Vec2 point(bool relative) {
        const double x = number();
        const double y = number();
        return relative ? m_current + Vec2(x, y) : Vec2(x, y);
    }

    Subpath& open() {
        // A drawing command after Z continues from the closed subpath's start in a new subpath.
        if (m_subpaths.empty() || m_subpaths.back().closed) m_subpaths.push_back({});
        return m_subpaths.back();
    }

    void add(PathSegment s) {
        if (++m_segments > m_maxSegments) fail("more than " + std::to_string(m_maxSegments) + " path segments");
        open().segments.push_back(s);
        m_current = s.end();
    }

    void run(char command) {
        const bool rel = std::islower(static_cast<unsigned char>(command)) != 0;
        const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
        PathSegment s;
        s.points[0] = m_current;
        switch (upper) {
            case 'M':
                m_current = m_start = point(rel);
                m_subpaths.push_back({});
                m_lastControl = m_current;
                return;
            case 'Z':
                if (!m_subpaths.empty() && !m_subpaths.back().closed) {
                    Subpath& sub = m_subpaths.back();
                    if (!sub.segments.empty() && m_current != m_start) {
                        s.kind = PathSegment::Kind::Line;
                        s.points[1] = m_start;
                        add(s);
                    }
                    sub.closed = true;
                }
                m_current = m_lastControl = m_start;
                return;
            case 'L': s.kind = PathSegment::Kind::Line; s.points[1] = point(rel); break;
            case 'H': s.kind = PathSegment::Kind::Line; s.points[1] = {number() + (rel ? m_current.x : 0.0), m_current.y}; break;
            case 'V': s.kind = PathSegment::Kind::Line; s.points[1] = {m_current.x, number() + (rel ? m_current.y : 0.0)}; break;
            case 'C':
                s.kind = PathSegment::Kind::Cubic;
                s.points[1] = point(rel);
                s.points[2] = point(rel);
                s.points[3] = point(rel);
                break;
            case 'S':
                s.kind = PathSegment::Kind::Cubic;
                s.points[1] = reflected("CcSs");
                s.points[2] = point(rel);
                s.points[3] = point(rel);
                break;
            case 'Q':
                s.kind = PathSegment::Kind::Quadratic;
                s.points[1] = point(rel);
                s.points[2] = point(rel);
                break;
            case 'T':
                s.kind = PathSegment::Kind::Quadratic;
                s.points[1] = reflected("QqTt");
                s.points[2] = point(rel);
                break;
            case 'A':
                s.kind = PathSegment::Kind::Arc;
                s.radii = {std::abs(number()), std::abs(number())};
                s.rotationDegrees = number();
                s.largeArc = flag();
                s.sweep = flag();
                s.points[1] = point(rel);
                break;
            default: fail("unknown command");
        }
        // Remember the control point that S and T reflect.
        if (s.kind == PathSegment::Kind::Cubic) m_lastControl = s.points[2];
        else if (s.kind == PathSegment::Kind::Quadratic) m_lastControl = s.points[1];
        else m_lastControl = s.end();
        add(s);
    }

    /// The reflection of the previous control point, if the previous command was one of kinds.
    Vec2 reflected(std::string_view kinds) const {
        if (m_previous != 0 && kinds.find(m_previous) != std::string_view::npos) return 2.0 * m_current - m_lastControl;
        return m_current;
    }

    std::string_view m_d;
    std::size_t m_maxSegments;
    std::size_t m_pos = 0;
    char m_command = 0;
    std::size_t m_segments = 0;
    char m_previous = 0;
    Vec2 m_current{0.0, 0.0};
    Vec2 m_start{0.0, 0.0};
    Vec2 m_lastControl{0.0, 0.0};
    std::vector<Subpath> m_subpaths;
};

// ---------------------------------------------------------------------------------------------
// [SECTION] Arcs
// ---------------------------------------------------------------------------------------------

/// An arc in center form: the affine image of the unit circle's arc [theta, theta + delta].
struct CenterArc {
    Vec2 center;
    Vec2 axisX;  ///< image of (1, 0): rx (cos phi, sin phi)
    Vec2 axisY;  ///< image of (0, 1): ry (-sin phi, cos phi)
    double theta = 0.0;
    double delta = 0.0;
    Vec2 map(Vec2 q) const { return center + q.x * axisX + q.y * axisY; }
};

double angleBetween(Vec2 u, Vec2 v) { return std::atan2(core::cross(u, v), glm::dot(u, v)); }

/// SVG F.6.5 (endpoint to center) with F.6.6 (radii scaled up until the arc fits), written in
/// coordinates divided by the radii so that nothing is squared: radii of 1e-300 or 1e300 would
/// otherwise underflow or overflow into NaN. Nullopt when no finite arc results (then the arc
/// is drawn as the straight line SVG prescribes for degenerate radii).
std::optional<CenterArc> centerForm(const PathSegment& a) {
    const Vec2 p1 = a.points[0], p2 = a.points[1];
    double rx = std::abs(a.radii.x), ry = std::abs(a.radii.y);
    const double phi = a.rotationDegrees * std::numbers::pi / 180.0;
    const double c = std::cos(phi), s = std::sin(phi);
    const Vec2 h = (p1 - p2) / 2.0;
    const Vec2 q{c * h.x + s * h.y, -s * h.x + c * h.y};
    Vec2 n{q.x / rx, q.y / ry};  // the half chord in units of the radii
    const double root = std::hypot(n.x, n.y);  // sqrt(lambda) of F.6.6, without squaring
    if (!std::isfinite(root) || !(root > 0.0)) return std::nullopt;
    if (root > 1.0) {
        const double grow = root;
        rx *= grow;
        ry *= grow;
        n /= grow;
    }
    const double fit = glm::dot(n, n);
    double k = std::sqrt(std::max(0.0, (1.0 - fit) / fit));
    if (a.largeArc == a.sweep) k = -k;
    const Vec2 cq{k * rx * n.y, -k * ry * n.x};
    CenterArc arc;
    arc.center = Vec2{c * cq.x - s * cq.y, s * cq.x + c * cq.y} + (p1 + p2) / 2.0;
    arc.axisX = rx * Vec2{c, s};
    arc.axisY = ry * Vec2{-s, c};
    const Vec2 u{n.x - k * n.y, n.y + k * n.x};
    const Vec2 v{-n.x - k * n.y, -n.y + k * n.x};
    arc.theta = std::atan2(u.y, u.x);
    arc.delta = angleBetween(u, v);
    if (!a.sweep && arc.delta > 0) arc.delta -= 2.0 * std::numbers::pi;
    if (a.sweep && arc.delta < 0) arc.delta += 2.0 * std::numbers::pi;
    if (!core::isFinite(arc.center) || !core::isFinite(arc.axisX) || !core::isFinite(arc.axisY) || !std::isfinite(arc.theta) ||
        !std::isfinite(arc.delta))
        return std::nullopt;
    return arc;
}

enum class ArcCase { Nothing, Line, Curve };

ArcCase arcCase(const PathSegment& a) {
    if (a.points[0] == a.points[1]) return ArcCase::Nothing;  // SVG: the arc is omitted
    if (a.radii.x == 0.0 || a.radii.y == 0.0) return ArcCase::Line;
    return ArcCase::Curve;
}

core::BezierSegment lineSegment(Vec2 a, Vec2 b) { return core::BezierSegment{{a, b}, {}, 0.0, 1.0}; }

core::BezierSegment straightCubic(Vec2 p, Vec2 q) {
    return core::BezierSegment{{p, p + (q - p) / 3.0, p + 2.0 * (q - p) / 3.0, q}, {}, 0.0, 1.0};
}

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// The standard cubic of a unit-circle arc of angle delta starting at angle a (k = 4/3 tan(d/4)).
std::array<Vec2, 4> unitCubic(double a, double delta) {
    const double k = 4.0 / 3.0 * std::tan(delta / 4.0);
    const Vec2 p0 = unit(a), p3 = unit(a + delta);
    return {p0, p0 + k * Vec2(-p0.y, p0.x), p3 - k * Vec2(-p3.y, p3.x), p3};
}

/// Largest distance between that cubic and the unit circle (the nearest circle point is along
/// the radius), measured at 64 parameters; the error curve is smooth with one or two humps.
double unitCubicError(double delta) {
    const auto p = unitCubic(0.0, delta);
    double worst = 0.0;
    for (int i = 1; i < 64; ++i) {
        const double u = i / 64.0, v = 1.0 - u;
        const Vec2 b = v * v * v * p[0] + 3.0 * v * v * u * p[1] + 3.0 * v * u * u * p[2] + u * u * u * p[3];
        worst = std::max(worst, std::abs(glm::length(b) - 1.0));
    }
    return worst;
}

}  // namespace

bool readSvgNumber(std::string_view d, std::size_t& pos, double& value) {
    std::size_t i = pos;
    if (i < d.size() && (d[i] == '+' || d[i] == '-')) ++i;
    const std::size_t digitsStart = i;
    while (i < d.size() && isDigit(d[i])) ++i;
    std::size_t mantissaDigits = i - digitsStart;
    if (i < d.size() && d[i] == '.') {
        ++i;
        const std::size_t fraction = i;
        while (i < d.size() && isDigit(d[i])) ++i;
        mantissaDigits += i - fraction;
    }
    if (mantissaDigits == 0) return false;
    // An exponent only if digits follow: in "1e" or "2em" the 'e' is not part of the number.
    if (i < d.size() && (d[i] == 'e' || d[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < d.size() && (d[j] == '+' || d[j] == '-')) ++j;
        if (j < d.size() && isDigit(d[j])) {
            while (j < d.size() && isDigit(d[j])) ++j;
            i = j;
        }
    }
    const char* first = d.data() + pos + (d[pos] == '+' ? 1 : 0);
    double parsed = 0.0;
    const auto [end, ec] = std::from_chars(first, d.data() + i, parsed);
    if (ec != std::errc() || end != d.data() + i || !std::isfinite(parsed)) return false;
    value = parsed;
    pos = i;
    return true;
}

core::Vec2 PathSegment::end() const {
    switch (kind) {
        case Kind::Line: return points[1];
        case Kind::Quadratic: return points[2];
        case Kind::Cubic: return points[3];
        case Kind::Arc: return points[1];
    }
    return points[1];
}

core::Result<std::vector<Subpath>> parsePathData(std::string_view data, std::size_t maxSegments) {
    try {
        PathParser parser(data, maxSegments);
        return parser.parse();
    } catch (const ParseFailure& f) {
        return core::makeError("path data at offset " + std::to_string(f.offset) + ": " + f.what);
    }
}

std::vector<core::BezierSegment> arcToRationalQuadratics(const PathSegment& a) {
    switch (arcCase(a)) {
        case ArcCase::Nothing: return {};
        case ArcCase::Line: return {lineSegment(a.points[0], a.points[1])};
        case ArcCase::Curve: break;
    }
    const auto center = centerForm(a);
    if (!center) return {lineSegment(a.points[0], a.points[1])};
    const CenterArc& arc = *center;
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(arc.delta) / (std::numbers::pi / 2.0) - 1e-9)));
    const double step = arc.delta / pieces;
    std::vector<core::BezierSegment> out;
    for (int i = 0; i < pieces; ++i) {
        // Unit circle: ends on the circle, the middle control where the end tangents meet, with
        // weight cos(step/2): exactly the circle, and so (affine invariance) exactly the ellipse.
        const double a0 = arc.theta + i * step;
        const double w = std::cos(step / 2.0);
        core::BezierSegment s;
        s.points = {arc.map(unit(a0)), arc.map(unit(a0 + step / 2.0) / w), arc.map(unit(a0 + step))};
        s.weights = {1.0, w, 1.0};
        s.t0 = i;
        s.t1 = i + 1;
        out.push_back(std::move(s));
    }
    // The end points as written, not as recomputed through cos and sin.
    out.front().points.front() = a.points[0];
    out.back().points.back() = a.points[1];
    return out;
}

std::vector<core::BezierSegment> arcToCubics(const PathSegment& a, double tolerance) {
    switch (arcCase(a)) {
        case ArcCase::Nothing: return {};
        case ArcCase::Line: return {straightCubic(a.points[0], a.points[1])};
        case ArcCase::Curve: break;
    }
    const auto center = centerForm(a);
    if (!center) return {straightCubic(a.points[0], a.points[1])};
    const CenterArc& arc = *center;
    // The affine map stretches distances by at most its larger radius.
    const double stretch = std::max(glm::length(arc.axisX), glm::length(arc.axisY));
    int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(arc.delta) / (std::numbers::pi / 2.0) - 1e-9)));
    while (pieces < 4096 && unitCubicError(arc.delta / pieces) * stretch > tolerance) pieces *= 2;
    const double step = arc.delta / pieces;
    std::vector<core::BezierSegment> out;
    for (int i = 0; i < pieces; ++i) {
        const auto p = unitCubic(arc.theta + i * step, step);
        out.push_back(core::BezierSegment{{arc.map(p[0]), arc.map(p[1]), arc.map(p[2]), arc.map(p[3])}, {}, double(i), double(i + 1)});
    }
    out.front().points.front() = a.points[0];
    out.back().points.back() = a.points[1];
    return out;
}

}  // namespace curvedit::io
