// Properties of every curve family: interpolation, partition of unity, basis consistency,
// derivatives, the cubic B-spline matrix against Cox-de Boor, NURBS conics, local control.
#include "core/bspline_basis.h"
#include "core/curve.h"
#include "curve_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace curvedit::core {
namespace {
using testing::curveSize;
using testing::mustMake;
using testing::randomSpec;

const CurveType kAllTypes[] = {CurveType::Polyline, CurveType::Hermite,  CurveType::Bezier,
                               CurveType::CatmullRom, CurveType::BSpline, CurveType::Nurbs};

// p(t) recomputed from the basis: sum b_i(t) control_i.
Vec2 fromBasis(const Curve& c, double t) {
    const auto b = c.basis(t);
    const std::size_t n = c.points().size();
    Vec2 p(0.0);
    for (std::size_t i = 0; i < b.size(); ++i) p += b[i] * (i < n ? c.points()[i] : c.spec().tangents[i - n]);
    return p;
}

std::vector<double> samples(const Curve& c, int count) {
    std::vector<double> ts;
    const Interval d = c.domain();
    for (int i = 0; i <= count; ++i) ts.push_back(d.t0 + d.length() * i / count);
    return ts;
}

TEST(CurveFamilies, BasisReproducesTheCurveForEveryFamily) {
    std::mt19937 rng(7);
    for (CurveType type : kAllTypes)
        for (bool closed : {false, true})
            for (int trial = 0; trial < 5; ++trial) {
                const Curve c = mustMake(randomSpec(rng, type, 7, 3, closed));
                const double tol = 1e-12 * curveSize(c);
                for (double t : samples(c, 97)) {
                    const Vec2 a = c.point(t), b = fromBasis(c, t);
                    ASSERT_NEAR(a.x, b.x, tol) << toString(type) << " closed=" << closed << " t=" << t;
                    ASSERT_NEAR(a.y, b.y, tol) << toString(type) << " closed=" << closed << " t=" << t;
                }
            }
}

// What sameBasisFunctions claims, checked: moving every point and tangent leaves each b_i(t)
// as it was (so a plot of them may skip a drag), and a change of anything else is seen.
TEST(CurveFamilies, TheBasisFunctionsDoNotDependOnWhereTheControlsAre) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> move(-300.0, 300.0);
    for (CurveType type : kAllTypes)
        for (bool closed : {false, true}) {
            const CurveSpec spec = randomSpec(rng, type, 8, 3, closed);
            CurveSpec moved = spec;
            for (Vec2& p : moved.points) p += Vec2(move(rng), move(rng));
            for (Vec2& m : moved.tangents) m += Vec2(move(rng), move(rng));
            ASSERT_TRUE(sameBasisFunctions(spec, moved)) << toString(type);
            const Curve a = mustMake(spec), b = mustMake(moved);
            for (double t : samples(a, 61)) ASSERT_EQ(a.basis(t), b.basis(t)) << toString(type) << " t=" << t;

            CurveSpec fewer = spec;
            fewer.points.pop_back();
            EXPECT_FALSE(sameBasisFunctions(spec, fewer)) << toString(type);
            CurveSpec other = spec;
            other.closed = !closed;
            EXPECT_FALSE(sameBasisFunctions(spec, other)) << toString(type);
            other = spec;
            other.degree += 1;
            EXPECT_FALSE(sameBasisFunctions(spec, other)) << toString(type);
            if (type == CurveType::Nurbs) {
                other = spec;
                other.weights[2] *= 2.0;
                EXPECT_FALSE(sameBasisFunctions(spec, other));
            }
            if (type == CurveType::CatmullRom) {
                other = spec;
                other.endTangents = other.endTangents == EndTangents::Zero ? EndTangents::Extrapolate : EndTangents::Zero;
                EXPECT_FALSE(sameBasisFunctions(spec, other));
            }
            if ((type == CurveType::BSpline || type == CurveType::Nurbs) && !closed) {
                other = spec;
                other.knotKind = other.knotKind == KnotKind::Uniform ? KnotKind::Clamped : KnotKind::Uniform;
                EXPECT_FALSE(sameBasisFunctions(spec, other));
                // Explicit knots, one of them moved: the same kind, other functions.
                CurveSpec knotted = spec;
                knotted.knotKind = KnotKind::Explicit;
                knotted.knots = mustMake(spec).knots();
                other = knotted;
                const std::size_t mid = other.knots.size() / 2;
                other.knots[mid] = 0.5 * (other.knots[mid] + other.knots[mid + 1]);
                ASSERT_TRUE(makeCurve(other).ok());
                EXPECT_FALSE(sameBasisFunctions(knotted, other));
                EXPECT_NE(mustMake(knotted).basis(other.knots[mid]), mustMake(other).basis(other.knots[mid]));
            }
        }
}

TEST(CurveFamilies, PointBasesSumToOne) {
    std::mt19937 rng(11);
    for (CurveType type : kAllTypes)
        for (bool closed : {false, true}) {
            const Curve c = mustMake(randomSpec(rng, type, 9, 3, closed));
            for (double t : samples(c, 113)) {
                const auto b = c.basis(t);
                double sum = 0.0;
                for (std::size_t i = 0; i < c.points().size(); ++i) sum += b[i];
                ASSERT_NEAR(sum, 1.0, 1e-13) << toString(type) << " t=" << t;
            }
        }
}

TEST(CurveFamilies, HermiteTangentBasesVanishAtEveryJoint) {
    // The lecture's columns: point columns sum to [0 0 0 1]^T, so translating both points
    // translates the curve; the tangent functions are zero at the joints, so tangents never move
    // the interpolated points.
    std::mt19937 rng(3);
    const Curve c = mustMake(randomSpec(rng, CurveType::Hermite, 5));
    const std::size_t n = c.points().size();
    for (std::size_t k = 0; k < n; ++k) {
        const auto b = c.basis(static_cast<double>(k));
        for (std::size_t i = n; i < 2 * n; ++i) EXPECT_NEAR(b[i], 0.0, 1e-15);
        EXPECT_NEAR(b[k], 1.0, 1e-15);
    }
    // And the derivative of the point bases sums to zero (translation leaves p' unchanged).
    const Curve moved = [&] {
        CurveSpec s = c.spec();
        for (auto& p : s.points) p += Vec2(12.5, -3.0);
        return mustMake(s);
    }();
    for (double t : samples(c, 50)) {
        const Vec2 d0 = c.derivative(t), d1 = moved.derivative(t);
        EXPECT_NEAR(d0.x, d1.x, 1e-10);
        EXPECT_NEAR(d0.y, d1.y, 1e-10);
    }
}

TEST(CurveFamilies, InterpolationProperties) {
    std::mt19937 rng(5);
    const double tol = 1e-12 * 100;
    for (bool closed : {false, true}) {
        const Curve cr = mustMake(randomSpec(rng, CurveType::CatmullRom, 8, 3, closed));
        for (std::size_t k = 0; k < cr.points().size(); ++k) {
            const Vec2 p = cr.point(static_cast<double>(k));
            EXPECT_NEAR(p.x, cr.points()[k].x, tol);
            EXPECT_NEAR(p.y, cr.points()[k].y, tol);
        }
    }
    // Catmull-Rom tangents are (p[k+1] - p[k-1]) / 2 at the inner points.
    const Curve cr = mustMake(randomSpec(rng, CurveType::CatmullRom, 6));
    for (std::size_t k = 1; k + 1 < cr.points().size(); ++k) {
        const Vec2 m = 0.5 * (cr.points()[k + 1] - cr.points()[k - 1]);
        EXPECT_NEAR(cr.derivative(double(k)).x, m.x, tol);
        EXPECT_NEAR(cr.derivative(double(k)).y, m.y, tol);
    }
    for (int d : {1, 2, 3, 5}) {
        const Curve bz = mustMake(randomSpec(rng, CurveType::Bezier, 4 * d + 1, d));
        for (std::size_t k = 0; k * d < bz.points().size(); ++k) {
            const Vec2 p = bz.point(static_cast<double>(k));
            EXPECT_NEAR(p.x, bz.points()[k * d].x, tol);
            EXPECT_NEAR(p.y, bz.points()[k * d].y, tol);
        }
    }
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs})
        for (int p : {1, 2, 3, 4, 7}) {
            const Curve b = mustMake(randomSpec(rng, type, 12, p));
            const Vec2 a = b.point(b.domain().t0), z = b.point(b.domain().t1);
            EXPECT_NEAR(a.x, b.points().front().x, tol);
            EXPECT_NEAR(a.y, b.points().front().y, tol);
            EXPECT_NEAR(z.x, b.points().back().x, tol);
            EXPECT_NEAR(z.y, b.points().back().y, tol);
        }
}

TEST(CurveFamilies, ClampedKnotsMatchTheLecture) {
    EXPECT_EQ(clampedKnots(4, 2), (std::vector<double>{0, 0, 0, 1, 2, 2, 2}));
    EXPECT_EQ(uniformKnots(4, 2), (std::vector<double>{0, 1, 2, 3, 4, 5, 6}));
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 2;
    s.knotKind = KnotKind::Uniform;
    s.points = {{0, 0}, {1, 1}, {2, 0}, {3, 1}};
    const Curve c = mustMake(s);
    EXPECT_EQ(c.domain(), (Interval{2, 4}));
    EXPECT_EQ(c.segmentCount(), 2u);
    // A uniform quadratic starts at the midpoint of its first two points: it misses the ends.
    EXPECT_NEAR(c.point(2).x, 0.5, 1e-15);
    EXPECT_NEAR(c.point(2).y, 0.5, 1e-15);
}

TEST(CurveFamilies, DerivativesMatchFiniteDifferences) {
    std::mt19937 rng(13);
    for (CurveType type : kAllTypes)
        for (bool closed : {false, true}) {
            const Curve c = mustMake(randomSpec(rng, type, 7, 3, closed));
            for (std::size_t k = 0; k < c.segmentCount(); ++k) {
                const Interval iv = c.segmentInterval(k);
                for (double f : {0.2, 0.5, 0.8}) {
                    const double t = iv.t0 + f * iv.length();
                    const double h = 1e-5 * iv.length();
                    const Vec2 d1 = (c.point(t + h) - c.point(t - h)) / (2 * h);
                    const Vec2 d2 = (c.point(t + h) - 2.0 * c.point(t) + c.point(t - h)) / (h * h);
                    const double s1 = 1e-6 * (1 + glm::length(d1)), s2 = 1e-3 * (1 + glm::length(d2));
                    EXPECT_NEAR(c.derivative(t).x, d1.x, s1) << toString(type);
                    EXPECT_NEAR(c.derivative(t).y, d1.y, s1) << toString(type);
                    EXPECT_NEAR(c.derivative(t, 2).x, d2.x, s2) << toString(type);
                    EXPECT_NEAR(c.derivative(t, 2).y, d2.y, s2) << toString(type);
                }
            }
        }
}

TEST(CurveFamilies, UniformCubicBSplineMatrixEqualsCoxDeBoor) {
    // The lecture: p(t) = [t^3 t^2 t 1] (1/6)[-1 3 -3 1; 3 -6 3 0; -3 0 3 0; 1 4 1 0] [p_{k-1}..p_{k+2}].
    std::mt19937 rng(17);
    CurveSpec s = randomSpec(rng, CurveType::BSpline, 10, 3);
    s.knotKind = KnotKind::Uniform;
    const Curve c = mustMake(s);
    const double M[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}};
    for (std::size_t seg = 0; seg < c.segmentCount(); ++seg)
        for (double u : {0.0, 0.25, 0.5, 0.9}) {
            const double T[4] = {u * u * u, u * u, u, 1};
            Vec2 p(0.0);
            for (int col = 0; col < 4; ++col) {
                double b = 0;
                for (int row = 0; row < 4; ++row) b += T[row] * M[row][col] / 6.0;
                p += b * s.points[seg + static_cast<std::size_t>(col)];
            }
            const double t = c.segmentInterval(seg).t0 + u;
            EXPECT_NEAR(c.point(t).x, p.x, 1e-12);
            EXPECT_NEAR(c.point(t).y, p.y, 1e-12);
            const auto ref = coxDeBoor(c.knots(), 3, t);
            Vec2 q(0.0);
            for (std::size_t i = 0; i < ref.size(); ++i) q += ref[i] * s.points[i];
            EXPECT_NEAR(q.x, p.x, 1e-12);
            EXPECT_NEAR(q.y, p.y, 1e-12);
        }
}

TEST(CurveFamilies, EveryDegreeAgainstTheDirectRecurrence) {
    std::mt19937 rng(19);
    for (int p : {0, 1, 2, 5, 8})
        for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform, KnotKind::Explicit}) {
            CurveSpec s = randomSpec(rng, CurveType::BSpline, 14, p);
            s.knotKind = kind;
            if (kind == KnotKind::Explicit) s.knots = testing::randomKnots(rng, s.points.size(), p);
            const Curve c = mustMake(s);
            for (double t : samples(c, 200)) {
                const auto ref = coxDeBoor(c.knots(), p, t);
                ASSERT_EQ(ref.size(), s.points.size());
                Vec2 q(0.0);
                double sum = 0;
                for (std::size_t i = 0; i < ref.size(); ++i) {
                    q += ref[i] * s.points[i];
                    sum += ref[i];
                    ASSERT_GE(ref[i], -1e-15);
                }
                ASSERT_NEAR(sum, 1.0, 1e-12);
                const auto b = c.basis(t);
                for (std::size_t i = 0; i < b.size(); ++i) ASSERT_NEAR(b[i], ref[i], 1e-12) << "p=" << p << " t=" << t;
                if (p == 0) continue;  // degree 0 jumps at knots; compare inside spans only below
                ASSERT_NEAR(c.point(t).x, q.x, 1e-10) << "p=" << p << " t=" << t;
                ASSERT_NEAR(c.point(t).y, q.y, 1e-10) << "p=" << p << " t=" << t;
            }
        }
}

TEST(CurveFamilies, DegreeZeroIsPiecewiseConstant) {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 0;
    s.knotKind = KnotKind::Uniform;
    s.points = {{0, 0}, {1, 2}, {3, 1}};
    const Curve c = mustMake(s);
    EXPECT_EQ(c.segmentCount(), 3u);
    EXPECT_EQ(c.point(0.5), Vec2(0, 0));
    EXPECT_EQ(c.point(1.5), Vec2(1, 2));
    EXPECT_EQ(c.point(3.0), Vec2(3, 1));
}

TEST(CurveFamilies, NurbsCircleHasConstantRadius) {
    // The standard 9-point circle: square corners with weight sqrt(2)/2, knots 0,0,0,1,1,2,2,3,3,4,4,4.
    CurveSpec s;
    s.type = CurveType::Nurbs;
    s.degree = 2;
    const double r = 250.0, w = std::sqrt(0.5);
    s.points = {{r, 0}, {r, r}, {0, r}, {-r, r}, {-r, 0}, {-r, -r}, {0, -r}, {r, -r}, {r, 0}};
    s.weights = {1, w, 1, w, 1, w, 1, w, 1};
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    const Curve c = mustMake(s);
    double worst = 0.0;
    for (double t : samples(c, 4000)) worst = std::max(worst, std::abs(glm::length(c.point(t)) - r));
    EXPECT_LT(worst / r, 1e-12);
    // Rational derivatives: the velocity is perpendicular to the radius, acceleration consistent
    // with curvature 1/r.
    for (double t : samples(c, 37)) {
        const Vec2 p = c.point(t), d1 = c.derivative(t), d2 = c.derivative(t, 2);
        EXPECT_NEAR(glm::dot(p, d1) / (r * glm::length(d1)), 0.0, 1e-12);
        const double kappa = cross(d1, d2) / std::pow(glm::length(d1), 3);
        EXPECT_NEAR(kappa * r, 1.0, 1e-9);
    }
}

TEST(CurveFamilies, HighDegreeBezierStaysAccurate) {
    // Degree 30 on the line x = t: de Casteljau reproduces linear precision exactly-ish, where
    // power-basis evaluation would lose ~1e-6.
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 30;
    for (int i = 0; i <= 30; ++i) s.points.push_back(Vec2(i / 30.0 * 1000.0, std::sin(i * 0.3) * 100.0));
    const Curve c = mustMake(s);
    for (double t : samples(c, 100)) EXPECT_NEAR(c.point(t).x, 1000.0 * t, 1e-10);
    const auto b = bernstein(30, 0.37);
    double sum = 0;
    for (double v : b) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-14);
}

TEST(CurveFamilies, MovingAControlChangesOnlyItsSupport) {
    std::mt19937 rng(23);
    for (CurveType type : kAllTypes)
        for (bool closed : {false, true}) {
            const CurveSpec spec = randomSpec(rng, type, 13, 3, closed);
            const Curve c = mustMake(spec);
            for (std::size_t i = 0; i < c.controlCount(); i += 2) {
                Curve moved = c;
                const std::size_t n = spec.points.size();
                const Vec2 old = i < n ? spec.points[i] : spec.tangents[i - n];
                ASSERT_TRUE(moved.moveControl(i, old + Vec2(40, -30)).ok());
                const auto segs = c.supportSegments(i);
                for (std::size_t k = 0; k < c.segmentCount(); ++k) {
                    const bool inSupport = std::find(segs.begin(), segs.end(), k) != segs.end();
                    const Interval iv = c.segmentInterval(k);
                    const double t = iv.t0 + 0.5 * iv.length();
                    const double delta = glm::length(moved.point(t) - c.point(t));
                    if (inSupport) EXPECT_GT(delta, 1e-9) << toString(type) << " control " << i << " seg " << k;
                    else EXPECT_EQ(delta, 0.0) << toString(type) << " control " << i << " seg " << k;
                }
            }
        }
}

TEST(CurveFamilies, SupportIntervalIsWhereMovingTheControlChangesTheCurve) {
    // Open curves: support(i) is the union of its support segments' intervals; outside it the
    // curve does not move, inside it does. Closed curves that wrap report the whole domain.
    std::mt19937 rng(24);
    for (CurveType type : kAllTypes) {
        const CurveSpec spec = randomSpec(rng, type, 11, 3, false);
        const Curve c = mustMake(spec);
        for (std::size_t i = 0; i < c.controlCount(); ++i) {
            const Interval sup = c.support(i);
            const auto segs = c.supportSegments(i);
            ASSERT_FALSE(segs.empty());
            EXPECT_EQ(sup.t0, c.segmentInterval(*std::min_element(segs.begin(), segs.end())).t0) << toString(type) << " " << i;
            EXPECT_EQ(sup.t1, c.segmentInterval(*std::max_element(segs.begin(), segs.end())).t1) << toString(type) << " " << i;
            Curve moved = c;
            const std::size_t n = spec.points.size();
            const Vec2 old = i < n ? spec.points[i] : spec.tangents[i - n];
            ASSERT_TRUE(moved.moveControl(i, old + Vec2(25, 35)).ok());
            for (int k = 0; k <= 200; ++k) {
                const double t = c.domain().t0 + c.domain().length() * k / 200.0;
                if (t < sup.t0 || t > sup.t1) {
                    EXPECT_EQ(moved.point(t), c.point(t)) << toString(type) << " control " << i << " t " << t;
                }
            }
            const double mid = 0.5 * (sup.t0 + sup.t1);
            if (type != CurveType::Polyline && type != CurveType::Hermite && type != CurveType::CatmullRom) {
                EXPECT_GT(glm::length(moved.point(mid) - c.point(mid)), 0.0) << toString(type) << " control " << i;
            }
        }
    }
    const Curve loop = mustMake(randomSpec(rng, CurveType::BSpline, 8, 3, true));
    EXPECT_EQ(loop.support(0), loop.domain()) << "the first control's support wraps round the seam";
}

TEST(CurveFamilies, ClosedCurvesMeetAtTheSeam) {
    std::mt19937 rng(29);
    for (CurveType type : kAllTypes) {
        const Curve c = mustMake(randomSpec(rng, type, 8, 3, true));
        const Vec2 a = c.point(c.domain().t0), b = c.point(c.domain().t1);
        EXPECT_NEAR(glm::length(a - b), 0.0, 1e-11) << toString(type);
        if (type == CurveType::BSpline || type == CurveType::Nurbs || type == CurveType::CatmullRom) {
            // Arriving at the seam (t1 from below) and leaving it (t0 from above): C1, and C2
            // for the cubic splines (Catmull-Rom is only C1 anywhere).
            const int orders = type == CurveType::CatmullRom ? 1 : 2;
            for (int order = 1; order <= orders; ++order) {
                const Vec2 l = c.derivativeSided(c.domain().t1, order, -1), r = c.derivativeSided(c.domain().t0, order, +1);
                EXPECT_NEAR(glm::length(l - r), 0.0, 1e-9 * (1.0 + glm::length(l))) << toString(type) << " order " << order;
            }
        }
    }
}

TEST(CurveFamilies, OutOfDomainIsClampedOrRefused) {
    std::mt19937 rng(31);
    const Curve c = mustMake(randomSpec(rng, CurveType::BSpline, 6));
    EXPECT_EQ(c.point(-5.0), c.point(c.domain().t0));
    EXPECT_EQ(c.point(1e9), c.point(c.domain().t1));
    EXPECT_TRUE(isFinite(c.point(std::nan(""))));
    const auto r = c.pointChecked(7.5);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "t = 7.5 is outside the domain [0, 3]");
    EXPECT_FALSE(c.pointChecked(std::nan("")).ok());
    EXPECT_TRUE(c.pointChecked(3.0).ok());
}

}  // namespace
}  // namespace curvedit::core
