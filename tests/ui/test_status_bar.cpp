// The status bar's message through the real frame loop: it takes the room of the other fields
// while it is shown, a notice goes after a few seconds (fading), an error stays until clicked.
#include "io/json_format.h"
#include "ui/status_bar.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace curvedit::testing {
namespace {

namespace fs = std::filesystem;

const ui::HeadlessOptions kNarrow{720, 480, 1.0f, 1};
const ui::HeadlessOptions kWide{1280, 480, 1.0f, 1};

// A copy of an example under `name`, opened: the notice "opened <name>".
void openNamed(UiDriver& d, const std::string& name) {
    const fs::path dir = fs::path(CURVEDIT_BINARY_DIR) / "ui_status_bar";
    fs::create_directories(dir);
    const fs::path file = dir / name;
    fs::copy_file(fs::path(CURVEDIT_SOURCE_DIR) / "assets/examples/bezier.json", file,
                  fs::copy_options::overwrite_existing);
    ASSERT_TRUE(d.editor().openFile(file).ok()) << d.editor().statusMessage();
    d.moveTo({-500, -500});
    d.frames(2);
    ASSERT_EQ(d.editor().statusInfo().message, "opened " + name);
    ASSERT_FALSE(d.editor().statusIsError());
}
void openShortNamed(UiDriver& d) { openNamed(d, "a.json"); }

// The bundled Catmull-Rom example, its curve selected, the mouse away from the canvas.
void openCatmullRomExample(UiDriver& d) {
    auto doc = io::loadDocument(fs::path(CURVEDIT_SOURCE_DIR) / "assets/examples/catmull-rom.json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    d.load(doc.value());
    d.model().selectCurve(0);
    d.moveTo({-500, -500});
    d.frames(2);
}

bool shown(UiDriver& d, const char* item) { return d.editor().locator().find(item).has_value(); }

// The cursor's decimals follow the zoom: enough to tell one pixel from the next, no more.
TEST(StatusBar, TheCursorHasTheDecimalsItsZoomResolves) {
    const core::Vec2 p(123.456789, -6.5);
    EXPECT_EQ(ui::cursorText(p, 0.8), "x       123  y        -6") << "a pixel is more than a unit";
    EXPECT_EQ(ui::cursorText(p, 8.0), "x     123.5  y      -6.5");
    EXPECT_EQ(ui::cursorText(p, 250.0), "x   123.457  y    -6.500");
    EXPECT_EQ(ui::cursorText(p, 1e7), "x 123.4567890  y -6.5000000");
    EXPECT_EQ(ui::cursorText(core::Vec2(-0.153, -0.04), 8.0), "x      -0.2  y       0.0") << "no -0";
    EXPECT_EQ(ui::cursorText(core::Vec2(-0.153, 0.4), 0.8), "x         0  y         0");
    EXPECT_EQ(ui::cursorText(std::nullopt, 8.0), "x         -  y         -");
    // Far out, as wide as the widest value in view, with or without a cursor: the field kept
    // 9 places and lost its gap ("x -1234301.2  y"), and the fields after it shifted.
    const double reach = 2345678.9;
    EXPECT_EQ(ui::cursorText(core::Vec2(-1234301.23, 5.0), 8.0, reach), "x -1234301.2  y        5.0");
    EXPECT_EQ(ui::cursorText(std::nullopt, 8.0, reach), "x          -  y          -");
    EXPECT_EQ(ui::cursorText(core::Vec2(-2345678.9, -2345678.9), 8.0, reach).size(),
              ui::cursorText(std::nullopt, 8.0, reach).size());
    EXPECT_EQ(ui::cursorText(std::nullopt, 8.0).size(), ui::cursorText(core::Vec2(1, 2), 0.5).size())
        << "as wide with the cursor as without, at the usual zooms";
}

// "no curve selected" has no short form: beside a message it goes whole (measured as the
// empty family name, it stayed and pushed the message off a 720 px bar).
TEST(StatusBar, NoCurveSelectedGivesWayToAMessageWhole) {
    for (const std::string& name : {std::string(70, 'n') + ".json", std::string(78, 'n') + ".json"}) {
        UiDriver d(kNarrow);
        ASSERT_TRUE(d.ok()) << d.error();
        openNamed(d, name);
        d.model().selectCurve(std::nullopt);
        d.frames(2);
        ASSERT_EQ(d.editor().statusInfo().curveType, "");
        const auto message = d.editor().locator().find("Status/Message");
        ASSERT_TRUE(message);
        EXPECT_LE(message->max.x, static_cast<float>(kNarrow.width)) << name.size() << ": the message is whole";
        if (const auto curve = d.editor().locator().find("Status/Curve")) {
            EXPECT_LE(curve->max.x, message->min.x) << "the field, if shown, is whole and before the message";
        }
    }
}

TEST(StatusBar, ANoticeInANarrowWindowTakesTheToleranceFieldsRoomAndIsReadWhole) {
    UiDriver d(kNarrow);
    ASSERT_TRUE(d.ok()) << d.error();
    d.frames(2);
    const auto before = d.editor().locator().find("Status/Tolerance");
    ASSERT_TRUE(before) << "no message: every field";
    openShortNamed(d);
    const auto message = d.editor().locator().find("Status/Message");
    ASSERT_TRUE(message);
    EXPECT_LE(message->max.x, static_cast<float>(kNarrow.width)) << "the whole message is inside the bar";
    // The first field to make room: at this width, down to the zoom alone.
    const auto after = d.editor().locator().find("Status/Tolerance");
    ASSERT_TRUE(after) << "the zoom stays";
    EXPECT_LT(after->max.x - after->min.x, 0.6f * (before->max.x - before->min.x));
    EXPECT_TRUE(shown(d, "Status/Cursor"));
    EXPECT_TRUE(shown(d, "Status/Curve")) << "only as much room as the message needs";
    EXPECT_GT(message->min.x, d.editor().locator().find("Status/Curve")->max.x);
}

// Without a message too, a field is shown whole or not at all: at 640 px the tolerance gives
// way to the zoom alone ("zoom 0.23" was all that was left of it), and the rest stay whole.
TEST(StatusBar, InASmallWindowEveryFieldShownIsWholeAndTheZoomStays) {
    const fs::path example = fs::path(CURVEDIT_SOURCE_DIR) / "assets/examples/catmull-rom.json";
    auto open = [&](UiDriver& d) {
        auto doc = io::loadDocument(example);
        ASSERT_TRUE(doc.ok()) << doc.error().message;
        d.load(doc.value());
        d.moveTo({-500, -500});
        d.frames(2);
        ASSERT_EQ(d.editor().statusInfo().message, "");
    };
    float fullWidth = 0.0f;
    {
        // In a wide window the field says both (one editor at a time: ImGui is global).
        UiDriver wide(kWide);
        ASSERT_TRUE(wide.ok()) << wide.error();
        open(wide);
        const auto full = wide.editor().locator().find("Status/Tolerance");
        ASSERT_TRUE(full);
        fullWidth = full->max.x - full->min.x;
    }
    const ui::HeadlessOptions small{640, 400, 1.0f, 1};
    UiDriver d(small);
    ASSERT_TRUE(d.ok()) << d.error();
    open(d);
    for (const char* item : {"Status/Cursor", "Status/Curve", "Status/Tolerance"}) {
        const auto r = d.editor().locator().find(item);
        ASSERT_TRUE(r) << item << " is shown";
        EXPECT_LE(r->max.x, static_cast<float>(small.width) - 4.0f) << item << " ends inside the bar";
    }
    const auto tolerance = d.editor().locator().find("Status/Tolerance");
    EXPECT_LT(tolerance->max.x - tolerance->min.x, 0.6f * fullWidth) << "the short form: the zoom alone";
}

// With the flattening view on, the curve's field (both counts, the tolerance in px and units)
// is wider than a 480 px bar: there it keeps the two counts alone, whole ("...: adapt" before).
TEST(StatusBar, TheFlatteningCountsStayWholeInANarrowWindow) {
    for (const int width : {1280, 480, 400}) {
        UiDriver d({width, 400, 1.0f, 1});
        ASSERT_TRUE(d.ok()) << d.error();
        openCatmullRomExample(d);
        ASSERT_TRUE(d.chooseMenu("Lecture/Flattening: adaptive vs uniform"));
        d.moveTo({-500, -500});
        d.frames(2);
        ASSERT_TRUE(d.editor().statusInfo().tessellation);
        ASSERT_EQ(d.editor().statusInfo().message, "");
        const auto curve = d.editor().locator().find("Status/Curve");
        ASSERT_TRUE(curve) << width;
        EXPECT_LE(curve->max.x, static_cast<float>(width) - 4.0f) << width << ": the field ends inside the bar";
        const float w = curve->max.x - curve->min.x;
        if (width == 1280) {
            EXPECT_GT(w, 400.0f) << "the whole form";
        } else {
            EXPECT_LT(w, 200.0f) << width << ": the counts alone";
        }
    }
}

// The flattening view has its own tolerance, in px (and units), in the curve's field; the
// canvas's "tolerance 0.25 units" beside it read as a contradiction, so the zoom is shown alone
// while the view is on, and the whole field again once it is off.
TEST(StatusBar, TheFlatteningViewsToleranceIsTheOnlyOneShown) {
    UiDriver d({1280, 400, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    openCatmullRomExample(d);
    auto width = [&] {
        const auto r = d.editor().locator().find("Status/Tolerance");
        return r ? r->max.x - r->min.x : -1.0f;
    };
    const float whole = width();
    ASSERT_GT(whole, 0.0f);
    for (bool on : {true, false}) {
        ASSERT_TRUE(d.chooseMenu("Lecture/Flattening: adaptive vs uniform"));
        d.moveTo({-500, -500});
        d.frames(2);
        ASSERT_EQ(d.editor().statusInfo().tessellation.has_value(), on);
        if (on) {
            EXPECT_GT(width(), 0.0f) << "the zoom is still shown";
            EXPECT_LT(width(), 0.6f * whole) << "the zoom alone";
        } else {
            EXPECT_EQ(width(), whole) << "the whole field again";
        }
    }
}

TEST(StatusBar, ALongMessageTakesEveryFieldsRoomInTurnAndIsThenCutWithATooltip) {
    UiDriver d(kNarrow);
    ASSERT_TRUE(d.ok()) << d.error();
    // Over a hundred letters of file name: a notice longer than the whole bar.
    openNamed(d, "a-document-whose-name-says-what-it-holds-at-great-length-as-some-people-like-"
                 "to-name-their-files-so-that-nothing-is-left-unsaid.json");
    EXPECT_FALSE(shown(d, "Status/Tolerance"));
    EXPECT_FALSE(shown(d, "Status/Cursor"));
    EXPECT_FALSE(shown(d, "Status/Curve"));
    const auto message = d.editor().locator().find("Status/Message");
    ASSERT_TRUE(message);
    EXPECT_LT(message->min.x, 20.0f) << "the message starts the bar";
    EXPECT_FALSE(shown(d, "Status/Message in full"));
    d.moveTo({message->min.x + 3, message->center().y});
    d.frames(2);
    EXPECT_TRUE(shown(d, "Status/Message in full")) << "still longer than the bar: all of it on hover";
}

TEST(StatusBar, AMessageTakesTheCursorsRoomBeforeTheCurveSummarys) {
    UiDriver d(kNarrow);
    ASSERT_TRUE(d.ok()) << d.error();
    openNamed(d, "a-name-of-fifty-letters-or-so-for-the-bar.json");
    EXPECT_FALSE(shown(d, "Status/Tolerance"));
    EXPECT_FALSE(shown(d, "Status/Cursor"));
    EXPECT_TRUE(shown(d, "Status/Curve"));
    const auto message = d.editor().locator().find("Status/Message");
    ASSERT_TRUE(message);
    EXPECT_LE(message->max.x, static_cast<float>(kNarrow.width));
}

TEST(StatusBar, AWideWindowKeepsEveryFieldBesideTheNotice) {
    UiDriver d(kWide);
    ASSERT_TRUE(d.ok()) << d.error();
    openShortNamed(d);
    EXPECT_TRUE(shown(d, "Status/Cursor"));
    EXPECT_TRUE(shown(d, "Status/Curve"));
    EXPECT_TRUE(shown(d, "Status/Tolerance"));
    EXPECT_TRUE(shown(d, "Status/Message"));
}

TEST(StatusBar, ANoticeFadesAndGoesAndTheFieldsComeBack) {
    UiDriver d(kNarrow);
    ASSERT_TRUE(d.ok()) << d.error();
    openShortNamed(d);
    const float age = 3.0f / 60.0f;  // the frames openShortNamed ran
    // The window sleeps while nothing happens; it must wake for the fade.
    EXPECT_NEAR(d.editor().secondsUntilDue(), ui::Editor::kNoticeSeconds - 1.0 - age, 1e-3);
    d.wait(static_cast<float>(ui::Editor::kNoticeSeconds) - 1.0f - age);
    EXPECT_FLOAT_EQ(d.editor().statusInfo().messageAlpha, 1.0f) << "a second before the end: not yet fading";
    d.wait(0.5f);
    EXPECT_EQ(d.editor().statusInfo().message, "opened a.json");
    EXPECT_NEAR(d.editor().statusInfo().messageAlpha, 0.5f, 0.02f) << "half way through its last second";
    EXPECT_EQ(d.editor().secondsUntilDue(), 0.0) << "fading: a frame each time";
    d.wait(0.6f);
    EXPECT_EQ(d.editor().statusInfo().message, "") << "gone after kNoticeSeconds";
    EXPECT_FALSE(shown(d, "Status/Message"));
    EXPECT_TRUE(shown(d, "Status/Tolerance")) << "the field is back";
    EXPECT_EQ(d.editor().statusMessage(), "opened a.json") << "the latest message is still known";
    EXPECT_EQ(d.editor().secondsUntilDue(), HUGE_VAL) << "nothing more to draw";
}

TEST(StatusBar, AnErrorStaysUntilItIsClickedAndANewMessageShowsAgain) {
    UiDriver d(kNarrow);
    ASSERT_TRUE(d.ok()) << d.error();
    const fs::path missing = fs::path(CURVEDIT_BINARY_DIR) / "ui_status_bar" / "missing.json";
    fs::remove(missing);
    EXPECT_FALSE(d.editor().openFile(missing).ok());
    d.moveTo({-500, -500});
    d.frames(2);
    ASSERT_TRUE(d.editor().statusIsError());
    const std::string error = d.editor().statusInfo().message;
    EXPECT_NE(error.find("missing.json"), std::string::npos) << error;
    d.wait(60.0f);
    EXPECT_EQ(d.editor().statusInfo().message, error) << "a minute later";
    EXPECT_FLOAT_EQ(d.editor().statusInfo().messageAlpha, 1.0f) << "errors do not fade";

    const auto rect = d.editor().locator().find("Status/Message");
    ASSERT_TRUE(rect);
    d.moveTo({rect->min.x + 4, rect->center().y});
    d.frames(2);
    EXPECT_TRUE(shown(d, "Status/Message")) << "hovering does not dismiss";
    d.click({rect->min.x + 4, rect->center().y});
    d.moveTo({-500, -500});
    d.frames(1);
    EXPECT_EQ(d.editor().statusInfo().message, "") << "clicked away";
    EXPECT_FALSE(shown(d, "Status/Message"));
    EXPECT_EQ(d.editor().statusMessage(), error);

    openShortNamed(d);  // asserts the new notice is shown
}

}  // namespace
}  // namespace curvedit::testing
