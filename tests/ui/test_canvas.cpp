// Canvas interaction through the real input path: mouse and keys into ImGui's IO, frames run
// headless, then the document, the camera and the pixels are checked.
#include "core/nearest.h"
#include "ui/canvas_painter.h"
#include "render/support_golden.h"
#include "ui/keys.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>

#include <cmath>

namespace curvedit::testing {
namespace {

using core::Vec2;
using model::pointRef;

// Where the pointer rests for screenshots: outside the window, so nothing is hovered.
// The part of a screenshot inside r (ImGui units are pixels: the driver's scale is 1), to compare
// two pictures where they should agree: the status bar's message and cursor position change
// with nearly every action.
render::Image cropped(const render::Image& image, ui::Rect r) {
    const int x0 = static_cast<int>(r.min.x), y0 = static_cast<int>(r.min.y);
    const int w = static_cast<int>(r.max.x) - x0, h = static_cast<int>(r.max.y) - y0;
    render::Image out{w, h, {}};
    out.rgba.reserve(static_cast<std::size_t>(w) * h * 4);
    for (int y = y0; y < y0 + h; ++y) {
        const std::uint8_t* row = image.pixel(x0, y);
        out.rgba.insert(out.rgba.end(), row, row + static_cast<std::size_t>(w) * 4);
    }
    return out;
}

class CanvasTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(d.ok()) << d.error();
        // The canvas alone with its panels: the lecture's basis panel has goldens of its own.
        d.editor().viewOptions().basisPanel = false;
        d.load(sampleDocument());
    }
    // Wheels in at `on` (a point of the selected curve) as far as the view goes (at least to
    // `atLeast` px per unit); the curve must still be drawn through it.
    void zoomAllTheWayInAt(Vec2 on, double atLeast) {
        for (int i = 0; i < 40; ++i) {
            const Vec2 at = rounded(d.editor().camera().worldToScreen(on));
            d.wheel(at, 5.0f);
        }
        d.moveTo(kAway);
        d.frames(2);
        EXPECT_GT(d.editor().camera().zoom, atLeast) << "the wheel zooms in far";
        EXPECT_EQ(d.editor().camera().zoom, d.editor().camera().maxZoom) << "up to the limit";
        EXPECT_LT(d.editor().camera().maxZoom, render::Camera2D::kMaxZoom) << "precision sets the limit here";
        EXPECT_GT(d.editor().statusInfo().chords, 0u) << "the curve has a tessellation at this zoom";
        // The selected curve's amber within 2 px of where its point is drawn.
        const render::Image shot = d.capture();
        const Vec2 at = rounded(d.editor().camera().worldToScreen(on));
        int closest = 255;
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) {
                const std::uint8_t* px = shot.pixel(static_cast<int>(at.x) + dx, static_cast<int>(at.y) + dy);
                const int want[3] = {0xf2, 0xb4, 0x50};
                int worst = 0;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(px[c] - want[c]));
                closest = std::min(closest, worst);
            }
        EXPECT_LE(closest, 40) << "the curve is drawn through its point, zoom " << d.editor().camera().zoom;
    }
    UiDriver d;
};

// Zooming in as far as the wheel goes on a curve point: the curve is still drawn there (float32
// vertices cannot resolve a quarter pixel at every zoom, so the zoom stops where they can).
TEST_F(CanvasTest, ZoomingInAsFarAsTheWheelGoesKeepsTheCurveDrawn) {
    d.click(rounded(d.screenOf(0, pointRef(0))));
    const core::Curve& curve = d.model().curve(0);
    const core::Interval dom = curve.domain();
    const Vec2 on = curve.point(dom.t0 + 0.37 * dom.length());
    zoomAllTheWayInAt(on, 100.0);
}

// Vertices are relative to an origin near the document (CanvasPainter::vertexOriginFor), so a
// small curve ten million units out is drawn exactly as the same curve near (0, 0), and may be
// zoomed into as far. (With vertices in absolute float32 it could be shown about 50 px wide.)
TEST_F(CanvasTest, ACurveFarFromTheOriginIsDrawnLikeTheSameCurveNearIt) {
    d.editor().viewOptions().grid = false;  // grid lines and axes fall elsewhere on the document
    const std::vector<Vec2> shape = {{0, 0}, {300, 600}, {700, -600}, {1000, 0}};
    auto load = [&](Vec2 offset) {
        core::CurveSpec s;
        s.type = core::CurveType::Bezier;
        for (Vec2 p : shape) s.points.push_back(p + offset);
        model::Document doc;
        doc.curves.push_back({"far", s, ""});
        d.load(doc);
        d.moveTo(kAway);
        d.frames(2);
        return cropped(d.capture(), d.editor().canvasRect());
    };
    const render::Image far = load({1e7, 3e6});
    const Vec2 origin = d.editor().painter().origin();
    EXPECT_EQ(origin, ui::CanvasPainter::vertexOriginFor(d.model().entry(0).spec.points));
    EXPECT_LT(glm::length(origin - Vec2(1e7 + 500, 3e6)), 4096.0) << "the origin is near the curve";
    EXPECT_GT(d.editor().statusInfo().chords, 0u);
    const double farZoom = d.editor().camera().zoom, farLimit = d.editor().camera().maxZoom;
    // The zoom limit is now that of double precision at 1e7 (the proofs need a tolerance of
    // 1e-9 of the coordinates), 84 times deeper than float32 about (0, 0) allowed.
    EXPECT_NEAR(farLimit, std::exp2(-2.5) / core::TessellatedCurve::toleranceFloor(3000.0, 1e7 + 1000), 1e-9 * farLimit);
    EXPECT_GT(farLimit, 50.0 * std::ldexp(1.0, 20) / (1e7 + 1000));
    {
        SCOPED_TRACE("zoomed all the way in");
        d.click(rounded(d.editor().camera().worldToScreen(Vec2(1e7, 3e6))));  // selects the curve
        zoomAllTheWayInAt(d.model().curve(0).point(0.37), 8.0);
        d.editor().zoomToFit();
    }

    // The same curve shifted so that its vertices are the same floats, about an origin of 0.
    const render::Image near = load(Vec2(1e7, 3e6) - origin);
    EXPECT_EQ(d.editor().painter().origin(), Vec2(0.0));
    EXPECT_NEAR(d.editor().camera().zoom, farZoom, 1e-9 * farZoom);
    EXPECT_GT(d.editor().camera().maxZoom, farLimit) << "near (0, 0) float32 alone limits it";
    // Within one level: the flattening itself runs in double at the far coordinates, whose
    // last bits round differently (seen: 4 pixels 1 level apart).
    const testing::ImageDifference diff = testing::compareImages(near, far, 1);
    EXPECT_EQ(diff.pixelsOver, 0) << "largest delta " << diff.largestDelta;
    int amber = 0;
    for (std::size_t i = 0; i < far.rgba.size(); i += 4) amber += far.rgba[i] > 0xc0 && far.rgba[i + 2] < 0x80 ? 1 : 0;
    EXPECT_GT(amber, 500) << "the curve is there, not just background";
}

// The origin rule: (0, 0) for documents near it, a point near the document otherwise.
// The selected curve is drawn over the others: two polylines on the same line, the first one
// selected, show its colour there (it was drawn first, and so under the second).
TEST(CanvasOrder, TheSelectedCurveIsDrawnOverTheOthers) {
    UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    model::Document doc;
    for (const char* name : {"first", "second"}) {
        model::CurveEntry line;
        line.name = name;
        line.spec.type = core::CurveType::Polyline;
        line.spec.degree = 1;
        line.spec.points = {{0, 0}, {400, 100}};
        doc.curves.push_back(line);
    }
    d.load(doc);
    d.moveTo({-500, -500});
    for (std::size_t selected : {0u, 1u}) {
        d.model().selectCurve(selected);
        d.frames(2);
        auto image = d.editor().renderCanvasImage();
        ASSERT_TRUE(image.ok()) << image.error().message;
        const Vec2 middle = 0.5 * (d.screenOf(0, pointRef(0)) + d.screenOf(0, pointRef(1)));
        const core::Vec2 at = middle - d.editor().canvasRect().min;
        const std::uint8_t* px = image->pixel(static_cast<int>(std::lround(at.x)), static_cast<int>(std::lround(at.y)));
        const render::Rgba amber = render::kDarkPalette.curveSelected;
        EXPECT_NEAR(px[0], amber.r * 255.0, 40.0) << "curve " << selected << " selected";
        EXPECT_NEAR(px[1], amber.g * 255.0, 40.0) << "curve " << selected << " selected";
        EXPECT_NEAR(px[2], amber.b * 255.0, 40.0) << "curve " << selected << " selected";
    }
}

TEST(VertexOrigin, IsZeroNearTheOriginAndNearTheDocumentElsewhere) {
    using ui::CanvasPainter;
    EXPECT_EQ(CanvasPainter::vertexOriginFor({}), Vec2(0.0));
    const std::vector<Vec2> example = {{0, 0}, {900, 0}, {450, 600}};
    EXPECT_EQ(CanvasPainter::vertexOriginFor(example), Vec2(0.0));
    const std::vector<Vec2> offCentre = {{-1500, 1000}, {-500, 1500}};
    EXPECT_EQ(CanvasPainter::vertexOriginFor(offCentre), Vec2(0.0)) << "centre within half a cell (4096) of 0";
    const std::vector<Vec2> beside = {{-3000, 2000}, {-2000, 2500}};
    EXPECT_EQ(CanvasPainter::vertexOriginFor(beside), Vec2(-4096, 4096));
    const std::vector<Vec2> tiny = {{5e8, -5e8}, {5e8 + 0.5, -5e8 + 0.25}};
    const Vec2 o = CanvasPainter::vertexOriginFor(tiny);
    EXPECT_LE(std::abs(o.x - 5e8), 2.0);
    EXPECT_LE(std::abs(o.y + 5e8), 2.0);
}

// Zoomed in close, a point of another curve goes far out (an edit, a paste): that curve now
// needs a coarser tolerance than the zoom's for its float32 vertices. It gets one and stays drawn.
TEST_F(CanvasTest, ACurveEditedFarOutWhileZoomedInStaysDrawn) {
    render::Camera2D& camera = d.editor().camera();
    camera.zoomAbout(camera.worldToScreen(d.model().entry(0).spec.points[0]), 1000.0);
    d.frames(2);
    ASSERT_TRUE(d.model().setControl(1, pointRef(0), {3e5, 0}).ok());
    d.model().selectCurve(1);
    d.frames(2);
    const double zoomTolerance = ui::CanvasPainter::toleranceForZoom(camera.zoom);
    EXPECT_GT(d.editor().statusInfo().chords, 0u) << "curve 1 has a tessellation";
    EXPECT_GT(d.editor().statusInfo().tolerance, zoomTolerance) << "at the coarser tolerance its floats hold";
    EXPECT_GE(d.editor().statusInfo().tolerance,
              core::TessellatedCurve::smallestTolerance(d.model().curve(1)));
}

// A point typed far out and back: the curve is drawn at the zoom's tolerance again (its
// tessellation, made coarse for the far coordinate, was then only updated in place, and stayed
// at 3.28e4 units, 3 chords, until the zoom changed).
TEST_F(CanvasTest, APointMovedFarOutAndBackLeavesTheCurveDrawnFine) {
    d.model().selectCurve(0);
    d.frames(2);
    const double before = d.editor().statusInfo().tolerance;
    const std::size_t chords = d.editor().statusInfo().chords;
    const Vec2 p = d.model().entry(0).spec.points[1];
    ASSERT_TRUE(d.model().setControl(0, pointRef(1), {123456789012.0, p.y}).ok());
    d.frames(2);
    EXPECT_GT(d.editor().statusInfo().tolerance, 1e3 * before) << "coarse while it is far out";
    ASSERT_TRUE(d.model().setControl(0, pointRef(1), p).ok());
    d.frames(2);
    EXPECT_EQ(d.editor().statusInfo().tolerance, before);
    EXPECT_EQ(d.editor().statusInfo().chords, chords);
    d.tap(ui::key::Z, true);  // undo, twice: the same
    d.tap(ui::key::Z, true);
    d.frames(2);
    EXPECT_EQ(d.editor().statusInfo().tolerance, before);
}

TEST_F(CanvasTest, DraggingControlPointTwoMovesItByThePixelOffset) {
    const Vec2 before = d.model().entry(0).spec.points[2];
    const double zoom = d.editor().camera().zoom;
    const Vec2 start = rounded(d.screenOf(0, pointRef(2)));
    d.drag(start, start + Vec2(40, -30));
    const Vec2 after = d.model().entry(0).spec.points[2];
    // Screen y grows downwards, document y upwards.
    EXPECT_NEAR(after.x, before.x + 40.0 / zoom, 1e-9);
    EXPECT_NEAR(after.y, before.y + 30.0 / zoom, 1e-9);
    EXPECT_EQ(d.model().entry(0).spec.points[1], (Vec2{100, 200})) << "only the grabbed point moves";
    EXPECT_EQ(d.model().history().undoCount(), 1u) << "a whole drag is one undo step";
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("ui", "drag_point2", d.capture()));

    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().entry(0).spec.points[2], before);
    d.tap(ui::key::Z, true, true);
    EXPECT_EQ(d.model().entry(0).spec.points[2], after) << "Ctrl+Shift+Z redoes";
}

// Arrow keys nudge the selected points by a screen pixel (Shift: ten) at the current zoom; a
// held key's repeats are one undo step; keys that go to a text field move nothing.
TEST_F(CanvasTest, ArrowKeysNudgeTheSelectedPointsByWholePixels) {
    d.click(rounded(d.screenOf(0, pointRef(2))));
    d.keyDown(ui::key::LeftShift);
    d.click(rounded(d.screenOf(0, pointRef(3))));
    d.keyUp(ui::key::LeftShift);
    ASSERT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(2), pointRef(3)}));
    const std::vector<Vec2> start = d.model().entry(0).spec.points;
    const double zoom = d.editor().camera().zoom;
    auto moved = [&](std::size_t i) { return d.model().entry(0).spec.points[i] - start[i]; };

    d.tap(ui::key::Right);
    for (std::size_t i : {2u, 3u}) {
        EXPECT_NEAR(moved(i).x, 1.0 / zoom, 1e-9) << "point " << i;
        EXPECT_NEAR(moved(i).y, 0.0, 1e-9) << "point " << i;
    }
    EXPECT_EQ(d.model().entry(0).spec.points[1], start[1]) << "unselected points stay";
    EXPECT_EQ(d.model().history().undoCount(), 1u);
    EXPECT_EQ(d.model().undoLabel(), "Move 2 points");

    d.tap(ui::key::Up, false, true);
    EXPECT_NEAR(moved(2).y, 10.0 / zoom, 1e-9) << "Shift: ten pixels, and up is up on screen";
    EXPECT_EQ(d.model().history().undoCount(), 2u);
    const Vec2 afterTaps = moved(2);

    // Held for a second: the key repeats, and the whole hold is one step.
    d.keyDown(ui::key::Left);
    d.frames(60);
    EXPECT_TRUE(d.model().dragging()) << "the nudge lasts while the key is held";
    d.keyUp(ui::key::Left);
    const double steps = (afterTaps.x - moved(2).x) * zoom;
    EXPECT_GT(steps, 5.0) << "key repeat moves on";
    EXPECT_NEAR(steps, std::round(steps), 1e-6) << "by whole pixels";
    EXPECT_FALSE(d.model().dragging());
    EXPECT_EQ(d.model().history().undoCount(), 3u) << "one undo step for the hold";
    d.tap(ui::key::Z, true);
    EXPECT_NEAR(moved(2).x, afterTaps.x, 1e-9);
    EXPECT_NEAR(moved(2).y, afterTaps.y, 1e-9);

    // A click during a hold does nothing, and the hold stays one step (a click that ended the
    // nudge had split it in two, the key's repeats starting another).
    d.keyDown(ui::key::Right);
    d.frames(30);
    d.click(rounded(d.screenOf(0, pointRef(1))));
    d.frames(30);
    d.keyUp(ui::key::Right);
    EXPECT_EQ(d.model().history().undoCount(), 3u) << "one step for the hold, the click in it";
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(2), pointRef(3)}));
    d.tap(ui::key::Z, true);

    // In a text field the arrows move its cursor, not the points.
    const std::vector<Vec2> before = d.model().entry(0).spec.points;
    ASSERT_TRUE(d.clickItem("Inspector/Name"));
    d.tap(ui::key::Left);
    d.tap(ui::key::Up);
    d.tap(ui::key::Escape);
    EXPECT_EQ(d.model().entry(0).spec.points, before);
    EXPECT_EQ(d.model().history().undoCount(), 2u);

    // A curve selected without points moves whole, as Delete and the gizmo take it.
    d.tap(ui::key::Escape);
    d.model().selectCurve(0);
    d.frames(1);
    ASSERT_TRUE(d.model().selection().controls.empty());
    d.tap(ui::key::Down);
    for (std::size_t i = 0; i < before.size(); ++i) {
        EXPECT_NEAR(d.model().entry(0).spec.points[i].x, before[i].x, 1e-9) << i;
        EXPECT_NEAR(d.model().entry(0).spec.points[i].y, before[i].y - 1.0 / zoom, 1e-9) << i;
    }
    EXPECT_EQ(d.model().history().undoCount(), 3u);
}

TEST_F(CanvasTest, EscapeCancelsADragOrANudgeAndNothingChanges) {
    const std::vector<Vec2> start = d.model().entry(0).spec.points;
    const Vec2 at = rounded(d.screenOf(0, pointRef(2)));

    // A mouse drag: the point follows, Escape puts it back, and the rest of the drag is ignored.
    d.moveTo(at);
    d.press();
    d.moveTo(at + Vec2(20, 0));
    d.moveTo(at + Vec2(40, 10));
    ASSERT_TRUE(d.model().dragging());
    ASSERT_NE(d.model().entry(0).spec.points[2], start[2]);
    d.tap(ui::key::Escape);
    EXPECT_FALSE(d.model().dragging());
    EXPECT_EQ(d.model().entry(0).spec.points, start);
    EXPECT_EQ(d.editor().statusMessage(), "Escape cancelled the move: nothing changed");
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(2)}))
        << "the Escape that cancels keeps the selection";
    d.moveTo(at + Vec2(60, 0));
    d.release();
    d.frames(2);
    EXPECT_EQ(d.model().entry(0).spec.points, start) << "the held button moves nothing after Escape";
    EXPECT_EQ(d.model().history().undoCount(), 0u);

    // A held arrow: the same, and the key still down starts no new nudge.
    d.keyDown(ui::key::Right);
    d.frames(20);
    ASSERT_TRUE(d.model().dragging());
    d.tap(ui::key::Escape);
    EXPECT_EQ(d.model().entry(0).spec.points, start);
    d.frames(20);
    EXPECT_EQ(d.model().entry(0).spec.points, start) << "no nudge until the arrow is released";
    d.keyUp(ui::key::Right);
    EXPECT_EQ(d.model().history().undoCount(), 0u);
    d.tap(ui::key::Right);
    EXPECT_NE(d.model().entry(0).spec.points[2], start[2]) << "after the release, the arrows nudge again";
    EXPECT_EQ(d.model().history().undoCount(), 1u);

    // Delete during a move does nothing, and says why.
    d.keyDown(ui::key::Left);
    d.frames(3);
    d.tap(ui::key::Delete);
    d.keyUp(ui::key::Left);
    EXPECT_EQ(d.model().entry(0).spec.points.size(), start.size());
    EXPECT_NE(d.editor().statusMessage().find("Delete does nothing while a mouse button or an arrow key is held"), std::string::npos)
        << d.editor().statusMessage();

    // A plain Escape with nothing in hand still steps the selection back.
    d.tap(ui::key::Escape);
    EXPECT_TRUE(d.model().selection().controls.empty());
}

TEST_F(CanvasTest, TheCurveFollowsTheDragEveryFrame) {
    const Vec2 start = rounded(d.screenOf(0, pointRef(2)));
    d.moveTo(start);
    d.press();
    d.moveTo(start + Vec2(10, 0));
    const double x1 = d.model().entry(0).spec.points[2].x;
    d.moveTo(start + Vec2(20, 0));
    const double x2 = d.model().entry(0).spec.points[2].x;
    EXPECT_LT(x1, x2) << "the point moves while the button is still held";
    EXPECT_TRUE(d.model().dragging());
    EXPECT_EQ(d.model().history().undoCount(), 0u) << "nothing is recorded before the release";
    d.release();
    EXPECT_FALSE(d.model().dragging());
    EXPECT_EQ(d.model().history().undoCount(), 1u);
}

TEST(CanvasDrag, OnALongCurveOnlyTheMovedSupportIsUploaded) {
    UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    d.editor().viewOptions().basisPanel = false;
    model::Document doc;
    model::CurveEntry zigzag;
    zigzag.name = "zigzag";
    zigzag.spec.type = core::CurveType::BSpline;
    zigzag.spec.degree = 3;
    for (int i = 0; i < 200; ++i) zigzag.spec.points.push_back({i * 10.0, (i % 2) * 40.0});
    doc.curves.push_back(zigzag);
    d.load(std::move(doc));
    const std::size_t total = d.editor().painter().chordCount(0);
    ASSERT_GT(total, 400u);
    const std::size_t before = d.editor().painter().incrementalUploads();
    const Vec2 start = rounded(d.screenOf(0, pointRef(100)));
    d.drag(start, start + Vec2(0, -20), 4);
    ASSERT_NE(d.model().entry(0).spec.points[100], (Vec2{1000, 0}));
    const std::size_t uploaded = d.editor().painter().incrementalUploads() - before;
    EXPECT_GT(uploaded, 0u) << "the drag went through the incremental path";
    // Four drag updates, each re-flattening the 4 segments around point 100 out of 197: every
    // update uploads well under an eighth of the curve (a full rebuild would upload it all).
    EXPECT_LT(uploaded, 4 * total / 8) << uploaded << " vertex slots uploaded for a curve of " << total << " chords";
}

TEST_F(CanvasTest, HoverHighlightsThePointWithinTheHitRadiusAtAnyZoom) {
    for (float notches : {0.0f, 4.0f, -8.0f}) {
        d.wheel(rounded(d.screenOf(0, pointRef(3))), notches);
        const Vec2 p = d.screenOf(0, pointRef(3));
        d.moveTo(p + Vec2(5, 3));  // 5.8 px away: inside the 8 px radius
        ASSERT_TRUE(d.editor().canvas().hovered()) << "zoom " << d.editor().camera().zoom;
        EXPECT_EQ(d.editor().canvas().hovered()->control, pointRef(3));
        const render::Image hovered = d.capture();
        d.moveTo(p + Vec2(9, 0));  // 9 px away: outside
        EXPECT_FALSE(d.editor().canvas().hovered() && d.editor().canvas().hovered()->control == pointRef(3));
        if (notches == 0.0f) {
            // The pointer stays on the canvas here on purpose: the highlight is what is shown.
            EXPECT_TRUE(matchesGolden("ui", "hover_point3", hovered));
            // The highlight is visible, and it is all that changes: the point's marker grows and
            // turns white, nothing else above the status bar (where the cursor position is shown).
            const ui::Rect aboveStatusBar{{0, 0}, {static_cast<double>(hovered.width), d.editor().canvasRect().max.y}};
            const ImageDifference highlight =
                compareImages(cropped(d.capture(), aboveStatusBar), cropped(hovered, aboveStatusBar));
            EXPECT_GT(highlight.pixelsOver, 0u) << "the hovered point looks different";
            // A 12 px marker covers some 113 pixels; 133 differ on llvmpipe, with the antialiased rim.
            EXPECT_LT(highlight.pixelsOver, 300u) << "only around the one marker";
        }
    }
}

TEST_F(CanvasTest, WheelZoomKeepsThePointUnderTheCursorFixed) {
    const Vec2 cursor = rounded(d.screenOf(0, pointRef(1)));
    const double zoomBefore = d.editor().camera().zoom;
    const Vec2 worldBefore = d.editor().camera().screenToWorld(cursor);
    d.wheel(cursor, 3.0f);
    EXPECT_NEAR(d.editor().camera().zoom, zoomBefore * std::pow(1.15, 3.0), 1e-9 * zoomBefore);
    const Vec2 worldAfter = d.editor().camera().screenToWorld(cursor);
    EXPECT_NEAR(worldAfter.x, worldBefore.x, 1e-9);
    EXPECT_NEAR(worldAfter.y, worldBefore.y, 1e-9);
    // The control point that was under the cursor is still drawn there (it was within half a
    // pixel of it, the rounding of the cursor).
    EXPECT_LT(glm::length(d.screenOf(0, pointRef(1)) - cursor), 0.75);
    d.moveTo(kAway);
    d.frames(1);
    EXPECT_TRUE(matchesGolden("ui", "wheel_zoom_in", d.capture()));
    d.wheel(cursor, -5.0f);
    const Vec2 worldOut = d.editor().camera().screenToWorld(cursor);
    EXPECT_NEAR(worldOut.x, worldBefore.x, 1e-9);
    EXPECT_NEAR(worldOut.y, worldBefore.y, 1e-9);
}

TEST_F(CanvasTest, TheTessellationToleranceFollowsTheZoom) {
    // Between 0.125 and 0.25 px on screen at every zoom (a power of two of document units, so
    // that small zoom steps keep the tessellation), and the curve re-flattened when it changes.
    const Vec2 cursor = rounded(d.screenOf(0, pointRef(1)));
    double previous = 0.0, first = 0.0;
    for (int step = 0; step < 6; ++step) {
        d.frames(1);
        const double zoom = d.editor().camera().zoom;  // ImGui units per document unit; scale 1
        const double tolerance = d.editor().painter().tolerance();
        const double pixels = tolerance * zoom;
        EXPECT_GT(pixels, 0.125 - 1e-12) << "step " << step;
        EXPECT_LE(pixels, 0.25 + 1e-12) << "step " << step;
        EXPECT_EQ(std::exp2(std::round(std::log2(tolerance))), tolerance) << "a power of two";
        if (step > 0) {
            EXPECT_LE(tolerance, previous) << "zooming in never coarsens";
        }
        if (step == 0) first = tolerance;
        previous = tolerance;
        d.wheel(cursor, 2.0f);
    }
    // Ten notches of 1.15 zoom in about 4x: the tolerance is at least two halvings finer.
    EXPECT_LE(previous, first / 4.0);
}

TEST_F(CanvasTest, DoubleClickOnTheCurveInsertsAPointOnIt) {
    d.model().selectCurve(1);
    const core::Curve wave = d.model().curve(1);
    const Vec2 onCurve = wave.point(1.4);
    const Vec2 clickAt = rounded(d.editor().camera().worldToScreen(onCurve));
    const std::size_t count = d.model().entry(1).spec.points.size();
    d.doubleClick(clickAt);
    ASSERT_EQ(d.model().entry(1).spec.points.size(), count + 1) << d.editor().statusMessage();
    const auto& sel = d.model().selection();
    ASSERT_EQ(sel.curve, std::optional<std::size_t>(1));
    ASSERT_EQ(sel.controls.size(), 1u);
    const Vec2 inserted = d.model().entry(1).spec.points[sel.controls[0].index];
    auto nearOld = core::nearestPoint(wave, inserted);
    ASSERT_TRUE(nearOld.ok());
    EXPECT_LT(nearOld->distance, 1e-9) << "the new point lies on the curve that was clicked";
    auto nearNew = core::nearestPoint(d.model().curve(1), inserted);
    ASSERT_TRUE(nearNew.ok());
    EXPECT_LT(nearNew->distance, 1e-9) << "and on the curve it is now part of";
    EXPECT_LT(glm::length(d.editor().camera().worldToScreen(inserted) - clickAt), 6.0)
        << "where the user double-clicked";
    // A Catmull-Rom's insertion is not exact, and the status bar says where the shape changes.
    EXPECT_EQ(d.editor().statusMessage(), "inserted a point on the curve; the curve changes from P0 to P4: a "
                                          "Catmull-Rom's tangents come from the neighbours");
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("ui", "double_click_insert", d.capture()));
}

// Points at one place are drawn in order, the last on top: a click takes that one, the point
// whose ring the user sees.
TEST_F(CanvasTest, OfCoincidentPointsAClickTakesTheOneDrawnOnTop) {
    d.load(cubicBezierDocument("pinched", {{0, 0}, {150, 200}, {150, 200}, {300, 0}}));
    d.click(rounded(d.screenOf(0, pointRef(1))));
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(2)}));

    // A Hermite point with a zero tangent: its tangent handle lies on it, and the point wins.
    model::Document doc = cubicBezierDocument("zero tangent", {{0, 0}, {150, 200}, {300, 0}});
    doc.curves[0].spec.type = core::CurveType::Hermite;
    doc.curves[0].spec.tangents = {{100, 0}, {0, 0}, {100, 0}};
    d.load(doc);
    d.click(rounded(d.screenOf(0, pointRef(1))));
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(1)}));
}

TEST_F(CanvasTest, ClickSelectsCurveAndEmptyClickClears) {
    const core::Curve& wave = d.model().curve(1);
    d.click(rounded(d.editor().camera().worldToScreen(wave.point(2.5))));
    EXPECT_EQ(d.model().selection().curve, std::optional<std::size_t>(1));
    EXPECT_TRUE(d.model().selection().controls.empty());
    d.click(d.editor().canvasRect().min + Vec2(8, 8));  // empty canvas, top-left corner
    EXPECT_TRUE(d.model().selection().empty());
}

TEST_F(CanvasTest, ShiftClickAddsAPointToTheSelectionAndADragMovesThemAll) {
    d.click(rounded(d.screenOf(0, pointRef(1))));
    d.keyDown(ui::key::LeftShift);
    d.click(rounded(d.screenOf(0, pointRef(3))));
    d.keyUp(ui::key::LeftShift);
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(1), pointRef(3)}));
    EXPECT_EQ(d.model().history().undoCount(), 0u) << "clicks change nothing";

    const std::vector<Vec2> before = d.model().entry(0).spec.points;
    const Vec2 from = rounded(d.screenOf(0, pointRef(3)));
    const render::Camera2D& camera = d.editor().camera();
    const Vec2 offset = camera.screenToWorld(from + Vec2(30, 20)) - camera.screenToWorld(from);
    d.drag(from, from + Vec2(30, 20));
    const std::vector<Vec2> after = d.model().entry(0).spec.points;
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
        const Vec2 expected = i == 1 || i == 3 ? before[i] + offset : before[i];
        EXPECT_NEAR(after[i].x, expected.x, 1e-9) << "point " << i;
        EXPECT_NEAR(after[i].y, expected.y, 1e-9) << "point " << i;
    }
    EXPECT_EQ(d.model().history().undoCount(), 1u) << "the selection moves as one undo step";

    // Shift+click on a selected point takes it out again.
    d.keyDown(ui::key::LeftShift);
    d.click(rounded(d.screenOf(0, pointRef(1))));
    d.keyUp(ui::key::LeftShift);
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(3)}));
    EXPECT_EQ(d.model().entry(0).spec.points, after);
}

TEST_F(CanvasTest, APlainClickOnOneOfSeveralSelectedPointsSelectsItAlone) {
    d.click(rounded(d.screenOf(0, pointRef(1))));
    d.keyDown(ui::key::LeftShift);
    d.click(rounded(d.screenOf(0, pointRef(3))));
    d.keyUp(ui::key::LeftShift);
    ASSERT_EQ(d.model().selection().controls.size(), 2u);
    const std::vector<Vec2> before = d.model().entry(0).spec.points;

    d.click(rounded(d.screenOf(0, pointRef(3))));
    EXPECT_EQ(d.model().selection().controls, (std::vector<model::ControlRef>{pointRef(3)}))
        << "a click, unlike a drag, is about that one point";
    EXPECT_EQ(d.model().entry(0).spec.points, before);
    EXPECT_EQ(d.model().history().undoCount(), 0u);
}

// How many pixels on a circle of radius r about p are within 40 of the selection amber.
int amberOnCircle(const render::Image& shot, Vec2 p, double r) {
    int count = 0;
    for (int k = 0; k < 72; ++k) {
        const double a = k * (2.0 * M_PI / 72.0);
        const std::uint8_t* px = shot.pixel(static_cast<int>(std::lround(p.x + r * std::cos(a))),
                                            static_cast<int>(std::lround(p.y + r * std::sin(a))));
        const int want[3] = {0xf2, 0xb4, 0x50};
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(px[c] - want[c]));
        if (worst <= 40) ++count;
    }
    return count;
}

TEST_F(CanvasTest, ASelectedPointWearsAnAmberHaloAndAnUnselectedOneDoesNot) {
    d.click(rounded(d.screenOf(0, pointRef(2))));
    d.moveTo(kAway);
    d.frames(2);
    const render::Image shot = d.capture();
    // The halo: 24 px across, 2 px wide, so its middle is 11 px out; outside the 17 px ring.
    EXPECT_GE(amberOnCircle(shot, d.screenOf(0, pointRef(2)), 11.0), 48) << "all round the selected point, but where lines cross it";
    EXPECT_LE(amberOnCircle(shot, d.screenOf(0, pointRef(1)), 11.0), 12) << "the unselected point has none";
    EXPECT_LE(amberOnCircle(shot, d.screenOf(1, pointRef(2)), 11.0), 12) << "nor has a point of another curve";
}

TEST_F(CanvasTest, ARubberBandOnEmptyCanvasSelectsThePointsInsideIt) {
    // From the canvas's empty top-left corner to just past point 2 of the arch.
    const Vec2 from = d.editor().canvasRect().min + Vec2(8, 8);
    const Vec2 to = rounded(d.screenOf(0, pointRef(2))) + Vec2(10, 10);
    const auto inside = [&](Vec2 p) { return p.x >= from.x && p.x <= to.x && p.y >= from.y && p.y <= to.y; };
    std::vector<model::ControlRef> expected;
    for (std::size_t i = 0; i < d.model().entry(0).spec.points.size(); ++i) {
        if (inside(d.screenOf(0, pointRef(i)))) expected.push_back(pointRef(i));
    }
    ASSERT_GE(expected.size(), 2u) << "the band must hold several arch points for this test";
    const std::vector<Vec2> before = d.model().entry(0).spec.points;
    d.moveTo(from);
    d.press();
    for (int i = 1; i <= 6; ++i) d.moveTo(rounded(from + (to - from) * (i / 6.0)));
    d.frames(1);
    ASSERT_TRUE(d.editor().canvas().selectionBox());
    EXPECT_TRUE(matchesGolden("ui", "rubber_band", d.capture()));
    d.release();
    d.frames(1);
    EXPECT_FALSE(d.editor().canvas().selectionBox());
    EXPECT_EQ(d.model().selection().curve, std::optional<std::size_t>(0));
    EXPECT_EQ(d.model().selection().controls, expected);
    EXPECT_EQ(d.model().entry(0).spec.points, before) << "a rubber band moves nothing";
    EXPECT_EQ(d.model().history().undoCount(), 0u);
}

TEST_F(CanvasTest, CtrlClickAppendsAndDeleteRemoves) {
    const std::size_t count = d.model().entry(0).spec.points.size();
    const render::Image before = d.capture();  // the pointer has not entered the window yet
    const Vec2 at{600, 150};
    d.keyDown(ui::key::LeftControl);
    d.click(at);
    d.keyUp(ui::key::LeftControl);
    ASSERT_EQ(d.model().entry(0).spec.points.size(), count + 1) << d.editor().statusMessage();
    const Vec2 appended = d.model().entry(0).spec.points.back();
    const Vec2 expected = d.editor().camera().screenToWorld(at);
    EXPECT_NEAR(appended.x, expected.x, 1e-9);
    EXPECT_NEAR(appended.y, expected.y, 1e-9);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("ui", "append_point", d.capture()));

    d.click(rounded(d.screenOf(0, pointRef(count))));
    d.tap(ui::key::Delete);
    EXPECT_EQ(d.model().entry(0).spec.points.size(), count);
    d.moveTo(kAway);
    d.frames(2);
    const render::Image deleted = d.capture();
    EXPECT_TRUE(matchesGolden("ui", "delete_point", deleted));
    // The canvas is as it was before the append, exactly: Delete leaves the arch selected as a
    // whole curve, which is how the test began. Outside it, the status bar says "deleted" and the
    // Inspector's title bar is drawn inactive, as ImGui unfocuses its windows on a click in the
    // void (the canvas); neither is about the document, so only the canvas is compared.
    const ui::Rect canvas = d.editor().canvasRect();
    const ImageDifference diff = compareImages(cropped(before, canvas), cropped(deleted, canvas), 0);
    EXPECT_EQ(diff.pixelsOver, 0u) << "largest delta " << diff.largestDelta;
    EXPECT_EQ(d.editor().statusMessage(), "deleted 1 point");
}

// Every point selected (Ctrl+A) and Delete: the curve goes, as when it is selected alone (a
// curve with no points cannot be; this was refused with "needs at least 4 points, got 0").
TEST_F(CanvasTest, DeletingEveryPointDeletesTheCurveAsOneUndoStep) {
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    d.tap(ui::key::A, true);
    ASSERT_EQ(d.model().selection().controls.size(), d.model().entry(0).spec.points.size());
    d.moveTo(kAway);
    d.tap(ui::key::Delete);
    ASSERT_EQ(d.model().curveCount(), 1u);
    EXPECT_EQ(d.model().entry(0).name, "wave");
    EXPECT_EQ(d.editor().statusMessage(), "deleted the curve \"arch\"");
    d.tap(ui::key::Z, true);
    ASSERT_EQ(d.model().curveCount(), 2u);
    EXPECT_EQ(d.model().entry(0).name, "arch");
}

// Escape clears the selection; an Escape that closes a menu clears nothing else.
TEST_F(CanvasTest, EscapeClearsTheSelectionUnlessItClosesAMenu) {
    d.click(rounded(d.screenOf(0, pointRef(2))));
    ASSERT_EQ(d.model().selection().controls.size(), 1u);
    ASSERT_TRUE(d.clickItem("Edit"));
    d.frames(1);
    ASSERT_TRUE(d.editor().locator().find("Edit/Undo"));
    d.tap(ui::key::Escape);
    EXPECT_FALSE(d.editor().locator().find("Edit/Undo")) << "the menu closed";
    EXPECT_EQ(d.model().selection().controls.size(), 1u) << "and the selection stays";
    d.moveTo(kAway);
    d.tap(ui::key::Escape);
    EXPECT_EQ(d.model().selection().curve, std::optional<std::size_t>(0)) << "first the points go, the curve stays";
    EXPECT_TRUE(d.model().selection().controls.empty());
    d.tap(ui::key::Escape);
    EXPECT_FALSE(d.model().selection().curve) << "then the curve";
}

TEST_F(CanvasTest, ShiftSnapsTheDraggedPointToTheGrid) {
    const Vec2 start = rounded(d.screenOf(0, pointRef(2)));
    d.keyDown(ui::key::LeftShift);
    d.drag(start, start + Vec2(23, -17));
    d.keyUp(ui::key::LeftShift);
    const Vec2 p = d.model().entry(0).spec.points[2];
    const double step = d.editor().canvas().settings().gridSpacing;
    ASSERT_GT(step, 0.0);
    EXPECT_NEAR(std::remainder(p.x, step), 0.0, 1e-9 * step) << p.x << " on a grid of " << step;
    EXPECT_NEAR(std::remainder(p.y, step), 0.0, 1e-9 * step) << p.y;
    EXPECT_NE(p, (Vec2{300, 200}));
    // The grid is on by default (ViewOptions) and its minor lines are the snapping step.
    ASSERT_TRUE(d.editor().viewOptions().grid);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("ui", "snap_drag", d.capture()));
}

TEST_F(CanvasTest, MiddleDragAndSpaceDragPan) {
    const Vec2 centre = d.editor().camera().center;
    const double zoom = d.editor().camera().zoom;
    d.drag({300, 300}, {350, 280}, 5, 2);
    EXPECT_NEAR(d.editor().camera().center.x, centre.x - 50.0 / zoom, 1e-9);
    EXPECT_NEAR(d.editor().camera().center.y, centre.y - 20.0 / zoom, 1e-9);
    d.moveTo(kAway);
    d.frames(2);
    EXPECT_TRUE(matchesGolden("ui", "pan_middle", d.capture()));
    const Vec2 after = d.editor().camera().center;
    d.keyDown(ui::key::Space);
    d.drag({300, 300}, {280, 300}, 4);
    d.keyUp(ui::key::Space);
    EXPECT_NEAR(d.editor().camera().center.x, after.x + 20.0 / zoom, 1e-9);
    EXPECT_EQ(d.model().history().undoCount(), 0u) << "panning edits nothing";
}

// Delete with a curve selected (no points) deletes the curve. The canvas took its picture of
// the curves before the edit, and with the mouse over the canvas it picked from that picture
// right after: from a curve that was no more (a crash found by driving the real window).
TEST_F(CanvasTest, DeletingACurveWithTheMouseOverTheCanvasPicksNothingStale) {
    // Two B-splines (the crash's case; the sanitizer build sees any stale read).
    model::Document doc = sampleDocument();
    doc.curves[1].spec = doc.curves[0].spec;
    for (core::Vec2& p : doc.curves[1].spec.points) p += core::Vec2(0, -300);
    for (std::size_t which : {std::size_t{1}, std::size_t{0}}) {
        SCOPED_TRACE(which);
        d.load(doc);
        ASSERT_TRUE(d.clickItem(which == 0 ? "Inspector/Curves/arch" : "Inspector/Curves/wave"));
        ASSERT_TRUE(d.model().selection().curve);
        ASSERT_TRUE(d.model().selection().controls.empty());
        // Over the remaining curve, so that picking looks at every curve near the mouse.
        const std::size_t other = 1 - which;
        const core::Curve& stays = d.model().curve(other);
        d.moveTo(d.editor().camera().worldToScreen(stays.point(stays.domain().t0 + 0.5 * stays.domain().length())));
        d.frames(1);
        d.tap(ui::key::Delete);
        d.frames(2);
        ASSERT_EQ(d.model().curveCount(), 1u);
        EXPECT_EQ(d.model().entry(0).name, which == 0 ? "wave" : "arch");
    }
    // Ctrl+clicks on empty canvas with nothing selected start new curves (the second click of a
    // pair adds one, the model's curves may move in memory): the same holds there, with the
    // mouse over the canvas. Three new curves, each after a click that clears the selection.
    // A spot of the canvas 60 px and more from the remaining curve and its points.
    const auto canvas = d.editor().canvasRect();
    core::Vec2 empty(0.0);
    double clearest = 0.0;
    for (double x = canvas.min.x + 80; x < canvas.max.x - 140; x += 10) {
        for (double y = canvas.min.y + 80; y < canvas.max.y - 80; y += 10) {
            double gap = HUGE_VAL;
            for (int i = 0; i <= 200; ++i) {
                const core::Curve& c = d.model().curve(0);
                gap = std::min(gap, glm::length(d.editor().camera().worldToScreen(c.point(c.domain().length() * i / 200.0)) - Vec2(x, y)));
            }
            for (const Vec2& p : d.model().entry(0).spec.points) gap = std::min(gap, glm::length(d.editor().camera().worldToScreen(p) - Vec2(x, y)));
            if (gap > clearest) clearest = gap, empty = Vec2(x, y);
        }
    }
    ASSERT_GT(clearest, 60.0) << empty.x << "," << empty.y;
    for (int k = 0; k < 3; ++k) {
        d.click(rounded(empty));
        ASSERT_FALSE(d.model().selection().curve);
        d.keyDown(ui::key::LeftControl);
        d.click(rounded(empty + Vec2(40.0 + 25.0 * k, 0)));
        d.click(rounded(empty + Vec2(40.0 + 25.0 * k, 40)));
        d.keyUp(ui::key::LeftControl);
        d.frames(2);
        EXPECT_EQ(d.model().curveCount(), 2u + k);
    }
}

}  // namespace
}  // namespace curvedit::testing
