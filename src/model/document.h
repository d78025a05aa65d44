// The document being edited: named curve specs plus whatever io found but does not understand.
// Plain values (copyable, comparable) so that commands and tests can snapshot and compare them.
#pragma once
#include "core/curve_spec.h"

#include <cstddef>
#include <string>
#include <vector>

namespace curvedit::model {

struct CurveEntry {
    std::string name;
    core::CurveSpec spec;
    /// Unknown keys of this curve as a JSON object text, kept verbatim by io; "" if none.
    std::string extraJson;
};

struct Document {
    std::vector<CurveEntry> curves;
    /// Unknown top-level keys as a JSON object text, kept verbatim by io; "" if none.
    std::string extraJson;
};

/// Exact (bitwise for numbers) equality of two specs, every field included, even those the
/// family ignores: undo must restore what was there, not something equivalent.
bool sameSpec(const core::CurveSpec& a, const core::CurveSpec& b);
bool operator==(const CurveEntry& a, const CurveEntry& b);
bool operator==(const Document& a, const Document& b);

/// Index of the first curve with this name, or curves.size() if none.
std::size_t findCurve(const Document& doc, const std::string& name);
/// A name not used by any curve: base, else "base 2", "base 3", ...
std::string uniqueCurveName(const Document& doc, const std::string& base);

}  // namespace curvedit::model
