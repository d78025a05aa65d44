// Boehm knot insertion: the curve and its parameter stay identical, multiplicities and domains
// are respected, and the knot-insertion Bézier decomposition agrees with Curve's blossoms.
#include "core/knot_insertion.h"

#include "core/shape_test_support.h"

namespace curvedit::core {
namespace {

using namespace curvedit::core::testing;

CurveSpec randomSpline(std::mt19937& rng, CurveType type, int p, std::size_t n, KnotKind kind,
                       bool closed = false) {
    CurveSpec s;
    s.type = type;
    s.degree = p;
    s.points = randomPoints(rng, n);
    s.knotKind = kind;
    if (kind == KnotKind::Explicit) s.knots = randomKnots(rng, n, p);
    if (type == CurveType::Nurbs) s.weights = randomWeights(rng, n);
    s.closed = closed;
    return s;
}

std::vector<CurveSpec> assortedSplines(std::mt19937& rng) {
    std::vector<CurveSpec> out;
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs})
        for (int p : {1, 2, 3, 5})
            for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform, KnotKind::Explicit})
                out.push_back(randomSpline(rng, type, p, static_cast<std::size_t>(p) + 4, kind));
    out.push_back(randomSpline(rng, CurveType::BSpline, 3, 6, KnotKind::Uniform, true));
    out.push_back(randomSpline(rng, CurveType::Nurbs, 2, 5, KnotKind::Uniform, true));
    return out;
}

TEST(KnotInsertion, InsertionLeavesCurveAndParameterUnchanged) {
    std::mt19937 rng(41);
    for (const CurveSpec& spec : assortedSplines(rng)) {
        const Curve c = curveOf(spec);
        std::uniform_real_distribution<double> where(c.domain().t0, c.domain().t1);
        for (int trial = 0; trial < 5; ++trial) {
            const double t = where(rng);
            Result<CurveSpec> r = insertKnot(c, t);
            ASSERT_TRUE(r.ok()) << r.error().message;
            const Curve d = curveOf(*r);
            EXPECT_EQ(d.points().size(), c.effectivePoints().size() + 1);
            EXPECT_EQ(d.domain(), c.domain());
            EXPECT_EQ(knotMultiplicity(d.knots(), t), knotMultiplicity(c.knots(), t) + 1);
            EXPECT_LT(maxRelativeDeviation(c, d), 1e-12)
                << toString(spec.type) << " degree " << spec.degree << " " << toString(spec.knotKind);
        }
    }
}

TEST(KnotInsertion, RepeatedInsertionUpToTheDegree) {
    std::mt19937 rng(42);
    const Curve c = curveOf(randomSpline(rng, CurveType::Nurbs, 4, 9, KnotKind::Clamped));
    Result<CurveSpec> r = insertKnot(c, 2.5, 4);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const Curve d = curveOf(*r);
    EXPECT_EQ(knotMultiplicity(d.knots(), 2.5), 4);
    EXPECT_LT(maxRelativeDeviation(c, d), 1e-12);
    // Weights stay positive (convex combinations of the old ones).
    for (double w : r->weights) EXPECT_GT(w, 0.0);
}

TEST(KnotInsertion, AtAnExistingKnotAndAtUnclampedDomainEnds) {
    std::mt19937 rng(43);
    const Curve c = curveOf(randomSpline(rng, CurveType::BSpline, 3, 7, KnotKind::Uniform));
    for (double t : {c.domain().t0, 4.0, c.domain().t1}) {
        Result<CurveSpec> r = insertKnot(c, t, 2);
        ASSERT_TRUE(r.ok()) << r.error().message;
        const Curve d = curveOf(*r);
        EXPECT_EQ(d.domain(), c.domain());
        EXPECT_LT(maxRelativeDeviation(c, d), 1e-12) << "t = " << t;
    }
}

TEST(KnotInsertion, KnotInsertionDecompositionAgreesWithBlossoms) {
    std::mt19937 rng(44);
    for (const CurveSpec& spec : assortedSplines(rng)) {
        const Curve c = curveOf(spec);
        Result<std::vector<BezierSegment>> byInsertion = bezierSegmentsByKnotInsertion(c);
        ASSERT_TRUE(byInsertion.ok()) << byInsertion.error().message;
        const std::vector<BezierSegment> byBlossom = c.bezierSegments();
        ASSERT_EQ(byInsertion->size(), byBlossom.size());
        const double scale = scaleOf(c.points());
        for (std::size_t k = 0; k < byBlossom.size(); ++k) {
            const BezierSegment& a = (*byInsertion)[k];
            const BezierSegment& b = byBlossom[k];
            EXPECT_EQ(a.degree(), spec.degree);
            EXPECT_EQ(a.t0, b.t0);
            EXPECT_EQ(a.t1, b.t1);
            ASSERT_EQ(a.points.size(), b.points.size());
            for (std::size_t i = 0; i < a.points.size(); ++i)
                EXPECT_LT(glm::length(a.points[i] - b.points[i]) / scale, 1e-12);
            ASSERT_EQ(a.weights.size(), b.weights.size());
            // NURBS weights are only defined up to a common factor per segment; both paths
            // start from the same homogeneous controls, so they agree exactly here.
            for (std::size_t i = 0; i < a.weights.size(); ++i)
                EXPECT_NEAR(a.weights[i], b.weights[i], 1e-12 * b.weights[i]);
            for (int i = 0; i <= 100; ++i) {
                const double u = i / 100.0;
                EXPECT_LT(glm::length(evaluate(a, u) - c.point(a.t0 + u * (a.t1 - a.t0))) / scale,
                          1e-12);
            }
        }
    }
}

TEST(KnotInsertion, DegreeZeroDecomposesIntoPoints) {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 0;
    s.points = {Vec2(0, 0), Vec2(1, 2), Vec2(3, 1)};
    s.knotKind = KnotKind::Clamped;
    const Curve c = curveOf(s);
    Result<std::vector<BezierSegment>> segs = bezierSegmentsByKnotInsertion(c);
    ASSERT_TRUE(segs.ok());
    ASSERT_EQ(segs->size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ((*segs)[k].points, std::vector<Vec2>{s.points[k]});
}

TEST(KnotInsertion, ErrorOutsideTheDomain) {
    std::mt19937 rng(45);
    const Curve c = curveOf(randomSpline(rng, CurveType::BSpline, 3, 6, KnotKind::Uniform));
    Result<CurveSpec> r = insertKnot(c, 2.5);  // domain [3, 6]
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("outside the domain [3, 6]"), std::string::npos)
        << r.error().message;
    EXPECT_FALSE(insertKnot(c, std::nan("")).ok());
}

TEST(KnotInsertion, ErrorWhenMultiplicityWouldExceedDegree) {
    std::mt19937 rng(46);
    const Curve c = curveOf(randomSpline(rng, CurveType::BSpline, 2, 6, KnotKind::Clamped));
    ASSERT_TRUE(insertKnot(c, 1.0, 1).ok());
    Result<CurveSpec> r = insertKnot(c, 1.0, 2);  // 1 is already a knot: 1 + 2 > 2
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message,
              "knot t = 1 has multiplicity 1 already; inserting it 2 times more would make 3, and a knot inside a "
              "degree-2 curve can have at most 2");
    Result<CurveSpec> end = insertKnot(c, 0.0);  // clamped end: multiplicity 3 already
    ASSERT_FALSE(end.ok());
    EXPECT_EQ(end.error().message,
              "knot t = 0 has multiplicity 3 already, degree + 1 (a clamped end of the domain): inserting it adds "
              "nothing");
}

TEST(KnotInsertion, ErrorForOtherFamilies) {
    CurveSpec s;
    s.type = CurveType::CatmullRom;
    s.points = {Vec2(0, 0), Vec2(1, 1), Vec2(2, 0)};
    Result<CurveSpec> r = insertKnot(curveOf(s), 0.5);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("B-spline or NURBS"), std::string::npos);
}

TEST(KnotInsertion, ErrorForZeroTimes) {
    std::mt19937 rng(47);
    const Curve c = curveOf(randomSpline(rng, CurveType::BSpline, 2, 5, KnotKind::Clamped));
    EXPECT_FALSE(insertKnot(c, 0.5, 0).ok());
}

TEST(KnotInsertion, RawFormRefusesMalformedSplines) {
    HomogeneousSpline s;
    s.degree = 2;
    s.knots = {0, 0, 0, 1, 1};
    s.controls = {Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1)};  // needs 6 knots
    EXPECT_FALSE(insertKnot(s, 0.5, 1).ok());
}

}  // namespace
}  // namespace curvedit::core
