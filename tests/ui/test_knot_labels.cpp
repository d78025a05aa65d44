// The basis plot's multiplicity labels: beside their dots, never on a dot or another label.
#include "ui/knot_labels.h"

#include <gtest/gtest.h>

#include <vector>

namespace curvedit::testing {
namespace {

using ui::KnotMark;
using ui::placeKnotLabels;

constexpr float kGap = 2.0f;

// A clamped cubic's knots: x4 at both ends, single knots between.
std::vector<KnotMark> clamped(float left, float right, int inner) {
    std::vector<KnotMark> marks{{left, 5.5f, 18.0f, false}};
    for (int i = 1; i <= inner; ++i)
        marks.push_back({left + (right - left) * static_cast<float>(i) / static_cast<float>(inner + 1), 2.5f, 0.0f, false});
    marks.push_back({right, 5.5f, 18.0f, true});
    return marks;
}

// No label on a dot or another label, and all inside the plot.
void expectClear(const std::vector<KnotMark>& marks, const std::vector<std::optional<float>>& lefts, float lo, float hi) {
    ASSERT_EQ(lefts.size(), marks.size());
    for (std::size_t i = 0; i < marks.size(); ++i) {
        if (!lefts[i]) continue;
        const float a = *lefts[i], b = a + marks[i].labelWidth;
        EXPECT_GE(a, lo);
        EXPECT_LE(b, hi);
        for (const KnotMark& m : marks) EXPECT_TRUE(b + kGap <= m.x - m.radius || m.x + m.radius + kGap <= a) << i;
        for (std::size_t j = 0; j < i; ++j) {
            if (!lefts[j]) continue;
            EXPECT_TRUE(b + kGap <= *lefts[j] || *lefts[j] + marks[j].labelWidth + kGap <= a) << i << " " << j;
        }
    }
}

TEST(KnotLabels, SitInsideTheEndsWhereThereIsRoom) {
    const auto marks = clamped(20.0f, 300.0f, 3);
    const auto lefts = placeKnotLabels(marks, 0.0f, 310.0f, kGap);
    ASSERT_TRUE(lefts.front() && lefts.back());
    EXPECT_FLOAT_EQ(*lefts.front(), 20.0f + 5.5f + kGap);         // right of the start's dot
    EXPECT_FLOAT_EQ(*lefts.back(), 300.0f - 5.5f - kGap - 18.0f);  // left of the end's dot
    for (std::size_t i = 1; i + 1 < lefts.size(); ++i) EXPECT_FALSE(lefts[i]) << "single knots have no label";
    expectClear(marks, lefts, 0.0f, 310.0f);
}

// A knot next to the start's dot: the start's label has no room on either side (the plot
// begins left of it) and is left out rather than drawn over the dot.
TEST(KnotLabels, GiveWayWhereKnotsCrowd) {
    std::vector<KnotMark> marks = clamped(20.0f, 60.0f, 2);
    const auto lefts = placeKnotLabels(marks, 14.0f, 70.0f, kGap);
    EXPECT_FALSE(lefts.front());
    expectClear(marks, lefts, 14.0f, 70.0f);
}

// A double knot in the middle whose right side is taken takes its left side.
TEST(KnotLabels, TakeTheOtherSideWhenOneIsTaken) {
    const std::vector<KnotMark> marks{{100.0f, 3.5f, 18.0f, false}, {115.0f, 2.5f, 0.0f, false}};
    const auto lefts = placeKnotLabels(marks, 0.0f, 300.0f, kGap);
    ASSERT_TRUE(lefts[0]);
    EXPECT_FLOAT_EQ(*lefts[0], 100.0f - 3.5f - kGap - 18.0f);
    expectClear(marks, lefts, 0.0f, 300.0f);
}

// Labels at every knot of a crowded vector, at many widths: never one on another.
TEST(KnotLabels, NeverOverlapAtAnyWidth) {
    for (float width = 40.0f; width <= 400.0f; width += 7.0f) {
        std::vector<KnotMark> marks;
        for (int i = 0; i < 9; ++i)
            marks.push_back({10.0f + width * static_cast<float>(i * i) / 64.0f, 3.5f + (i % 3), i % 2 ? 0.0f : 18.0f,
                             i == 8});
        const auto lefts = placeKnotLabels(marks, 0.0f, width + 20.0f, kGap);
        expectClear(marks, lefts, 0.0f, width + 20.0f);
    }
}

}  // namespace
}  // namespace curvedit::testing
