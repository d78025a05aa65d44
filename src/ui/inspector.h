// The inspector panel: the selected curve's family, degree, knots, weights and joints, and the
// selected point's coordinates, tangent and weight, all editable as numbers. It reports edits;
// the editor turns them into undoable model commands.
#pragma once
#include "core/curve.h"
#include "model/document.h"
#include "model/selection.h"
#include "ui/item_locator.h"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace curvedit::ui {

struct InspectorEdit {
    enum class Kind {
        SelectCurve,    ///< curve
        Rename,         ///< curve, text
        SetType,        ///< curve, integer (CurveType)
        SetDegree,      ///< curve, integer
        SetKnotKind,    ///< curve, integer (KnotKind)
        SetKnots,       ///< curve, values (explicit knots)
        SetClosed,      ///< curve, integer (0/1)
        SetEndTangents, ///< curve, integer (EndTangents)
        SetJointMode,   ///< curve, index (joint), integer (JointMode)
        SetControl,     ///< curve, control, value
        SetWeight,      ///< curve, index (point), values[0]
        MoveSelection,  ///< curve, value (offset): the selected points together, one step
    };
    Kind kind = Kind::SelectCurve;
    std::size_t curve = 0;
    std::size_t index = 0;
    int integer = 0;
    model::ControlRef control;
    core::Vec2 value{0, 0};
    std::vector<double> values;
    std::string text;
};

/// What the inspector shows. curves[i] is the validated form of doc.curves[i] (for its knots).
struct InspectorInput {
    const model::Document* doc = nullptr;
    std::vector<const core::Curve*> curves;
    const model::Selection* selection = nullptr;
    /// An Alt+drag's weight (point, weight) of the selected curve: shown in the weight field in
    /// place of the document's while the drag lasts.
    std::optional<std::pair<std::size_t, double>> weightPreview;
};

/// Draws the inspector's content inside the current ImGui window; at most one edit per frame.
/// Every field is recorded in the locator as "Inspector/<label>".
/// What a frame of the inspector asks for: an edit, and the control a row under the mouse
/// names (a Bézier joint's anchor), which the canvas marks as if the mouse were on it.
struct InspectorResult {
    std::optional<InspectorEdit> edit;
    std::optional<model::ControlRef> pointed;
};
InspectorResult drawInspector(const InspectorInput& input, ItemLocator& locator);

}  // namespace curvedit::ui
