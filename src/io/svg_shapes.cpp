#include "io/svg_shapes.h"

#include "io/svg_attributes.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace curvedit::io {
namespace {

// The shortest text that reads back as the same double, so no digit is lost on the way
// through the path parser.
std::string number(double v) {
    std::array<char, 32> buf{};
    const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), v).ptr;
    return std::string(buf.data(), end);
}

struct PathText {
    std::string d;
    PathText& command(char c) {
        d += c;
        return *this;
    }
    PathText& pair(double x, double y) {
        d += ' ' + number(x) + ' ' + number(y);
        return *this;
    }
    // A clockwise-on-screen elliptical arc (sweep 1) to (x, y).
    PathText& arc(double rx, double ry, double x, double y) {
        d += " A " + number(rx) + ' ' + number(ry) + " 0 0 1";
        return pair(x, y).command(' ');
    }
};

// A length attribute: nullopt when absent or "auto" (SVG 2: rx, ry, width and height may say
// so; the callers apply what auto means); an error when it is not a length, or too large to
// stay finite in user units.
core::Result<std::optional<double>> length(const SvgAttributeLookup& attribute, const char* name) {
    const std::string* text = attribute(name);
    if (!text) return std::optional<double>{};
    std::size_t pos = 0;
    skipSvgSeparators(*text, pos);
    if (std::string_view(*text).substr(pos).starts_with("auto") &&
        std::all_of(text->begin() + static_cast<std::ptrdiff_t>(pos + 4), text->end(), isSvgSpace))
        return std::optional<double>{};
    const std::string quoted = std::string(name) + "=\"" + quotedForSvgMessage(*text) + "\": ";
    if (const auto v = parseSvgLength(*text)) {
        if (!std::isfinite(*v)) return core::makeError(quoted + "too large");
        return std::optional<double>{*v};
    }
    const bool percent = text->find('%') != std::string::npos;
    return core::makeError(quoted + "not a length" + (percent ? " (percentages are not supported)" : ""));
}

// Each named length (nullopt where absent or auto) into out.
template <std::size_t N>
core::Status lengths(const SvgAttributeLookup& attribute, const std::array<const char*, N>& names,
                     std::array<std::optional<double>, N>& out) {
    for (std::size_t i = 0; i < N; ++i) {
        auto v = length(attribute, names[i]);
        if (!v) return v.error();
        out[i] = *v;
    }
    return core::Ok{};
}

std::string ellipsePath(double cx, double cy, double rx, double ry) {
    if (!(rx > 0.0) || !(ry > 0.0) || !std::isfinite(cx + rx) || !std::isfinite(cy + ry)) return "";
    PathText p;
    p.command('M').pair(cx + rx, cy);
    p.arc(rx, ry, cx, cy + ry).arc(rx, ry, cx - rx, cy).arc(rx, ry, cx, cy - ry).arc(rx, ry, cx + rx, cy);
    return p.command('Z').d;
}

std::string rectPath(double x, double y, double w, double h, std::optional<double> rxIn, std::optional<double> ryIn) {
    if (!(w > 0.0) || !(h > 0.0) || !std::isfinite(x + w) || !std::isfinite(y + h)) return "";
    // One radius given stands for both; a negative one counts as absent; each at most half a side.
    const std::optional<double> rxGiven = rxIn && *rxIn >= 0.0 ? rxIn : std::nullopt;
    const std::optional<double> ryGiven = ryIn && *ryIn >= 0.0 ? ryIn : std::nullopt;
    const double rx = std::min(rxGiven.value_or(ryGiven.value_or(0.0)), w / 2.0);
    const double ry = std::min(ryGiven.value_or(rxGiven.value_or(0.0)), h / 2.0);
    PathText p;
    if (rx <= 0.0 || ry <= 0.0) {
        p.command('M').pair(x, y).command(' ').command('L').pair(x + w, y).command(' ').command('L').pair(x + w, y + h);
        p.command(' ').command('L').pair(x, y + h);
        return p.command(' ').command('Z').d;
    }
    // A side the corners use up entirely (rx = w / 2) gets no line of no length.
    const bool across = w > 2.0 * rx, down = h > 2.0 * ry;
    auto side = [&](bool keep, double sx, double sy) {
        if (keep) p.command('L').pair(sx, sy).command(' ');
    };
    p.command('M').pair(x + rx, y).command(' ');
    side(across, x + w - rx, y);
    p.arc(rx, ry, x + w, y + ry);
    side(down, x + w, y + h - ry);
    p.arc(rx, ry, x + w - rx, y + h);
    side(across, x + rx, y + h);
    p.arc(rx, ry, x, y + h - ry);
    side(down, x, y + ry);
    p.arc(rx, ry, x + rx, y);
    return p.command('Z').d;
}

core::Result<std::string> pointsPath(const SvgAttributeLookup& attribute, bool closed) {
    const std::string* text = attribute("points");
    if (!text) return std::string();
    std::size_t pos = 0;
    std::vector<double> v = svgNumberList(*text, pos);
    skipSvgSeparators(*text, pos);
    if (pos != text->size())
        return core::makeError("points=\"" + quotedForSvgMessage(*text) + "\": not a list of numbers at offset " + std::to_string(pos));
    // An odd count: SVG draws the pairs before the lone number.
    if (v.size() < 4) return std::string();
    PathText p;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) p.command(i == 0 ? 'M' : 'L').pair(v[i], v[i + 1]).command(' ');
    if (closed) p.command('Z');
    return p.d;
}

}  // namespace

bool isSvgBasicShape(std::string_view tag) {
    return tag == "rect" || tag == "circle" || tag == "ellipse" || tag == "line" || tag == "polyline" || tag == "polygon";
}

core::Result<std::string> svgBasicShapePathData(std::string_view tag, const SvgAttributeLookup& attribute) {
    if (tag == "polyline" || tag == "polygon") return pointsPath(attribute, tag == "polygon");
    if (tag == "rect") {
        std::array<std::optional<double>, 6> v;
        if (auto ok = lengths(attribute, std::array{"x", "y", "width", "height", "rx", "ry"}, v); !ok) return ok.error();
        return rectPath(v[0].value_or(0.0), v[1].value_or(0.0), v[2].value_or(0.0), v[3].value_or(0.0), v[4], v[5]);
    }
    if (tag == "circle") {
        std::array<std::optional<double>, 3> v;
        if (auto ok = lengths(attribute, std::array{"cx", "cy", "r"}, v); !ok) return ok.error();
        return ellipsePath(v[0].value_or(0.0), v[1].value_or(0.0), v[2].value_or(0.0), v[2].value_or(0.0));
    }
    if (tag == "ellipse") {
        // SVG 2: a radius that is absent or auto takes the other's value, and so does a
        // negative one (an invalid value falls back to auto).
        std::array<std::optional<double>, 4> v;
        if (auto ok = lengths(attribute, std::array{"cx", "cy", "rx", "ry"}, v); !ok) return ok.error();
        for (std::size_t r : {2u, 3u})
            if (v[r] && *v[r] < 0.0) v[r].reset();
        const double rx = v[2].value_or(v[3].value_or(0.0)), ry = v[3].value_or(v[2].value_or(0.0));
        return ellipsePath(v[0].value_or(0.0), v[1].value_or(0.0), rx, ry);
    }
    if (tag == "line") {
        std::array<std::optional<double>, 4> v;
        if (auto ok = lengths(attribute, std::array{"x1", "y1", "x2", "y2"}, v); !ok) return ok.error();
        PathText p;
        p.command('M').pair(v[0].value_or(0.0), v[1].value_or(0.0)).command(' ').command('L').pair(v[2].value_or(0.0), v[3].value_or(0.0));
        return p.d;
    }
    return core::makeError("<" + std::string(tag) + "> is not a basic shape");
}

}  // namespace curvedit::io
