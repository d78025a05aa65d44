// The grid's coordinate labels: each names the line it sits by, none overlaps another or leaves
// the canvas, and crowded lines are labelled on round steps.
#include "render/grid_spacing.h"
#include "ui/grid_labels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace curvedit::testing {
namespace {

using core::Vec2;

constexpr float kAdvance = 7.0f;  // the built-in font's advance, per character
constexpr float kLine = 13.0f;
float fixedWidth(const std::string& text) { return kAdvance * static_cast<float>(text.size()); }

render::Camera2D cameraAt(Vec2 center, double zoom, Vec2 lo, Vec2 hi) {
    render::Camera2D c;
    c.center = center;
    c.zoom = zoom;
    c.viewportOrigin = lo;
    c.viewportSize = hi - lo;
    return c;
}

// Checks every label against the camera: its text is its line's coordinate, a multiple of the
// lines' step, it lies inside the canvas, and it overlaps no other label.
void expectSound(const render::Camera2D& camera, Vec2 lo, Vec2 hi, double step,
                 const std::vector<ui::GridLabel>& labels) {
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const ui::GridLabel& l = labels[i];
        const double value = std::stod(l.text);
        const double steps = value / step;
        ASSERT_NEAR(steps, std::round(steps), 1e-6) << l.text << " is on a grid line";
        if (l.vertical) {
            EXPECT_NEAR(camera.worldToScreen({value, 0.0}).x + 3.0, l.at.x, 1e-6 * (1.0 + std::abs(l.at.x))) << l.text;
        } else {
            EXPECT_NEAR(camera.worldToScreen({0.0, value}).y - kLine - 1.0, l.at.y, 1e-6 * (1.0 + std::abs(l.at.y)))
                << l.text;
        }
        const Vec2 a = l.at, b = l.at + Vec2(fixedWidth(l.text), kLine);
        EXPECT_GE(a.x, lo.x) << l.text;
        EXPECT_GE(a.y, lo.y) << l.text;
        EXPECT_LE(b.x, hi.x) << l.text;
        EXPECT_LE(b.y, hi.y) << l.text;
        for (std::size_t j = 0; j < i; ++j) {
            const ui::GridLabel& m = labels[j];
            if (j + 1 == i && m.vertical == l.vertical) {
                // Consecutive labels of a row are a round step apart: 1, 2, 2.5 or 5 times ten
                // to a power (every 20th line of 2 was 40 apart).
                const double apart = std::abs(value - std::stod(m.text));
                const double mantissa = apart / std::pow(10.0, std::floor(std::log10(apart) + 1e-9));
                const bool round = std::abs(mantissa - 1.0) < 1e-6 || std::abs(mantissa - 2.0) < 1e-6 ||
                                   std::abs(mantissa - 2.5) < 1e-6 || std::abs(mantissa - 5.0) < 1e-6 ||
                                   std::abs(mantissa - 10.0) < 1e-5;
                EXPECT_TRUE(round) << "'" << m.text << "' to '" << l.text << "': " << apart;
            }
            const Vec2 c = m.at, d = m.at + Vec2(fixedWidth(m.text), kLine);
            const bool apart = b.x <= c.x || d.x <= a.x || b.y <= c.y || d.y <= a.y;
            EXPECT_TRUE(apart) << "'" << l.text << "' overlaps '" << m.text << "'";
        }
    }
}

TEST(GridLabels, AValueReadsWithTheDecimalsOfItsStepAndNeverAsMinusZero) {
    EXPECT_EQ(ui::gridValueText(-250.0, 50.0), "-250");
    EXPECT_EQ(ui::gridValueText(1.5, 0.5), "1.5");
    EXPECT_EQ(ui::gridValueText(-0.05, 0.05), "-0.05");
    EXPECT_EQ(ui::gridValueText(-1e-17, 0.5), "0.0");
    EXPECT_EQ(ui::gridValueText(0.30000000000000004, 0.1), "0.3");
    EXPECT_EQ(ui::gridValueText(2000000.0, 1000000.0), "2000000");
    EXPECT_EQ(ui::gridValueText(7.5, 2.5), "7.5");  // every 5th line of 0.5
    EXPECT_EQ(ui::gridValueText(0.75, 0.25), "0.75");
    EXPECT_EQ(ui::gridValueText(3.0, 1.0), "3");
}

TEST(GridLabels, AtTheDefaultViewEveryMajorLineIsLabelledOnBothEdges) {
    const Vec2 lo(0, 20), hi(640, 540);
    const render::Camera2D camera = cameraAt({300, 250}, 1.0, lo, hi);
    const double major = render::gridSpacing(camera.zoom).major;  // 100 units, 100 px apart
    ASSERT_EQ(major, 100.0);
    // Minor lines 20 px apart: every 5th (the major ones) is the first round step 50 px apart.
    const auto labels = ui::canvasGridLabels(camera, lo, hi, &fixedWidth, kLine);
    std::vector<std::string> xs, ys;
    for (const auto& l : labels) (l.vertical ? xs : ys).push_back(l.text);
    // Lines at x = 0 ... 600 and y = 0 ... 500, but each label stays whole and clear of the
    // others: x = 0 sits in the corner of the y labels, "600" would run past the right edge
    // (its line is 20 px from it), "500" past the top (10 px below it), and y = 0 is 10 px
    // above the bottom, in the row of the x labels.
    EXPECT_EQ(xs, (std::vector<std::string>{"100", "200", "300", "400", "500"}));
    EXPECT_EQ(ys, (std::vector<std::string>{"100", "200", "300", "400"}));
    expectSound(camera, lo, hi, major, labels);
}

TEST(GridLabels, LinesTooCloseForTheirLabelsAreLabelledOnRoundSteps) {
    // Far from the origin, seven-digit values 60 px apart: a label and its gap need 61 px, so
    // every second line is labelled, on even multiples of the step.
    const Vec2 lo(0, 0), hi(800, 400);
    const double major = 100.0;
    const render::Camera2D camera = cameraAt({5000000, 0}, 0.6, lo, hi);
    const auto labels = ui::gridLabels(camera, lo, hi, major, &fixedWidth, kLine, 0.0);
    int vertical = 0;
    for (const auto& l : labels) {
        if (!l.vertical) continue;
        ++vertical;
        EXPECT_EQ(std::llround(std::stod(l.text) / major) % 2, 0) << l.text;
    }
    EXPECT_GE(vertical, 5);
    expectSound(camera, lo, hi, major, labels);
}

TEST(GridLabels, AnyViewGivesSoundLabels) {
    std::mt19937 rng(4711);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int labelled = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const Vec2 lo(unit(rng) * 100.0, 20.0 + unit(rng) * 100.0);
        // A quarter of the canvases tiny (a short window with the basis panel, a narrow one).
        const bool tiny = trial % 4 == 0;
        const Vec2 hi = lo + (tiny ? Vec2(5.0 + unit(rng) * 60.0, 5.0 + unit(rng) * 40.0)
                                   : Vec2(80.0 + unit(rng) * 900.0, 60.0 + unit(rng) * 600.0));
        const double zoom = std::pow(10.0, -4.0 + 8.0 * unit(rng));
        const Vec2 center(std::pow(10.0, 6.0 * unit(rng)) * (unit(rng) - 0.5),
                          std::pow(10.0, 6.0 * unit(rng)) * (unit(rng) - 0.5));
        const render::Camera2D camera = cameraAt(center, zoom, lo, hi);
        const double minor = render::gridSpacing(zoom).minor;
        const auto labels = ui::canvasGridLabels(camera, lo, hi, &fixedWidth, kLine);
        expectSound(camera, lo, hi, minor, labels);
        // A canvas of 300 x 200 px or more always has major lines (at most 120 px apart) with
        // room for their labels, unless the values are very long (far out).
        if (!tiny && hi.x - lo.x >= 300.0 && hi.y - lo.y >= 200.0 && std::abs(center.x) < 1e4 && std::abs(center.y) < 1e4) {
            EXPECT_FALSE(labels.empty()) << "trial " << trial;
        }
        labelled += labels.empty() ? 0 : 1;
        if (::testing::Test::HasFailure()) {
            ADD_FAILURE() << "trial " << trial << " zoom " << zoom << " centre (" << center.x << ", " << center.y << ")";
            return;
        }
    }
    EXPECT_GT(labelled, 200) << "most views have labels";
}

// Labels come no closer than kLeastLabelSpacing where the lines allow, and no farther than a
// round step above it needs: at 5.72 px/unit (minor lines 5 units, 28.6 px apart) every 10
// units, 57 px apart, where only the major lines, 286 px apart, had labels.
TEST(GridLabels, LabelsAreSpacedEvenlyAtEveryZoom) {
    const Vec2 lo(0, 20), hi(900, 620);
    {
        const render::Camera2D camera = cameraAt({300, 250}, 5.72, lo, hi);
        std::vector<double> ys;
        for (const auto& l : ui::canvasGridLabels(camera, lo, hi, &fixedWidth, kLine))
            if (!l.vertical) ys.push_back(std::stod(l.text));
        ASSERT_GE(ys.size(), 5u);
        for (std::size_t i = 1; i < ys.size(); ++i) EXPECT_NEAR(std::abs(ys[i] - ys[i - 1]), 10.0, 1e-9);
    }
    for (double zoom = 1e-3; zoom < 1e3; zoom *= 1.37) {
        const render::Camera2D camera = cameraAt({0.37 / zoom, 0.11 / zoom}, zoom, lo, hi);
        std::vector<double> ys;
        for (const auto& l : ui::canvasGridLabels(camera, lo, hi, &fixedWidth, kLine))
            if (!l.vertical) ys.push_back(l.at.y);
        ASSERT_GE(ys.size(), 3u) << "zoom " << zoom;
        for (std::size_t i = 1; i < ys.size(); ++i) {
            const double apart = std::abs(ys[i] - ys[i - 1]);
            EXPECT_GE(apart, ui::kLeastLabelSpacing - 1e-6) << "zoom " << zoom;
            // The next round step (x2 or x2.5) above the least spacing, from minor lines 12 px
            // apart at least.
            EXPECT_LE(apart, 2.5 * ui::kLeastLabelSpacing + 1e-6) << "zoom " << zoom;
        }
    }
}

// A labelled step is measured by its own labels: far out, every 0.2 reads "-50499.8" and fits
// 70 px apart, where the lines' 0.05 ("-50499.95") would not, so the labels are not spread to
// every 0.25 (87.5 px).
TEST(GridLabels, EachStepIsMeasuredByItsOwnLabels) {
    const Vec2 lo(0, 20), hi(1000, 700);
    const render::Camera2D camera = cameraAt({-50500.3, -50400}, 350.0, lo, hi);
    ASSERT_DOUBLE_EQ(render::gridSpacing(camera.zoom).minor, 0.05);
    const auto labels = ui::canvasGridLabels(camera, lo, hi, &fixedWidth, kLine);
    std::vector<double> xs;
    for (const auto& l : labels)
        if (l.vertical) xs.push_back(std::stod(l.text));
    ASSERT_GE(xs.size(), 5u);
    for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_NEAR(xs[i] - xs[i - 1], 0.2, 1e-9);
    expectSound(camera, lo, hi, 0.05, labels);
}

// A canvas too low for the row of x labels, or too narrow for a y label, gets none of them
// rather than labels that leave it.
TEST(GridLabels, ATinyCanvasGetsNoLabelThatLeavesIt) {
    const Vec2 lo(0, 100), low(640, 112);
    const render::Camera2D flat = cameraAt({300, 0}, 1.0, lo, low);
    const auto none = ui::canvasGridLabels(flat, lo, low, &fixedWidth, kLine);
    EXPECT_TRUE(none.empty()) << none.size() << " labels in a canvas 12 px high, the first at y " << none.front().at.y;
    const Vec2 narrow(40, 600);
    const render::Camera2D far = cameraAt({0, -250000}, 0.002, lo, narrow);
    for (const auto& l : ui::canvasGridLabels(far, lo, narrow, &fixedWidth, kLine))
        EXPECT_LE(l.at.x + fixedWidth(l.text), narrow.x) << l.text;
}

}  // namespace
}  // namespace curvedit::testing
