// The properties every input must keep, shared by the libFuzzer targets and the ctest replay of
// tests/io/regressions: no crash (the sanitizers watch), one-line errors, and for accepted
// documents valid curves and an exact, byte-stable save -> load round trip.
#pragma once
#include "core/curve.h"
#include "io/json_format.h"
#include "io/svg_import.h"
#include "io/svg_path.h"

#include <string>
#include <string_view>

namespace curvedit::fuzz {

/// "" when the document loader behaves; else what went wrong.
inline std::string checkDocumentInput(std::string_view data) {
    auto doc = io::parseDocument(data, "fuzz.json");
    if (!doc.ok()) {
        const std::string& m = doc.error().message;
        if (m.find('\n') != std::string::npos) return "error message is not one line: " + m;
        if (m.rfind("fuzz.json", 0) != 0) return "error message does not name the file: " + m;
        return "";
    }
    for (const auto& c : doc->curves)
        if (!core::makeCurve(c.spec).ok()) return "accepted a curve makeCurve refuses: " + c.name;
    auto first = io::serializeDocument(doc.value());
    if (!first.ok()) return "cannot save what was loaded: " + first.error().message;
    auto again = io::parseDocument(first.value(), "saved.json");
    if (!again.ok()) return "cannot load what was saved: " + again.error().message;
    if (!(again.value() == doc.value())) return "save -> load changed the document";
    auto second = io::serializeDocument(again.value());
    if (!second.ok() || second.value() != first.value()) return "save -> load -> save is not byte-identical";
    return "";
}

/// "" when the SVG path parser and importer behave. Input starting with '<' is an SVG file,
/// anything else path data (each subpath converted both ways).
inline std::string checkSvgInput(std::string_view data) {
    if (!data.empty() && data.front() == '<') {
        auto doc = io::importSvg(data, "fuzz.svg");
        if (!doc.ok()) {
            const std::string& m = doc.error().message;
            return m.find('\n') == std::string::npos ? "" : "error message is not one line: " + m;
        }
        for (const auto& c : doc->curves)
            if (!core::makeCurve(c.spec).ok()) return "imported a curve makeCurve refuses: " + c.name;
        return "";
    }
    auto paths = io::parsePathData(data, 100'000);
    if (!paths.ok()) return "";
    for (const auto& subpath : paths.value()) {
        if (subpath.segments.empty()) return "a subpath without segments was returned";
        for (std::size_t i = 1; i < subpath.segments.size(); ++i)
            if (!(subpath.segments[i].start() == subpath.segments[i - 1].end())) return "segments do not join";
        for (const bool nurbs : {true, false}) {
            io::SvgImportOptions options;
            options.arcsAsNurbs = nurbs;
            (void)io::curveFromSubpath(subpath, options);  // must not crash; huge numbers may fail
        }
    }
    return "";
}

}  // namespace curvedit::fuzz
