// Menus, shortcuts, undo and the whole editor's pixels, driven by the mouse through ImGui's IO.
#include "io/recent_files.h"
#include "io/svg_export.h"
#include "model/curve_edits.h"
#include "render/support_golden.h"
#include "ui/keys.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>
#include <fstream>
#include <imgui.h>

#include <filesystem>
#include <sstream>

namespace curvedit::testing {
namespace {

using core::CurveType;
using core::Vec2;

render::Image topRows(const render::Image& image, int rows) {
    render::Image out{image.width, rows, {}};
    out.rgba.assign(image.rgba.begin(), image.rgba.begin() + static_cast<std::ptrdiff_t>(image.width) * rows * 4);
    return out;
}

class MenuTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(d.ok()) << d.error();
        d.editor().viewOptions().basisPanel = false;  // it has goldens of its own (lecture tests)
        d.load(sampleDocument());
        d.model().selectCurve(1);  // the Catmull-Rom "wave"
        d.moveTo(kAway);
        d.frames(2);
    }
    UiDriver d;
};

TEST_F(MenuTest, SplineBSplineChangesTheTypeAndUndoBringsBackThePicture) {
    const render::Image before = d.capture();
    EXPECT_TRUE(matchesGolden("ui", "menu_before_bspline", before));

    // The Edit menu names what Undo would take back: the menu widens for "Undo change type to
    // B-spline" (its items span the menu), where it held a bare "Undo" before.
    auto undoItemWidth = [&] {
        EXPECT_TRUE(d.clickItem("Edit"));
        d.frames(1);
        const auto r = d.editor().locator().find("Edit/Undo");
        d.tap(ui::key::Escape);
        d.frames(1);
        return r ? r->max.x - r->min.x : 0.0f;
    };
    const float plainWidth = undoItemWidth();
    ASSERT_TRUE(d.chooseMenu("Spline/B-spline"));
    EXPECT_EQ(d.model().entry(1).spec.type, CurveType::BSpline);
    EXPECT_EQ(d.model().entry(1).spec.points.size(), 5u) << "the control points are kept";
    EXPECT_EQ(d.editor().statusMessage(),
              "change type to B-spline (the same points; Lecture > Convert to keeps the shape)")
        << "the curve changed shape: the status line says so, and where the shape is kept";
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("ui", "menu_bspline", d.capture()));

    EXPECT_GT(undoItemWidth(), ImGui::CalcTextSize("Undo change type to B-spline").x) << "the item holds the edit's name";
    EXPECT_LT(plainWidth, ImGui::CalcTextSize("Undo change type to B-spline").x) << "before the edit: a bare \"Undo\"";

    ASSERT_TRUE(d.chooseMenu("Edit/Undo"));
    EXPECT_EQ(d.model().entry(1).spec.type, CurveType::CatmullRom);
    d.moveTo(kAway);
    d.frames(2);
    // Undo restores the earlier picture: canvas, menus and inspector. Only the status bar differs,
    // where the message now says what was undone.
    const int aboveStatus = static_cast<int>(d.editor().canvasRect().max.y);
    const render::Image undone = d.capture();
    EXPECT_NE(d.editor().statusMessage().find("undid"), std::string::npos) << d.editor().statusMessage();
    const ImageDifference diff = compareImages(topRows(before, aboveStatus), topRows(undone, aboveStatus), 0);
    EXPECT_EQ(diff.pixelsOver, 0u) << "largest delta " << diff.largestDelta;
    // At the ends of the history the keys say so, rather than leave "undid ..." as if it happened
    // again.
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.editor().statusMessage(), "nothing to undo");
    d.tap(ui::key::Z, true, true);
    EXPECT_EQ(d.model().entry(1).spec.type, CurveType::BSpline);
    EXPECT_NE(d.editor().statusMessage().find("redid"), std::string::npos) << d.editor().statusMessage();
    d.tap(ui::key::Z, true, true);
    EXPECT_EQ(d.editor().statusMessage(), "nothing to redo");

    // B-spline to NURBS keeps the shape too (all weights 1): nothing to warn about.
    const core::Curve bspline = d.model().curve(1);
    ASSERT_TRUE(d.chooseMenu("Spline/NURBS"));
    EXPECT_EQ(d.model().entry(1).spec.type, CurveType::Nurbs);
    EXPECT_TRUE(model::tracesAlike(bspline, d.model().curve(1)));
    EXPECT_EQ(d.editor().statusMessage(), "change type to NURBS");
}

TEST_F(MenuTest, SubmenusChangeDegreeAndKnots) {
    d.model().selectCurve(0);
    ASSERT_TRUE(d.chooseMenu("Spline/Degree/2"));
    EXPECT_EQ(d.model().entry(0).spec.degree, 2);
    ASSERT_TRUE(d.chooseMenu("Spline/Knots/Uniform"));
    EXPECT_EQ(d.model().entry(0).spec.knotKind, core::KnotKind::Uniform);
    ASSERT_TRUE(d.chooseMenu("Spline/Closed"));
    EXPECT_TRUE(d.model().entry(0).spec.closed);
    EXPECT_EQ(d.model().history().undoCount(), 3u);
}

// A refused edit's error answers that edit; once another edit works it is stale and goes. An
// error that is not an edit's (a file that would not open) stays until clicked or replaced.
TEST_F(MenuTest, AnEditThatWorksDismissesTheRefusalOfAnEarlierOne) {
    d.model().selectCurve(0);
    ASSERT_EQ(d.model().entry(0).spec.type, CurveType::BSpline);
    // Degree 4 is the most the 5 points take; the inspector's "+" asks for 5 and is refused.
    ASSERT_EQ(d.model().entry(0).spec.points.size(), 5u);
    ASSERT_TRUE(d.chooseMenu("Spline/Degree/4"));
    ASSERT_EQ(d.model().entry(0).spec.degree, 4);
    ASSERT_TRUE(d.clickStepButton("Inspector/Degree", true));
    d.moveTo(kAway);
    d.frames(2);
    ASSERT_TRUE(d.editor().statusIsError()) << d.editor().statusMessage();
    EXPECT_EQ(d.editor().statusInfo().message, d.editor().statusMessage());
    ASSERT_TRUE(d.chooseMenu("Spline/Knots/Uniform"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_EQ(d.editor().statusInfo().message, "set uniform knots") << "the refusal is stale: the edit says what it did";
    EXPECT_FALSE(d.editor().statusIsError());

    const std::filesystem::path missing = std::filesystem::path(CURVEDIT_BINARY_DIR) / "ui_menus" / "missing.json";
    std::filesystem::remove(missing);
    EXPECT_FALSE(d.editor().openFile(missing).ok());
    const std::string error = d.editor().statusMessage();
    ASSERT_TRUE(d.chooseMenu("Spline/Knots/Clamped"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_EQ(d.editor().statusInfo().message, error) << "not an edit's error: it stays";
}

// An edit from the inspector or a menu says what it did, in the words of its undo; one that
// changes nothing says nothing.
TEST_F(MenuTest, InspectorAndMenuEditsSayWhatTheyDid) {
    d.model().selectCurve(0);
    d.frames(1);
    ASSERT_TRUE(d.clickItem("Inspector/Closed"));
    d.moveTo(kAway);
    d.frames(2);
    ASSERT_TRUE(d.model().entry(0).spec.closed);
    EXPECT_EQ(d.editor().statusMessage(), "close curve");
    ASSERT_TRUE(d.chooseMenu("Spline/Degree/2"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_EQ(d.editor().statusMessage(), "set degree 2 (the same points, a new curve)");
    // The inspector's "+" the same way, and going up it names the way that keeps the shape.
    ASSERT_TRUE(d.clickStepButton("Inspector/Degree", true));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_EQ(d.editor().statusMessage(),
              "set degree 3 (the same points, a new curve; Lecture > Elevate degree raises it and keeps the shape)");
    ASSERT_TRUE(d.chooseMenu("Spline/Degree/2"));
    ASSERT_TRUE(d.chooseMenu("Spline/Degree/2"));  // already 2
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_EQ(d.model().history().undoCount(), 4u) << "no edit";
}

TEST_F(MenuTest, EveryMenuItemOfTheIssueIsThere) {
    const char* items[] = {
        "File/New", "File/Open...", "File/Open Recent", "File/Save", "File/Save As...",
        "File/Import SVG...", "File/Export SVG...", "File/Export PNG...", "File/Quit",
        "Edit/Undo", "Edit/Redo", "Edit/Cut", "Edit/Copy", "Edit/Paste", "Edit/Duplicate", "Edit/Delete",
        "Edit/Select All",
        "Spline/Polyline", "Spline/Hermite", "Spline/B\xC3\xA9zier", "Spline/Catmull-Rom",
        "Spline/B-spline", "Spline/NURBS", "Spline/Degree", "Spline/Knots", "Spline/Closed",
        "Spline/End Tangents",
        "View/Control Polygon", "View/Convex Hull", "View/Basis Functions", "View/Inspector", "View/Hide Panels",
        "View/Tessellation Vertices", "View/Grid", "View/Zoom to Fit",
    };
    for (const char* menu : {"File", "Edit", "Spline", "View"}) {
        ASSERT_TRUE(d.clickItem(menu));
        d.frames(1);
        const std::string prefix = std::string(menu) + "/";
        for (const char* item : items) {
            if (std::string(item).rfind(prefix, 0) == 0) {
                EXPECT_TRUE(d.editor().locator().find(item)) << item;
            }
        }
        d.tap(ui::key::Escape);
        for (const char* item : items) {
            if (std::string(item).rfind(prefix, 0) == 0) {
                EXPECT_FALSE(d.editor().locator().find(item)) << item << ": Escape closes the menu";
            }
        }
    }
}

TEST_F(MenuTest, ViewTogglesChangeWhatTheCanvasShows) {
    const render::Image plain = d.capture();
    ASSERT_TRUE(d.chooseMenu("View/Convex Hull"));
    EXPECT_TRUE(d.editor().viewOptions().hull);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_GT(compareImages(plain, d.capture()).pixelsOver, 1000u) << "the hull is drawn";
    ASSERT_TRUE(d.chooseMenu("View/Convex Hull"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_EQ(compareImages(plain, d.capture()).pixelsOver, 0u) << "and gone again";
    // The tessellation's vertices: a dot of 5 px at each of the chords' ends, on both curves.
    ASSERT_TRUE(d.chooseMenu("View/Tessellation Vertices"));
    EXPECT_TRUE(d.editor().viewOptions().tessellation);
    d.moveTo(kAway);
    d.frames(2);
    const std::size_t chords = d.editor().statusInfo().chords;
    EXPECT_GT(compareImages(plain, d.capture()).pixelsOver, 8 * chords) << "about 20 pixels a dot, " << chords << " chords";
    ASSERT_TRUE(d.chooseMenu("View/Tessellation Vertices"));
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_EQ(compareImages(plain, d.capture()).pixelsOver, 0u);
}

TEST_F(MenuTest, KeyboardShortcutsUndoRedoAndNewAsksAboutUnsavedChanges) {
    ASSERT_TRUE(d.chooseMenu("Spline/Polyline"));
    EXPECT_EQ(d.model().entry(1).spec.type, CurveType::Polyline);
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().entry(1).spec.type, CurveType::CatmullRom);
    d.tap(ui::key::Z, true, true);
    EXPECT_EQ(d.model().entry(1).spec.type, CurveType::Polyline);
    ASSERT_TRUE(d.model().isDirty());

    d.tap(ui::key::N, true);
    EXPECT_EQ(d.model().curveCount(), 2u) << "not replaced before the user answers";
    ASSERT_TRUE(d.clickItem("Unsaved changes/Cancel"));
    d.frames(2);
    EXPECT_EQ(d.model().curveCount(), 2u);
    d.tap(ui::key::N, true);
    ASSERT_TRUE(d.clickItem("Unsaved changes/Discard"));
    d.frames(2);
    EXPECT_EQ(d.model().curveCount(), 0u);
}

TEST_F(MenuTest, OpenAndQuitAskAboutUnsavedChangesToo) {
    ASSERT_TRUE(d.chooseMenu("Spline/Polyline"));
    ASSERT_TRUE(d.model().isDirty());
    // Ctrl+O: the question first; Cancel keeps everything, no file dialog.
    d.tap(ui::key::O, true);
    ASSERT_TRUE(d.editor().locator().find("Unsaved changes/Cancel"));
    EXPECT_FALSE(d.editor().locator().find("File dialog/OK"));
    ASSERT_TRUE(d.clickItem("Unsaved changes/Cancel"));
    d.frames(2);
    EXPECT_FALSE(d.editor().locator().find("File dialog/OK"));
    EXPECT_TRUE(d.model().isDirty());
    // Discard: now the file dialog opens (and is cancelled: the document stays).
    d.tap(ui::key::O, true);
    ASSERT_TRUE(d.clickItem("Unsaved changes/Discard"));
    d.frames(2);
    ASSERT_TRUE(d.editor().locator().find("File dialog/OK"));
    ASSERT_TRUE(d.clickItem("File dialog/Cancel"));
    d.frames(1);
    EXPECT_EQ(d.model().entry(1).spec.type, CurveType::Polyline);

    // Quit (the window's close box, or File > Quit): asked too; Cancel keeps the editor running.
    d.editor().requestQuit();
    d.frames(1);
    ASSERT_TRUE(d.editor().locator().find("Unsaved changes/Cancel"));
    ASSERT_TRUE(d.clickItem("Unsaved changes/Cancel"));
    d.frames(1);
    EXPECT_FALSE(d.editor().quitConfirmed());
    ASSERT_TRUE(d.chooseMenu("File/Quit"));
    d.frames(1);
    ASSERT_TRUE(d.clickItem("Unsaved changes/Discard"));
    d.frames(1);
    EXPECT_TRUE(d.editor().quitConfirmed());
}

TEST_F(MenuTest, OpeningABrokenFileKeepsTheDocumentAndSaysWhereAndWhy) {
    const std::filesystem::path dir = std::filesystem::path(CURVEDIT_BINARY_DIR) / "ui_menus";
    std::filesystem::create_directories(dir);
    const std::filesystem::path bad = dir / "broken.json";
    {
        std::ofstream out(bad);
        out << "{\"format\": \"curvedit\", \"version\": 1,\n \"curves\": [{\"name\": \"a\", \"type\": \"bspline\",\n"
               "  \"points\": [[0,0],[1,1],[2,0],[3, true]]}]}\n";
    }
    const model::Document before = d.model().document();
    ASSERT_FALSE(d.editor().openFile(bad).ok());
    d.frames(1);
    EXPECT_TRUE(d.model().document() == before) << "the open document is kept";
    const std::string message = d.editor().statusMessage();
    EXPECT_NE(message.find("broken.json"), std::string::npos) << message;
    EXPECT_NE(message.find("curves[0].points[3"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

TEST_F(MenuTest, TheStatusBarDropsTheDialogsOldErrorWhenTheDialogHasANewOne) {
    const std::filesystem::path dir = std::filesystem::path(CURVEDIT_BINARY_DIR) / "ui_menus";
    std::filesystem::create_directories(dir);
    const std::filesystem::path bad = dir / "broken_twice.json";
    std::ofstream(bad) << "{\"format\": \"curvedit\", \"version\": 1, \"curves\": [}";
    ImGuiIO& io = ImGui::GetIO();
    auto enter = [&](const std::string& path) {
        ASSERT_TRUE(d.clickItem("File dialog/Path"));
        d.tap(ui::key::A, true);
        for (char c : path) {
            io.AddInputCharacter(static_cast<unsigned>(c));
            d.frames(1);
        }
        d.tap(ui::key::Enter);
        d.frames(2);
    };
    ASSERT_TRUE(d.chooseMenu("File/Open..."));
    enter(bad.string());
    const std::string loadError = d.editor().fileDialog().error();
    EXPECT_NE(loadError.find("broken_twice.json"), std::string::npos) << loadError;
    EXPECT_EQ(d.editor().statusInfo().message, loadError) << "the status bar says it too";
    // Whole in the dialog, wrapped to its width (the parse error ran out of it), and the
    // buttons under it inside the dialog.
    d.frames(1);
    const auto error = d.editor().locator().find("File dialog/Error");
    const auto field = d.editor().locator().find("File dialog/Path");
    const auto ok = d.editor().locator().find("File dialog/OK");
    ASSERT_TRUE(error && field && ok);
    EXPECT_LE(error->max.x, field->max.x + 1.0f) << "no wider than the path field, which spans the dialog";
    EXPECT_GT(error->max.y - error->min.y, 1.5f * ImGui::GetTextLineHeight()) << "wrapped onto more lines";
    EXPECT_GE(ok->min.y, error->max.y);

    enter("/no/such/file.json");
    EXPECT_EQ(d.editor().fileDialog().error(), "/no/such/file.json: No such file or directory");
    d.frames(1);
    EXPECT_EQ(d.editor().statusInfo().message, "") << "not the first file's error beside the dialog's new one";
}

// A file the editor was started with that cannot be read: the Open dialog comes up on it with
// the reason, over an empty document (the reason had been in the status bar alone).
TEST(StartFile, ABrokenFileOpensTheOpenDialogOnItWithTheReason) {
    const std::filesystem::path dir = std::filesystem::path(CURVEDIT_BINARY_DIR) / "ui_start_file";
    std::filesystem::create_directories(dir);
    const std::filesystem::path bad = dir / "broken.json";
    std::ofstream(bad) << "{\"format\": \"curvedit\", \"version\": 1, \"curves\": [}";
    UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(model::Document{});
    EXPECT_FALSE(d.editor().openFileAtStart(bad).ok());
    d.frames(2);
    ASSERT_TRUE(d.editor().fileDialog().isOpen());
    EXPECT_NE(d.editor().fileDialog().error().find("broken.json"), std::string::npos) << d.editor().fileDialog().error();
    EXPECT_TRUE(d.editor().locator().find("File dialog/Error"));
    EXPECT_EQ(d.model().curveCount(), 0u);
    ASSERT_TRUE(d.clickItem("File dialog/Cancel"));
    d.frames(2);
    EXPECT_FALSE(d.editor().fileDialog().isOpen());
    // A good file opens as before, with no dialog.
    const std::filesystem::path good = dir / "good.json";
    ASSERT_TRUE(d.editor().saveFile(good).ok());
    EXPECT_TRUE(d.editor().openFileAtStart(good).ok());
    d.frames(2);
    EXPECT_FALSE(d.editor().fileDialog().isOpen());
}

TEST_F(MenuTest, OpenDialogRefusesABadPathWithAMessage) {
    ASSERT_TRUE(d.chooseMenu("File/Open..."));
    ASSERT_TRUE(d.clickItem("File dialog/Path"));
    // Select the field's text and type over it, one character per frame as a keyboard would.
    ImGuiIO& io = ImGui::GetIO();
    d.tap(ui::key::A, true);
    for (char c : std::string("/no/such/file.json")) {
        io.AddInputCharacter(static_cast<unsigned>(c));
        d.frames(1);
    }
    d.tap(ui::key::Enter);
    EXPECT_NE(d.editor().locator().find("File dialog/OK"), std::nullopt) << "the dialog stays open";
    EXPECT_EQ(d.editor().fileDialog().error(), "/no/such/file.json: No such file or directory")
        << "in the words the loader uses";
    EXPECT_EQ(d.model().curveCount(), 2u) << "the open document is kept";
    d.frames(1);
    d.moveTo(kAway);
    d.frames(1);
    ASSERT_TRUE(d.clickItem("File dialog/Cancel"));
    d.frames(1);
    EXPECT_EQ(d.editor().locator().find("File dialog/OK"), std::nullopt);
}

// Types over the file dialog's path field, one character per frame as a keyboard would.
void typePath(UiDriver& d, const std::string& path) {
    ASSERT_TRUE(d.clickItem("File dialog/Path"));
    d.tap(ui::key::A, true);
    for (char c : path) {
        ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
        d.frames(1);
    }
}

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Each 2x2 block of pixels averaged into one: a 2x export brought back to the canvas's size.
render::Image downsampled(const render::Image& image) {
    render::Image out;
    out.width = image.width / 2;
    out.height = image.height / 2;
    out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 4; ++c) {
                const int sum = image.pixel(2 * x, 2 * y)[c] + image.pixel(2 * x + 1, 2 * y)[c] +
                                image.pixel(2 * x, 2 * y + 1)[c] + image.pixel(2 * x + 1, 2 * y + 1)[c];
                out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4 + c] = static_cast<std::uint8_t>((sum + 2) / 4);
            }
    return out;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// The sample document saved by File > Save As as `file`, in a folder made afresh.
void saveSampleAs(UiDriver& d, const std::filesystem::path& file) {
    std::filesystem::remove_all(file.parent_path());
    std::filesystem::create_directories(file.parent_path());
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    d.moveTo(kAway);
    d.frames(2);
    ASSERT_TRUE(d.chooseMenu("File/Save As..."));
    typePath(d, file.string());
    d.tap(ui::key::Enter);
    d.frames(2);
    ASSERT_TRUE(std::filesystem::exists(file));
}

// Each opening of a file dialog starts its path field afresh: the whole path selected, so
// that typed text replaces it. ImGui kept the field's selection from the dialog before (the
// same widget): after Import SVG (15 characters selected there), "abc" typed into Export PNG
// made "abcdlg.png", and Enter saved under that name.
TEST(FileMenu, EachDialogSelectsItsWholePathAgain) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(CURVEDIT_BINARY_DIR) / "ui_file_dialog_selection";
    UiDriver d;
    ASSERT_NO_FATAL_FAILURE(saveSampleAs(d, dir / "dlg.json"));
    ASSERT_TRUE(d.chooseMenu("File/Import SVG..."));  // its field: the folder alone
    d.frames(2);
    d.tap(ui::key::Escape);
    d.frames(2);
    ASSERT_FALSE(d.editor().fileDialog().isOpen());
    ASSERT_TRUE(d.chooseMenu("File/Export PNG..."));  // its field: the folder and dlg.png
    d.frames(2);
    for (char c : std::string("abc")) {
        ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
        d.frames(1);
    }
    d.tap(ui::key::Enter);
    d.frames(2);
    EXPECT_FALSE(d.editor().fileDialog().isOpen()) << d.editor().fileDialog().error();
    EXPECT_TRUE(fs::exists(dir / "abc.png")) << "the typed name replaced the whole path";
    EXPECT_FALSE(fs::exists(dir / "abcdlg.png"));
}

// An untitled document's dialogs start in the current folder: Import SVG listed its parent, and
// Export SVG suggested "<folder>.svg" beside the folder (from the UX test).
TEST(FileMenu, AnUntitledDocumentsDialogsStartInTheCurrentFolder) {
    namespace fs = std::filesystem;
    UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    ASSERT_FALSE(d.editor().filePath().has_value());
    d.moveTo(kAway);
    d.frames(2);
    const fs::path here = fs::current_path();
    auto fieldOf = [&](const char* item) {
        EXPECT_TRUE(d.chooseMenu(item));
        d.frames(2);
        const std::string field = d.editor().fileDialog().pathField();
        d.tap(ui::key::Escape);
        d.frames(2);
        return field;
    };
    EXPECT_EQ(fieldOf("File/Import SVG..."), (here / "").string());
    EXPECT_EQ(fieldOf("File/Open..."), (here / "").string());
    EXPECT_EQ(fieldOf("File/Export SVG..."), (here / "untitled.svg").string());
    EXPECT_EQ(fieldOf("File/Save As..."), (here / "untitled.json").string());
}

// After File > New the dialogs start in the folder of the last file used, not the current
// folder, wherever the user had been working (from the UX test).
TEST(FileMenu, AfterNewTheDialogsStartInTheLastFolderUsed) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(CURVEDIT_BINARY_DIR) / "ui_file_dialog_last_folder";
    UiDriver d;
    ASSERT_NO_FATAL_FAILURE(saveSampleAs(d, dir / "work.json"));
    ASSERT_TRUE(d.chooseMenu("File/New"));
    d.frames(2);
    ASSERT_FALSE(d.editor().filePath().has_value());
    ASSERT_TRUE(d.chooseMenu("File/Open..."));
    d.frames(2);
    EXPECT_EQ(d.editor().fileDialog().pathField(), (dir / "").string());
    d.tap(ui::key::Escape);
    d.frames(2);
    ASSERT_TRUE(d.chooseMenu("File/Save As..."));
    d.frames(2);
    EXPECT_EQ(d.editor().fileDialog().pathField(), (dir / "untitled.json").string());
}

// Export PNG offers the canvas at 1x, 2x and 4x, in pixels, as far as the GL can draw.
TEST(FileMenu, ExportPngOffersTheSizesTheGlCanDraw) {
    using Sizes = std::vector<std::string>;
    EXPECT_EQ(ui::Editor::pngExportSizes({960, 518}, 1.0, 16384), (Sizes{"960 x 518", "1920 x 1036", "3840 x 2072"}));
    EXPECT_EQ(ui::Editor::pngExportSizes({960, 518}, 2.0, 4096), (Sizes{"1920 x 1036", "3840 x 2072"}))
        << "a HiDPI canvas: 4x would be 7680 px wide, 2x is the last that fits";
    EXPECT_EQ(ui::Editor::pngExportSizes({960, 518}, 2.0, 7680), (Sizes{"1920 x 1036", "3840 x 2072", "7680 x 4144"}));
    EXPECT_EQ(ui::Editor::pngExportSizes({9000, 100}, 1.0, 8192), (Sizes{"9000 x 100"})) << "the first is always offered";
    EXPECT_EQ(ui::Editor::pngExportSizes({1920, 1080}, 2.0, 16384), (Sizes{"3840 x 2160", "7680 x 4320"}))
        << "a full-HD HiDPI canvas: 4x would be 133 million pixels";
}

// The File menu's round trip as a person makes it: Save As, Export SVG and Export PNG through
// the file dialog, then in a later session File > Open Recent brings the document back, and an
// entry whose file is gone says so and leaves the list.
TEST(FileMenu, SaveAsExportsAndOpenRecentInALaterSession) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(CURVEDIT_BINARY_DIR) / "ui_file_menu";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path recent = dir / "state" / "recent.json";
    const fs::path doc = fs::absolute(dir / "wave.json");
    {
        UiDriver d;
        ASSERT_TRUE(d.ok()) << d.error();
        ASSERT_TRUE(d.editor().keepRecentFilesIn(recent).ok());
        d.load(sampleDocument());
        d.moveTo(kAway);
        d.frames(2);

        ASSERT_TRUE(d.chooseMenu("File/Save As..."));
        typePath(d, doc.string());
        d.tap(ui::key::Enter);
        d.frames(2);
        EXPECT_FALSE(d.editor().locator().find("File dialog/OK")) << d.editor().fileDialog().error();
        ASSERT_TRUE(fs::exists(doc));
        EXPECT_FALSE(d.model().isDirty());
        EXPECT_EQ(d.editor().windowTitle(), "wave.json - curvedit");
        ASSERT_FALSE(d.editor().recentFiles().empty());
        EXPECT_EQ(d.editor().recentFiles().front(), doc.string());
        auto stored = io::readRecentFiles(recent);
        ASSERT_TRUE(stored.ok()) << stored.error().message;
        EXPECT_EQ(*stored, d.editor().recentFiles()) << "kept on disk as it changes";

        // The export dialogs start at the document's name with their own extension: OK takes it.
        ASSERT_TRUE(d.chooseMenu("File/Export SVG..."));
        ASSERT_TRUE(d.clickItem("File dialog/OK"));
        d.frames(2);
        const std::string svg = readText(dir / "wave.svg");
        EXPECT_NE(svg.find("<svg"), std::string::npos);
        EXPECT_EQ(occurrences(svg, "<path"), 2u) << "one path per curve:\n" << svg;
        // What `curvedit export` writes for the document, whatever the view's zoom.
        auto cli = io::exportSvg(d.model().document());
        ASSERT_TRUE(cli.ok());
        EXPECT_EQ(svg, *cli);
        d.wheel(d.editor().canvasRect().min + core::Vec2(200, 150), 2.0f);
        d.frames(2);
        ASSERT_TRUE(d.chooseMenu("File/Export SVG..."));
        ASSERT_TRUE(d.clickItem("File dialog/OK"));
        d.frames(2);
        ASSERT_TRUE(d.editor().fileDialog().isOpen()) << "asks before it replaces the file";
        ASSERT_TRUE(d.clickItem("File dialog/OK"));  // "Replace"
        d.frames(2);
        EXPECT_EQ(readText(dir / "wave.svg"), *cli) << "the same file after a zoom";

        ASSERT_TRUE(d.chooseMenu("File/Export PNG..."));
        ASSERT_TRUE(d.clickItem("File dialog/OK"));
        d.frames(2);
        render::Image png;
        ASSERT_TRUE(readPng((dir / "wave.png").string(), png));
        auto canvas = d.editor().renderCanvasImage();
        ASSERT_TRUE(canvas.ok()) << canvas.error().message;
        EXPECT_EQ(png.width, static_cast<int>(d.editor().canvasRect().size().x));
        EXPECT_EQ(png.height, static_cast<int>(d.editor().canvasRect().size().y));
        EXPECT_EQ(compareImages(*canvas, png, 0).pixelsOver, 0u) << "the file holds the canvas as drawn";
        EXPECT_EQ(d.editor().statusMessage(), "exported wave.png");

        // Twice as many pixels each way, as the dialog's size choice says, and the choice is
        // kept for the next export.
        const double toleranceBefore = d.editor().statusInfo().tolerance;
        const std::size_t chordsBefore = d.editor().statusInfo().chords;
        // Export PNG over wave.png into `image`: the size `size` chosen first, or (null) the one
        // kept from the last export, which is checked to be the 2x one.
        auto exportOver = [&](const char* size, render::Image& image) {
            ASSERT_TRUE(d.chooseMenu("File/Export PNG..."));
            if (size) ASSERT_TRUE(d.clickItem(size));
            else EXPECT_EQ(d.editor().fileDialog().choice(), 1);
            ASSERT_TRUE(d.clickItem("File dialog/OK"));
            d.frames(2);
            ASSERT_TRUE(d.clickItem("File dialog/OK"));  // "Replace"
            d.frames(2);
            ASSERT_TRUE(readPng((dir / "wave.png").string(), image));
        };
        render::Image big;
        exportOver("File dialog/Size 1", big);
        if (::testing::Test::HasFatalFailure()) return;
        EXPECT_EQ(big.width, 2 * png.width);
        EXPECT_EQ(big.height, 2 * png.height);
        auto twice = d.editor().renderCanvasImage(2.0);
        ASSERT_TRUE(twice.ok()) << twice.error().message;
        EXPECT_EQ(compareImages(*twice, big, 0).pixelsOver, 0u);
        // The same picture, finer: halved again it is within a few levels of the canvas.
        const ImageDifference halved = compareImages(downsampled(big), png, 48);
        std::printf("2x export halved against 1x: %zu of %d pixels over 48 levels, largest %d\n", halved.pixelsOver,
                    png.width * png.height, halved.largestDelta);
        EXPECT_LT(halved.pixelsOver, static_cast<std::size_t>(png.width * png.height / 1000));
        // The export leaves the editor at the screen's scale: the next frame's status bar has
        // the screen's tolerance and chords, not the export's.
        d.frames(1);
        EXPECT_EQ(d.editor().statusInfo().tolerance, toleranceBefore);
        EXPECT_EQ(d.editor().statusInfo().chords, chordsBefore);
        // The size chosen last time is the one the next export writes.
        render::Image again;
        exportOver(nullptr, again);
        if (::testing::Test::HasFatalFailure()) return;
        EXPECT_EQ(again.width, 2 * png.width);
    }
    {
        // A later session: an empty editor that keeps its list in the same place.
        UiDriver d;
        ASSERT_TRUE(d.ok()) << d.error();
        ASSERT_TRUE(d.editor().keepRecentFilesIn(recent).ok());
        d.load(model::Document{});
        d.frames(2);
        ASSERT_EQ(d.model().curveCount(), 0u);
        const std::string item = "File/Open Recent/" + doc.string();
        ASSERT_TRUE(d.clickItem("File"));
        d.frames(1);
        ASSERT_TRUE(d.editor().locator().find("File/Open Recent"));
        const ImVec2 sub = d.editor().locator().find("File/Open Recent")->center();
        d.moveTo({sub.x, sub.y});  // a submenu opens on hover
        d.frames(2);
        ASSERT_TRUE(d.clickItem(item));
        d.frames(2);
        ASSERT_EQ(d.model().curveCount(), 2u);
        EXPECT_EQ(d.model().entry(1).spec.type, CurveType::CatmullRom);
        EXPECT_EQ(d.editor().windowTitle(), "wave.json - curvedit");

        // The file goes away; choosing it again explains, keeps the document and drops the entry.
        fs::remove(doc);
        ASSERT_TRUE(d.clickItem("File"));
        d.frames(1);
        d.moveTo({sub.x, sub.y});
        d.frames(2);
        ASSERT_TRUE(d.clickItem(item));
        d.frames(2);
        EXPECT_NE(d.editor().statusMessage().find("wave.json"), std::string::npos) << d.editor().statusMessage();
        EXPECT_TRUE(d.editor().statusIsError());
        EXPECT_EQ(d.model().curveCount(), 2u) << "the open document is kept";
        EXPECT_TRUE(d.editor().recentFiles().empty());
        auto stored = io::readRecentFiles(recent);
        ASSERT_TRUE(stored.ok());
        EXPECT_TRUE(stored->empty());
    }
}

TEST(EditorPictures, WholeEditorAtHiDpiScaleTwo) {
    UiDriver d({960, 600, 2.0f, 4});
    ASSERT_TRUE(d.ok()) << d.error();
    d.editor().viewOptions().basisPanel = false;  // the lecture tests draw it at scale 2 too
    d.load(sampleDocument());
    d.moveTo(kAway);
    d.frames(2);
    const render::Image image = d.capture();
    EXPECT_EQ(image.width, 1920);
    EXPECT_EQ(image.height, 1200);
    EXPECT_TRUE(matchesGolden("ui", "editor_hidpi2", image));
}

}  // namespace
}  // namespace curvedit::testing
