#include "io/svg_attributes.h"

#include "io/svg_path.h"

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
