// The knot ruler's rules: moves stay between neighbours, multiplicity never passes degree + 1,
// the domain never empties.
#include "core/curve.h"
#include "core/knot_edit.h"

#include <gtest/gtest.h>

namespace curvedit::core {
namespace {

TEST(KnotEdit, RunsReportMultiplicities) {
    const auto runs = knotRuns({0, 0, 0, 1, 2, 2, 3, 3, 3});
    ASSERT_EQ(runs.size(), 4u);
    EXPECT_EQ(runs[0].multiplicity, 3u);
    EXPECT_EQ(runs[2].value, 2.0);
    EXPECT_EQ(runs[2].first, 4u);
    EXPECT_EQ(runs[2].multiplicity, 2u);
}

TEST(KnotEdit, MovesAreClampedBetweenNeighbours) {
    const std::vector<double> k = {0, 0, 0, 1, 2, 3, 3, 3};  // 5 points, degree 2
    auto r = moveKnot(k, 2, 5, 3, 1.5);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ((*r)[3], 1.5);
    r = moveKnot(k, 2, 5, 3, 2.7);
    EXPECT_EQ((*r)[3], 2.0);  // joins knots[4]: multiplicity 2 <= 3 is fine
    r = moveKnot(k, 2, 5, 4, -4);
    EXPECT_EQ((*r)[4], 1.0);
}

TEST(KnotEdit, MultiplicityNeverExceedsTheOrder) {
    const std::vector<double> k = {0, 0, 0, 1, 2, 3, 3, 3};
    const auto r = moveKnot(k, 2, 5, 3, -1.0);  // would make four zeros
    ASSERT_TRUE(r.ok());
    EXPECT_GT((*r)[3], 0.0);
    EXPECT_LT((*r)[3], 1e-3);
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 2;
    s.points = {{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}};
    s.knotKind = KnotKind::Explicit;
    s.knots = *r;
    EXPECT_TRUE(makeCurve(s).ok());
}

TEST(KnotEdit, RefusesBadInput) {
    const std::vector<double> k = {0, 0, 1, 1};
    EXPECT_FALSE(moveKnot(k, 1, 2, 4, 0.5).ok());
    EXPECT_FALSE(moveKnot(k, 1, 2, 1, NAN).ok());
}

}  // namespace
}  // namespace curvedit::core
