// Random sessions through the real input path: seeded sequences of clicks, Ctrl+clicks, drags,
// shortcuts and menu choices (the Lecture's edits among them), after each of which the editor
// must still stand. Chiefly a crash test: a crash here (an undo that took the selected curve
// away crashed the editor) or, under the sanitizers, a memory error fails the suite. It also
// checks that the selection names a curve there is, and that every curve still makes (which
// the model ensures for every edit it stores, so that check is a last guard).
#include "core/curve.h"
#include "ui/keys.h"
#include "ui/support_driver.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace curvedit::testing {
namespace {

using core::Vec2;

const char* const kMenuChoices[] = {
    "Edit/Undo", "Edit/Redo", "Edit/Copy", "Edit/Paste", "Edit/Duplicate", "Edit/Delete", "Edit/Select All",
    "Spline/Polyline", "Spline/Hermite", "Spline/Bézier", "Spline/Catmull-Rom", "Spline/B-spline", "Spline/NURBS",
    "Spline/Closed", "Lecture/Construction at t", "Lecture/Subdivide at t", "Lecture/Split at t",
    "Lecture/Insert knot at t", "Lecture/Elevate degree", "Lecture/Seeing the basis functions",
    "Lecture/Perspective demo", "Lecture/Convert to/B-spline", "Lecture/Convert to/Bézier",
    "Lecture/Convert to/Hermite", "Lecture/Convert to/Catmull-Rom", "Lecture/Convert to/NURBS",
    "Lecture/Convert to/Polyline", "Lecture/Affine gizmo",
    "Lecture/Flattening: adaptive vs uniform", "Lecture/Continuity badges", "Lecture/Segment hulls (and overshoot)",
};

const int kKeys[] = {ui::key::Z, ui::key::Delete, ui::key::A, ui::key::D, ui::key::F, ui::key::B, ui::key::I,
                     ui::key::Tab, ui::key::Escape};

void randomSession(unsigned seed, int actions) {
    UiDriver d({900, 600, 1.0f, 1});
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(sampleDocument());
    d.frames(2);
    std::mt19937 rng(seed);
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
    auto anywhere = [&]() {
        const ui::Rect r = d.editor().canvasRect();
        std::uniform_real_distribution<double> x(r.min.x + 2, r.max.x - 2), y(r.min.y + 2, r.max.y - 2);
        return Vec2(std::round(x(rng)), std::round(y(rng)));
    };
    // A control point of the selected curve (else of curve 0), where one is on screen.
    auto aControl = [&]() -> Vec2 {
        const auto c = d.model().selection().curve.value_or(0);
        if (c >= d.model().curveCount() || d.model().entry(c).spec.points.empty()) return anywhere();
        const std::size_t n = d.model().entry(c).spec.points.size();
        const Vec2 p = d.screenOf(c, model::pointRef(static_cast<std::size_t>(pick(static_cast<int>(n)))));
        return Vec2(std::round(p.x), std::round(p.y));
    };
    std::string log;
    for (int step = 0; step < actions; ++step) {
        const int kind = pick(11);
        switch (kind) {
            case 0: d.click(anywhere()); log += "click; "; break;
            case 1: d.click(aControl()); log += "click a point; "; break;
            case 2: {
                const Vec2 from = aControl();
                d.drag(from, from + Vec2(pick(81) - 40, pick(81) - 40), 3);
                log += "drag a point; ";
                break;
            }
            case 3:
                d.keyDown(ui::key::LeftControl);
                d.click(anywhere());
                d.keyUp(ui::key::LeftControl);
                log += "ctrl+click; ";
                break;
            case 4: {
                const int key = kKeys[pick(static_cast<int>(std::size(kKeys)))];
                const bool ctrl = key == ui::key::Z || key == ui::key::A || key == ui::key::D;
                const bool shift = key == ui::key::Z && pick(2) == 0;
                d.tap(key, ctrl, shift);
                log += "key " + std::to_string(key) + (ctrl ? " ctrl" : "") + (shift ? " shift" : "") + "; ";
                break;
            }
            case 5: d.doubleClick(aControl()); log += "double-click; "; break;
            case 6:
                // A new curve: nothing selected (a click in the canvas's corner), two Ctrl+clicks.
                d.click(Vec2(d.editor().canvasRect().min) + Vec2(3, 3));
                d.keyDown(ui::key::LeftControl);
                d.click(anywhere());
                d.click(anywhere());
                d.keyUp(ui::key::LeftControl);
                log += "new curve; ";
                break;
            case 7: d.tap(ui::key::Z, true); log += "undo; "; break;
            case 8: d.tap(ui::key::Z, true, true); log += "redo; "; break;
            default: {
                const char* item = kMenuChoices[pick(static_cast<int>(std::size(kMenuChoices)))];
                (void)d.chooseMenu(item);  // an item that is off (or not drawn) changes nothing
                d.tap(ui::key::Escape);
                log += std::string(item) + "; ";
                break;
            }
        }
        d.frames(1);
        // The document stays valid: every curve makes, the selection names a curve there is.
        for (std::size_t c = 0; c < d.model().curveCount(); ++c) {
            ASSERT_TRUE(core::makeCurve(d.model().entry(c).spec).ok()) << "seed " << seed << " after: " << log;
        }
        if (const auto s = d.model().selection().curve) {
            ASSERT_LT(*s, d.model().curveCount()) << "seed " << seed << " after: " << log;
        }
    }
}

TEST(RandomSessions, TheEditorStandsAndItsDocumentStaysValid) {
    // CURVEDIT_RANDOM_SESSIONS=N runs N more seeds (a longer hunt than the suite's).
    unsigned seeds = 3;
    if (const char* more = std::getenv("CURVEDIT_RANDOM_SESSIONS")) seeds += static_cast<unsigned>(std::atoi(more));
    for (unsigned seed = 1; seed <= seeds; ++seed) randomSession(seed, 120);
}

}  // namespace
}  // namespace curvedit::testing
