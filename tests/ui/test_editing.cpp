// Editing through the real input path on the example documents: Bézier handles keep their joint
// mode, Hermite tangent handles, Save As through the file dialog, and crash recovery.
#include "io/autosave.h"
#include "io/json_format.h"
#include "model/joints.h"
#include "ui/keys.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace curvedit::testing {
namespace {

namespace fs = std::filesystem;
using core::Vec2;
using model::pointRef;

// No goldens here: a smaller frame without MSAA keeps the many typing and waiting frames quick.
const ui::HeadlessOptions kSmall{720, 480, 1.0f, 1};

model::Document example(const std::string& name) {
    auto doc = io::loadDocument(fs::path(CURVEDIT_SOURCE_DIR) / "assets/examples" / name);
    EXPECT_TRUE(doc.ok()) << (doc.ok() ? "" : doc.error().message);
    return doc.ok() ? doc.value() : model::Document{};
}

fs::path freshFolder(const std::string& name) {
    fs::path dir = fs::path(CURVEDIT_BINARY_DIR) / "ui_editing" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void typeText(UiDriver& d, const std::string& text) { d.type(text); }

// Clicks the inspector field `item`, types `text` over what it holds and confirms with Enter.
::testing::AssertionResult typeIntoField(UiDriver& d, const std::string& item, const std::string& text) {
    if (auto clicked = d.clickItem(item); !clicked) return clicked;
    d.tap(ui::key::A, true);
    typeText(d, text);
    d.tap(ui::key::Enter);
    d.frames(1);
    return ::testing::AssertionSuccess();
}

// Types `path` over the file dialog's path field and confirms it with Enter.
::testing::AssertionResult enterPath(UiDriver& d, const std::string& path) {
    if (auto clicked = d.clickItem("File dialog/Path"); !clicked) return clicked;
    d.tap(ui::key::A, true);
    typeText(d, path);
    d.tap(ui::key::Enter);
    d.frames(2);
    return ::testing::AssertionSuccess();
}

// The degree field's step buttons: "-" at degree 0 (order 1) says why nothing happened, as "+"
// past the point count does, instead of doing nothing without a word.
TEST(Editing, TheDegreeStepButtonsRefuseWithAReasonAtBothEnds) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());  // "arch": a cubic B-spline of 5 points
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    ASSERT_TRUE(d.clickStepButton("Inspector/Degree", true));
    EXPECT_EQ(d.model().entry(0).spec.degree, 4);
    ASSERT_TRUE(d.clickStepButton("Inspector/Degree", true));
    EXPECT_EQ(d.model().entry(0).spec.degree, 4) << "5 points hold degree 4 at most";
    d.frames(2);
    EXPECT_TRUE(d.editor().statusInfo().messageIsError);
    for (int k = 0; k < 4; ++k) ASSERT_TRUE(d.clickStepButton("Inspector/Degree", false));
    EXPECT_EQ(d.model().entry(0).spec.degree, 0) << "order 1, the lecture's step function";
    d.frames(2);
    EXPECT_FALSE(d.editor().statusInfo().messageIsError) << "edits that work dismiss the refusal";
    ASSERT_TRUE(d.clickStepButton("Inspector/Degree", false));
    EXPECT_EQ(d.model().entry(0).spec.degree, 0);
    d.frames(2);
    EXPECT_TRUE(d.editor().statusInfo().messageIsError);
    EXPECT_NE(d.editor().statusInfo().message.find("degree 0 (order 1"), std::string::npos)
        << d.editor().statusInfo().message;
    EXPECT_EQ(d.model().history().undoCount(), 5u) << "the refused steps are not undo steps";
}

// A typed degree counts when the edit ends, not at each key: "20" typed had made the curve
// degree 2 at the "2" (its knots made again), and then refused 20; Escape left it at 2.
TEST(Editing, ATypedDegreeCountsWhenTheEditEnds) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());  // "arch": a cubic B-spline of 5 points
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    const core::CurveSpec before = d.model().entry(0).spec;
    ASSERT_EQ(before.degree, 3);
    auto unchanged = [&] {
        const core::CurveSpec& now = d.model().entry(0).spec;
        return now.degree == before.degree && now.knotKind == before.knotKind && now.knots == before.knots &&
               now.points == before.points;
    };
    ASSERT_TRUE(typeIntoField(d, "Inspector/Degree", "20"));
    d.frames(2);
    EXPECT_TRUE(unchanged()) << "refused whole";
    EXPECT_TRUE(d.editor().statusInfo().messageIsError);
    EXPECT_NE(d.editor().statusMessage().find("degree 20"), std::string::npos) << d.editor().statusMessage();
    EXPECT_EQ(d.model().history().undoCount(), 0u);

    ASSERT_TRUE(d.clickItem("Inspector/Degree"));
    d.tap(ui::key::A, true);
    typeText(d, "2");
    d.frames(2);
    EXPECT_TRUE(unchanged()) << "nothing while typing";
    d.tap(ui::key::Escape);
    d.frames(2);
    EXPECT_TRUE(unchanged()) << "nor after Escape";
    EXPECT_EQ(d.model().history().undoCount(), 0u);

    ASSERT_TRUE(typeIntoField(d, "Inspector/Degree", "2"));
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).spec.degree, 2);
    EXPECT_EQ(d.model().history().undoCount(), 1u) << "one step for the typed degree";
}

// A field left with text that is no number keeps its value and the status bar says why, as it
// does for a number out of range (1e400 had gone back without a word, where 1e16 had a reason).
TEST(Editing, TextThatIsNoNumberIsRefusedWithAReason) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    d.click(rounded(d.screenOf(0, pointRef(1))));  // selects point 1 of "arch"
    d.frames(2);
    const core::Vec2 before = d.model().entry(0).spec.points[1];
    struct Case {
        const char* field;
        const char* text;
        const char* says;
    };
    for (const Case& c : {Case{"Inspector/Position/x", "1e400", "\"1e400\" is beyond what a number holds here"},
                          Case{"Inspector/Position/y", "1e4e4", "\"1e4e4\" is not a number"},
                          Case{"Inspector/Degree", "2.5", "2.5 is not a whole number"}}) {
        ASSERT_TRUE(typeIntoField(d, c.field, c.text)) << c.field;
        d.frames(2);
        EXPECT_EQ(d.model().entry(0).spec.points[1], before) << c.text;
        EXPECT_EQ(d.model().entry(0).spec.degree, 3) << c.text;
        EXPECT_TRUE(d.editor().statusInfo().messageIsError) << c.text;
        EXPECT_NE(d.editor().statusMessage().find(c.says), std::string::npos) << d.editor().statusMessage();
    }
    EXPECT_EQ(d.model().history().undoCount(), 0u);
}

// Many curves scroll in a list of their own, kept on the selected one: with 300 curves the
// selected curve's fields had come after 300 rows.
TEST(Editing, ManyCurvesScrollInTheirOwnListKeptOnTheSelectedOne) {
    UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    model::Document doc;
    for (int i = 0; i < 300; ++i) {
        model::CurveEntry line;
        line.name = "c" + std::to_string(i);
        line.spec.type = core::CurveType::Polyline;
        line.spec.degree = 1;
        line.spec.points = {{0.0, 2.0 * i}, {400.0, 2.0 * i + 50.0}};
        doc.curves.push_back(line);
    }
    d.load(doc);
    d.moveTo({-500, -500});
    d.model().selectCurve(250);
    d.frames(3);
    const auto row = d.editor().locator().find("Inspector/Curves/c250");
    ASSERT_TRUE(row) << "the selected curve's row is in view";
    EXPECT_FALSE(d.editor().locator().find("Inspector/Curves/c0")) << "rows scrolled away are not clickable";
    const auto name = d.editor().locator().find("Inspector/Name");
    ASSERT_TRUE(name);
    EXPECT_LT(name->max.y, 0.6f * static_cast<float>(UiDriver::defaultOptions().height)) << "the curve's fields stay in view";
    ASSERT_TRUE(d.clickItem("Inspector/Curves/c251"));  // the row below, where it is drawn
    d.frames(2);
    EXPECT_EQ(d.model().selection().curve, std::optional<std::size_t>(251));
}

// A Bézier's degree fixes its point count: + and - go on to the next degree the points take, and
// where none is above, raising it is refused with a refusal that names what does raise it (and
// keeps the shape).
TEST(Editing, RaisingABezierDegreePointsToElevateDegree) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(example("glyph.json"));
    d.model().selectCurve(0);
    ASSERT_EQ(d.model().entry(0).spec.type, core::CurveType::Bezier);
    const int degree = d.model().entry(0).spec.degree;
    // The menu greys the degree out: choosing it does nothing and says nothing (its tooltip
    // gives the reason).
    ASSERT_TRUE(d.chooseMenu("Spline/Degree/" + std::to_string(degree + 1)));
    d.tap(ui::key::Escape);
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).spec.degree, degree);
    EXPECT_EQ(d.editor().statusInfo().message, "");
    // The inspector's "+" goes on to the next degree these 18 points take (a closed Bézier of
    // degree d has d m points: 6, not 4 or 5), and "-" back.
    ASSERT_EQ(degree, 3);
    ASSERT_EQ(d.model().entry(0).spec.points.size(), 18u);
    ASSERT_TRUE(d.clickStepButton("Inspector/Degree", true));
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).spec.degree, 6);
    EXPECT_FALSE(d.editor().statusInfo().messageIsError) << d.editor().statusMessage();
    ASSERT_TRUE(d.clickStepButton("Inspector/Degree", false));
    EXPECT_EQ(d.model().entry(0).spec.degree, 3);
    // Where no degree above fits (one cubic segment: 4 points take 1 and 3), "+" is refused with
    // the reason and the way up.
    d.load(cubicBezierDocument("c", {{0, 0}, {100, 200}, {300, 200}, {400, 0}}));
    ASSERT_TRUE(d.clickStepButton("Inspector/Degree", true));
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).spec.degree, 3);
    EXPECT_TRUE(d.editor().statusInfo().messageIsError);
    EXPECT_NE(d.editor().statusMessage().find("Lecture > Elevate degree raises it and keeps the shape"),
              std::string::npos)
        << d.editor().statusMessage();
    // A typed degree is taken as typed: refused, not moved on.
    ASSERT_TRUE(typeIntoField(d, "Inspector/Degree", "2"));
    EXPECT_EQ(d.model().entry(0).spec.degree, 3) << "4 points take no degree 2";
    EXPECT_TRUE(d.editor().statusInfo().messageIsError);
}

// Copy, paste, duplicate and cut work on whole curves through the clipboard, as curvedit JSON:
// a paste lands 16 px on from where its curve was (32 px the second time), under a unique name,
// selected, as one undo step; a cut curve pastes back under its own name.
TEST(Editing, CopyPasteDuplicateAndCutWholeCurves) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());  // "arch" and "wave"
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    const model::CurveEntry arch = d.model().entry(0);
    const render::Camera2D& camera = d.editor().camera();
    const Vec2 step = camera.screenToWorld({16.0, 16.0}) - camera.screenToWorld({0.0, 0.0});
    auto shiftedBy = [&](const model::CurveEntry& entry, Vec2 by, const model::CurveEntry& source) {
        if (entry.spec.points.size() != source.spec.points.size()) return ::testing::AssertionFailure() << "point count";
        for (std::size_t i = 0; i < entry.spec.points.size(); ++i)
            if (glm::length(entry.spec.points[i] - (source.spec.points[i] + by)) > 1e-9)
                return ::testing::AssertionFailure() << "point " << i << " off";
        if (entry.spec.type != source.spec.type || entry.spec.degree != source.spec.degree ||
            entry.spec.knotKind != source.spec.knotKind)
            return ::testing::AssertionFailure() << "not the same kind of curve";
        return ::testing::AssertionSuccess();
    };

    d.tap(ui::key::C, true);
    d.frames(1);
    EXPECT_EQ(d.editor().statusInfo().message, "copied the curve \"arch\"");
    auto clip = io::parseDocument(ImGui::GetClipboardText(), "clipboard");
    ASSERT_TRUE(clip.ok()) << "the clipboard holds a curvedit document";
    ASSERT_EQ(clip->curves.size(), 1u);
    EXPECT_EQ(clip->curves[0], arch);

    const std::size_t steps = d.model().history().undoCount();
    d.tap(ui::key::V, true);
    d.frames(1);
    ASSERT_EQ(d.model().curveCount(), 3u);
    EXPECT_EQ(d.model().entry(2).name, "arch 2");
    EXPECT_TRUE(shiftedBy(d.model().entry(2), step, arch));
    EXPECT_EQ(d.model().selection().curve, std::optional<std::size_t>(2));
    EXPECT_EQ(d.editor().statusInfo().message, "pasted the curve \"arch 2\"");
    d.tap(ui::key::V, true);
    d.frames(1);
    ASSERT_EQ(d.model().curveCount(), 4u);
    EXPECT_EQ(d.model().entry(3).name, "arch 3");
    EXPECT_TRUE(shiftedBy(d.model().entry(3), 2.0 * step, arch)) << "the second paste goes on";
    EXPECT_EQ(d.model().history().undoCount(), steps + 2) << "one step a paste";
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().curveCount(), 3u);

    // Duplicate (the menu item; Ctrl+D the same) copies the selected curve without the clipboard.
    ASSERT_TRUE(d.clickItem("Inspector/Curves/wave"));
    const model::CurveEntry wave = d.model().entry(1);
    ASSERT_TRUE(d.chooseMenu("Edit/Duplicate"));
    ASSERT_EQ(d.model().curveCount(), 4u);
    EXPECT_EQ(d.model().entry(3).name, "wave 2");
    EXPECT_TRUE(shiftedBy(d.model().entry(3), step, wave));
    d.tap(ui::key::D, true);  // of "wave 2", now selected: named on from "wave", 16 px further
    ASSERT_EQ(d.model().curveCount(), 5u);
    EXPECT_EQ(d.model().entry(4).name, "wave 3");
    EXPECT_TRUE(shiftedBy(d.model().entry(4), 2.0 * step, wave));
    EXPECT_EQ(io::parseDocument(ImGui::GetClipboardText(), "clipboard")->curves[0], arch)
        << "duplicate leaves the clipboard alone";

    // Cut takes the curve away; a paste brings it back under its own name, 16 px on.
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    d.tap(ui::key::X, true);
    d.frames(1);
    EXPECT_EQ(d.model().curveCount(), 4u);
    EXPECT_EQ(model::findCurve(d.model().document(), "arch"), d.model().curveCount());
    EXPECT_EQ(d.editor().statusInfo().message, "cut the curve \"arch\"");
    d.tap(ui::key::V, true);
    d.frames(1);
    ASSERT_EQ(d.model().curveCount(), 5u);
    EXPECT_EQ(d.model().entry(4).name, "arch");
    EXPECT_TRUE(shiftedBy(d.model().entry(4), step, arch));

    // What is not a curvedit document is not pasted, and says so.
    ImGui::SetClipboardText("hello");
    d.tap(ui::key::V, true);
    d.frames(1);
    EXPECT_EQ(d.model().curveCount(), 5u);
    EXPECT_TRUE(d.editor().statusInfo().messageIsError);
    EXPECT_NE(d.editor().statusInfo().message.find("no curvedit curves"), std::string::npos);
}

// Deleting a Bézier anchor takes its two handles with it (the segments around it merge): the
// status line counts all three.
TEST(Editing, DeletingABezierAnchorSaysItsHandlesWentToo) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(example("bezier.json"));
    ASSERT_EQ(d.model().entry(0).spec.points.size(), 7u);
    d.click(rounded(d.screenOf(0, pointRef(3))));
    ASSERT_EQ(d.model().selection().controls.size(), 1u);
    d.tap(ui::key::Delete);
    d.frames(1);
    EXPECT_EQ(d.model().entry(0).spec.points.size(), 4u);
    EXPECT_EQ(d.editor().statusInfo().message, "deleted 1 anchor and its 2 handles");
}

// Hovering a joint's row in the inspector marks its anchor on the canvas as the mouse would
// (the hovered marker), and only that one.
TEST(Editing, HoveringAJointRowMarksItsAnchorOnTheCanvas) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(example("bezier.json"));
    d.model().selectCurve(0);
    d.moveTo({5, 5});
    d.frames(2);
    auto centre = [&](std::size_t point) {
        const render::Image shot = d.capture();
        const Vec2 c = rounded(d.screenOf(0, pointRef(point)));
        const std::uint8_t* px = shot.pixel(static_cast<int>(c.x), static_cast<int>(c.y));
        return std::array<int, 3>{px[0], px[1], px[2]};
    };
    const auto anchorBefore = centre(3), endBefore = centre(0);
    const auto row = d.editor().locator().find("Inspector/Joint 1");
    ASSERT_TRUE(row);
    d.moveTo({std::round(row->center().x), std::round(row->center().y)});
    d.frames(2);
    EXPECT_NE(centre(3), anchorBefore) << "P3, joint 1's anchor, is marked";
    EXPECT_EQ(centre(0), endBefore) << "P0 is not";
    d.tap(ui::key::I);  // the inspector goes, the mouse still where its row was
    d.frames(2);
    EXPECT_EQ(centre(3), anchorBefore) << "no row, no mark";
    d.tap(ui::key::I);
    d.frames(2);
    d.moveTo({5, 5});
    d.frames(2);
    EXPECT_EQ(centre(3), anchorBefore) << "and the mark goes with the mouse";
}

// A new document shows the page documents are drawn on (0..1000 x 0..700, as the examples and an
// empty document's SVG): the first Ctrl+clicks land at such coordinates, not about (0, 0).
TEST(Editing, ANewDocumentShowsThePageFromTheOrigin) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(example("glyph.json"));
    ASSERT_TRUE(d.chooseMenu("File/New"));
    d.frames(2);
    ASSERT_EQ(d.model().curveCount(), 0u);
    const ui::Rect canvas = d.editor().canvasRect();
    const render::Camera2D& camera = d.editor().camera();
    EXPECT_TRUE(canvas.contains(camera.worldToScreen({0, 0})));
    EXPECT_TRUE(canvas.contains(camera.worldToScreen({1000, 700})));
    const Vec2 middle = camera.worldToScreen({500, 350}) - 0.5 * (canvas.min + canvas.max);
    EXPECT_LT(glm::length(middle), 1.0) << "the page in the middle of the canvas";
    const double across = (camera.worldToScreen({1000, 0}).x - camera.worldToScreen({0, 0}).x) / canvas.size().x;
    const double up = std::abs(camera.worldToScreen({0, 700}).y - camera.worldToScreen({0, 0}).y) / canvas.size().y;
    EXPECT_GE(std::max(across, up), 0.59) << "and filling most of it (up to its margins)";
}

TEST(Editing, DraggingABezierHandleKeepsItsJointMirrored) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.editor().viewOptions().basisPanel = false;
    d.load(example("glyph.json"));
    const core::CurveSpec& spec = d.model().entry(0).spec;
    ASSERT_EQ(model::jointMode(spec, 1), core::JointMode::Mirrored);
    const auto joint = model::bezierJoint(spec, 1);
    ASSERT_TRUE(joint);
    const Vec2 handleBefore = spec.points[joint->in];
    const Vec2 start = rounded(d.screenOf(0, pointRef(joint->in)));
    d.drag(start, start + Vec2(-25, 15));
    const core::CurveSpec& after = d.model().entry(0).spec;
    EXPECT_NE(after.points[joint->in], handleBefore) << "the handle moved";
    const Vec2 in = after.points[joint->in] - after.points[joint->anchor];
    const Vec2 out = after.points[joint->out] - after.points[joint->anchor];
    EXPECT_NEAR(in.x, -out.x, 1e-9) << "the other handle mirrors it";
    EXPECT_NEAR(in.y, -out.y, 1e-9);
    EXPECT_EQ(model::jointMode(after, 1), core::JointMode::Mirrored);
}

TEST(Editing, DraggingAHermiteTangentHandleChangesTheTangent) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.editor().viewOptions().basisPanel = false;
    d.load(example("hermite.json"));
    const Vec2 point = d.model().entry(0).spec.points[1];
    const Vec2 tangent = d.model().entry(0).spec.tangents[1];
    const double zoom = d.editor().camera().zoom;
    const Vec2 start = rounded(d.screenOf(0, model::tangentRef(1)));
    d.drag(start, start + Vec2(30, 0));
    EXPECT_EQ(d.model().entry(0).spec.points[1], point) << "the point stays";
    // The handle is drawn at p + m/3: moving it 30 px changes m by 3 * 30 px in units.
    EXPECT_NEAR(d.model().entry(0).spec.tangents[1].x, tangent.x + 90.0 / zoom, 1e-9);
    EXPECT_NEAR(d.model().entry(0).spec.tangents[1].y, tangent.y, 1e-9);
}

// A Hermite's tangent handles move alone and join no group: Ctrl+A takes the points (as a
// rubber band over the curve does, and the group's centre acts on them), and Shift+click on a
// handle keeps the selected points (it traded them for the handle) and says why.
TEST(Editing, AHermitesTangentHandlesJoinNoGroup) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.editor().viewOptions().basisPanel = false;
    d.load(example("hermite.json"));
    d.model().selectCurve(0);
    d.frames(1);
    const std::size_t points = d.model().entry(0).spec.points.size();
    d.tap(ui::key::A, true);
    d.frames(1);
    const model::Selection all = d.model().selection();
    ASSERT_EQ(all.controls.size(), points) << "the points alone";
    for (const model::ControlRef& r : all.controls) EXPECT_EQ(r.kind, model::ControlKind::Point);

    d.click(rounded(d.screenOf(0, pointRef(1))));
    d.keyDown(ui::key::LeftShift);
    d.click(rounded(d.screenOf(0, pointRef(2))));
    ASSERT_EQ(d.model().selection().controls.size(), 2u);
    const Vec2 tangent = d.model().entry(0).spec.tangents[0];
    d.click(rounded(d.screenOf(0, model::tangentRef(0))));
    d.keyUp(ui::key::LeftShift);
    d.frames(1);
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(1), pointRef(2)}))
        << "the points stay selected";
    EXPECT_NE(d.editor().statusMessage().find("tangent handle is selected alone"), std::string::npos)
        << d.editor().statusMessage();
    EXPECT_TRUE(d.editor().messageShown());
    EXPECT_EQ(d.model().entry(0).spec.tangents[0], tangent);
    // Without Shift the handle is taken alone, as before, and the explanation has done its work.
    d.click(rounded(d.screenOf(0, model::tangentRef(0))));
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{model::tangentRef(0)}));
    EXPECT_FALSE(d.editor().messageShown()) << d.editor().statusMessage();
}

TEST(Editing, SaveAsThroughTheFileDialogWritesTheDocument) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    const fs::path target = freshFolder("save_as") / "saved.json";
    d.tap(ui::key::S, true, true);  // Ctrl+Shift+S
    ASSERT_TRUE(enterPath(d, target.string()));
    ASSERT_TRUE(fs::exists(target)) << d.editor().statusMessage();
    auto saved = io::loadDocument(target);
    ASSERT_TRUE(saved.ok());
    EXPECT_EQ(saved.value(), d.model().document());
    EXPECT_FALSE(d.model().isDirty());
    EXPECT_EQ(d.editor().windowTitle(), "saved.json - curvedit");
}

// Saving over another file asks first: the dialog stays, nothing is written, and its button
// says Replace; a second confirm on the same path replaces it. Another path asks afresh.
TEST(Editing, SaveAsOverAnExistingFileAsksBeforeReplacingIt) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    const fs::path target = freshFolder("save_over") / "taken.json";
    { std::ofstream(target) << "precious"; }
    d.tap(ui::key::S, true, true);
    ASSERT_TRUE(enterPath(d, target.string()));
    ASSERT_TRUE(d.editor().locator().find("File dialog/OK")) << "the dialog is still open";
    std::ifstream in(target);
    const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(kept, "precious") << "not replaced on the first confirm";
    EXPECT_NE(d.editor().windowTitle(), "taken.json - curvedit");
    ASSERT_TRUE(d.clickItem("File dialog/OK"));  // now "Replace"
    d.frames(2);
    EXPECT_FALSE(d.editor().locator().find("File dialog/OK"));
    auto saved = io::loadDocument(target);
    ASSERT_TRUE(saved.ok()) << d.editor().statusMessage();
    EXPECT_EQ(saved.value(), d.model().document());
    EXPECT_FALSE(d.model().isDirty());
}

// Quit on an untitled document with changes, and Save: the Save As dialog, and once it has saved,
// the quit goes on (it stayed open). Cancelling that Save As calls the quit off, and a later Save
// As does not bring it back.
TEST(Editing, QuitThenSaveOnAnUntitledDocumentQuitsOnceSaved) {
    const fs::path folder = freshFolder("quit_save");
    for (bool cancel : {false, true}) {
        SCOPED_TRACE(cancel ? "Save As cancelled" : "Save As confirmed");
        UiDriver d(kSmall);
        ASSERT_TRUE(d.ok()) << d.error();
        d.load(sampleDocument());
        ASSERT_TRUE(d.model().setDegree(0, 2).ok());
        ASSERT_TRUE(d.model().isDirty());
        d.editor().requestQuit();
        d.frames(3);  // the question sizes itself to its text in its first frames
        ASSERT_TRUE(d.clickItem("Unsaved changes/Save"));
        d.frames(2);
        ASSERT_TRUE(d.editor().locator().find("File dialog/OK"))
            << "an untitled document: Save As";
        EXPECT_FALSE(d.editor().quitConfirmed());
        if (cancel) {
            ASSERT_TRUE(d.clickItem("File dialog/Cancel"));
            d.frames(1);
            d.tap(ui::key::S, true, true);
        }
        const fs::path target = folder / (cancel ? "later.json" : "quit.json");
        ASSERT_TRUE(enterPath(d, target.string()));
        ASSERT_TRUE(fs::exists(target)) << d.editor().statusMessage();
        EXPECT_FALSE(d.model().isDirty());
        EXPECT_EQ(d.editor().quitConfirmed(), !cancel);
    }
}

// "Up" lists the parent folder, and the path field follows it (Open would have used the old one).
TEST(Editing, TheFileDialogsUpButtonMovesThePathFieldToo) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    const fs::path folder = freshFolder("dialog_up");
    fs::create_directories(folder / "inner");
    d.load(sampleDocument());
    d.tap(ui::key::S, true, true);
    ASSERT_TRUE(enterPath(d, (folder / "inner").string()));  // a folder: confirming opens it
    ASSERT_TRUE(d.clickItem("File dialog/Up"));
    d.frames(1);
    ASSERT_TRUE(d.clickItem("File dialog/Path"));
    d.tap(ui::key::End);
    typeText(d, "up.json");
    d.tap(ui::key::Enter);
    d.frames(2);
    EXPECT_TRUE(fs::exists(folder / "up.json")) << d.editor().statusMessage();
    EXPECT_FALSE(fs::exists(folder / "inner" / "up.json"));
}

// A document may state a joint mode its handles miss (written by hand or by another tool): the
// editor opens it as written, says so in the status bar and the inspector, and the first drag of
// one of the joint's handles makes the joint obey.
TEST(Editing, AJointThatMissesItsModeIsSaidOnOpenAndHoldsAfterADrag) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.editor().viewOptions().basisPanel = false;
    const fs::path file = freshFolder("loose_joint") / "loose.json";
    {
        std::ofstream out(file);
        out << R"({"format": "curvedit", "version": 1, "curves": [
          {"name": "s", "type": "bezier", "degree": 3, "joints": ["mirrored"],
           "points": [[0,0],[50,100],[100,100],[200,100],[330,140],[400,-50],[500,0]]}]})";
    }
    ASSERT_TRUE(d.editor().openFile(file).ok()) << d.editor().statusMessage();
    d.moveTo({-500, -500});
    d.frames(2);
    EXPECT_FALSE(d.editor().statusIsError());
    EXPECT_NE(d.editor().statusMessage().find("\"s\" joint 1 misses its mode (mirrored) by 50 units"),
              std::string::npos)
        << d.editor().statusMessage();
    EXPECT_EQ(d.model().entry(0).spec.points[4], Vec2(330, 140)) << "opened as written";
    // Longer than the status bar has room for: the whole message on hover.
    EXPECT_FALSE(d.editor().locator().find("Status/Message in full"));
    const auto message = d.editor().locator().find("Status/Message");
    ASSERT_TRUE(message);
    d.moveTo({message->min.x + 3, message->center().y});  // its first letters: in a small window the rest is past the edge
    d.frames(2);
    EXPECT_TRUE(d.editor().locator().find("Status/Message in full"));
    d.moveTo({-500, -500});
    d.frames(2);
    EXPECT_TRUE(d.editor().locator().find("Inspector/Joint 1 not held"));

    const Vec2 handle = rounded(d.screenOf(0, pointRef(4)));
    d.drag(handle, handle + Vec2(6, -4));
    d.moveTo({-500, -500});
    d.frames(2);
    const core::CurveSpec& after = d.model().entry(0).spec;
    EXPECT_TRUE(model::jointModeHolds(after, 0)) << "the other handle turned to mirror the dragged one";
    EXPECT_NE(after.points[2], Vec2(100, 100)) << "the handle before the joint followed";
    EXPECT_FALSE(d.editor().locator().find("Inspector/Joint 1 not held"));
}

TEST(Editing, AfterACrashTheRecoveredDocumentIsOffered) {
    const fs::path doc = freshFolder("recovery") / "arch.json";
    fs::copy_file(fs::path(CURVEDIT_SOURCE_DIR) / "assets/examples/bspline.json", doc);
    model::Document edited;
    {
        UiDriver d(kSmall);
        ASSERT_TRUE(d.ok()) << d.error();
        ASSERT_TRUE(d.editor().openFile(doc).ok());
        d.frames(3);
        const Vec2 start = rounded(d.screenOf(0, pointRef(3)));
        d.drag(start, start + Vec2(0, -40));
        d.frames(70);  // autosave runs at most once a second (of the fixed 1/60 s clock)
        edited = d.model().document();
        ASSERT_TRUE(io::findRecovery(doc)) << "an autosave was written";
        // The driver goes away without saving: as far as the file knows, the editor crashed.
    }
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    ASSERT_TRUE(d.editor().openFile(doc).ok());
    d.frames(3);
    ASSERT_TRUE(d.editor().recoveryOffer()) << "the recovered document is offered";
    EXPECT_NE(d.model().document(), edited) << "the file on disk is the old one";
    ASSERT_TRUE(d.clickItem("Recover/Recover"));
    d.frames(2);
    EXPECT_EQ(d.model().document(), edited);
    EXPECT_TRUE(d.model().isDirty()) << "recovered changes are not saved yet";
}

}  // namespace
}  // namespace curvedit::testing

namespace curvedit::testing {
namespace {

// Several points selected: the inspector gives the centre of their bounding box, and a typed
// centre moves them all by the difference (as a drag of them would), as one undo step.
TEST(Editing, TypingTheCentreOfSeveralSelectedPointsMovesThemTogether) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    d.click(rounded(d.screenOf(0, pointRef(1))));  // arch: (100, 200), then (400, 0), (520, 120)
    d.keyDown(ui::key::LeftShift);
    d.click(rounded(d.screenOf(0, pointRef(3))));
    d.click(rounded(d.screenOf(0, pointRef(4))));
    d.keyUp(ui::key::LeftShift);
    d.moveTo({-500, -500});
    d.frames(2);
    ASSERT_EQ(d.model().selection().controls.size(), 3u);
    // The box is [100, 520] x [0, 200]: its centre (310, 100), shown.
    ASSERT_TRUE(d.editor().locator().find("Inspector/Centre/x"));
    const std::vector<Vec2> before = d.model().entry(0).spec.points;
    ASSERT_TRUE(typeIntoField(d, "Inspector/Centre/x", "300"));
    ASSERT_TRUE(typeIntoField(d, "Inspector/Centre/y", "125"));
    const std::vector<Vec2> after = d.model().entry(0).spec.points;
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
        const Vec2 expected = i == 1 || i == 3 || i == 4 ? before[i] + Vec2(-10, 25) : before[i];
        EXPECT_NEAR(after[i].x, expected.x, 1e-9) << "point " << i << " " << d.editor().statusMessage();
        EXPECT_NEAR(after[i].y, expected.y, 1e-9) << "point " << i;
    }
    EXPECT_EQ(d.model().history().undoCount(), 2u) << "one undo step per typed number";
    EXPECT_EQ(d.model().selection().controls.size(), 3u) << "the selection stays";
    d.tap(ui::key::Z, true);
    d.frames(1);
    EXPECT_EQ(d.model().entry(0).spec.points[1], before[1] + Vec2(-10, 0)) << "undo takes back the y only";
}

// A Bézier's anchors drag their handles along; with the handles selected too, each still moves
// once: typing the centre of all of them translates the curve.
TEST(Editing, TypingTheCentreOfAWholeBezierTranslatesIt) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(cubicBezierDocument("s", {{0, 0}, {50, 100}, {150, 100}, {200, 0}, {250, -100}, {350, -100}, {400, 0}}));
    d.model().selectCurve(0);
    d.frames(1);
    d.tap(ui::key::A, true);
    d.moveTo({-500, -500});
    d.frames(2);
    ASSERT_EQ(d.model().selection().controls.size(), 7u);
    const std::vector<Vec2> before = d.model().entry(0).spec.points;
    ASSERT_TRUE(typeIntoField(d, "Inspector/Centre/x", "260.5"));  // the box's centre is (200, 0)
    const std::vector<Vec2> after = d.model().entry(0).spec.points;
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
        EXPECT_NEAR(after[i].x, before[i].x + 60.5, 1e-9) << "point " << i << " " << d.editor().statusMessage();
        EXPECT_NEAR(after[i].y, before[i].y, 1e-9) << "point " << i;
    }
}

TEST(Editing, TypingACoordinateInTheInspectorMovesThePoint) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    d.click(rounded(d.screenOf(0, pointRef(1))));  // selects point 1 of "arch"
    ASSERT_TRUE(d.clickItem("Inspector/Position/x"));
    d.tap(ui::key::A, true);
    typeText(d, "123.5");
    EXPECT_EQ(d.model().entry(0).spec.points[1].x, 100.0) << "nothing changes while typing";
    d.tap(ui::key::Enter);
    d.frames(1);
    EXPECT_EQ(d.model().entry(0).spec.points[1], (Vec2{123.5, 200})) << d.editor().statusMessage();
    EXPECT_EQ(d.model().history().undoCount(), 1u) << "the typed number is one undo step";
}

// A field shows 7 digits but edits the exact value: a digit typed at the end of 412.34567890123
// extends it (a field that edited its shown "412.3" made 412.39), and Escape, leaving the field
// untouched or text that is no number change nothing.
TEST(Editing, ACoordinateFieldEditsTheExactValueItDoesNotShowInFull) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(cubicBezierDocument("s", {{0, 0}, {412.34567890123, 100}, {150, 100}, {200, 0}}));
    d.model().selectCurve(0);
    d.frames(1);
    d.click(rounded(d.screenOf(0, pointRef(1))));
    ASSERT_EQ(d.model().selection().controls.size(), 1u);
    auto x = [&] { return d.model().entry(0).spec.points[1].x; };

    ASSERT_TRUE(d.clickItem("Inspector/Position/x"));  // in, on to y and out: no edit
    ASSERT_TRUE(d.clickItem("Inspector/Position/y"));
    d.tap(ui::key::Escape);
    d.frames(1);
    EXPECT_EQ(x(), 412.34567890123);
    EXPECT_EQ(d.model().history().undoCount(), 0u);

    ASSERT_TRUE(d.clickItem("Inspector/Position/x"));  // typed, then Escape
    typeText(d, "5");
    d.tap(ui::key::Escape);
    d.frames(1);
    EXPECT_EQ(x(), 412.34567890123);
    EXPECT_EQ(d.model().history().undoCount(), 0u) << "Escape gives the value back";

    ASSERT_TRUE(d.clickItem("Inspector/Position/x"));  // no number
    typeText(d, "1e");
    d.tap(ui::key::Enter);
    d.frames(1);
    EXPECT_EQ(x(), 412.34567890123);
    EXPECT_EQ(d.model().history().undoCount(), 0u) << "\"1e\" is no number";

    ASSERT_TRUE(d.clickItem("Inspector/Position/x"));  // one digit more at the end
    d.tap(ui::key::End);
    typeText(d, "9");
    d.tap(ui::key::Enter);
    d.frames(1);
    EXPECT_EQ(x(), 412.345678901239) << d.editor().statusMessage();
    EXPECT_EQ(d.model().entry(0).spec.points[1].y, 100.0);
    EXPECT_EQ(d.model().history().undoCount(), 1u);

    // Typed and left by a click on the canvas: the typed value.
    ASSERT_TRUE(d.clickItem("Inspector/Position/y"));
    typeText(d, "-7.25");
    d.click({5, 300});
    d.frames(1);
    EXPECT_EQ(d.model().entry(0).spec.points[1].y, -7.25) << d.editor().statusMessage();
    EXPECT_EQ(x(), 412.345678901239);
}

// Moving between fields keeps what was typed and rounds nothing: Tab takes the focus before the
// field left is drawn, and a click on (or Shift+Tab to) a field drawn before it is handled first;
// in both cases ImGui hands back the shown 7 digits (which were committed: 100.123456789 became
// 100.1235 by a click on x after y).
TEST(Editing, MovingBetweenNumberFieldsKeepsTheTypedAndTheUntypedValues) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(cubicBezierDocument("s", {{0, 0}, {412.34567890123, 100.123456789}, {150, 100}, {200, 0}}));
    d.model().selectCurve(0);
    d.frames(1);
    d.click(rounded(d.screenOf(0, pointRef(1))));
    auto p = [&] { return d.model().entry(0).spec.points[1]; };

    ASSERT_TRUE(d.clickItem("Inspector/Position/y"));  // y, then a click on x: nothing typed
    ASSERT_TRUE(d.clickItem("Inspector/Position/x"));
    d.tap(ui::key::Escape);
    d.frames(1);
    EXPECT_EQ(p(), (Vec2{412.34567890123, 100.123456789}));
    EXPECT_EQ(d.model().history().undoCount(), 0u) << "no step for a visit";

    ASSERT_TRUE(d.clickItem("Inspector/Position/x"));  // typed, then Tab to y
    typeText(d, "-7.25");
    d.tap(ui::key::Tab);
    d.frames(1);
    EXPECT_EQ(p().x, -7.25) << d.editor().statusMessage();
    typeText(d, "3");  // y holds its exact value, all selected: the first key replaces it
    d.tap(ui::key::Tab, false, true);  // Shift+Tab back to x
    d.frames(1);
    EXPECT_EQ(p(), (Vec2{-7.25, 3.0})) << d.editor().statusMessage();
    typeText(d, "+10");  // relative, as ImGui's InputDouble read it, from the exact value
    d.tap(ui::key::Enter);
    d.frames(1);
    EXPECT_EQ(p().x, 2.75);
    ASSERT_TRUE(d.clickItem("Inspector/Position/y"));
    typeText(d, "*2");
    d.tap(ui::key::Enter);
    d.frames(1);
    EXPECT_EQ(p().y, 6.0);
    ASSERT_TRUE(d.clickItem("Inspector/Position/y"));
    typeText(d, "1,5");  // a decimal comma
    d.tap(ui::key::Enter);
    d.frames(1);
    EXPECT_EQ(p().y, 1.5);
    EXPECT_EQ(d.model().history().undoCount(), 5u);
}

// Ctrl+S while a number is being typed saves it: the field is left first (it did nothing, and
// said nothing, until the field was left).
TEST(Editing, CtrlSInANumberFieldSavesWhatItHolds) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    const fs::path file = freshFolder("ctrl_s_in_field") / "doc.json";
    ASSERT_TRUE(d.editor().saveFile(file).ok());
    d.click(rounded(d.screenOf(0, pointRef(1))));
    ASSERT_TRUE(d.clickItem("Inspector/Position/x"));
    typeText(d, "333");
    d.tap(ui::key::S, true);
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).spec.points[1].x, 333.0) << d.editor().statusMessage();
    EXPECT_FALSE(d.model().isDirty()) << d.editor().statusMessage();
    auto saved = io::loadDocument(file);
    ASSERT_TRUE(saved.ok());
    EXPECT_EQ(saved.value().curves[0].spec.points[1].x, 333.0);
}

// A typed coordinate is stored as typed, not as the old value moved by the difference
// (1.1 came back 1.1000000000000227 next to 380, and 1e-12 came back 0).
TEST(Editing, ATypedCoordinateIsStoredExactly) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    d.click(rounded(d.screenOf(0, pointRef(1))));
    ASSERT_TRUE(typeIntoField(d, "Inspector/Position/x", "1.1"));
    EXPECT_EQ(d.model().entry(0).spec.points[1].x, 1.1);
    ASSERT_TRUE(typeIntoField(d, "Inspector/Position/y", "1e-12"));
    EXPECT_EQ(d.model().entry(0).spec.points[1].y, 1e-12);
}

}  // namespace
}  // namespace curvedit::testing

namespace curvedit::testing {
namespace {

// Knot values typed in the inspector: a valid one makes the vector explicit (one undo step); an
// invalid one is refused with the model's message, which names the knot as the field's label
// does ("knots[4]").
TEST(Editing, TypingAKnotValueInTheInspectorMakesTheKnotsExplicitOrSaysWhyNot) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    d.model().selectCurve(0);
    d.frames(2);
    ASSERT_EQ(d.model().curve(0).knots(), (std::vector<double>{0, 0, 0, 0, 1, 2, 2, 2, 2}));
    ASSERT_TRUE(d.clickItem("Inspector/Knot values"));
    d.frames(2);
    auto typeKnot = [&](const char* text) {
        EXPECT_TRUE(d.clickItem("Inspector/##knot4"));
        d.tap(ui::key::A, true);
        typeText(d, text);
        d.tap(ui::key::Enter);
        d.frames(2);
    };
    typeKnot("1.5");
    EXPECT_EQ(d.model().entry(0).spec.knotKind, core::KnotKind::Explicit) << d.editor().statusMessage();
    EXPECT_EQ(d.model().curve(0).knots(), (std::vector<double>{0, 0, 0, 0, 1.5, 2, 2, 2, 2}));
    EXPECT_EQ(d.model().history().undoCount(), 1u);
    typeKnot("3");
    EXPECT_EQ(d.model().curve(0).knots()[4], 1.5) << "refused";
    EXPECT_EQ(d.model().history().undoCount(), 1u);
    EXPECT_NE(d.editor().statusMessage().find("knots[4] = 3"), std::string::npos) << d.editor().statusMessage();
}

TEST(Editing, CtrlClicksOnAnEmptyDocumentDrawANewCurve) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(model::Document{});
    const core::Vec2 o = d.editor().canvasRect().min;
    const core::Vec2 a = o + core::Vec2(100, 50), b = o + core::Vec2(300, 150), c = o + core::Vec2(400, 20);
    d.keyDown(ui::key::LeftControl);
    d.click(a);
    EXPECT_EQ(d.model().curveCount(), 0u) << "one point is not a curve yet";
    d.click(b);
    ASSERT_EQ(d.model().curveCount(), 1u) << d.editor().statusMessage();
    d.click(c);
    d.keyUp(ui::key::LeftControl);
    const core::CurveSpec& spec = d.model().entry(0).spec;
    ASSERT_EQ(spec.points.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const core::Vec2 expected = d.editor().camera().screenToWorld(std::array{a, b, c}[i]);
        EXPECT_NEAR(spec.points[i].x, expected.x, 1e-9);
        EXPECT_NEAR(spec.points[i].y, expected.y, 1e-9);
    }
}

}  // namespace
}  // namespace curvedit::testing

namespace curvedit::testing {
namespace {

// A name typed into the inspector is kept however the field is left: Enter, Tab, a click on the
// canvas, or Ctrl+S (which saves the new name). Escape keeps the old one.
TEST(Editing, ATypedNameIsKeptHoweverTheFieldIsLeft) {
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    const fs::path file = freshFolder("rename") / "doc.json";
    ASSERT_TRUE(d.editor().saveFile(file).ok());
    d.model().selectCurve(0);
    d.frames(2);
    auto typeName = [&](const std::string& text) {
        EXPECT_TRUE(d.clickItem("Inspector/Name"));
        d.tap(ui::key::A, true);
        typeText(d, text);
    };
    typeName("by enter");
    d.tap(ui::key::Enter);
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).name, "by enter");
    typeName("by tab");
    d.tap(ui::key::Tab);
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).name, "by tab");
    typeName("by click");
    d.click(rounded(d.screenOf(0, pointRef(1)) + Vec2(0.0, 40.0)));
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).name, "by click");
    d.model().selectCurve(0);  // the click on the canvas selected nothing
    d.frames(2);
    // An emptied field keeps the name, and says why.
    EXPECT_TRUE(d.clickItem("Inspector/Name"));
    d.tap(ui::key::A, true);
    d.tap(ui::key::Backspace);
    d.tap(ui::key::Enter);
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).name, "by click");
    EXPECT_EQ(d.editor().statusMessage(), "a curve needs a name");
    d.frames(2);
    typeName("by escape");
    d.tap(ui::key::Escape);
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).name, "by click");
    typeName("by save");
    d.tap(ui::key::S, true);
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).name, "by save") << d.editor().statusMessage();
    EXPECT_FALSE(d.model().isDirty()) << d.editor().statusMessage();
    auto saved = io::loadDocument(file);
    ASSERT_TRUE(saved.ok());
    EXPECT_EQ(saved.value().curves[0].name, "by save");
}

}  // namespace
}  // namespace curvedit::testing

namespace curvedit::testing {
namespace {

// Undo after drawing a curve with Ctrl+clicks takes the new curve away (it crashed the editor),
// also beside another curve and at the end of a longer chain; redo brings it back.
TEST(Editing, UndoTakesAwayACurveDrawnWithCtrlClicks) {
    for (int extra = 0; extra < 2; ++extra) {
        UiDriver d(kSmall);
        ASSERT_TRUE(d.ok()) << d.error();
        d.load(sampleDocument());
        d.frames(2);
        const core::Vec2 o = d.editor().canvasRect().min;
        d.click(o + core::Vec2(20, 20));  // nothing selected
        ASSERT_FALSE(d.model().selection().curve.has_value());
        const std::size_t before = d.model().curveCount();
        d.keyDown(ui::key::LeftControl);
        d.click(o + core::Vec2(60, 40));
        d.click(o + core::Vec2(200, 60));
        for (int i = 0; i < extra; ++i) d.click(o + core::Vec2(260 + 40 * i, 100));
        d.keyUp(ui::key::LeftControl);
        ASSERT_EQ(d.model().curveCount(), before + 1) << d.editor().statusMessage();
        for (int i = 0; i <= extra; ++i) {
            d.tap(ui::key::Z, true);
            d.frames(2);
        }
        EXPECT_EQ(d.model().curveCount(), before) << d.editor().statusMessage();
        d.tap(ui::key::Z, true, true);
        d.frames(2);
        EXPECT_EQ(d.model().curveCount(), before + 1) << d.editor().statusMessage();
    }
    // The same for the other edits that take the selected curve away: a redo of its deletion,
    // and an undo of a duplicate.
    UiDriver d(kSmall);
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    const std::size_t count = d.model().curveCount();
    d.model().selectCurve(0);
    d.frames(2);
    d.tap(ui::key::Delete);
    d.frames(2);
    ASSERT_EQ(d.model().curveCount(), count - 1) << d.editor().statusMessage();
    d.tap(ui::key::Z, true);
    d.frames(2);
    ASSERT_EQ(d.model().curveCount(), count) << d.editor().statusMessage();
    d.model().selectCurve(0);
    d.frames(2);
    d.tap(ui::key::Z, true, true);
    d.frames(2);
    EXPECT_EQ(d.model().curveCount(), count - 1) << d.editor().statusMessage();
    d.tap(ui::key::Z, true);
    d.frames(2);
    d.model().selectCurve(0);
    d.tap(ui::key::D, true);
    d.frames(2);
    ASSERT_EQ(d.model().curveCount(), count + 1) << d.editor().statusMessage();
    d.tap(ui::key::Z, true);
    d.frames(2);
    EXPECT_EQ(d.model().curveCount(), count) << d.editor().statusMessage();
}

// Knots typed so that the domain ends at a knot of full multiplicity: the inspector says which
// points now do nothing, where the student typing them looks.
TEST(EditingKnots, TheInspectorNamesPointsThatHaveNoEffect) {
    UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());  // the arch: 5 points of degree 3, clamped on [0, 2]
    EXPECT_FALSE(d.editor().locator().find("Inspector/Idle controls"));
    ASSERT_TRUE(d.model().setKnots(0, core::KnotKind::Explicit, {0, 0, 0, 0, 1, 1, 1, 1, 2}).ok());
    d.frames(2);
    const auto line = d.editor().locator().find("Inspector/Idle controls");
    ASSERT_TRUE(line) << "no word of P4";
    EXPECT_EQ(core::describeIdleControls(d.model().curve(0)),
              "P4 has no effect: its basis function is zero on the whole domain [0, 1]");
    d.tap(ui::key::Z, true);
    d.frames(2);
    EXPECT_FALSE(d.editor().locator().find("Inspector/Idle controls")) << "gone with the knots that made it";
}

}  // namespace
}  // namespace curvedit::testing
