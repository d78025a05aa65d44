// The curvedit JSON document format (docs/file-format.md): validating loader and canonical writer.
// Loading never throws and never yields an invalid curve; saving is atomic and byte-stable.
#pragma once
#include "core/result.h"
#include "model/document.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace curvedit::io {

/// The version this build writes and the newest it reads.
inline constexpr int kFormatVersion = 1;

/// What a document may hold; the defaults are the documented limits.
struct LoadLimits {
    std::uintmax_t maxFileBytes = 256u * 1024u * 1024u;
    std::size_t maxTotalPoints = 1'000'000;  ///< points (and Hermite tangents) over all curves
    int maxDepth = 64;                       ///< nesting of arrays and objects
    int maxDegree = 64;                      ///< higher degrees are refused before the core sees them
};

/// Parses and validates a document's text. sourceName starts every error message, which is one
/// line: "arch.json:3:17: <syntax problem>" or "arch.json: curves[2].knots[5] = 2 < knots[4] = 3: ...".
/// Every curve is checked with core::makeCurve; unknown keys land in the extraJson fields.
core::Result<model::Document> parseDocument(std::string_view text, const std::string& sourceName,
                                            const LoadLimits& limits = {});

/// Reads (refusing directories, unreadable and oversized files) and parses a document file.
core::Result<model::Document> loadDocument(const std::filesystem::path& path, const LoadLimits& limits = {});

/// The canonical text of a document: fixed key order, shortest round-trip numbers, one point per
/// line, unknown keys after the known ones. Refuses non-finite numbers and curves makeCurve
/// refuses (a file we write must load again). parseDocument(serialize(d)) == d, so
/// save -> load -> save is byte-identical.
core::Result<std::string> serializeDocument(const model::Document& doc);

/// serializeDocument, then writeFileAtomically: a failed save leaves the old file as it was.
core::Status saveDocument(const model::Document& doc, const std::filesystem::path& path);

}  // namespace curvedit::io
