// Values of SVG attributes that are not path data: lists of numbers and lengths.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace curvedit::io {

/// XML white space (and form feed, which SVG's number lists allow too).
bool isSvgSpace(char ch);

/// Moves pos past white space and commas.
void skipSvgSeparators(std::string_view s, std::size_t& pos);

/// Numbers separated by white space or commas from pos on: "0 0 100 70" (viewBox),
/// "1,0,0,1,5,5", "10,20 30,40" (points); pos ends at the first thing that is not one.
std::vector<double> svgNumberList(std::string_view s, std::size_t& pos);

/// Text from the file as it may appear in a one-line message: control characters as \xNN,
/// and at most 80 bytes of it (cut before a UTF-8 sequence that would not fit whole).
std::string quotedForSvgMessage(std::string_view s);

/// A length in user units: "700", "700px", "210mm" (CSS units at 96 per inch); nullopt for
/// percentages (they need the viewport, which the import does not lay out) and garbage.
std::optional<double> parseSvgLength(std::string_view s);

}  // namespace curvedit::io
