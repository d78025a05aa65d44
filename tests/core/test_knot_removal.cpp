// Knot removal undoes knot insertion exactly, keeps curve and parameter, and refuses a knot the
// curve needs (where it is only as smooth as the multiplicity says).
#include "core/knot_removal.h"

#include "core/shape_test_support.h"

namespace curvedit::core {
namespace {

using namespace curvedit::core::testing;

HomogeneousSpline rawOf(const CurveSpec& spec) {
    Result<HomogeneousSpline> h = homogeneousSpline(curveOf(spec));
    if (!h) throw std::runtime_error(h.error().message);
    return std::move(h).value();
}

void expectSameCurve(const Curve& a, const Curve& b, double tolerance) {
    ASSERT_EQ(a.domain().t0, b.domain().t0);
    ASSERT_EQ(a.domain().t1, b.domain().t1);
    for (int i = 0; i <= 200; ++i) {
        const double t = a.domain().t0 + (a.domain().t1 - a.domain().t0) * i / 200.0;
        EXPECT_LT(glm::length(a.point(t) - b.point(t)), tolerance) << "t = " << t;
    }
}

TEST(KnotRemoval, UndoesInsertionOfEveryDegreeAndKind) {
    std::mt19937 rng(61);
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs}) {
        for (int p : {1, 2, 3, 5}) {
            CurveSpec s;
            s.type = type;
            s.degree = p;
            s.points = randomPoints(rng, static_cast<std::size_t>(p) + 5);
            s.knotKind = KnotKind::Explicit;
            s.knots = randomKnots(rng, s.points.size(), p);
            if (type == CurveType::Nurbs) s.weights = randomWeights(rng, s.points.size());
            const HomogeneousSpline original = rawOf(s);
            const Curve curve = curveOf(s);
            std::uniform_real_distribution<double> where(curve.domain().t0, curve.domain().t1);
            for (int times = 1; times <= p; ++times) {
                HomogeneousSpline h = original;
                const double t = where(rng);
                ASSERT_TRUE(insertKnot(h, t, times).ok());
                for (int k = 0; k < times; ++k) ASSERT_TRUE(removeKnot(h, t, 1e-9)) << "p " << p << " removal " << k;
                ASSERT_EQ(h.knots, original.knots);
                ASSERT_EQ(h.controls.size(), original.controls.size());
                for (std::size_t i = 0; i < h.controls.size(); ++i)
                    EXPECT_LT(glm::length(h.controls[i] - original.controls[i]), 1e-9) << "p " << p << " control " << i;
                // The knot is now one the curve needs (random knots, random points): it stays.
                EXPECT_FALSE(removeKnot(h, t, 1e-9));
            }
        }
    }
}

TEST(KnotRemoval, RefusesAKnotTheCurveNeedsAndChangesNothing) {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 3;
    s.points = {{0, 0}, {100, 200}, {200, -50}, {300, 150}, {400, 0}, {500, 100}};
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};  // simple interior knots: the curve is only C2 there
    HomogeneousSpline h = rawOf(s);
    const HomogeneousSpline before = h;
    EXPECT_FALSE(removeKnot(h, 1.0, 1e-6));
    EXPECT_FALSE(removeKnot(h, 1.5, 1e-6)) << "not a knot";
    EXPECT_FALSE(removeKnot(h, 0.0, 1e-6)) << "an end of the domain";
    EXPECT_EQ(h.knots, before.knots);
    EXPECT_EQ(h.controls, before.controls);
}

// A Catmull-Rom as a B-spline: from its composite Bézier (triple knots) the removable knots go,
// and a double knot is left at each joint, where the curve is C1 and not C2.
TEST(KnotRemoval, ACatmullRomAsBezierKeepsADoubleKnotAtEachJoint) {
    std::mt19937 rng(62);
    CurveSpec cr;
    cr.type = CurveType::CatmullRom;
    cr.points = randomPoints(rng, 6);
    const Curve source = curveOf(cr);
    const std::vector<BezierSegment> segs = source.bezierSegments();
    CurveSpec triple;
    triple.type = CurveType::BSpline;
    triple.degree = 3;
    triple.knotKind = KnotKind::Explicit;
    triple.knots = {0, 0, 0, 0};
    for (std::size_t j = 0; j < segs.size(); ++j) {
        if (j > 0) triple.points.pop_back();
        triple.points.insert(triple.points.end(), segs[j].points.begin(), segs[j].points.end());
        for (int k = 0; k < (j + 1 < segs.size() ? 3 : 4); ++k) triple.knots.push_back(double(j + 1));
    }
    HomogeneousSpline h = rawOf(triple);
    removeRemovableKnots(h, 1e-9 * 1000.0);
    for (std::size_t j = 1; j < segs.size(); ++j) EXPECT_EQ(knotMultiplicity(h.knots, double(j)), 2) << "joint " << j;
    expectSameCurve(source, curveOf(toSpec(h)), 1e-9);
}

}  // namespace
}  // namespace curvedit::core
