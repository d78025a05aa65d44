// Basis-function plots: every family's b_i(t) graph within the tolerance in plot units (both
// directions, against the curve's own basis()), exact corners of hat functions, errors.
#include "core/basis_plot.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <random>

namespace curvedit::core {
namespace {

using testing::mustMake;

double distanceToChord(Vec2 q, Vec2 a, Vec2 b) {
    const Vec2 v = b - a;
    const double l2 = glm::dot(v, v);
    const double s = l2 > 0.0 ? std::clamp(glm::dot(q - a, v) / l2, 0.0, 1.0) : 0.0;
    return glm::length(q - (a + s * v));
}

// Both directions against dense samples of the true graph (t, curve.basis(t)[i]) in plot units.
void expectPlotWithin(const Curve& c, std::size_t i, PlotFrame f, const Polyline& p, double tol) {
    ASSERT_GE(p.points.size(), 2u);
    auto graph = [&](double t) {
        return Vec2(f.origin.x + f.scale.x * t, f.origin.y + f.scale.y * c.basis(t)[i]);
    };
    const Interval dom = c.domain();
    EXPECT_EQ(p.params.front(), dom.t0);
    EXPECT_EQ(p.params.back(), dom.t1);
    const std::size_t m = 3000;
    std::vector<double> ts(m + 1);
    std::vector<Vec2> g(m + 1);
    for (std::size_t j = 0; j <= m; ++j) ts[j] = dom.t0 + dom.length() * static_cast<double>(j) / m, g[j] = graph(ts[j]);
    // The curve's own joints too, so that corners of the graph are sampled exactly.
    for (double t : c.joints()) ts.push_back(t), g.push_back(graph(t));
    double toPoly = 0.0, toGraph = 0.0;
    for (std::size_t j = 0; j < ts.size(); ++j) {
        auto hi = std::upper_bound(p.params.begin(), p.params.end(), ts[j]);
        std::size_t k = static_cast<std::size_t>(hi - p.params.begin());
        k = std::clamp<std::size_t>(k, 1, p.points.size() - 1) - 1;
        double d = distanceToChord(g[j], p.points[k], p.points[k + 1]);
        if (k > 0) d = std::min(d, distanceToChord(g[j], p.points[k - 1], p.points[k]));
        toPoly = std::max(toPoly, d);
    }
    for (std::size_t k = 0; k + 1 < p.points.size(); ++k) {
        for (int s = 0; s <= 8; ++s) {
            const Vec2 x = p.points[k] + (s / 8.0) * (p.points[k + 1] - p.points[k]);
            double best = 1e300;
            for (std::size_t j = 0; j + 1 <= m; ++j)
                if (ts[j + 1] >= p.params[k] && ts[j] <= p.params[k + 1]) best = std::min(best, distanceToChord(x, g[j], g[j + 1]));
            toGraph = std::max(toGraph, best);
        }
    }
    EXPECT_LE(toPoly, tol) << "basis " << i;
    EXPECT_LE(toGraph, tol + 2e-3) << "basis " << i;  // dense graph's own chord error
}

TEST(BasisPlot, EveryFamilyWithinToleranceInPlotUnits) {
    std::mt19937 rng(21);
    const PlotFrame frame{{10.0, -5.0}, {50.0, -200.0}};
    struct Case {
        CurveType type;
        int degree;
        bool closed;
    };
    for (const Case& k : {Case{CurveType::BSpline, 1, false}, Case{CurveType::BSpline, 2, false},
                          Case{CurveType::BSpline, 3, false}, Case{CurveType::BSpline, 3, true},
                          Case{CurveType::Nurbs, 2, false}, Case{CurveType::Nurbs, 3, false},
                          Case{CurveType::Hermite, 3, false}, Case{CurveType::CatmullRom, 3, false},
                          Case{CurveType::Bezier, 4, false}, Case{CurveType::Polyline, 1, false}}) {
        SCOPED_TRACE(::testing::Message() << toString(k.type) << " degree " << k.degree << " closed " << k.closed);
        CurveSpec spec = testing::randomSpec(rng, k.type, 7, k.degree, k.closed);
        if (k.type == CurveType::BSpline && k.degree == 2) {
            spec.knotKind = KnotKind::Explicit;
            spec.knots = testing::randomKnots(rng, spec.points.size(), 2);
        }
        const Curve c = mustMake(spec);
        Result<std::vector<Polyline>> plots = plotBasisFunctions(c, frame, 0.05);
        ASSERT_TRUE(plots.ok()) << plots.error().message;
        ASSERT_EQ(plots->size(), c.controlCount());
        for (std::size_t i = 0; i < plots->size(); ++i) expectPlotWithin(c, i, frame, (*plots)[i], 0.05);
    }
}

// A long curve's function is 0 outside its support: one chord on each side there, so that
// plotting all of them stays linear in the curve's length (the panel plots them every frame).
TEST(BasisPlot, OutsideItsSupportAFunctionIsOneChordEachSide) {
    std::mt19937 rng(5);
    const Curve c = mustMake(testing::randomSpec(rng, CurveType::BSpline, 2000, 3));
    const PlotFrame frame{{0.0, 0.0}, {1.0, -100.0}};
    Result<std::vector<Polyline>> all = plotBasisFunctions(c, frame, 0.05);
    ASSERT_TRUE(all.ok()) << all.error().message;
    std::size_t vertices = 0;
    for (const Polyline& p : *all) vertices += p.points.size();
    EXPECT_LT(vertices, 2000u * 40u) << "about a support's worth of vertices per function";
    for (std::size_t i : {std::size_t{0}, std::size_t{1000}, std::size_t{1999}}) {
        Result<Polyline> one = plotBasisFunction(c, i, frame, 0.05);
        ASSERT_TRUE(one.ok());
        EXPECT_EQ(one->points, (*all)[i].points) << "all at once = one by one, control " << i;
        const Interval support = c.support(i);
        std::size_t before = 0, after = 0;
        for (double t : one->params) {
            before += t < support.t0 ? 1 : 0;
            after += t > support.t1 ? 1 : 0;
        }
        EXPECT_LE(before, 1u) << "control " << i;
        EXPECT_LE(after, 1u) << "control " << i;
    }
}

// A degree-1 B-spline's basis functions are hats: three chords up, down, and flat elsewhere,
// with vertices exactly at the knots.
// Knots 0 0 1 2 3 4 4, domain [0, 4]: b_2 is the hat over [1, 3].
Curve hatCurve() {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 1;
    s.knotKind = KnotKind::Clamped;
    s.points = {{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}};
    return mustMake(s);
}

TEST(BasisPlot, HatFunctionsKeepTheirCorners) {
    const Curve c = hatCurve();
    Result<Polyline> p = plotBasisFunction(c, 2, PlotFrame{}, 1e-3);
    ASSERT_TRUE(p.ok());
    ASSERT_EQ(p->points.size(), 5u);
    const std::vector<Vec2> expected = {{0, 0}, {1, 0}, {2, 1}, {3, 0}, {4, 0}};
    for (std::size_t j = 0; j < expected.size(); ++j) EXPECT_LT(glm::length(p->points[j] - expected[j]), 1e-12);
}

// PlotExtent::Support leaves out the stretches at 0 before and after the support; a support
// that wraps round a closed curve keeps the stretch at 0 between its two parts (no jump).
TEST(BasisPlot, TheSupportExtentRunsFromTheSupportsFirstSegmentToItsLast) {
    const Curve hats = hatCurve();
    Result<Polyline> hat = plotBasisFunction(hats, 2, PlotFrame{}, 1e-3, PlotExtent::Support);
    ASSERT_TRUE(hat.ok());
    ASSERT_EQ(hat->points.size(), 3u);
    const std::vector<Vec2> expected = {{1, 0}, {2, 1}, {3, 0}};
    for (std::size_t j = 0; j < expected.size(); ++j) EXPECT_LT(glm::length(hat->points[j] - expected[j]), 1e-12);

    std::mt19937 rng(6);
    const Curve c = mustMake(testing::randomSpec(rng, CurveType::BSpline, 400, 3));
    const PlotFrame frame{{10.0, 200.0}, {2.0, -100.0}};
    Result<std::vector<Polyline>> all = plotBasisFunctions(c, frame, 0.05, PlotExtent::Support);
    ASSERT_TRUE(all.ok()) << all.error().message;
    for (std::size_t i = 0; i < all->size(); ++i) {
        const Polyline& p = (*all)[i];
        const Interval support = c.support(i);
        ASSERT_GE(p.points.size(), 2u);
        EXPECT_EQ(p.params.front(), std::max(support.t0, c.domain().t0)) << "control " << i;
        EXPECT_EQ(p.params.back(), std::min(support.t1, c.domain().t1)) << "control " << i;
        EXPECT_TRUE(p.jumps.empty());
        for (std::size_t k = 0; k < p.points.size(); ++k)
            ASSERT_NEAR(p.points[k].y, frame.origin.y + frame.scale.y * c.basis(p.params[k])[i], 1e-9) << i;
    }

    CurveSpec closed = testing::randomSpec(rng, CurveType::BSpline, 12, 3);
    closed.closed = true;
    closed.knotKind = KnotKind::Uniform;
    const Curve loop = mustMake(closed);
    Result<Polyline> wrapped = plotBasisFunction(loop, 0, PlotFrame{}, 1e-3, PlotExtent::Support);
    ASSERT_TRUE(wrapped.ok());
    const Result<Polyline> whole = plotBasisFunction(loop, 0, PlotFrame{}, 1e-3);
    EXPECT_TRUE(wrapped->jumps.empty()) << "the zero stretch between the two parts is kept";
    EXPECT_EQ(wrapped->params.front(), loop.domain().t0);
    EXPECT_EQ(wrapped->params.back(), loop.domain().t1);
    EXPECT_EQ(wrapped->points, whole->points) << "a wrapped support spans the domain";
}

TEST(BasisPlot, Errors) {
    std::mt19937 rng(22);
    const Curve c = mustMake(testing::randomSpec(rng, CurveType::BSpline, 6, 3));
    EXPECT_FALSE(plotBasisFunction(c, 6, PlotFrame{}, 0.1).ok());
    EXPECT_FALSE(plotBasisFunction(c, 0, PlotFrame{{0, 0}, {0, 1}}, 0.1).ok());
    EXPECT_FALSE(plotBasisFunction(c, 0, PlotFrame{{std::nan(""), 0}, {1, 1}}, 0.1).ok());
    EXPECT_FALSE(plotBasisFunction(c, 0, PlotFrame{}, 0.0).ok());
    EXPECT_FALSE(plotBasisFunctions(c, PlotFrame{}, -1.0).ok());
}

}  // namespace
}  // namespace curvedit::core
