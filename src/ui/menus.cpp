// The main menu bar of issue 5 section 2, every item recorded for the test driver.
#include "ui/menus.h"

#include "model/curve_edits.h"
#include "ui/tooltip.h"

#include <imgui.h>

#include <string>

namespace curvedit::ui {

namespace {

constexpr core::CurveType kTypes[] = {
    core::CurveType::Polyline, core::CurveType::Hermite, core::CurveType::Bezier,
    core::CurveType::CatmullRom, core::CurveType::BSpline, core::CurveType::Nurbs,
};

// A menu whose items record themselves under "<path>/<label>".
class MenuScope {
public:
    MenuScope(ItemLocator& locator, std::string path) : m_locator(locator), m_path(std::move(path)) {}

    bool item(const char* label, const char* shortcut = nullptr, bool checked = false, bool enabled = true) {
        bool chosen = ImGui::MenuItem(label, shortcut, checked, enabled);
        m_locator.recordLastItem(m_path + "/" + label);
        return chosen;
    }
    /// An item that shows more than its name ("Undo move tangent"), recorded and identified by
    /// the name alone, so that its place in the menu is the same whatever it shows.
    bool item(const char* name, const std::string& shown, const char* shortcut, bool enabled) {
        const std::string label = shown + "###" + name;
        bool chosen = ImGui::MenuItem(label.c_str(), shortcut, false, enabled);
        m_locator.recordLastItem(m_path + "/" + name);
        return chosen;
    }
    bool beginSubmenu(const char* label, bool enabled = true) {
        bool open = ImGui::BeginMenu(label, enabled);
        m_locator.recordLastItem(m_path + "/" + label);
        return open;
    }
    MenuScope sub(const char* label) const { return MenuScope(m_locator, m_path + "/" + label); }

private:
    ItemLocator& m_locator;
    std::string m_path;
};

bool beginTopMenu(ItemLocator& locator, const char* label) {
    bool open = ImGui::BeginMenu(label);
    locator.recordLastItem(label);
    return open;
}

void fileMenu(const MenuState& s, ItemLocator& locator, std::optional<MenuChoice>& choice) {
    if (!beginTopMenu(locator, "File")) return;
    MenuScope m(locator, "File");
    if (m.item("New", "Ctrl+N")) choice = {Action::New};
    if (m.item("Open...", "Ctrl+O")) choice = {Action::Open};
    if (m.beginSubmenu("Open Recent", !s.recentFiles.empty())) {
        MenuScope r = m.sub("Open Recent");
        for (std::size_t i = 0; i < s.recentFiles.size(); ++i) {
            if (r.item(s.recentFiles[i].c_str())) choice = {Action::OpenRecent, static_cast<int>(i)};
        }
        ImGui::EndMenu();
    }
    ImGui::Separator();
    if (m.item("Save", "Ctrl+S")) choice = {Action::Save};
    if (m.item("Save As...", "Ctrl+Shift+S")) choice = {Action::SaveAs};
    ImGui::Separator();
    if (m.item("Import SVG...")) choice = {Action::ImportSvg};
    if (m.item("Export SVG...")) choice = {Action::ExportSvg};
    if (m.item("Export PNG...")) choice = {Action::ExportPng};
    ImGui::Separator();
    if (m.item("Quit", "Ctrl+Q")) choice = {Action::Quit};
    ImGui::EndMenu();
}

void editMenu(const MenuState& s, ItemLocator& locator, std::optional<MenuChoice>& choice) {
    if (!beginTopMenu(locator, "Edit")) return;
    MenuScope m(locator, "Edit");
    // Named by what they would take back, as the status bar names what they did.
    auto named = [](const char* verb, const std::string& what) { return what.empty() ? std::string(verb) : std::string(verb) + " " + what; };
    if (m.item("Undo", named("Undo", s.undoLabel), "Ctrl+Z", s.canUndo)) choice = {Action::Undo};
    if (m.item("Redo", named("Redo", s.redoLabel), "Ctrl+Shift+Z", s.canRedo)) choice = {Action::Redo};
    ImGui::Separator();
    // The clipboard holds whole curves, as curvedit JSON (a document of one curve).
    if (m.item("Cut", "Ctrl+X", false, s.hasSelection)) choice = {Action::Cut};
    if (m.item("Copy", "Ctrl+C", false, s.hasSelection)) choice = {Action::Copy};
    if (m.item("Paste", "Ctrl+V")) choice = {Action::Paste};
    if (m.item("Duplicate", "Ctrl+D", false, s.hasSelection)) choice = {Action::Duplicate};
    ImGui::Separator();
    if (m.item("Delete", "Del", false, s.hasSelection)) choice = {Action::Delete};
    if (m.item("Select All", "Ctrl+A")) choice = {Action::SelectAll};
    ImGui::EndMenu();
}

// Why the Spline menu is off: it acts on the selected curve, and there is none.
constexpr const char* kSelectACurveTip =
    "The Spline menu changes the selected curve: select one first (click it, or its name in the\n"
    "inspector's list). Two Ctrl+clicks on empty canvas draw a new one.";

void splineMenu(const MenuState& s, ItemLocator& locator, std::optional<MenuChoice>& choice) {
    if (!beginTopMenu(locator, "Spline")) return;
    MenuScope m(locator, "Spline");
    const core::CurveSpec& c = s.curve;
    for (core::CurveType t : kTypes) {
        if (m.item(typeLabel(t), nullptr, s.hasCurve && c.type == t, s.hasCurve)) {
            choice = {Action::SetType, static_cast<int>(t)};
        }
        if (s.hasCurve && c.type != t && ImGui::IsItemHovered()) tooltip("%s", kTypeKeepsPointsTip);
        if (!s.hasCurve && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) tooltip("%s", kSelectACurveTip);
    }
    ImGui::Separator();
    bool hasDegree = s.hasCurve && (c.type == core::CurveType::Bezier || c.type == core::CurveType::BSpline ||
                                    c.type == core::CurveType::Nurbs);
    if (m.beginSubmenu("Degree", hasDegree)) {
        MenuScope d = m.sub("Degree");
        // Degree 0 (order 1, piecewise constant) exists for B-splines only. A degree the points
        // do not take is greyed, and says why where the mouse rests on it.
        for (int degree = c.type == core::CurveType::Bezier ? 1 : 0; degree <= 7; ++degree) {
            std::string label = std::to_string(degree);
            const core::Status fits = model::degreeFits(c, degree);
            if (d.item(label.c_str(), nullptr, c.degree == degree, fits.ok())) choice = {Action::SetDegree, degree};
            if (!fits && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
                const bool elevate = c.type == core::CurveType::Bezier && degree > c.degree;
                tooltip("%s%s%s", fits.error().message.c_str(), elevate ? "\n" : "",
                                  elevate ? kElevateDegreeHint : "");
            }
        }
        ImGui::EndMenu();
    }
    bool hasKnots = s.hasCurve && (c.type == core::CurveType::BSpline || c.type == core::CurveType::Nurbs);
    if (m.beginSubmenu("Knots", hasKnots)) {
        MenuScope k = m.sub("Knots");
        if (k.item("Clamped", nullptr, c.knotKind == core::KnotKind::Clamped)) {
            choice = {Action::SetKnots, static_cast<int>(core::KnotKind::Clamped)};
        }
        if (k.item("Uniform", nullptr, c.knotKind == core::KnotKind::Uniform)) {
            choice = {Action::SetKnots, static_cast<int>(core::KnotKind::Uniform)};
        }
        ImGui::EndMenu();
    }
    if (m.item("Closed", nullptr, s.hasCurve && c.closed, s.hasCurve)) choice = {Action::ToggleClosed};
    if (!s.hasCurve && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) tooltip("%s", kSelectACurveTip);
    bool hasEnds = s.hasCurve && c.type == core::CurveType::CatmullRom && !c.closed;
    if (m.beginSubmenu("End Tangents", hasEnds)) {
        MenuScope e = m.sub("End Tangents");
        if (e.item("Zero", nullptr, c.endTangents == core::EndTangents::Zero)) {
            choice = {Action::SetEndTangents, static_cast<int>(core::EndTangents::Zero)};
        }
        if (e.item("Extrapolate", nullptr, c.endTangents == core::EndTangents::Extrapolate)) {
            choice = {Action::SetEndTangents, static_cast<int>(core::EndTangents::Extrapolate)};
        }
        ImGui::EndMenu();
    }
    ImGui::EndMenu();
}

void viewMenu(const MenuState& s, ItemLocator& locator, std::optional<MenuChoice>& choice) {
    if (!beginTopMenu(locator, "View")) return;
    MenuScope m(locator, "View");
    if (m.item("Control Polygon", nullptr, s.controlPolygon)) choice = {Action::ToggleControlPolygon};
    if (m.item("Convex Hull", nullptr, s.hull)) choice = {Action::ToggleHull};
    if (m.item("Basis Functions", "B", s.basisPanel)) choice = {Action::ToggleBasisPanel};
    if (m.item("Inspector", "I", s.inspector)) choice = {Action::ToggleInspector};
    if (m.item("Hide Panels", "Tab", s.panelsHidden)) choice = {Action::TogglePanels};
    if (m.item("Tessellation Vertices", nullptr, s.tessellation)) choice = {Action::ToggleTessellation};
    if (m.item("Grid", nullptr, s.grid)) choice = {Action::ToggleGrid};
    if (m.item("B-spline Patch (3D)", nullptr, s.patchView)) choice = {Action::TogglePatchView};
    ImGui::Separator();
    if (m.item("Zoom to Fit", "F")) choice = {Action::ZoomToFit};
    ImGui::EndMenu();
}

}  // namespace

const char* typeLabel(core::CurveType type) {
    switch (type) {
        case core::CurveType::Polyline: return "Polyline";
        case core::CurveType::Hermite: return "Hermite";
        case core::CurveType::Bezier: return "B\xC3\xA9zier";  // UTF-8, inside the built-in font's Latin-1
        case core::CurveType::CatmullRom: return "Catmull-Rom";
        case core::CurveType::BSpline: return "B-spline";
        case core::CurveType::Nurbs: return "NURBS";
    }
    return "?";
}

MenuBarResult drawMenuBar(const MenuState& state, ItemLocator& locator) {
    MenuBarResult result;
    if (!ImGui::BeginMainMenuBar()) return result;
    result.height = ImGui::GetWindowSize().y;
    fileMenu(state, locator, result.choice);
    editMenu(state, locator, result.choice);
    splineMenu(state, locator, result.choice);
    viewMenu(state, locator, result.choice);
    ImGui::EndMainMenuBar();
    return result;
}

}  // namespace curvedit::ui
