// Small windows: the basis panel gives the canvas the larger part, its plot keeps a usable
// size, and zoom to fit does not spend a small canvas on margins.
#include "io/json_format.h"
#include "io/view_preferences.h"
#include "ui/basis_panel.h"
#include "ui/keys.h"
#include "ui/lecture_tools.h"
#include "ui/support_driver.h"
#include "ui/tooltip.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

namespace curvedit::testing {
namespace {

namespace fs = std::filesystem;

// The canvas column from the menu bar to the status bar: the canvas and the panel below it.
float column(UiDriver& d) {
    const ui::Rect canvas = d.editor().canvasRect();
    return canvas.max.y - canvas.min.y + d.editor().basisPanelHeight();
}

void openArch(UiDriver& d) {
    auto doc = io::loadDocument(fs::path(CURVEDIT_SOURCE_DIR) / "assets/examples/bspline.json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    d.load(doc.value());
    d.moveTo({-500, -500});
    d.frames(2);
}

// The plot was drawn, with no error in its place, and at least its smallest size.
void expectPlotDrawn(UiDriver& d) {
    EXPECT_EQ(d.editor().lecture().basisPanel().error(), "");
    const auto plot = d.editor().locator().find("Basis/plot");
    ASSERT_TRUE(plot);
    EXPECT_GE(plot->max.y - plot->min.y, ui::BasisPanel::kMinPlotHeight);
    EXPECT_GE(plot->max.x - plot->min.x, ui::BasisPanel::kMinPlotWidth);
}

TEST(SmallWindow, MenuTooltipsWrapInsideASmallWindow) {
    // 520 units wide: the Lecture menu's explanations (lines of up to about 90 characters, some
    // 630 units) ran off the window's right edge, cut mid-word.
    UiDriver d({520, 420, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    ASSERT_TRUE(d.clickItem("Lecture"));
    d.frames(2);
    const std::vector<std::string> items = d.editor().locator().pathsUnder("Lecture/");
    ASSERT_GE(items.size(), 8u);
    int shown = 0;
    for (const std::string& item : items) {
        if (item.starts_with("Lecture/Convert to/")) continue;  // a submenu's items, drawn only when it is open
        const auto rect = d.editor().locator().find(item);
        ASSERT_TRUE(rect) << item;
        d.moveTo({rect->center().x, rect->center().y});
        d.frames(2);
        const auto tip = d.shownTooltip();
        if (!tip) continue;
        ++shown;
        EXPECT_GE(tip->min.x, 0.0f) << item;
        EXPECT_LE(tip->max.x, 520.0f) << item << ": the tooltip runs off the window";
    }
    EXPECT_GE(shown, 8) << "the Lecture items explain themselves";
}

TEST(SmallWindow, AWrappedTooltipKeepsOnlyItsSentenceAndListBreaks) {
    EXPECT_EQ(ui::reflowedForWrapping("Projects the curve (a box around\nit) as a NURBS:\nprojected points, weights,\n"
                                      "exactly.\nCtrl+Z brings it back\nDrag t:\n- in the panel\n\nthen more\ngot 4\nLecture > x"),
              "Projects the curve (a box around it) as a NURBS: projected points, weights, "
              "exactly.\nCtrl+Z brings it back\nDrag t:\n- in the panel\n\nthen more got 4\nLecture > x");
}

TEST(SmallWindow, TheDefaultWindowKeepsTheBasisPanelsFullHeight) {
    UiDriver d;  // 960 x 600
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    EXPECT_FLOAT_EQ(d.editor().basisPanelHeight(), ui::BasisPanel::kHeight);
    expectPlotDrawn(d);
}

TEST(SmallWindow, At640x480TheCanvasKeepsTheLargerPartOfTheColumn) {
    UiDriver d({640, 480, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    EXPECT_NEAR(d.editor().basisPanelHeight(), ui::LectureTools::kPanelShare * column(d), 0.01f);
    EXPECT_LT(d.editor().basisPanelHeight(), ui::BasisPanel::kHeight);
    const ui::Rect canvas = d.editor().canvasRect();
    EXPECT_GT(canvas.max.y - canvas.min.y, d.editor().basisPanelHeight());
    expectPlotDrawn(d);
}

// The basis values beside the plot stay whole in small windows and beside a wide inspector: the
// knot ruler's hint under a Catmull-Rom's plot (wider than the plot) widened the plot's group
// and pushed them out of the panel ("partit", values cut or in a scrolled sliver at 640x400).
TEST(SmallWindow, TheBasisValuesStayWholeBesideTheirPlot) {
    for (const char* name : {"catmull-rom", "hermite", "bspline", "nurbs-circle"}) {
        for (const core::Vec2 window : {core::Vec2(800, 500), core::Vec2(640, 400)}) {
            for (const float inspector : {0.0f, 400.0f}) {
                UiDriver d({static_cast<int>(window.x), static_cast<int>(window.y), 1.0f, 1});
                ASSERT_TRUE(d.ok()) << d.error();
                auto doc = io::loadDocument(fs::path(CURVEDIT_SOURCE_DIR) / "assets/examples" / (std::string(name) + ".json"));
                ASSERT_TRUE(doc.ok()) << doc.error().message;
                d.editor().viewOptions().inspectorWidth = inspector;  // 0: the default; else clamped to half
                d.load(doc.value());
                d.model().selectCurve(0);
                d.moveTo({-500, -500});
                d.frames(3);
                const auto legend = d.editor().lecture().basisPanel().legendLayout();
                const std::string where = std::string(name) + " at " + std::to_string(int(window.x)) + "x" +
                                          std::to_string(int(window.y)) + ", inspector " + std::to_string(inspector);
                EXPECT_TRUE(legend.whole) << where;
                // The row above the plot keeps its button inside the panel (p(t) gives way).
                const auto split = d.editor().locator().find("Basis/Split at t");
                ASSERT_TRUE(split) << where;
                EXPECT_LE(split->max.x, d.editor().canvasRect().max.x) << where;
                // Six or eight values fit beside the plot at 640x400 in two columns, and a
                // B-spline's seven with the sum in the cell they leave; the circle's nine do not.
                if (std::string(name) != "nurbs-circle" || window.y > 400.0) {
                    EXPECT_TRUE(legend.fits) << where << ": " << legend.columns << " columns";
                }
                expectPlotDrawn(d);
            }
        }
    }
}

// Below the panel's smallest height the panel takes the whole column and no more: the menu bar
// stays where it is, whole.
TEST(SmallWindow, At200x150ThePanelStaysBelowTheMenuBar) {
    UiDriver d({200, 150, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    EXPECT_LE(d.editor().basisPanelHeight(), column(d) + 0.01f);
    EXPECT_GE(d.editor().canvasRect().max.y, d.editor().canvasRect().min.y) << "an empty canvas, not a negative one";
    const auto file = d.editor().locator().find("File");
    ASSERT_TRUE(file) << "the File menu is drawn";
    EXPECT_LE(file->max.y, d.editor().canvasRect().min.y + 0.01f) << "and above the column";
}

TEST(SmallWindow, At420x300ThePanelKeepsItsSmallestPlotAndTheCurveFillsMoreThanHalfTheCanvas) {
    UiDriver d({420, 300, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    EXPECT_FLOAT_EQ(d.editor().basisPanelHeight(), ui::BasisPanel::kMinHeight) << "not below the smallest panel";
    expectPlotDrawn(d);
    // Zoom to fit (on open): every control inside the canvas, and spanning most of its height.
    const ui::Rect canvas = d.editor().canvasRect();
    float top = 1e9f, bottom = -1e9f;
    for (std::size_t i = 0; i < d.model().entry(0).spec.points.size(); ++i) {
        const core::Vec2 p = d.screenOf(0, model::pointRef(i));
        EXPECT_TRUE(canvas.contains(p)) << "point " << i;
        top = std::min(top, static_cast<float>(p.y));
        bottom = std::max(bottom, static_cast<float>(p.y));
    }
    EXPECT_GT(bottom - top, 0.5f * (canvas.max.y - canvas.min.y));
}

// Tab puts both panels away and the canvas takes the window from the menu bar to the status bar;
// Tab again brings them back as they were. I and B each toggle one, and bring the other back too.
TEST(SmallWindow, TabGivesTheCanvasTheWholeWindowAndIAndBToggleOnePanel) {
    UiDriver d({420, 300, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    const ui::Rect withPanels = d.editor().canvasRect();
    ASSERT_LT(withPanels.max.x, 300.0) << "the inspector takes the right";
    auto hasPanels = [&](bool basis, bool inspector) {
        EXPECT_EQ(d.editor().locator().find("Basis/plot").has_value(), basis);
        EXPECT_EQ(d.editor().locator().find("Inspector/Name").has_value(), inspector);
        EXPECT_EQ(d.editor().basisPanelHeight() > 0.0f, basis);
        const ui::Rect c = d.editor().canvasRect();
        EXPECT_EQ(c.max.x, inspector ? withPanels.max.x : 420.0);
        EXPECT_EQ(c.min.y, withPanels.min.y) << "the menu bar stays";
        EXPECT_EQ(column(d), withPanels.max.y - withPanels.min.y + ui::BasisPanel::kMinHeight);
    };
    hasPanels(true, true);
    auto tap = [&](int key, bool basis, bool inspector) {
        d.tap(key);
        d.frames(2);
        hasPanels(basis, inspector);
    };
    tap(ui::key::Tab, false, false);
    EXPECT_TRUE(d.editor().viewOptions().panelsHidden);
    tap(ui::key::Tab, true, true);
    tap(ui::key::I, true, false);
    tap(ui::key::B, false, false);
    EXPECT_FALSE(d.editor().viewOptions().panelsHidden) << "each switched off, not put away";
    tap(ui::key::I, false, true);

    // Put away, then asked for one: it comes back and so does the other as it was (off here).
    tap(ui::key::Tab, false, false);
    ASSERT_TRUE(d.chooseMenu("View/Basis Functions"));
    d.frames(2);
    hasPanels(true, true);
    EXPECT_FALSE(d.editor().viewOptions().panelsHidden);
}

// A view still as zoom to fit left it is fitted again when the canvas changes size (a window
// resized, the panels put away); one the user zoomed stays as they chose it.
TEST(SmallWindow, AFittedViewFollowsTheCanvasSizeAndAZoomedOneStaysPut) {
    UiDriver d({420, 300, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    const double fitted = d.editor().camera().zoom;
    d.tap(ui::key::Tab);
    d.frames(2);
    EXPECT_GT(d.editor().camera().zoom, 1.2 * fitted) << "fitted to the whole window";
    d.tap(ui::key::Tab);
    d.frames(2);
    EXPECT_DOUBLE_EQ(d.editor().camera().zoom, fitted) << "and to the canvas beside the panels again";

    const ui::Rect canvas = d.editor().canvasRect();
    d.wheel(0.5 * (canvas.min + canvas.max), 1.0f);
    d.frames(2);
    const double chosen = d.editor().camera().zoom;
    ASSERT_NE(chosen, fitted);
    d.tap(ui::key::Tab);
    d.frames(2);
    EXPECT_EQ(d.editor().camera().zoom, chosen) << "the user's zoom is kept";
}

// The inspector takes a third of a small window (it took 0.4, mostly empty), and its left edge
// drags: the canvas gives or takes the difference, and the width stays chosen through a resize
// of nothing else (the next frames).
TEST(SmallWindow, TheInspectorTakesAThirdOfASmallWindowAndItsLeftEdgeDrags) {
    UiDriver d({800, 500, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    const ui::Rect canvas = d.editor().canvasRect();
    const float inspector = 800.0f - static_cast<float>(canvas.max.x);
    EXPECT_NEAR(inspector, 800.0f / 3.0f, 1.0f);  // ImGui rounds window sizes

    // The edge, on the canvas's right border, half way down the column.
    const core::Vec2 edge(canvas.max.x + 1.0, 0.5 * (canvas.min.y + canvas.max.y));
    d.drag(edge, edge + core::Vec2(-90.0, 0.0), 6);
    d.moveTo({-500, -500});
    d.frames(2);
    const ui::Rect wider = d.editor().canvasRect();
    EXPECT_NEAR(800.0f - static_cast<float>(wider.max.x), inspector + 90.0f, 1.5f) << "the inspector grew";
    EXPECT_NEAR(d.editor().viewOptions().inspectorWidth, inspector + 90.0f, 1.5f);
    EXPECT_EQ(d.model().document().curves.size(), 1u);
    EXPECT_FALSE(d.model().canUndo()) << "a layout drag edits nothing";

    // Not past half the window, nor below its smallest width.
    d.drag({wider.max.x + 1.0, edge.y}, {50.0, edge.y}, 6);
    d.moveTo({-500, -500});
    d.frames(2);
    EXPECT_NEAR(800.0f - static_cast<float>(d.editor().canvasRect().max.x), 0.5f * 800.0f, 1.5f);
    const ui::Rect widest = d.editor().canvasRect();
    d.drag({widest.max.x + 1.0, edge.y}, {790.0, edge.y}, 6);
    d.moveTo({-500, -500});
    d.frames(2);
    EXPECT_NEAR(800.0f - static_cast<float>(d.editor().canvasRect().max.x), 220.0f, 1.5f);

    // A double click on the edge gives back the default.
    const core::Vec2 narrowEdge(d.editor().canvasRect().max.x + 1.0, edge.y);
    d.doubleClick(narrowEdge);
    d.moveTo({-500, -500});
    d.frames(2);
    EXPECT_EQ(d.editor().viewOptions().inspectorWidth, 0.0f);
    EXPECT_NEAR(800.0f - static_cast<float>(d.editor().canvasRect().max.x), inspector, 1.0f);

    // Nothing else drags it: its right edge (over the scrollbar, at the window's edge), its
    // bottom corners, its top.
    const float before = 800.0f - static_cast<float>(d.editor().canvasRect().max.x);
    const ui::Rect now = d.editor().canvasRect();
    for (const auto& [from, to] : {std::pair{core::Vec2(798.0, edge.y), core::Vec2(700.0, edge.y)},
                                   std::pair{core::Vec2(797.0, now.max.y - 3.0), core::Vec2(650.0, now.max.y - 3.0)},
                                   std::pair{core::Vec2(now.max.x + 3.0, now.max.y - 3.0), core::Vec2(now.max.x - 80.0, now.max.y - 3.0)},
                                   std::pair{core::Vec2(700.0, now.min.y + 1.0), core::Vec2(600.0, now.min.y + 1.0)}}) {
        d.moveTo(from);
        d.press();
        for (int k = 0; k < 6; ++k) d.moveTo(from + (to - from) * ((k + 1) / 6.0));
        d.frames(4);  // held still: nothing creeps either
        d.release();
        d.moveTo({-500, -500});
        d.frames(2);
        EXPECT_NEAR(800.0f - static_cast<float>(d.editor().canvasRect().max.x), before, 0.5f)
            << "a drag from (" << from.x << ", " << from.y << ")";
    }
    EXPECT_EQ(d.editor().viewOptions().inspectorWidth, 0.0f) << "no width was chosen";
}

// A window too small for the inspector's least width chooses nothing: widened again, the
// inspector takes its default third.
// The view is kept between sessions: a stored file sets it up, a toggled panel and a dragged
// inspector width are written (the width once, when the drag is let go), and a broken file is
// named while the defaults stay.
TEST(SmallWindow, TheViewIsKeptBetweenSessions) {
    const fs::path dir = fs::path(CURVEDIT_BINARY_DIR) / "ui_view_preferences";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path file = dir / "view.json";
    {
        std::ofstream(file) << R"({"view": {"hull": true, "grid": false, "inspectorWidth": 300}})";
    }
    {
        UiDriver d({800, 500, 1.0f, 1});
        ASSERT_TRUE(d.ok()) << d.error();
        ASSERT_TRUE(d.editor().keepViewPreferencesIn(file).ok());
        EXPECT_TRUE(d.editor().viewOptions().hull);
        EXPECT_FALSE(d.editor().viewOptions().grid);
        EXPECT_EQ(d.editor().viewOptions().inspectorWidth, 300.0f);
        openArch(d);
        EXPECT_NEAR(800.0f - static_cast<float>(d.editor().canvasRect().max.x), 300.0f, 1.0f);
        ASSERT_TRUE(d.chooseMenu("View/Convex Hull"));
        d.frames(2);
        auto stored = io::readViewPreferences(file);
        ASSERT_TRUE(stored.ok()) << stored.error().message;
        EXPECT_EQ(stored->hull, std::optional<bool>(false)) << "the toggle is written";
        EXPECT_EQ(stored->grid, std::optional<bool>(false));
        // A drag of the inspector's edge: nothing written while held, its end when let go.
        const ui::Rect canvas = d.editor().canvasRect();
        const core::Vec2 edge(canvas.max.x + 1.0, 0.5 * (canvas.min.y + canvas.max.y));
        d.moveTo(edge);
        d.press();
        for (int k = 1; k <= 4; ++k) d.moveTo(edge + core::Vec2(-10.0 * k, 0.0));
        EXPECT_EQ(io::readViewPreferences(file)->inspectorWidth, std::optional<double>(300.0)) << "held: not yet";
        d.release();
        d.frames(2);
        EXPECT_NEAR(io::readViewPreferences(file)->inspectorWidth.value_or(0.0), 340.0, 1.5);
    }
    {
        UiDriver d({800, 500, 1.0f, 1});  // the next session starts as the last one ended
        ASSERT_TRUE(d.ok()) << d.error();
        ASSERT_TRUE(d.editor().keepViewPreferencesIn(file).ok());
        EXPECT_FALSE(d.editor().viewOptions().hull);
        EXPECT_NEAR(d.editor().viewOptions().inspectorWidth, 340.0f, 1.5f);
    }
    {
        std::ofstream(file) << R"({"view": {"hull": "yes"}})";
        UiDriver d({800, 500, 1.0f, 1});
        ASSERT_TRUE(d.ok()) << d.error();
        EXPECT_FALSE(d.editor().keepViewPreferencesIn(file).ok());
        EXPECT_FALSE(d.editor().viewOptions().hull) << "the default stays";
        EXPECT_NE(d.editor().statusMessage().find(file.string() + ": view.hull is not true or false"), std::string::npos)
            << d.editor().statusMessage();
    }
}

TEST(SmallWindow, ATinyWindowChoosesNoInspectorWidth) {
    UiDriver d({50, 300, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openArch(d);
    d.frames(3);
    EXPECT_EQ(d.editor().viewOptions().inspectorWidth, 0.0f);
}

// The 3D patch window fits a small main window whole, its view and help line on the screen (at
// 800x500 its lower part ran off the bottom).
TEST(SmallWindow, ThePatchWindowFitsInside) {
    UiDriver d({800, 500, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    ASSERT_TRUE(d.chooseMenu("View/B-spline Patch (3D)"));
    d.frames(3);
    const ui::PatchView& patch = d.editor().patchView();
    const glm::dvec2 end = patch.viewOrigin() + patch.camera().viewportSize;
    EXPECT_GE(patch.viewOrigin().x, 0.0);
    EXPECT_GE(patch.viewOrigin().y, ImGui::GetFrameHeight() * 2.0) << "below the menu bar, under its own title";
    EXPECT_LE(end.x, 800.0);
    EXPECT_LE(end.y, 500.0);
    EXPECT_GT(patch.camera().viewportSize.y, 100.0) << "room left for the view";
}

}  // namespace
}  // namespace curvedit::testing
