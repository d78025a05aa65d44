// NURBS are exact under perspective: the projected curve equals the projection of the curve.
#include "core/projective.h"
#include "curve_fixtures.h"

#include <gtest/gtest.h>

namespace curvedit::core {
namespace {
using testing::mustMake;
using testing::randomSpec;

Homography frame() {
    const Vec2 corners[4] = {{-150, -120}, {180, -90}, {120, 110}, {-90, 160}};
    auto H = homographyFromSquare(corners);
    EXPECT_TRUE(H.ok());
    return *H;
}

TEST(Projective, FrameMapsTheUnitSquareCorners) {
    const Vec2 corners[4] = {{10, 20}, {300, 0}, {280, 250}, {30, 200}};
    const auto H = homographyFromSquare(corners);
    ASSERT_TRUE(H.ok());
    const Vec2 square[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(glm::length(H->apply(square[i]) - corners[i]), 0.0, 1e-10);
    const Vec2 bad[4] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}};
    EXPECT_FALSE(homographyFromSquare(bad).ok());
}

TEST(Projective, ConvexQuadsAreTheImagesOfARectangle) {
    const Vec2 square[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const Vec2 clockwise[4] = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    const Vec2 trapezoid[4] = {{0, 0}, {4, 0}, {3, 2}, {1, 2}};
    const Vec2 bowtie[4] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    const Vec2 reflex[4] = {{0, 0}, {4, 0}, {1, 1}, {0, 4}};
    const Vec2 straight[4] = {{0, 0}, {1, 0}, {2, 0}, {1, 1}};
    const Vec2 doubled[4] = {{0, 0}, {0, 0}, {1, 1}, {0, 1}};
    EXPECT_TRUE(isConvexQuad(square));
    EXPECT_TRUE(isConvexQuad(clockwise)) << "either orientation";
    EXPECT_TRUE(isConvexQuad(trapezoid));
    EXPECT_FALSE(isConvexQuad(bowtie)) << "self-intersecting";
    EXPECT_FALSE(isConvexQuad(reflex)) << "a corner turned inwards";
    EXPECT_FALSE(isConvexQuad(straight)) << "three in a line";
    EXPECT_FALSE(isConvexQuad(doubled)) << "two corners on one point";
    // A convex image keeps W > 0 over the whole square; a folded one does not.
    auto folded = homographyFromSquare(reflex);
    if (folded) {
        bool negative = false;
        for (int i = 0; i <= 10; ++i)
            for (int j = 0; j <= 10; ++j) negative |= folded->w({i / 10.0, j / 10.0}) <= 0.0;
        EXPECT_TRUE(negative);
    }
}

TEST(Projective, ProjectedCurveIsTheProjectionOfTheCurve) {
    std::mt19937 rng(53);
    // Map document points into the unit square's neighbourhood first so W stays positive.
    Homography H = frame();
    for (CurveType type : {CurveType::Polyline, CurveType::Hermite, CurveType::Bezier, CurveType::CatmullRom,
                           CurveType::BSpline, CurveType::Nurbs})
        for (bool closed : {false, true}) {
            CurveSpec spec = randomSpec(rng, type, 8, 3, closed);
            for (auto& p : spec.points) p = p / 200.0 + Vec2(0.5);  // controls within [0,1]^2
            for (auto& t : spec.tangents) t /= 200.0;
            const Curve c = mustMake(spec);
            const auto projected = projectCurve(c, H);
            ASSERT_TRUE(projected.ok()) << projected.error().message;
            const Curve q = mustMake(*projected);
            ASSERT_EQ(q.domain(), c.domain()) << toString(type);
            for (int i = 0; i <= 200; ++i) {
                const double t = c.domain().t0 + c.domain().length() * i / 200.0;
                EXPECT_NEAR(glm::length(q.point(t) - H.apply(c.point(t))), 0.0, 1e-9) << toString(type) << " t=" << t;
            }
        }
}

TEST(Projective, PolynomialCurvesAreNotPerspectiveInvariant) {
    // The contrast the lecture draws: mapping only the controls of a polynomial B-spline (keeping
    // it polynomial) misses the true image, while the NURBS image is exact.
    std::mt19937 rng(59);
    CurveSpec spec = randomSpec(rng, CurveType::BSpline, 7, 3);
    for (auto& p : spec.points) p = p / 200.0 + Vec2(0.5);
    const Curve c = mustMake(spec);
    const Homography H = frame();
    CurveSpec naive = spec;
    for (auto& p : naive.points) p = H.apply(p);
    const Curve wrong = mustMake(naive);
    double worst = 0.0;
    for (int i = 0; i <= 100; ++i) {
        const double t = c.domain().t0 + c.domain().length() * i / 100.0;
        worst = std::max(worst, glm::length(wrong.point(t) - H.apply(c.point(t))));
    }
    EXPECT_GT(worst, 1.0);
}

// Projecting the points and keeping the weights is the exact image for an affine map only.
TEST(Projective, KeepingTheWeightsIsExactOnlyForAffineMaps) {
    std::mt19937 rng(61);
    CurveSpec spec = randomSpec(rng, CurveType::Nurbs, 7, 3);
    for (auto& p : spec.points) p = p / 200.0 + Vec2(0.5);
    const Curve c = mustMake(spec);
    Homography affine;
    affine.h[0][0] = 120.0, affine.h[0][1] = 30.0, affine.h[0][2] = -40.0;
    affine.h[1][0] = -20.0, affine.h[1][1] = 90.0, affine.h[1][2] = 15.0;
    auto worst = [&](const Homography& H) {
        const auto kept = projectPointsKeepingWeights(c, H);
        EXPECT_TRUE(kept.ok());
        const Curve q = mustMake(*kept);
        EXPECT_EQ(q.spec().weights, spec.weights) << "the weights are the curve's";
        double most = 0.0;
        for (int i = 0; i <= 100; ++i) {
            const double t = c.domain().t0 + c.domain().length() * i / 100.0;
            most = std::max(most, glm::length(q.point(t) - H.apply(c.point(t))));
        }
        return most;
    };
    EXPECT_LT(worst(affine), 1e-9);
    EXPECT_GT(worst(frame()), 1.0);
}

TEST(Projective, RefusesControlsBeyondTheHorizon) {
    Homography H;
    H.h[2][0] = 1.0;  // W = x + 1: the horizon is the line x = -1
    CurveSpec spec;
    spec.type = CurveType::Polyline;
    spec.points = {{0, 0}, {-3, 1}};
    const auto r = projectCurve(mustMake(spec), H);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "points[1] = (-3, 1) lies on or beyond the horizon of the perspective map (w = -2)");
}

}  // namespace
}  // namespace curvedit::core
