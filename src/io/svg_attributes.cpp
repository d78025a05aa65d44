#include "io/svg_attributes.h"

#include "io/svg_path.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace curvedit::io {

bool isSvgSpace(char ch) { return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f'; }

void skipSvgSeparators(std::string_view s, std::size_t& pos) {
    while (pos < s.size() && (isSvgSpace(s[pos]) || s[pos] == ',')) ++pos;
}

std::vector<double> svgNumberList(std::string_view s, std::size_t& pos) {
    std::vector<double> out;
    double value = 0.0;
    for (;;) {
        skipSvgSeparators(s, pos);
        if (!readSvgNumber(s, pos, value)) return out;
        out.push_back(value);
    }
}

std::string quotedForSvgMessage(std::string_view s) {
    std::size_t cut = std::min<std::size_t>(s.size(), 80);
    // Not in the middle of a UTF-8 sequence: back to the start of the last one if it is cut.
    if (cut < s.size())
        while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    std::string out;
    for (const char c : s.substr(0, cut)) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\x%02x", u);
            out += buffer;
        } else {
            out += c;
        }
    }
    if (cut < s.size()) out += "...";
    return out;
}

std::optional<double> parseSvgLength(std::string_view s) {
    std::size_t pos = 0;
    skipSvgSeparators(s, pos);
    double value = 0.0;
    if (!readSvgNumber(s, pos, value)) return std::nullopt;
    const std::string_view unit = s.substr(pos, s.find_last_not_of(" \t\r\n") + 1 - pos);
    static const std::map<std::string_view, double> units = {
        {"", 1.0}, {"px", 1.0}, {"in", 96.0}, {"cm", 96.0 / 2.54}, {"mm", 96.0 / 25.4}, {"pt", 96.0 / 72.0}, {"pc", 16.0}};
    const auto it = units.find(unit);
    if (it == units.end()) return std::nullopt;
    return value * it->second;
}

}  // namespace curvedit::io
