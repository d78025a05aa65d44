// What the user has picked: one curve and some of its controls (points, and Hermite tangents).
// A plain value, so that undo steps can remember the selection they were made with.
#pragma once
#include "core/curve_spec.h"
#include "model/document.h"

#include <compare>
#include <cstddef>
#include <optional>
#include <vector>

namespace curvedit::model {

enum class ControlKind {
    Point,    ///< spec.points[index]
    Tangent,  ///< spec.tangents[index] (Hermite only): the tangent vector of point index
};

/// One control of a curve. Ordered points first, then tangents, as core numbers its controls.
struct ControlRef {
    ControlKind kind = ControlKind::Point;
    std::size_t index = 0;
    auto operator<=>(const ControlRef&) const = default;
    bool operator==(const ControlRef&) const = default;
};

inline ControlRef pointRef(std::size_t i) { return {ControlKind::Point, i}; }
inline ControlRef tangentRef(std::size_t i) { return {ControlKind::Tangent, i}; }

/// Number of controls of a spec: its points, plus its tangents for Hermite.
std::size_t controlCount(const core::CurveSpec& spec);
/// Whether the control exists in this spec.
bool isValid(const core::CurveSpec& spec, ControlRef ref);
/// core's flat control index (Curve::basis, Curve::moveControl): points, then Hermite tangents.
std::size_t coreIndex(const core::CurveSpec& spec, ControlRef ref);
/// The inverse of coreIndex (index < controlCount(spec)).
ControlRef refOfCoreIndex(const core::CurveSpec& spec, std::size_t index);
/// Current value of a control (a position, or a Hermite tangent vector).
core::Vec2 controlValue(const core::CurveSpec& spec, ControlRef ref);
void setControlValue(core::CurveSpec& spec, ControlRef ref, core::Vec2 value);

struct Selection {
    std::optional<std::size_t> curve;  ///< index into Document::curves; none when empty
    std::vector<ControlRef> controls;  ///< of that curve; sorted, no duplicates

    bool empty() const { return !curve; }
    bool contains(ControlRef ref) const;
    bool operator==(const Selection&) const = default;
};

/// Sorts and deduplicates the controls (the invariant of Selection::controls).
void normalize(Selection& selection);
/// Drops what does not exist in the document any more: a curve index past the end, or controls
/// past the end of the selected curve's points or tangents.
void restrictTo(Selection& selection, const Document& doc);

}  // namespace curvedit::model
