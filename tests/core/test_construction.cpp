// de Casteljau and de Boor constructions: their last level is the curve point, their levels are
// the split halves, and the basis demo traces b_i(t).
#include "core/basis_demo.h"
#include "core/construction.h"
#include "curve_fixtures.h"

#include <gtest/gtest.h>

namespace curvedit::core {
namespace {
using testing::mustMake;
using testing::randomSpec;

TEST(Construction, LastLevelIsTheCurvePointForEveryFamily) {
    std::mt19937 rng(41);
    for (CurveType type : {CurveType::Polyline, CurveType::Hermite, CurveType::Bezier, CurveType::CatmullRom,
                           CurveType::BSpline, CurveType::Nurbs})
        for (int degree : {2, 3, 5}) {
            CurveSpec spec = randomSpec(rng, type, 11, degree);
            if (type == CurveType::BSpline && degree == 5) {
                spec.knotKind = KnotKind::Explicit;
                spec.knots = testing::randomKnots(rng, spec.points.size(), degree);
            }
            const Curve c = mustMake(spec);
            for (int i = 0; i <= 40; ++i) {
                const double t = c.domain().t0 + c.domain().length() * i / 40.0;
                const Construction k = constructionAt(c, t);
                ASSERT_EQ(k.levels.back().size(), 1u);
                ASSERT_EQ(k.levels.front().size(), static_cast<std::size_t>(c.degree()) + 1);
                const Vec2 p = c.point(t);
                EXPECT_NEAR(glm::length(k.levels.back()[0] - p), 0.0, 1e-10) << toString(type) << " t=" << t;
                for (std::size_t l = 0; l < k.levels.size(); ++l)
                    EXPECT_EQ(k.levels[l].size(), k.levels.front().size() - l);
            }
        }
}

TEST(Construction, DeCasteljauLevelsAreTheSplitHalves) {
    BezierSegment s;
    s.points = {{0, 0}, {100, 300}, {400, 300}, {500, 0}};
    s.weights = {1, 2, 0.5, 1};
    const double u = 0.3;
    const Construction c = deCasteljauLevels(s, u);
    const auto [left, right] = split(s, u);
    for (std::size_t l = 0; l < c.levels.size(); ++l) {
        EXPECT_NEAR(glm::length(c.levels[l].front() - left.points[l]), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(c.levels[l].back() - right.points[3 - l]), 0.0, 1e-12);
    }
}

TEST(BasisDemo, LiftedCurveTracesTheBasisFunction) {
    std::mt19937 rng(43);
    for (CurveType type : {CurveType::Polyline, CurveType::Hermite, CurveType::Bezier, CurveType::CatmullRom,
                           CurveType::BSpline, CurveType::Nurbs})
        for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform}) {
            CurveSpec spec = randomSpec(rng, type, 10, 3);
            spec.knotKind = kind;
            const Curve c = mustMake(spec);
            const BasisDemoLayout layout{100, 800, 50, 300};
            for (std::size_t i = 0; i < c.controlCount(); ++i) {
                const auto demo = basisDemoSpec(c, i, layout);
                ASSERT_TRUE(demo.ok()) << demo.error().message;
                const Curve d = mustMake(*demo);
                const Curve flat = [&] {
                    auto s = basisDemoSpec(c, i, BasisDemoLayout{100, 800, 50, 0});
                    return mustMake(*s);
                }();
                for (int k = 0; k <= 50; ++k) {
                    const double t = c.domain().t0 + c.domain().length() * k / 50.0;
                    // Constant speed: x(t) is linear in t (for the flat, unlifted layout).
                    EXPECT_NEAR(flat.point(t).x, 100 + 800 * (t - c.domain().t0) / c.domain().length(), 1e-9)
                        << toString(type);
                    EXPECT_NEAR(d.point(t).y, 50 + 300 * d.basis(t)[i], 1e-9) << toString(type) << " i=" << i;
                }
            }
        }
}

TEST(BasisDemo, RefusesClosedCurvesAndMissingControls) {
    std::mt19937 rng(47);
    const Curve closed = mustMake(randomSpec(rng, CurveType::BSpline, 6, 3, true));
    EXPECT_FALSE(basisDemoSpec(closed, 0, {}).ok());
    const Curve open = mustMake(randomSpec(rng, CurveType::BSpline, 6, 3));
    EXPECT_EQ(basisDemoSpec(open, 6, {}).error().message, "control 6 does not exist: the curve has 6 controls");
    EXPECT_FALSE(basisDemoSpec(open, 0, BasisDemoLayout{0, -1, 0, 1}).ok());
}

}  // namespace
}  // namespace curvedit::core
