// Affine invariance for every family: the curve of the transformed controls is the transformed
// curve, point by point and derivative by derivative; and the refusals.
#include "core/transform.h"

#include "core/shape_test_support.h"

#include <glm/gtc/constants.hpp>

namespace curvedit::core {
namespace {

using namespace curvedit::core::testing;

Affine2 randomAffine(std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-3.0, 3.0);
    Affine2 a;
    a.linear = glm::dmat2(d(rng), d(rng), d(rng), d(rng));
    a.offset = Vec2(d(rng) * 50, d(rng) * 50);
    return a;
}

std::vector<CurveSpec> everyFamily(std::mt19937& rng) {
    std::vector<CurveSpec> out;
    for (bool closed : {false, true}) {
        out.push_back(randomSpec(rng, CurveType::Polyline, 6, 1, closed));
        out.push_back(randomSpec(rng, CurveType::Hermite, 5, 3, closed));
        out.push_back(randomSpec(rng, CurveType::CatmullRom, 6, 3, closed));
        for (int d : {1, 2, 3, 6}) out.push_back(randomSpec(rng, CurveType::Bezier, 3 * d + 1, d, closed));
        for (int p : {0, 1, 2, 3, 5}) {
            if (closed && p == 0) continue;
            out.push_back(randomSpec(rng, CurveType::BSpline, 9, p, closed));
            out.push_back(randomSpec(rng, CurveType::Nurbs, 9, p, closed));
        }
    }
    CurveSpec zero = randomSpec(rng, CurveType::CatmullRom, 5);
    zero.endTangents = EndTangents::Zero;
    out.push_back(zero);
    CurveSpec explicitKnots = randomSpec(rng, CurveType::Nurbs, 8, 3);
    explicitKnots.knotKind = KnotKind::Explicit;
    explicitKnots.knots = randomKnots(rng, 8, 3);
    out.push_back(explicitKnots);
    return out;
}

TEST(Transform, TransformedControlsGiveTheTransformedCurve) {
    std::mt19937 rng(301);
    for (const CurveSpec& s : everyFamily(rng)) {
        const Curve c = mustMake(s);
        const Affine2 a = randomAffine(rng);
        Result<Curve> image = transformCurve(c, a);
        ASSERT_TRUE(image.ok()) << image.error().message;
        EXPECT_EQ(image->domain(), c.domain());
        double worst = 0.0, worstDerivative = 0.0, speed = 1.0;
        const Interval d = c.domain();
        for (int i = 0; i < 1000; ++i) {
            const double t = d.t0 + d.length() * i / 999.0;
            worst = std::max(worst, glm::length(image->point(t) - a.apply(c.point(t))));
            const Vec2 dv = a.applyToVector(c.derivative(t));
            speed = std::max(speed, glm::length(dv));
            worstDerivative = std::max(worstDerivative, glm::length(image->derivative(t) - dv));
        }
        // Relative to the size of the image's controls (the map scales by up to ~4).
        EXPECT_LT(worst / scaleOf(image->points()), 1e-12)
            << toString(s.type) << " degree " << s.degree << (s.closed ? " closed" : "");
        EXPECT_LT(worstDerivative / speed, 1e-11) << toString(s.type) << " degree " << s.degree;
    }
}

TEST(Transform, RigidMotionsAndComposition) {
    const double pi = glm::pi<double>();
    const Affine2 r = Affine2::rotation(pi / 2, Vec2(1.0, 1.0));
    const Vec2 p = r.apply(Vec2(2.0, 1.0));  // (1,0) from the centre turns to (0,1)
    EXPECT_NEAR(p.x, 1.0, 1e-15);
    EXPECT_NEAR(p.y, 2.0, 1e-15);
    const Affine2 s = Affine2::scaling(Vec2(2.0, -1.0), Vec2(1.0, 0.0));
    const Vec2 q = s.apply(Vec2(3.0, 4.0));
    EXPECT_NEAR(q.x, 5.0, 1e-15);
    EXPECT_NEAR(q.y, -4.0, 1e-15);
    const Affine2 both = compose(Affine2::translation(Vec2(10, 0)), s);
    const Vec2 b = both.apply(Vec2(3.0, 4.0));
    EXPECT_NEAR(b.x, 15.0, 1e-15);
    EXPECT_NEAR(b.y, -4.0, 1e-15);
}

TEST(Transform, HermiteTangentsGetOnlyTheLinearPart) {
    CurveSpec s;
    s.type = CurveType::Hermite;
    s.points = {Vec2(0, 0), Vec2(1, 0)};
    s.tangents = {Vec2(1, 1), Vec2(1, -1)};
    Result<CurveSpec> r = transformSpec(s, Affine2::translation(Vec2(5, 7)));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->tangents, s.tangents);
    EXPECT_EQ(r->points, (std::vector<Vec2>{Vec2(5, 7), Vec2(6, 7)}));
}

TEST(Transform, FromAHomogeneousMatrix) {
    glm::dmat3 m(1.0);
    m[0][0] = 2.0;  // x' = 2x + 3
    m[2][0] = 3.0;
    m[2][1] = -1.0;  // y' = y - 1
    Result<Affine2> a = affineFromMatrix(m);
    ASSERT_TRUE(a.ok());
    const Vec2 p = a->apply(Vec2(1.0, 1.0));
    EXPECT_EQ(p, Vec2(5.0, 0.0));
    EXPECT_EQ(p, Vec2(m * glm::dvec3(1.0, 1.0, 1.0)));
}

TEST(TransformErrors, PerspectiveMatrixIsRefused) {
    glm::dmat3 m(1.0);
    m[0][2] = 0.1;  // last row (0.1, 0, 1)
    Result<Affine2> a = affineFromMatrix(m);
    ASSERT_FALSE(a.ok());
    EXPECT_NE(a.error().message.find("not (0, 0, 1)"), std::string::npos) << a.error().message;
}

TEST(TransformErrors, NonFiniteMatrixIsRefused) {
    glm::dmat3 m(1.0);
    m[1][0] = std::nan("");
    EXPECT_FALSE(affineFromMatrix(m).ok());
    Affine2 a;
    a.offset.x = INFINITY;
    CurveSpec s;
    s.points = {Vec2(0, 0)};
    EXPECT_FALSE(transformSpec(s, a).ok());
}

TEST(TransformErrors, OverflowingImageNamesTheControl) {
    CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {Vec2(0, 0), Vec2(1e308, 0)};
    Result<CurveSpec> r = transformSpec(s, Affine2::scaling(Vec2(10.0, 1.0)));
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("points[1]"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace curvedit::core
