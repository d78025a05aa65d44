// Where the basis plot's multiplicity labels ("x4") go along its bottom edge.
//
// A repeated knot is drawn as one larger dot, and its label sits beside it: right of it, or
// left of it at the domain's end, where the plot ends. Where knots crowd (a narrow plot, knots
// dragged together), a label takes the other side, or is left out: the knot ruler under the
// plot stacks one dot per copy, so the multiplicity stays readable there. A label never runs
// into a dot or another label.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace curvedit::ui {

/// One distinct knot along the plot's bottom edge (screen x).
struct KnotMark {
    float x = 0.0f;           ///< the dot's centre
    float radius = 0.0f;      ///< the dot's half width
    float labelWidth = 0.0f;  ///< its label's width; 0 for a knot without one (multiplicity 1)
    bool atEnd = false;       ///< the domain's end: the label prefers the left side
};

/// The left edge of each mark's label, or nothing where it has no label or no room. Labels keep
/// `gap` from every dot and from each other, and stay within [left, right].
std::vector<std::optional<float>> placeKnotLabels(std::span<const KnotMark> marks, float left, float right,
                                                  float gap);

}  // namespace curvedit::ui
