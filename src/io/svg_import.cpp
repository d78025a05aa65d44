// SVG import: a small XML scanner (enough for the elements and attributes SVG files use; no DTD
// processing, so no entity expansion attacks), transform lists, and subpaths turned into curves.
#include "io/svg_import.h"

#include "core/convert.h"
#include "core/curve.h"
#include "io/file_io.h"
#include "io/svg_attributes.h"
#include "io/svg_shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <numbers>
#include <optional>

namespace curvedit::io {
namespace {

using core::BezierSegment;
using core::Vec2;

// ---------------------------------------------------------------------------------------------
// [SECTION] Affine maps and SVG transform lists
// ---------------------------------------------------------------------------------------------

/// x' = a x + c y + e, y' = b x + d y + f (the SVG matrix(a b c d e f)).
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    /// this after other: (this * other)(p) = this(other(p)).
    Affine operator*(const Affine& o) const {
        return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d, b * o.c + d * o.d,
                a * o.e + c * o.f + e, b * o.e + d * o.f + f};
    }
    /// The largest factor by which the map stretches a distance (the spectral norm).
    double stretch() const {
        const double p = a * a + b * b, q = a * c + b * d, r = c * c + d * d;
        const double mean = (p + r) / 2.0, half = std::sqrt((p - r) * (p - r) / 4.0 + q * q);
        return std::sqrt(mean + half);
    }
};

/// "translate(10 20) rotate(45, 5, 5) scale(2)": the product, left to right.
std::optional<Affine> parseTransform(std::string_view s) {
    Affine total;
    std::size_t pos = 0;
    for (;;) {
        skipSvgSeparators(s, pos);
        if (pos == s.size()) return total;
        const std::size_t nameStart = pos;
        while (pos < s.size() && std::isalpha(static_cast<unsigned char>(s[pos]))) ++pos;
        const std::string_view name = s.substr(nameStart, pos - nameStart);
        while (pos < s.size() && isSvgSpace(s[pos])) ++pos;
        if (pos == s.size() || s[pos] != '(') return std::nullopt;
        ++pos;
        const std::vector<double> v = svgNumberList(s, pos);
        skipSvgSeparators(s, pos);
        if (pos == s.size() || s[pos] != ')') return std::nullopt;
        ++pos;
        const double deg = std::numbers::pi / 180.0;
        Affine m;
        if (name == "matrix" && v.size() == 6) {
            m = {v[0], v[1], v[2], v[3], v[4], v[5]};
        } else if (name == "translate" && (v.size() == 1 || v.size() == 2)) {
            m.e = v[0];
            m.f = v.size() == 2 ? v[1] : 0.0;
        } else if (name == "scale" && (v.size() == 1 || v.size() == 2)) {
            m.a = v[0];
            m.d = v.size() == 2 ? v[1] : v[0];
        } else if (name == "rotate" && (v.size() == 1 || v.size() == 3)) {
            const double cs = std::cos(v[0] * deg), sn = std::sin(v[0] * deg);
            m = {cs, sn, -sn, cs, 0, 0};
            if (v.size() == 3) m = Affine{1, 0, 0, 1, v[1], v[2]} * m * Affine{1, 0, 0, 1, -v[1], -v[2]};
        } else if (name == "skewX" && v.size() == 1) {
            m.c = std::tan(v[0] * deg);
        } else if (name == "skewY" && v.size() == 1) {
            m.b = std::tan(v[0] * deg);
        } else {
            return std::nullopt;
        }
        total = total * m;
    }
}

// ---------------------------------------------------------------------------------------------
// [SECTION] XML scanning
// ---------------------------------------------------------------------------------------------

struct Tag {
    std::string name;
    std::map<std::string, std::string> attributes;
    bool closing = false;      ///< </name>
    bool selfClosing = false;  ///< <name ... />
    std::size_t offset = 0;
};

struct XmlFailure {
    std::size_t offset;
    std::string what;
};

/// Replaces the predefined and numeric character references; others are left as written.
std::string decodeEntities(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '&') {
            out += s[i];
            continue;
        }
        const std::size_t semi = s.find(';', i);
        if (semi == std::string_view::npos || semi - i > 10) {
            out += s[i];
            continue;
        }
        const std::string_view ref = s.substr(i + 1, semi - i - 1);
        static const std::map<std::string_view, char> named = {{"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
        if (const auto it = named.find(ref); it != named.end()) {
            out += it->second;
        } else if (ref.size() > 1 && ref[0] == '#') {
            // Only ASCII matters in path data and transforms; other characters are kept as '?'.
            const bool hex = ref[1] == 'x' || ref[1] == 'X';
            unsigned long code = 0;
            for (std::size_t k = hex ? 2 : 1; k < ref.size(); ++k) {
                const int digit = std::isdigit(static_cast<unsigned char>(ref[k])) ? ref[k] - '0'
                                  : hex && std::isxdigit(static_cast<unsigned char>(ref[k])) ? std::tolower(ref[k]) - 'a' + 10 : -1;
                if (digit < 0 || code > 0x10ffff) { code = '?'; break; }
                code = code * (hex ? 16 : 10) + static_cast<unsigned long>(digit);
            }
            out += code < 0x80 ? static_cast<char>(code) : '?';
        } else {
            out.append(s.substr(i, semi - i + 1));
        }
        i = semi;
    }
    return out;
}

class XmlScanner {
public:
    explicit XmlScanner(std::string_view text) : m_s(text) {}

    /// The next tag, skipping text, comments, CDATA, processing instructions and DOCTYPE.
    std::optional<Tag> next() {
        for (;;) {
            const std::size_t lt = m_s.find('<', m_pos);
            if (lt == std::string_view::npos) return std::nullopt;
            m_pos = lt;
            if (skipOver("<!--", "-->") || skipOver("<![CDATA[", "]]>") || skipOver("<?", "?>")) continue;
            if (m_s.substr(m_pos, 2) == "<!") {
                // <!DOCTYPE ...> possibly with an internal subset [...]: skipped, never expanded.
                const std::size_t bracket = m_s.find('[', m_pos), gt = m_s.find('>', m_pos);
                const std::size_t end = bracket < gt ? m_s.find("]>", bracket) : gt;
                if (end == std::string_view::npos) fail("unterminated <!...>");
                m_pos = end + (bracket < gt ? 2 : 1);
                continue;
            }
            return tag();
        }
    }

    /// 1-based line of an offset. Tags come in order, so counting on from the last answer keeps
    /// a file of many paths linear instead of quadratic.
    std::size_t lineOf(std::size_t offset) {
        offset = std::min(offset, m_s.size());
        if (offset < m_lineOffset) m_lineOffset = 0, m_line = 1;
        m_line += static_cast<std::size_t>(std::count(m_s.begin() + static_cast<std::ptrdiff_t>(m_lineOffset),
                                                      m_s.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
        m_lineOffset = offset;
        return m_line;
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw XmlFailure{m_pos, what}; }

    bool skipOver(std::string_view open, std::string_view close) {
        if (m_s.substr(m_pos, open.size()) != open) return false;
        const std::size_t end = m_s.find(close, m_pos + open.size());
        if (end == std::string_view::npos) fail("unterminated " + std::string(open));
        m_pos = end + close.size();
        return true;
    }

    static bool isNameChar(char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == ':' || ch == '-' || ch == '_' || ch == '.' ||
               static_cast<unsigned char>(ch) >= 0x80;
    }

    std::string name() {
        const std::size_t start = m_pos;
        while (m_pos < m_s.size() && isNameChar(m_s[m_pos])) ++m_pos;
        if (m_pos == start) fail("expected a name");
        return std::string(m_s.substr(start, m_pos - start));
    }

    void spaces() {
        while (m_pos < m_s.size() && isSvgSpace(m_s[m_pos])) ++m_pos;
    }

    Tag tag() {
        Tag t;
        t.offset = m_pos;
        ++m_pos;  // '<'
        if (m_pos < m_s.size() && m_s[m_pos] == '/') {
            t.closing = true;
            ++m_pos;
        }
        t.name = name();
        for (;;) {
            spaces();
            if (m_pos >= m_s.size()) fail("unterminated <" + t.name + ">");
            if (m_s[m_pos] == '>') {
                ++m_pos;
                return t;
            }
            if (m_s.substr(m_pos, 2) == "/>") {
                m_pos += 2;
                t.selfClosing = true;
                return t;
            }
            std::string key = name();
            spaces();
            if (m_pos >= m_s.size() || m_s[m_pos] != '=') fail("expected '=' after attribute " + key);
            ++m_pos;
            spaces();
            if (m_pos >= m_s.size() || (m_s[m_pos] != '"' && m_s[m_pos] != '\'')) fail("expected a quoted value for " + key);
            const char quote = m_s[m_pos++];
            const std::size_t end = m_s.find(quote, m_pos);
            if (end == std::string_view::npos) fail("unterminated value of " + key);
            t.attributes[key] = decodeEntities(m_s.substr(m_pos, end - m_pos));
            m_pos = end + 1;
        }
    }

    std::string_view m_s;
    std::size_t m_pos = 0;
    std::size_t m_lineOffset = 0;
    std::size_t m_line = 1;
};

// ---------------------------------------------------------------------------------------------
// [SECTION] Subpaths to curves
// ---------------------------------------------------------------------------------------------

BezierSegment polynomial(std::initializer_list<Vec2> points) { return BezierSegment{points, {}, 0.0, 1.0}; }

BezierSegment elevatedTo(BezierSegment s, int degree) {
    while (s.degree() < degree) s = core::elevate(s);
    return s;
}

/// Bounding-box diagonal of all control points, at least 1: the scale of "equal" comparisons.
double sizeOf(const std::vector<BezierSegment>& pieces) {
    Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
    for (const auto& s : pieces)
        for (const Vec2 p : s.points) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    return std::max(1.0, glm::length(hi - lo));
}

/// Gives the pieces consecutive unit intervals (as the composite families have them).
void numberPieces(std::vector<BezierSegment>& pieces) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        pieces[i].t0 = static_cast<double>(i);
        pieces[i].t1 = static_cast<double>(i + 1);
    }
}

core::Result<core::CurveSpec> specFromPieces(std::vector<BezierSegment> pieces, bool closedPath) {
    if (pieces.empty()) return core::makeError("nothing is drawn");
    numberPieces(pieces);
    const double size = sizeOf(pieces);
    const double eps = 1e-9 * size;
    // Z closes with a straight line unless the path is already back at its start; relative
    // coordinates may miss it by rounding, which is then snapped shut.
    const bool closed = closedPath && glm::length(pieces.back().points.back() - pieces.front().points.front()) <= eps;
    if (closed) pieces.back().points.back() = pieces.front().points.front();

    const bool rational = std::any_of(pieces.begin(), pieces.end(), [](const BezierSegment& s) { return s.rational(); });
    int degree = 1;
    for (const auto& s : pieces) degree = std::max(degree, s.degree());
    core::CurveSpec spec;
    if (degree == 1) {
        spec.type = core::CurveType::Polyline;
        spec.points.push_back(pieces.front().points.front());
        for (const auto& s : pieces) spec.points.push_back(s.points.back());
        if (closed && spec.points.size() >= 4) {
            spec.points.pop_back();
            spec.closed = true;
        }
        return spec;
    }
    if (rational) {
        // One NURBS: every piece elevated to the common degree p and joined with inner knots of
        // multiplicity p, so each piece is exactly one span. Arc pieces end with weight 1.
        spec.type = core::CurveType::Nurbs;
        spec.degree = degree;
        spec.knotKind = core::KnotKind::Explicit;
        spec.knots.assign(static_cast<std::size_t>(degree + 1), 0.0);
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            BezierSegment s = elevatedTo(pieces[i], degree);
            if (!s.rational()) s.weights.assign(s.points.size(), 1.0);
            for (std::size_t k = i == 0 ? 0 : 1; k < s.points.size(); ++k) {
                spec.points.push_back(s.points[k]);
                spec.weights.push_back(s.weights[k]);
            }
            const double knot = static_cast<double>(i + 1);
            spec.knots.insert(spec.knots.end(), static_cast<std::size_t>(i + 1 == pieces.size() ? degree + 1 : degree), knot);
        }
        return spec;
    }
    // Polynomial pieces: one composite Bézier of their highest degree, so that a path of
    // quadratics (Q, T) stays quadratic.
    for (auto& s : pieces) s = elevatedTo(s, degree);
    return core::compositeBezierFromSegments(pieces, closed, size);
}

// ---------------------------------------------------------------------------------------------
// [SECTION] The document walk
// ---------------------------------------------------------------------------------------------

struct Frame {
    std::string name;
    Affine transform;  ///< from this element's user space to the root's
    bool hidden;       ///< inside defs, clipPath, ...: not drawn, not imported
};

struct ImportedPath {
    std::string element;  ///< "path", or the basic shape it was ("circle")
    std::string name;
    std::vector<Subpath> subpaths;
    Affine transform;
    std::size_t line;
};

struct Failure {
    std::string message;
};

constexpr std::size_t kMaxPieces = 1'000'000;

}  // namespace

core::Result<core::CurveSpec> curveFromSubpath(const Subpath& subpath, const SvgImportOptions& options) {
    std::vector<BezierSegment> pieces;
    for (const PathSegment& seg : subpath.segments) {
        const auto& p = seg.points;
        switch (seg.kind) {
            case PathSegment::Kind::Line: pieces.push_back(polynomial({p[0], p[1]})); break;
            case PathSegment::Kind::Quadratic: pieces.push_back(polynomial({p[0], p[1], p[2]})); break;
            case PathSegment::Kind::Cubic: pieces.push_back(polynomial({p[0], p[1], p[2], p[3]})); break;
            case PathSegment::Kind::Arc: {
                const auto arc = options.arcsAsNurbs ? arcToRationalQuadratics(seg) : arcToCubics(seg, options.tolerance);
                pieces.insert(pieces.end(), arc.begin(), arc.end());
                break;
            }
        }
        // Arcs as cubics multiply: bound the memory a hostile file (or tolerance) can take.
        if (pieces.size() > kMaxPieces)
            return core::makeError("more than " + std::to_string(kMaxPieces) + " curve pieces; try a larger --tolerance");
    }
    return specFromPieces(std::move(pieces), subpath.closed);
}

core::Result<model::Document> importSvg(std::string_view svg, const std::string& sourceName, const SvgImportOptions& options) {
    if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
        return core::makeError(sourceName + ": the tolerance must be a finite number > 0");
    XmlScanner xml(svg);
    std::vector<ImportedPath> paths;
    std::optional<double> flipSum;  // minY + maxY of the root viewport in user units
    try {
        std::vector<Frame> stack;
        std::map<std::string, std::size_t> elementCount;  // paths and each kind of basic shape, for names
        std::size_t segmentCount = 0;
        bool sawSvg = false;
        while (auto tag = xml.next()) {
            const std::size_t line = xml.lineOf(tag->offset);
            if (tag->closing) {
                // Tolerant of sloppy nesting: close up to the matching open element.
                const auto match = std::find_if(stack.rbegin(), stack.rend(), [&](const Frame& f) { return f.name == tag->name; });
                if (match != stack.rend()) stack.erase(std::next(match).base(), stack.end());
                continue;
            }
            const auto attr = [&](const char* key) -> const std::string* {
                const auto it = tag->attributes.find(key);
                return it == tag->attributes.end() ? nullptr : &it->second;
            };
            Frame frame{tag->name, stack.empty() ? Affine{} : stack.back().transform, !stack.empty() && stack.back().hidden};
            static const std::vector<std::string> hiddenContainers = {"defs", "clipPath", "mask", "symbol", "marker", "pattern", "metadata"};
            if (std::find(hiddenContainers.begin(), hiddenContainers.end(), tag->name) != hiddenContainers.end()) frame.hidden = true;
            // The control polygon and point layers of our own export are pictures of controls,
            // not curves: importing them would add a curve per control polygon.
            if (const std::string* cls = attr("class"); cls && cls->find("curvedit-helper") != std::string::npos) frame.hidden = true;
            if (const std::string* t = attr("transform")) {
                const auto m = parseTransform(*t);
                if (!m) throw Failure{sourceName + ":" + std::to_string(line) + ": <" + tag->name + "> transform=\"" + quotedForSvgMessage(*t) + "\": not an SVG transform list"};
                frame.transform = frame.transform * *m;
            }
            if (tag->name == "svg" && !sawSvg) {
                sawSvg = true;
                if (const std::string* vb = attr("viewBox")) {
                    std::size_t pos = 0;
                    const auto v = svgNumberList(*vb, pos);
                    if (v.size() == 4 && v[3] > 0) flipSum = 2.0 * v[1] + v[3];
                } else if (const std::string* h = attr("height")) {
                    if (const auto height = parseSvgLength(*h)) flipSum = *height;
                }
            }
            const bool shape = isSvgBasicShape(tag->name);
            if ((tag->name == "path" || shape) && !frame.hidden) {
                const std::size_t count = ++elementCount[tag->name];
                const std::string* id = attr("id");
                const std::string* label = attr("inkscape:label");
                std::string name = label ? *label : id ? *id : tag->name + " " + std::to_string(count);
                const auto where = [&] { return sourceName + ":" + std::to_string(line) + ": " + tag->name + " '" + quotedForSvgMessage(name) + "': "; };
                // A basic shape is the path SVG defines it to be.
                std::string data;
                if (shape) {
                    auto d = svgBasicShapePathData(tag->name, attr);
                    if (!d.ok()) throw Failure{where() + d.error().message};
                    data = std::move(d.value());
                } else if (const std::string* d = attr("d")) {
                    data = *d;
                }
                auto parsed = parsePathData(data, 1'000'000 - std::min<std::size_t>(segmentCount, 999'999));
                if (!parsed.ok()) throw Failure{where() + parsed.error().message};
                for (const auto& s : parsed.value()) segmentCount += s.segments.size();
                if (!parsed->empty()) paths.push_back({tag->name, std::move(name), std::move(parsed.value()), frame.transform, line});
            }
            if (!tag->selfClosing) stack.push_back(std::move(frame));
        }
        if (!sawSvg) throw Failure{sourceName + ": no <svg> element; is this an SVG file?"};
    } catch (const XmlFailure& f) {
        return core::makeError(sourceName + ":" + std::to_string(xml.lineOf(f.offset)) + ": malformed XML: " + f.what);
    } catch (const Failure& f) {
        return core::makeError(f.message);
    }

    // Curves in root user space, then mirrored about the viewport's horizontal middle line.
    model::Document doc;
    double lo = INFINITY, hi = -INFINITY;
    std::size_t totalPoints = 0;
    for (const ImportedPath& path : paths) {
        SvgImportOptions local = options;
        // The transform may enlarge the arcs' error: ask for less before it.
        local.tolerance = options.tolerance / std::max(path.transform.stretch(), 1e-300);
        for (std::size_t k = 0; k < path.subpaths.size(); ++k) {
            auto spec = curveFromSubpath(path.subpaths[k], local);
            if (!spec.ok())
                return core::makeError(sourceName + ":" + std::to_string(path.line) + ": " + path.element + " '" + quotedForSvgMessage(path.name) + "' subpath " +
                                       std::to_string(k + 1) + ": " + spec.error().message);
            for (Vec2& p : spec->points) {
                p = path.transform.apply(p);
                lo = std::min(lo, p.y);
                hi = std::max(hi, p.y);
            }
            totalPoints += spec->points.size();
            if (totalPoints > 1'000'000)
                return core::makeError(sourceName + ": more than 1000000 points in total, the most a curvedit document holds");
            doc.curves.push_back({model::uniqueCurveName(doc, path.name), std::move(spec.value()), ""});
        }
    }
    const double sum = flipSum.value_or(doc.curves.empty() ? 0.0 : lo + hi);
    for (auto& c : doc.curves) {
        for (Vec2& p : c.spec.points) {
            p.y = sum - p.y;
            if (!core::isFinite(p)) return core::makeError(sourceName + ": path '" + quotedForSvgMessage(c.name) + "': coordinates overflow after the transform");
        }
        // A transform with a reflection or the flip may reverse the turning sense; geometry is
        // unchanged, and makeCurve is the final judge of the spec.
        if (auto made = core::makeCurve(c.spec); !made.ok())
            return core::makeError(sourceName + ": path '" + quotedForSvgMessage(c.name) + "': " + made.error().message);
    }
    return doc;
}

core::Result<model::Document> importSvgFile(const std::filesystem::path& path, const SvgImportOptions& options) {
    auto text = readFileLimited(path, 256u * 1024u * 1024u);
    if (!text.ok()) return text.error();
    return importSvg(text.value(), path.string(), options);
}

}  // namespace curvedit::io
