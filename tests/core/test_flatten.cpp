// Adaptive flattening: the two-sided tolerance on the corpus and on random curves of every family,
// near-minimal segment counts, the measuring tool itself, and the errors.
#include "core/curve.h"
#include "core/flatten.h"
#include "core/flatten_baselines.h"
#include "core/flatten_corpus.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace curvedit::core {
namespace {

using testing::mustMake;

CurveSpec corpusSpec(const std::string& name) {
    for (const CorpusCurve& c : flattenCorpus())
        if (c.name == name) return c.spec;
    ADD_FAILURE() << "no corpus curve " << name;
    return {};
}

void expectEndsOnCurve(const Curve& c, const Polyline& p) {
    ASSERT_GE(p.points.size(), 2u);
    EXPECT_EQ(p.params.front(), c.domain().t0);
    EXPECT_EQ(p.params.back(), c.domain().t1);
    EXPECT_TRUE(std::is_sorted(p.params.begin(), p.params.end()));
    for (std::size_t i = 0; i < p.points.size(); i += std::max<std::size_t>(1, p.points.size() / 16))
        EXPECT_LT(glm::length(p.points[i] - c.point(p.params[i])), 1e-9 * (1.0 + testing::curveSize(c)));
}

class CorpusTest : public ::testing::TestWithParam<std::string> {};

// The acceptance: max error / eps <= 1 against >= 20,000 samples, segments / N_opt <= 1.25.
TEST_P(CorpusTest, WithinToleranceAndNearOptimal) {
    const Curve c = mustMake(corpusSpec(GetParam()));
    const auto segs = c.bezierSegments();
    for (double eps : corpusTolerances()) {
        SCOPED_TRACE(eps);
        Result<Polyline> p = flatten(c, eps);
        ASSERT_TRUE(p.ok()) << p.error().message;
        expectEndsOnCurve(c, *p);
        const Deviation d = measureDeviation(segs, *p, 20000);
        EXPECT_LE(d.curveToPolyline, eps);
        EXPECT_LE(d.polylineToCurve, eps);
        // Not trivially loose either: a near-minimal polyline uses most of its tolerance.
        EXPECT_GT(d.max(), 0.5 * eps);
        const double nopt = optimalSegmentCount(segs, eps);
        EXPECT_LE(static_cast<double>(p->chordCount()), 1.25 * nopt);
        // The baselines keep the tolerance too, with more chords.
        using Method = Result<Polyline> (*)(const Curve&, double);
        for (Method baseline : {Method{&flattenWang}, Method{&flattenSubdivision}}) {
            Result<Polyline> b = baseline(c, eps);
            ASSERT_TRUE(b.ok()) << b.error().message;
            expectEndsOnCurve(c, *b);
            EXPECT_LE(measureDeviation(segs, *b, 5000).max(), eps);
            EXPECT_GT(b->chordCount(), p->chordCount());
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusTest,
                         ::testing::Values("s-curve", "nurbs-quarter-circle", "cubic-loop", "tall-arch", "near-cusp",
                                           "bspline-3", "bspline-7", "catmull-rom-50", "nurbs-circle"),
                         [](const auto& info) {
                             std::string n = info.param;
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

TEST(Flatten, CorpusMedianRatio) {
    std::vector<double> ratios;
    for (const CorpusCurve& cc : flattenCorpus()) {
        const Curve c = mustMake(cc.spec);
        const auto segs = c.bezierSegments();
        for (double eps : corpusTolerances()) {
            Result<Polyline> p = flatten(c, eps);
            ASSERT_TRUE(p.ok());
            ratios.push_back(static_cast<double>(p->chordCount()) / optimalSegmentCount(segs, eps));
        }
    }
    std::sort(ratios.begin(), ratios.end());
    EXPECT_LE(ratios[ratios.size() / 2], 1.10);
    EXPECT_LE(ratios.back(), 1.25);
}

// Seeded random curves of every family, open and closed, in both directions.
TEST(Flatten, RandomCurvesOfEveryFamilyStayWithinTolerance) {
    std::mt19937 rng(20261213);
    struct Case {
        CurveType type;
        int degree;
        bool closed;
    };
    const Case cases[] = {{CurveType::Polyline, 1, false}, {CurveType::Polyline, 1, true},
                          {CurveType::Hermite, 3, false},  {CurveType::Hermite, 3, true},
                          {CurveType::Bezier, 2, false},   {CurveType::Bezier, 3, false},
                          {CurveType::Bezier, 5, true},    {CurveType::Bezier, 9, false},
                          {CurveType::CatmullRom, 3, false}, {CurveType::CatmullRom, 3, true},
                          {CurveType::BSpline, 1, false},  {CurveType::BSpline, 2, false},
                          {CurveType::BSpline, 3, true},   {CurveType::BSpline, 5, false},
                          {CurveType::Nurbs, 2, false},    {CurveType::Nurbs, 3, true},
                          {CurveType::Nurbs, 4, false}};
    for (const Case& k : cases) {
        for (int rep = 0; rep < 2; ++rep) {
            CurveSpec spec = testing::randomSpec(rng, k.type, 6 + static_cast<std::size_t>(rep) * 3, k.degree, k.closed);
            if (k.type == CurveType::CatmullRom && rep == 1) spec.endTangents = EndTangents::Zero;
            if (k.type == CurveType::BSpline && !k.closed && rep == 1) {
                spec.knotKind = KnotKind::Explicit;
                spec.knots = testing::randomKnots(rng, spec.points.size(), k.degree);
            }
            Result<Curve> c = makeCurve(spec);
            ASSERT_TRUE(c.ok()) << c.error().message;
            const auto segs = c->bezierSegments();
            for (double eps : {0.5, 0.02}) {
                SCOPED_TRACE(::testing::Message() << toString(k.type) << " degree " << k.degree << " closed "
                                                  << k.closed << " rep " << rep << " eps " << eps);
                Result<Polyline> p = flatten(*c, eps);
                ASSERT_TRUE(p.ok()) << p.error().message;
                expectEndsOnCurve(*c, *p);
                const Deviation d = measureDeviation(segs, *p, 5000);
                EXPECT_LE(d.curveToPolyline, eps);
                EXPECT_LE(d.polylineToCurve, eps);
            }
        }
    }
}

TEST(Flatten, PolylineKeepsItsCornersAndNothingElse) {
    CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{0, 0}, {100, 0}, {100, 50}, {300, 50}, {300, 50.5}};
    const Curve c = mustMake(s);
    Result<Polyline> p = flatten(c, 0.1);
    ASSERT_TRUE(p.ok());
    ASSERT_EQ(p->points.size(), s.points.size());
    for (std::size_t i = 0; i < s.points.size(); ++i) EXPECT_EQ(p->points[i], s.points[i]);
}

TEST(Flatten, StraightCubicIsOneChord) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.points = {{0, 0}, {10, 10}, {20, 20}, {30, 30}};
    Result<Polyline> p = flatten(mustMake(s), 0.01);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p->chordCount(), 1u);
}

TEST(Flatten, BackAndForthLineIsSplitAtItsTurn) {
    // Collinear controls that run out and come back: no curvature, yet one chord is not enough.
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.points = {{0, 0}, {100, 0}, {100, 0}, {50, 0}};
    const Curve c = mustMake(s);
    Result<Polyline> p = flatten(c, 0.1);
    ASSERT_TRUE(p.ok());
    EXPECT_GE(p->chordCount(), 2u);
    EXPECT_LE(measureDeviation(c.bezierSegments(), *p, 20000).max(), 0.1);
}

TEST(Flatten, NoChordSpansWhereACubicTurnsBackAlongItself) {
    // x' = S - K u (h - u) dips below zero over (0, h) while the curve bends only a little
    // (y = e u^2): x runs out, back and out again, with the same speed at u = 0 and u = h.
    // A chord placed by the gentle curvature across that stretch looks fine at its two ends;
    // only the projection tests (the third-derivative term in the certificate, in the tight
    // cubic loop and, with the curve cut in two past the dip, in the joint certificate; the
    // Hermite one for the same curve raised to degree 5) refuse it. Without one of them chords
    // here end up to 160 eps off.
    const double S = 1000.0;
    int cases = 0;
    for (double h : {0.2, 0.3, 0.4}) {
        for (double k : {5.5, 5.9}) {  // K h^2 / S: the dip (above 4) and x(h) > 0 (below 6)
            for (double e : {1.0, 3.0, 10.0}) {
                const double K = k * S / (h * h);
                // Power form c0 = 0, c1 = (S, 0), c2 = (-K h / 2, e), c3 = (K / 3, 0).
                const std::vector<Vec2> q =
                    testing::bezierFromPower({Vec2(0.0), Vec2(S, 0.0), Vec2(-K * h / 2.0, e), Vec2(K / 3.0, 0.0)});
                // Cut in two, or whole, or whole and raised to degree 5 (cut < 0).
                for (double cut : {0.0, 0.9 * h, 1.5 * h, -1.0}) {
                    std::vector<BezierSegment> segs(1);
                    segs[0].points = cut < 0.0 ? testing::elevatedControls(q, 5) : q;
                    if (cut > 0.0) {  // de Casteljau at u = cut: two segments, a C-infinity joint
                        const auto [left, right] = split(segs[0], cut);
                        segs = {left, right};
                    }
                    for (double eps : {1.0, 0.3, 0.1}) {
                        Result<Polyline> p = flatten(segs, eps);
                        ASSERT_TRUE(p.ok());
                        EXPECT_LE(measureDeviation(segs, *p, 5000).max(), eps)
                            << "h " << h << ", K h^2 / S " << k << ", e " << e << ", cut at " << cut << ", eps " << eps;
                        ++cases;
                    }
                }
            }
        }
    }
    EXPECT_EQ(cases, 216);
}

TEST(Flatten, NearlyFlatConicsWithADeepWeightDipStayWithinTolerance) {
    // A rational quadratic with a small middle weight: w dips between any chord's ends, so the
    // curve there lies farther out than w at the ends suggests. Nearly flat (the middle control
    // 1 to 100 units off the base line of 1000), so that chords are long and the dip within
    // one is deep; only the certificates' dip term (w's convexity, du^2 h2.z / 4) keeps these
    // within eps. A seeded scan: without that term in the tight conic loop, 20 of these 300
    // curves went up to 1.08 eps.
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 300; ++i) {
        const double w1 = 0.05 + 0.7 * unit(rng), height = std::pow(10.0, 2.0 * unit(rng));
        const double eps = height * std::pow(10.0, -2.0 + 1.5 * unit(rng)), x1 = 1000.0 * unit(rng);
        BezierSegment seg;
        seg.points = {Vec2(0.0), Vec2(x1, height), Vec2(1000.0, 0.0)};
        seg.weights = {1.0, w1, 1.0};
        const std::span<const BezierSegment> segs(&seg, 1);
        Result<Polyline> p = flatten(segs, eps);
        ASSERT_TRUE(p.ok());
        const double err = measureDeviation(segs, *p, 4000).max() / eps;
        EXPECT_LE(err, 1.0) << "w1 " << w1 << ", middle control (" << x1 << ", " << height << "), eps " << eps;
        worst = std::max(worst, err);
    }
    EXPECT_GT(worst, 0.9);  // not vacuous: some chords are placed close to the tolerance
}

TEST(Flatten, HighDegreeBendsThatTheEndsHideStayWithinTolerance) {
    // Curves 1000 units wide whose bend is invisible to the chord from end to end at its two
    // ends: y'' = K u (1 - u)^2 (degree 5: zero at both ends, its slope K at u = 0 seen only
    // through p''') and y'' = K u^2 (1 - u)^2 (degree 6: zero with its slope at both ends, seen
    // only through the sixth-derivative remainder). The curvature at u = 0 is 0, so the first
    // chord tried is the whole curve; its bound must come from those terms (with p''' at the
    // chord ends right) for it to be refused. Each bend is 1.05 to 4 eps high.
    const double eps = 1.0;
    for (double times : {1.05, 1.2, 1.5, 2.0, 4.0}) {
        const double kSlope = times * eps / 0.0132263, kBulge = times * eps / 0.0057292;
        const std::vector<std::vector<Vec2>> shapes = {
            {Vec2(0.0), Vec2(1000.0, -kSlope / 20.0), Vec2(0.0), Vec2(0.0, kSlope / 6.0), Vec2(0.0, -kSlope / 6.0),
             Vec2(0.0, kSlope / 20.0)},
            {Vec2(0.0), Vec2(1000.0, -kBulge / 60.0), Vec2(0.0), Vec2(0.0), Vec2(0.0, kBulge / 12.0),
             Vec2(0.0, -kBulge / 10.0), Vec2(0.0, kBulge / 30.0)},
        };
        for (const std::vector<Vec2>& power : shapes) {
            BezierSegment seg;
            seg.points = testing::bezierFromPower(power);
            const std::span<const BezierSegment> segs(&seg, 1);
            Result<Polyline> p = flatten(segs, eps);
            ASSERT_TRUE(p.ok());
            const Deviation d = measureDeviation(segs, *p, 20000);
            EXPECT_LE(d.max(), eps) << "degree " << power.size() - 1 << ", bend " << times << " eps";
            EXPECT_GE(p->chordCount(), 2u);
        }
    }
}

TEST(Flatten, ExactCuspIsHandled) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.points = {{0, 0}, {1000, 1000}, {0, 1000}, {1000, 0}};  // cusp at u = 1/2
    const Curve c = mustMake(s);
    for (double eps : {1.0, 0.01}) {
        Result<Polyline> p = flatten(c, eps);
        ASSERT_TRUE(p.ok());
        EXPECT_LE(measureDeviation(c.bezierSegments(), *p, 20000).max(), eps);
        EXPECT_LE(static_cast<double>(p->chordCount()), 1.25 * optimalSegmentCount(c.bezierSegments(), eps) + 2.0);
    }
}

TEST(Flatten, DiscontinuousCurveReportsItsJumps) {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 0;
    s.knotKind = KnotKind::Clamped;
    s.points = {{0, 0}, {10, 0}, {10, 10}};
    const Curve c = mustMake(s);
    Result<Polyline> p = flatten(c, 0.1);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p->jumps.size(), 2u);
    EXPECT_EQ(p->chordCount(), 3u);  // each constant piece is a zero-length chord
    EXPECT_EQ(measureDeviation(c.bezierSegments(), *p, 1000).max(), 0.0);
}

TEST(Flatten, RefusesBadTolerances) {
    const Curve c = mustMake(corpusSpec("s-curve"));
    for (double eps : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity(), 1e-9}) {
        Result<Polyline> p = flatten(c, eps);
        ASSERT_FALSE(p.ok()) << eps;
        EXPECT_NE(p.error().message.find("tolerance"), std::string::npos);
    }
    EXPECT_TRUE(flatten(std::span<const BezierSegment>(), 1.0)->points.empty());
}

TEST(Flatten, RefusesBadSegments) {
    BezierSegment s;
    s.points = {{0, 0}, {1, std::nan("")}, {2, 0}};
    EXPECT_FALSE(flatten(std::span<const BezierSegment>(&s, 1), 0.1).ok());
    s.points = {{0, 0}, {1, 1}, {2, 0}};
    s.weights = {1.0, -1.0, 1.0};
    EXPECT_FALSE(flatten(std::span<const BezierSegment>(&s, 1), 0.1).ok());
}

// On a parabola Wang's bound is exact: q = (0,0) (1,2) (2,0) has s'' = 2 (0,-4) everywhere, so
// n steps deviate (along the axis) by exactly 1/n^2: eps = 0.01 needs n = 10. With n = 9 the
// middle chord is horizontal and its perpendicular deviation is the whole 1/81.
TEST(FlattenBaselines, WangIsExactOnAParabola) {
    BezierSegment s;
    s.points = {{0, 0}, {1, 2}, {2, 0}};
    EXPECT_EQ(wangSegmentCount(s, 0.01), 10u);
    EXPECT_EQ(wangSegmentCount(s, 0.0101), 10u);
    EXPECT_EQ(wangSegmentCount(s, 0.0099), 11u);
    const double eps = 1.0 / 81.0 + 1e-15;
    EXPECT_EQ(wangSegmentCount(s, eps), 9u);
    Result<Polyline> p = flattenWang(std::span<const BezierSegment>(&s, 1), eps);
    ASSERT_TRUE(p.ok());
    EXPECT_NEAR(measureDeviation(std::span<const BezierSegment>(&s, 1), *p, 20000).max(), 1.0 / 81.0, 1e-9);
    EXPECT_EQ(wangSegmentCount(s, 0.0), 0u);
}

TEST(FlattenBaselines, RationalWangBoundHoldsOnRandomNurbs) {
    std::mt19937 rng(7);
    for (int rep = 0; rep < 6; ++rep) {
        const Curve c = mustMake(testing::randomSpec(rng, CurveType::Nurbs, 6, 2 + rep % 3));
        Result<Polyline> p = flattenWang(c, 0.05);
        ASSERT_TRUE(p.ok());
        EXPECT_LE(measureDeviation(c.bezierSegments(), *p, 10000).max(), 0.05);
    }
}

TEST(FlattenBaselines, SubdivisionAndWangRefuseBadTolerances) {
    const Curve c = mustMake(corpusSpec("s-curve"));
    EXPECT_FALSE(flattenWang(c, 0.0).ok());
    EXPECT_FALSE(flattenSubdivision(c, std::nan("")).ok());
}

// N_opt has closed forms on circles: integral of sqrt(1/R) ds over a quarter is (pi/2) sqrt(R).
TEST(Flatten, SqrtCurvatureIntegralOfCircles) {
    const Curve quarter = mustMake(corpusSpec("nurbs-quarter-circle"));
    EXPECT_NEAR(sqrtCurvatureIntegral(quarter.bezierSegment(0)), std::numbers::pi / 2 * std::sqrt(1000.0), 1e-6);
    const Curve circle = mustMake(corpusSpec("nurbs-circle"));
    EXPECT_NEAR(optimalSegmentCount(circle.bezierSegments(), 0.25), 2 * std::numbers::pi * std::sqrt(500.0) / std::sqrt(2.0),
                1e-6);
    BezierSegment line;
    line.points = {{0, 0}, {5, 5}, {10, 10}};
    EXPECT_EQ(sqrtCurvatureIntegral(line), 0.0);
}

// The measuring tool must see a deviation that is there: one chord across a quarter circle is
// off by its sagitta R (1 - cos 45deg) at the middle.
TEST(Flatten, MeasureDeviationSeesTheSagitta) {
    const Curve quarter = mustMake(corpusSpec("nurbs-quarter-circle"));
    Polyline chord;
    chord.points = {quarter.point(0.0), quarter.point(1.0)};
    chord.params = {0.0, 1.0};
    const Deviation d = measureDeviation(quarter.bezierSegments(), chord, 4000);
    const double sagitta = 1000.0 * (1.0 - std::cos(std::numbers::pi / 4));
    EXPECT_NEAR(d.curveToPolyline, sagitta, 1e-3);
    EXPECT_NEAR(d.polylineToCurve, sagitta, 1e-3);
    // A chord shifted off the curve is seen from the polyline side too.
    Polyline shifted = chord;
    for (Vec2& v : shifted.points) v += Vec2(-3.0, -3.0);
    EXPECT_GT(measureDeviation(quarter.bezierSegments(), shifted, 4000).polylineToCurve, sagitta);
}

}  // namespace
}  // namespace curvedit::core
