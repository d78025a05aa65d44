// Reading and writing curvedit JSON documents. Two passes on load: a SAX pass that finds syntax
// errors with their line:column and enforces the depth and size limits without building anything,
// then a DOM pass whose every value is checked against the format with a path for each error.
#include "io/json_format.h"

#include "core/curve.h"
#include "core/number_format.h"
#include "io/file_io.h"
#include "io/json_members.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace curvedit::io {
namespace {

using json = nlohmann::json;
using core::CurveSpec;
using core::CurveType;
using core::Vec2;

// ---------------------------------------------------------------------------------------------
// [SECTION] Messages
// ---------------------------------------------------------------------------------------------

/// Control characters (and DEL) as \xNN so that a message stays one printable line.
std::string printable(std::string_view s) {
    std::string out;
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
            static const char* hex = "0123456789abcdef";
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 15];
        } else {
            out += c;
        }
    }
    return out;
}

struct TextPosition {
    std::size_t line = 1;
    std::size_t column = 1;
};

/// 1-based line and column (in bytes) of the byte at offset.
TextPosition positionOf(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    TextPosition p;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++p.line;
            lineStart = i + 1;
        }
    }
    p.column = offset - lineStart + 1;
    return p;
}

std::string at(const std::string& source, std::string_view text, std::size_t offset) {
    const TextPosition p = positionOf(text, offset);
    return source + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + ": ";
}

/// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 3: syntax error while
/// parsing value - invalid literal; last read: '...'; expected ..." without the prefix and the
/// echo of the input (which may hold invalid UTF-8 and says nothing the position does not).
std::string syntaxDetail(std::string what) {
    if (const auto colon = what.find("column "); colon != std::string::npos) {
        const auto end = what.find(": ", colon);
        if (end != std::string::npos) what.erase(0, end + 2);
    } else if (const auto bracket = what.find("] "); bracket != std::string::npos) {
        what.erase(0, bracket + 2);
    }
    if (const auto lastRead = what.find("; last read: '"); lastRead != std::string::npos) {
        const auto expected = what.find("'; expected", lastRead);
        what.erase(lastRead, expected == std::string::npos ? std::string::npos : expected + 1 - lastRead);
    }
    const std::string noise = "while parsing value - ";
    if (const auto n = what.find(noise); n != std::string::npos) what.erase(n, noise.size());
    return printable(what);
}

/// The first byte of the token whose last byte is at `last`: a string back to its opening quote,
/// a literal or a number back over its letters and digits, else the byte itself.
std::size_t tokenStart(std::string_view text, std::size_t last) {
    if (last >= text.size()) return last;
    if (text[last] == '"') {
        for (std::size_t i = last; i-- > 0;)
            if (text[i] == '"' && (i == 0 || text[i - 1] != '\\')) return i;
        return last;
    }
    auto inToken = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.'; };
    if (!inToken(text[last])) return last;
    std::size_t i = last;
    while (i > 0 && inToken(text[i - 1])) --i;
    return i;
}

/// The commonest slips in a document edited by hand, as a hint after the parser's words: a value
/// that follows another with only blanks between (a missing comma, where the parser says only
/// "unexpected string literal; expected '}'"), or a closing bracket right after a comma (one too
/// many). offset: the first byte of the token the parser did not expect; detail: what the parser
/// said. Empty where neither is the case.
std::string commaHint(std::string_view text, std::size_t offset, std::string_view detail) {
    if (offset >= text.size()) return "";
    std::size_t end = offset;  // one past the last byte before the blanks
    while (end > 0 && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
    if (end == 0) return "";
    const char before = text[end - 1], here = text[offset];
    const TextPosition p = positionOf(text, end - 1);
    const std::string place = "line " + std::to_string(p.line) + ", column " + std::to_string(p.column);
    if ((here == '}' || here == ']') && before == ',') return " (one ',' too many, at " + place + "?)";
    const bool valueEnds = before == '"' || before == ']' || before == '}' || std::isdigit(static_cast<unsigned char>(before)) ||
                           before == 'e' || before == 'l';  // true, false, null
    const bool valueStarts = here == '"' || here == '[' || here == '{' || here == '-' ||
                             std::isdigit(static_cast<unsigned char>(here)) || here == 't' || here == 'f' || here == 'n';
    // Only where the parser wanted the object or array to end there (not a ':' or the end of
    // the input: a missing colon, a second document after the first).
    const bool wantedClose = detail.ends_with("expected '}'") || detail.ends_with("expected ']'");
    if (valueEnds && valueStarts && offset > end && wantedClose) return " (a ',' missing after " + place + "?)";
    return "";
}

bool startsWithAny(std::string_view s, std::initializer_list<std::string_view> prefixes) {
    return std::any_of(prefixes.begin(), prefixes.end(), [&](std::string_view p) { return s.substr(0, p.size()) == p; });
}

// ---------------------------------------------------------------------------------------------
// [SECTION] Pass 1: syntax, depth and size, without building a DOM
// ---------------------------------------------------------------------------------------------

/// A SAX handler that only watches: nesting depth (nlohmann would parse 100,000 levels and the
/// copies would then overflow the stack), the number of values (bounds the DOM's memory) and
/// keys that appear twice in one object (the DOM would keep the last silently: a second
/// "points" or "curves" would drop what the first held, and a save would lose it for good).
class SyntaxChecker final : public nlohmann::json_sax<json> {
public:
    SyntaxChecker(int maxDepth, std::size_t maxValues) : m_maxDepth(maxDepth), m_maxValues(maxValues) {}

    bool null() override { return count(); }
    bool boolean(bool) override { return count(); }
    bool number_integer(number_integer_t) override { return count(); }
    bool number_unsigned(number_unsigned_t) override { return count(); }
    bool number_float(number_float_t, const string_t&) override { return count(); }
    bool string(string_t&) override { return count(); }
    bool binary(binary_t&) override { return count(); }
    bool start_object(std::size_t) override { return open(true); }
    bool key(string_t& k) override {
        Level& top = m_levels.back();
        if (!top.keys.insert(k).second) {
            const std::string where = path();
            m_duplicate = where + (where.empty() ? "" : ": ") + "the key \"" + k + "\" appears twice";
            return false;
        }
        top.key = k;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(false); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t position, const std::string& lastToken,
                     const nlohmann::detail::exception& ex) override {
        m_syntaxError = true;
        m_position = position;
        m_lastToken = lastToken;
        m_errorId = ex.id;
        m_what = ex.what();
        return false;
    }

    bool tooDeep() const { return m_tooDeep; }
    /// "curves[0]: the key "points" appears twice" (no path at the top level), or "".
    const std::string& duplicateKey() const { return m_duplicate; }
    bool tooManyValues() const { return m_tooMany; }
    bool syntaxError() const { return m_syntaxError; }
    std::size_t position() const { return m_position; }
    const std::string& lastToken() const { return m_lastToken; }
    int errorId() const { return m_errorId; }
    const std::string& what() const { return m_what; }

private:
    // An open object (its keys so far) or array (how many values it has so far).
    struct Level {
        bool object = false;
        std::set<std::string> keys;
        std::string key;  ///< the latest, whose value is being read
        std::size_t values = 0;
    };
    bool count() {
        if (!m_levels.empty() && !m_levels.back().object) ++m_levels.back().values;
        if (++m_values > m_maxValues) m_tooMany = true;
        return !m_tooMany;
    }
    bool open(bool object) {
        if (++m_depth > m_maxDepth) m_tooDeep = true;
        if (m_tooDeep || !count()) return false;
        m_levels.push_back({object, {}, {}, 0});
        return true;
    }
    bool close() {
        --m_depth;
        m_levels.pop_back();
        return true;
    }
    // Where the innermost open object is, as the loader's messages name places: curves[0].extra.
    std::string path() const {
        std::string out;
        for (std::size_t i = 0; i + 1 < m_levels.size(); ++i) {
            const Level& l = m_levels[i];
            if (l.object) out += (out.empty() ? "" : ".") + l.key;
            else out += "[" + std::to_string(l.values - 1) + "]";
        }
        return out;
    }

    int m_maxDepth;
    std::size_t m_maxValues;
    int m_depth = 0;
    std::size_t m_values = 0;
    std::vector<Level> m_levels;
    std::string m_duplicate;
    bool m_tooDeep = false;
    bool m_tooMany = false;
    bool m_syntaxError = false;
    std::size_t m_position = 0;
    std::string m_lastToken;
    int m_errorId = 0;
    std::string m_what;
};

/// Offset of the bracket that opens nesting level depth (1-based), outside strings.
std::size_t offsetOfDepth(std::string_view text, int depth) {
    int level = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++level == depth) return i;
        } else if (c == ']' || c == '}') {
            --level;
        }
    }
    return text.size();
}

/// One line for the first syntax or limit problem, or "" if the text is well-formed JSON.
std::string checkSyntax(std::string_view text, const std::string& source, const LoadLimits& limits) {
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        return source + ": the file is empty; expected a curvedit JSON document {\"format\": \"curvedit\", ...}";
    // Each point costs 3 values; tangents and weights at most as many again. Generous, but it
    // bounds the memory the DOM takes before the precise point limit is checked on it.
    const std::size_t maxValues = limits.maxTotalPoints * 8 + 4096;
    SyntaxChecker checker(limits.maxDepth, maxValues);
    bool ok = false;
    try {
        ok = json::sax_parse(text, &checker);
    } catch (const std::exception& e) {
        return source + ": " + printable(e.what());
    }
    if (ok) return "";
    if (checker.tooDeep())
        return at(source, text, offsetOfDepth(text, limits.maxDepth + 1)) + "nesting deeper than " +
               std::to_string(limits.maxDepth) + " levels; a curvedit document is at most " +
               std::to_string(limits.maxDepth) + " arrays or objects deep";
    if (!checker.duplicateKey().empty())
        return source + ": " + printable(checker.duplicateKey()) + "; a key may appear once in an object";
    if (checker.tooManyValues())
        return source + ": more than " + std::to_string(maxValues) +
               " JSON values; a curvedit document holds at most " + std::to_string(limits.maxTotalPoints) +
               " points";
    // nlohmann's position counts the bytes read: the offending byte is the last one read.
    const std::size_t position = checker.position();
    if (checker.errorId() == 406) {  // number overflow (1e999): point at the number's first byte
        const std::size_t start = position >= checker.lastToken().size() ? position - checker.lastToken().size() : 0;
        return at(source, text, start) + "the number " + printable(checker.lastToken()) +
               " is out of range; expected a finite number";
    }
    const std::size_t offset = position > 0 ? position - 1 : 0;
    const std::string_view here = text.substr(std::min(offset, text.size()));
    if (startsWithAny(here, {"//", "/*"}))
        return at(source, text, offset) + "a comment; JSON has no comments (remove it or keep the note in a \"name\")";
    if (startsWithAny(here, {"NaN", "nan", "Infinity", "-Infinity", "inf", "-inf"}))
        return at(source, text, offset) + "NaN and Infinity are not JSON numbers; expected a finite number";
    if (position > text.size())
        return at(source, text, text.size()) + "the file ends too early (truncated?): " +
               syntaxDetail(checker.what());
    // Named at the unexpected token's first byte (the parser stops at its last: the closing quote
    // of a string), where the eye looks for it, and the hint looks before it.
    const std::size_t start = tokenStart(text, offset);
    const std::string detail = syntaxDetail(checker.what());
    return at(source, text, start) + detail + commaHint(text, start, detail);
}

// ---------------------------------------------------------------------------------------------
// [SECTION] Pass 2: the meaning of every value, with a path in each error
// ---------------------------------------------------------------------------------------------

/// Thrown only inside this file and caught in parseDocument: the walk below would otherwise be a
/// thicket of early returns. It never crosses the module boundary.
struct Failure {
    std::string message;
};

std::string describe(const json& v) {
    switch (v.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return v.get<bool>() ? "true" : "false";
        case json::value_t::string: return "the string " + v.dump(-1, ' ', false, json::error_handler_t::replace);
        case json::value_t::array: return "an array of " + core::counted(v.size(), "value");
        case json::value_t::object: return "an object";
        case json::value_t::number_integer: return "the number " + std::to_string(v.get<std::int64_t>());
        case json::value_t::number_unsigned: return "the number " + std::to_string(v.get<std::uint64_t>());
        case json::value_t::number_float: return "the number " + core::formatNumber(v.get<double>());
        default: return "an unsupported value";
    }
}

const std::array<std::pair<CurveType, const char*>, 6> kTypeNames = {{
    {CurveType::Polyline, "polyline"},
    {CurveType::Hermite, "hermite"},
    {CurveType::Bezier, "bezier"},
    {CurveType::CatmullRom, "catmull-rom"},
    {CurveType::BSpline, "bspline"},
    {CurveType::Nurbs, "nurbs"},
}};

/// The keys a curve of this type understands; every other key is kept verbatim as extra JSON.
std::vector<std::string_view> knownKeys(CurveType type) {
    std::vector<std::string_view> keys = {"name", "type", "points", "closed"};
    switch (type) {
        case CurveType::Polyline: break;
        case CurveType::Hermite: keys.push_back("tangents"); break;
        case CurveType::Bezier: keys.insert(keys.end(), {"degree", "joints"}); break;
        case CurveType::CatmullRom: keys.push_back("endTangents"); break;
        case CurveType::BSpline: keys.insert(keys.end(), {"degree", "knots"}); break;
        case CurveType::Nurbs: keys.insert(keys.end(), {"degree", "knots", "weights"}); break;
    }
    return keys;
}

bool isKnown(const std::vector<std::string_view>& keys, const std::string& key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

const std::vector<std::string_view> kTopLevelKeys = {"format", "version", "curves"};

class Reader {
public:
    Reader(const std::string& source, const LoadLimits& limits) : m_source(source), m_limits(limits) {}

    /// root: the parsed text; text: the same as written, where unknown keys are taken from.
    model::Document document(const json& root, std::string_view text) {
        if (!root.is_object())
            fail("", "the top level is " + describe(root) + "; expected an object {\"format\": \"curvedit\", ...}");
        const auto format = root.find("format");
        if (format == root.end() || !format->is_string() || format->get<std::string>() != "curvedit")
            fail("format", (format == root.end() ? std::string("missing") : describe(*format)) +
                               "; expected \"curvedit\" (is this a curvedit document?)");
        const auto version = root.find("version");
        if (version == root.end()) fail("version", "missing; expected " + std::to_string(kFormatVersion));
        // 1.0 is the version 1 (JSON has one kind of number); 1.5 or "1" is no version at all.
        const std::string expected = kFormatVersion == 1 ? std::string("expected 1")
                                                         : "expected a whole number from 1 to " + std::to_string(kFormatVersion);
        if (!version->is_number()) fail("version", describe(*version) + "; " + expected);
        const double number = version->get<double>();
        if (number != std::floor(number)) fail("version", describe(*version) + " is not a whole number; " + expected);
        if (number < 1) fail("version", describe(*version) + "; " + expected);
        if (number > kFormatVersion)
            fail("version", "the file is of version " + core::formatNumber(number) +
                                ", newer than this curvedit reads (up to " + std::to_string(kFormatVersion) +
                                "); open it with a newer curvedit");
        const auto curves = root.find("curves");
        if (curves == root.end()) fail("curves", "missing; expected an array of curves (it may be empty)");
        if (!curves->is_array()) fail("curves", describe(*curves) + "; expected an array of curves");

        const std::vector<JsonMember> members = objectMembers(text);
        const auto curvesText = std::find_if(members.begin(), members.end(), [](const JsonMember& m) { return m.key == "curves"; });
        const std::vector<std::string_view> curveTexts =
            curvesText == members.end() ? std::vector<std::string_view>{} : arrayElements(curvesText->valueText);
        // Cannot happen for text nlohmann parsed; a wrong index would read outside the text.
        if (curveTexts.size() != curves->size()) fail("curves", "the text and its parse disagree on the number of curves");
        model::Document doc;
        for (std::size_t i = 0; i < curves->size(); ++i)
            doc.curves.push_back(curve((*curves)[i], curveTexts[i], "curves[" + std::to_string(i) + "]", doc));
        doc.extraJson = extraKeys(members, kTopLevelKeys);
        return doc;
    }

private:
    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw Failure{m_source + ": " + (path.empty() ? "" : path + ": ") + what};
    }

    // The unknown members as written (compacted), in the file's order; "" for none.
    static std::string extraKeys(std::vector<JsonMember> members, const std::vector<std::string_view>& known) {
        std::erase_if(members, [&](const JsonMember& m) { return isKnown(known, m.key); });
        return members.empty() ? std::string() : objectText(members);
    }

    double number(const json& v, const std::string& path) const {
        if (!v.is_number()) fail(path, describe(v) + "; expected a finite number");
        const double x = v.get<double>();
        if (!std::isfinite(x)) fail(path, describe(v) + "; expected a finite number");
        return x;
    }

    Vec2 vector(const json& v, const std::string& path) const {
        // The right shape with a bad coordinate names that coordinate ("points[1][1]: the
        // string "x""), not the pair, whose shape is fine.
        if (!v.is_array() || v.size() != 2) fail(path, describe(v) + "; expected [x, y], two finite numbers");
        return {number(v[0], path + "[0]"), number(v[1], path + "[1]")};
    }

    std::vector<Vec2> vectors(const json& curve, const char* key, const std::string& path) {
        const auto it = curve.find(key);
        if (it == curve.end()) fail(path, std::string("missing \"") + key + "\"; expected an array of [x, y]");
        const std::string here = path + "." + key;
        if (!it->is_array()) fail(here, describe(*it) + "; expected an array of [x, y]");
        m_totalPoints += it->size();
        if (m_totalPoints > m_limits.maxTotalPoints)
            fail(here, "the document holds more than " + std::to_string(m_limits.maxTotalPoints) +
                           " points in total, the most curvedit loads");
        std::vector<Vec2> out;
        out.reserve(it->size());
        for (std::size_t i = 0; i < it->size(); ++i) out.push_back(vector((*it)[i], here + "[" + std::to_string(i) + "]"));
        return out;
    }

    std::string string(const json& v, const std::string& path) const {
        if (!v.is_string()) fail(path, describe(v) + "; expected a string");
        return v.get<std::string>();
    }

    // The allowed keywords as every message lists them: "a" | "b" | "c".
    template <class Enum, std::size_t N>
    static std::string keywords(const std::array<std::pair<Enum, const char*>, N>& names) {
        std::string list;
        for (const auto& entry : names) list += std::string(list.empty() ? "" : " | ") + "\"" + entry.second + "\"";
        return list;
    }

    // otherForm: what else the key may hold besides a keyword, for the message ("an array ...").
    template <class Enum, std::size_t N>
    Enum choice(const json& v, const std::string& path, const std::array<std::pair<Enum, const char*>, N>& names,
                const char* otherForm = nullptr) const {
        for (const auto& [value, name] : names)
            if (v.is_string() && v.get<std::string>() == name) return value;
        fail(path, describe(v) + "; expected " + keywords(names) + (otherForm ? std::string(" | ") + otherForm : ""));
    }

    int degree(const json& v, const std::string& path, int minimum) const {
        const std::string range = "a whole number from " + std::to_string(minimum) + " to " + std::to_string(m_limits.maxDegree);
        if (!v.is_number()) fail(path, describe(v) + "; expected " + range);
        const double d = v.get<double>();
        if (d != std::floor(d)) fail(path, describe(v) + " is not a whole number; expected " + range);
        if (d < minimum || d > m_limits.maxDegree) fail(path, describe(v) + " is out of range; expected " + range);
        return static_cast<int>(d);
    }

    std::vector<double> numbers(const json& v, const std::string& path, const char* what) const {
        if (!v.is_array()) fail(path, describe(v) + "; expected an array of " + what);
        std::vector<double> out;
        out.reserve(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], path + "[" + std::to_string(i) + "]"));
        return out;
    }

    model::CurveEntry curve(const json& c, std::string_view text, const std::string& path, const model::Document& sofar) {
        if (!c.is_object()) fail(path, describe(c) + "; expected a curve object {\"type\": ..., \"points\": [...]}");
        const auto typeIt = c.find("type");
        if (typeIt == c.end()) fail(path, "missing \"type\"; expected " + keywords(kTypeNames));
        CurveSpec spec;
        spec.type = choice(*typeIt, path + ".type", kTypeNames);

        model::CurveEntry entry;
        const auto nameIt = c.find("name");
        entry.name = nameIt != c.end() ? string(*nameIt, path + ".name")
                                       : model::uniqueCurveName(sofar, core::toString(spec.type));
        if (const auto it = c.find("closed"); it != c.end()) {
            if (!it->is_boolean()) fail(path + ".closed", describe(*it) + "; expected true or false");
            spec.closed = it->get<bool>();
        }
        spec.points = vectors(c, "points", path);

        const auto option = [&](const char* key) { const auto it = c.find(key); return it == c.end() ? nullptr : &*it; };
        switch (spec.type) {
            case CurveType::Polyline: break;
            case CurveType::Hermite: spec.tangents = vectors(c, "tangents", path); break;
            case CurveType::Bezier:
                if (const json* d = option("degree")) spec.degree = degree(*d, path + ".degree", 1);
                if (const json* j = option("joints")) {
                    static const std::array<std::pair<core::JointMode, const char*>, 3> modes = {{
                        {core::JointMode::Free, "free"}, {core::JointMode::Aligned, "aligned"}, {core::JointMode::Mirrored, "mirrored"}}};
                    if (!j->is_array()) fail(path + ".joints", describe(*j) + "; expected an array of " + keywords(modes));
                    for (std::size_t i = 0; i < j->size(); ++i)
                        spec.joints.push_back(choice((*j)[i], path + ".joints[" + std::to_string(i) + "]", modes));
                }
                break;
            case CurveType::CatmullRom:
                if (const json* e = option("endTangents")) {
                    static const std::array<std::pair<core::EndTangents, const char*>, 2> ends = {{
                        {core::EndTangents::Zero, "zero"}, {core::EndTangents::Extrapolate, "extrapolate"}}};
                    spec.endTangents = choice(*e, path + ".endTangents", ends);
                }
                break;
            case CurveType::BSpline:
            case CurveType::Nurbs:
                if (const json* d = option("degree")) spec.degree = degree(*d, path + ".degree", 0);
                // A closed B-spline wraps its points over uniform knots; an open one is clamped.
                spec.knotKind = spec.closed ? core::KnotKind::Uniform : core::KnotKind::Clamped;
                if (const json* k = option("knots")) {
                    if (k->is_array()) {
                        spec.knotKind = core::KnotKind::Explicit;
                        spec.knots = numbers(*k, path + ".knots", "knot values");
                    } else {
                        static const std::array<std::pair<core::KnotKind, const char*>, 2> kinds = {{
                            {core::KnotKind::Clamped, "clamped"}, {core::KnotKind::Uniform, "uniform"}}};
                        spec.knotKind = choice(*k, path + ".knots", kinds, "an array of knot values");
                    }
                }
                if (spec.type == CurveType::Nurbs) {
                    const json* w = option("weights");
                    if (!w) fail(path, "missing \"weights\"; expected one positive weight per point");
                    spec.weights = numbers(*w, path + ".weights", "positive weights");
                }
                break;
        }

        auto made = core::makeCurve(spec);
        if (!made.ok()) {
            // Core messages start with the offending control ("knots[5] = 2 < ...") or are about
            // the whole curve ("B-spline of degree 3 needs ..."): hang them below the curve's path.
            const std::string& m = made.error().message;
            const auto bracket = m.find('[');
            const bool named = bracket != std::string::npos && bracket > 0 &&
                               std::all_of(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(bracket),
                                           [](char ch) { return std::isalpha(static_cast<unsigned char>(ch)); });
            throw Failure{m_source + ": " + path + (named ? "." : ": ") + m};
        }
        entry.spec = std::move(spec);
        entry.extraJson = extraKeys(objectMembers(text), knownKeys(entry.spec.type));
        return entry;
    }

    const std::string& m_source;
    const LoadLimits& m_limits;
    std::size_t m_totalPoints = 0;
};

// ---------------------------------------------------------------------------------------------
// [SECTION] Writing
// ---------------------------------------------------------------------------------------------

std::string number(double x) {
    // "-0" would read back as the integer 0 and then be written "0": not byte-stable.
    return core::formatNumber(x == 0.0 ? 0.0 : x);
}

std::string quoted(const std::string& s) {
    return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

class Writer {
public:
    std::string document(const model::Document& doc) {
        m_out = "{\n  \"format\": \"curvedit\",\n  \"version\": " + std::to_string(kFormatVersion) + ",\n  \"curves\": [";
        for (std::size_t i = 0; i < doc.curves.size(); ++i) {
            m_out += i == 0 ? "\n" : ",\n";
            curve(doc.curves[i], "curves[" + std::to_string(i) + "]");
        }
        m_out += doc.curves.empty() ? "]" : "\n  ]";
        extras(doc.extraJson, kTopLevelKeys, "  ", "extraJson");
        m_out += "\n}\n";
        return std::move(m_out);
    }

private:
    void key(const char* indent, const char* name) {
        m_out += ",\n";
        m_out += indent;
        m_out += "\"";
        m_out += name;
        m_out += "\": ";
    }

    void checkFinite(double x, const std::string& path) const {
        if (!std::isfinite(x))
            throw Failure{path + " = " + core::formatNumber(x) + ": not a finite number; refusing to write it (JSON has no NaN or Infinity)"};
    }

    void vectors(const std::vector<Vec2>& v, const std::string& path) {
        m_out += "[";
        for (std::size_t i = 0; i < v.size(); ++i) {
            const std::string here = path + "[" + std::to_string(i) + "]";
            checkFinite(v[i].x, here + "[0]");
            checkFinite(v[i].y, here + "[1]");
            m_out += i == 0 ? "\n        [" : ",\n        [";
            m_out += number(v[i].x) + ", " + number(v[i].y) + "]";
        }
        m_out += v.empty() ? "]" : "\n      ]";
    }

    void numbers(const std::vector<double>& v, const std::string& path) {
        m_out += "[";
        for (std::size_t i = 0; i < v.size(); ++i) {
            checkFinite(v[i], path + "[" + std::to_string(i) + "]");
            m_out += (i == 0 ? "" : ", ") + number(v[i]);
        }
        m_out += "]";
    }

    void curve(const model::CurveEntry& c, const std::string& path) {
        const CurveSpec& s = c.spec;
        if (auto made = core::makeCurve(s); !made.ok())
            throw Failure{path + " (" + c.name + "): " + made.error().message + "; refusing to write a curve that would not load"};
        m_out += "    {\n      \"name\": " + quoted(c.name);
        key("      ", "type");
        m_out += "\"" + std::string(core::toString(s.type)) + "\"";
        const bool hasDegree = s.type == CurveType::Bezier || s.type == CurveType::BSpline || s.type == CurveType::Nurbs;
        if (hasDegree) {
            key("      ", "degree");
            m_out += std::to_string(s.degree);
        }
        if (s.type == CurveType::BSpline || s.type == CurveType::Nurbs) {
            key("      ", "knots");
            if (s.knotKind == core::KnotKind::Explicit) numbers(s.knots, path + ".knots");
            else m_out += "\"" + std::string(core::toString(s.knotKind)) + "\"";
        }
        if (s.type == CurveType::Nurbs) {
            key("      ", "weights");
            numbers(s.weights, path + ".weights");
        }
        if (s.type == CurveType::Bezier && !s.joints.empty()) {
            key("      ", "joints");
            m_out += "[";
            for (std::size_t i = 0; i < s.joints.size(); ++i)
                m_out += std::string(i == 0 ? "\"" : ", \"") + core::toString(s.joints[i]) + "\"";
            m_out += "]";
        }
        if (s.type == CurveType::CatmullRom) {
            key("      ", "endTangents");
            m_out += "\"" + std::string(core::toString(s.endTangents)) + "\"";
        }
        key("      ", "closed");
        m_out += s.closed ? "true" : "false";
        key("      ", "points");
        vectors(s.points, path + ".points");
        if (s.type == CurveType::Hermite) {
            key("      ", "tangents");
            vectors(s.tangents, path + ".tangents");
        }
        const auto known = knownKeys(s.type);
        extras(c.extraJson, known, "      ", path + ".extraJson");
        m_out += "\n    }";
    }

    /// The unknown keys kept from loading, after the known ones, each as it was written; a key
    /// that is known now (say, "weights" kept from a B-spline that has become a NURBS) yields
    /// to the real value.
    void extras(const std::string& text, const std::vector<std::string_view>& known, const char* indent,
                const std::string& path) {
        if (text.empty()) return;
        json extra;
        try {
            extra = json::parse(text);
        } catch (const std::exception& e) {
            throw Failure{path + ": not valid JSON (" + std::string(e.what()) + ")"};
        }
        if (!extra.is_object()) throw Failure{path + ": " + describe(extra) + "; expected a JSON object"};
        std::set<std::string> seen;  // the parser above keeps the last of two; the file would not load
        for (const JsonMember& m : objectMembers(text)) {
            if (!seen.insert(m.key).second) throw Failure{path + ": the key " + quoted(m.key) + " appears twice"};
            if (isKnown(known, m.key)) continue;
            m_out += ",\n";
            m_out += indent;
            m_out.append(m.keyText);
            m_out += ": " + compactJson(m.valueText);
        }
    }

    std::string m_out;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// [SECTION] Entry points: nothing thrown inside gets past these
// ---------------------------------------------------------------------------------------------

core::Result<model::Document> parseDocument(std::string_view text, const std::string& sourceName,
                                            const LoadLimits& limits) {
    if (std::string syntax = checkSyntax(text, sourceName, limits); !syntax.empty())
        return core::makeError(std::move(syntax));
    try {
        const json root = json::parse(text);
        Reader reader(sourceName, limits);
        // nlohmann skips a byte order mark; the raw text the unknown keys come from must too.
        const std::string_view bom = "\xEF\xBB\xBF";
        return reader.document(root, text.starts_with(bom) ? text.substr(bom.size()) : text);
    } catch (const Failure& f) {
        return core::makeError(f.message);
    } catch (const std::exception& e) {
        return core::makeError(sourceName + ": " + printable(e.what()));
    }
}

core::Result<model::Document> loadDocument(const std::filesystem::path& path, const LoadLimits& limits) {
    auto text = readFileLimited(path, limits.maxFileBytes);
    if (!text.ok()) return text.error();
    return parseDocument(text.value(), path.string(), limits);
}

core::Result<std::string> serializeDocument(const model::Document& doc) {
    try {
        Writer writer;
        return writer.document(doc);
    } catch (const Failure& f) {
        return core::makeError(f.message);
    } catch (const std::exception& e) {
        return core::makeError(std::string("cannot write the document: ") + e.what());
    }
}

core::Status saveDocument(const model::Document& doc, const std::filesystem::path& path) {
    auto text = serializeDocument(doc);
    if (!text.ok()) return core::makeError("cannot save " + path.string() + ": " + text.error().message);
    return writeFileAtomically(path, text.value());
}

}  // namespace curvedit::io
