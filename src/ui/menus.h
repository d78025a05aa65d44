// The menu bar: File, Edit, Spline, View. It only reports what was chosen; the editor acts on it,
// so the same actions serve menu clicks, keyboard shortcuts and tests.
#pragma once
#include "core/curve_spec.h"
#include "ui/item_locator.h"

#include <optional>
#include <string>
#include <vector>

namespace curvedit::ui {

enum class Action {
    New, Open, OpenRecent, Save, SaveAs, ImportSvg, ExportSvg, ExportPng, Quit,
    Undo, Redo, Cut, Copy, Paste, Duplicate, Delete, SelectAll,
    SetType, SetDegree, SetKnots, ToggleClosed, SetEndTangents,
    ToggleControlPolygon, ToggleHull, ToggleBasisPanel, ToggleInspector, TogglePanels, ToggleTessellation,
    ToggleGrid, ZoomToFit, TogglePatchView,
};

/// A chosen action and its argument (the type, degree, knot kind, end tangents or recent index).
struct MenuChoice {
    Action action;
    int argument = 0;
    bool operator==(const MenuChoice&) const = default;
};

/// What the menus show: check marks, enabled items, recent files.
struct MenuState {
    bool canUndo = false;
    bool canRedo = false;
    std::string undoLabel, redoLabel;  ///< what Undo and Redo would take back ("move tangent"), if anything
    bool hasSelection = false;
    bool hasCurve = false;      ///< a curve is selected: the Spline menu applies to it
    core::CurveSpec curve;      ///< the selected curve's spec (valid when hasCurve)
    bool controlPolygon = true;
    bool hull = false;
    bool basisPanel = true;     ///< shown (not only switched on)
    bool inspector = true;      ///< shown
    bool panelsHidden = false;  ///< Tab has put both panels away
    bool tessellation = false;
    bool grid = true;
    bool patchView = false;  ///< the 3D B-spline patch window
    std::vector<std::string> recentFiles;
};

/// Labels as the menus show them (also used by the status bar and the inspector).
const char* typeLabel(core::CurveType type);
/// What choosing a type does, for the type items' tooltips and the status line after: the
/// control points stay and the curve becomes the new family's curve through them.
inline constexpr const char* kTypeKeepsPointsTip =
    "Keeps the control points; the curve becomes this family's curve of them.\n"
    "Lecture > Convert to... keeps the shape instead.";
inline constexpr const char* kTypeKeepsPointsAside = "the same points; Lecture > Convert to keeps the shape";
/// After a degree change that changed the curve (the points stay, read at the new degree).
inline constexpr const char* kDegreeKeepsPointsAside = "the same points, a new curve";
/// Said where a Bézier's points do not take a higher degree (a refusal, a greyed item).
inline constexpr const char* kElevateDegreeHint = "Lecture > Elevate degree raises it and keeps the shape";

struct MenuBarResult {
    std::optional<MenuChoice> choice;  ///< the item chosen this frame, if any
    float height = 0.0f;               ///< the bar's height in ImGui units
};

/// Draws the main menu bar. Records every item in the locator as "Menu/Item"
/// ("Spline/Degree/3" for submenus).
MenuBarResult drawMenuBar(const MenuState& state, ItemLocator& locator);

}  // namespace curvedit::ui
