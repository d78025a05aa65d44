// Segments in the lecture's matrix form: T(u) M P is the curve's own segment for every cubic
// family, B-spline segments have M_S exactly where their knots are equally spaced, the rows
// are named after the controls, and conversion gives the segment's exact Bézier controls.
#include "core/segment_geometry.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <random>

namespace curvedit::core {
namespace {

using testing::mustMake;

// T(u) M P against the curve at the segment's own parameter, for u in [0, 1].
void expectSameSegment(const Curve& c, std::size_t k, const SegmentGeometry& g) {
    const Interval iv = c.segmentInterval(k);
    EXPECT_EQ(g.interval, iv);
    for (int s = 0; s <= 8; ++s) {
        const double u = s / 8.0;
        const Vec2 want = c.point(iv.t0 + u * (iv.t1 - iv.t0));
        const Vec2 got = evaluateCubic(g.basis, g.controls, u);
        EXPECT_LT(glm::length(got - want), 1e-9 * (1.0 + glm::length(want))) << "segment " << k << ", u = " << u;
    }
}

TEST(SegmentGeometry, EveryCubicFamilysSegmentIsTMPOfItsOwnControls) {
    std::mt19937 rng(21);
    for (CurveType type : {CurveType::Bezier, CurveType::Hermite, CurveType::CatmullRom}) {
        for (bool closed : {false, true}) {
            const Curve c = mustMake(testing::randomSpec(rng, type, 10, 3, closed));
            for (std::size_t k = 0; k < c.segmentCount(); ++k) {
                auto g = segmentGeometry(c, k);
                ASSERT_TRUE(g.ok()) << g.error().message;
                expectSameSegment(c, k, *g);
            }
        }
    }
    CurveSpec uniform = testing::randomSpec(rng, CurveType::BSpline, 9, 3);
    uniform.knotKind = KnotKind::Uniform;
    for (bool closed : {false, true}) {
        uniform.closed = closed;
        const Curve c = mustMake(uniform);
        for (std::size_t k = 0; k < c.segmentCount(); ++k) {
            auto g = segmentGeometry(c, k);
            ASSERT_TRUE(g.ok()) << g.error().message;
            EXPECT_EQ(g->basis, CubicBasis::UniformBSpline);
            expectSameSegment(c, k, *g);
        }
    }
}

TEST(SegmentGeometry, AClampedBSplineHasMSOnlyWhereItsKnotsAreEquallySpaced) {
    std::mt19937 rng(22);
    // 8 points: 0,0,0,0,1,2,3,4,5,5,5,5. Only span 5 = [2, 3] has six equally spaced knots
    // around it (u_3 .. u_8 = 0 .. 5); the others see the repeated ends.
    const Curve c = mustMake(testing::randomSpec(rng, CurveType::BSpline, 8, 3));
    ASSERT_EQ(c.segmentCount(), 5u);
    for (std::size_t k = 0; k < 5; ++k) {
        auto g = segmentGeometry(c, k);
        EXPECT_EQ(g.ok(), k == 2) << "segment " << k;
        if (g) {
            expectSameSegment(c, k, *g);
            EXPECT_EQ(g->names, (std::array<std::string, 4>{"P2", "P3", "P4", "P5"}));
        } else {
            EXPECT_NE(g.error().message.find("not equally spaced"), std::string::npos) << g.error().message;
        }
    }
    // Any knot spacing, as long as it is even: u = (t - u_j) / h.
    CurveSpec wide = testing::randomSpec(rng, CurveType::BSpline, 6, 3);
    wide.knotKind = KnotKind::Explicit;
    wide.knots = {0, 2.5, 5, 7.5, 10, 12.5, 15, 17.5, 20, 22.5};
    const Curve w = mustMake(wide);
    for (std::size_t k = 0; k < w.segmentCount(); ++k) {
        auto g = segmentGeometry(w, k);
        ASSERT_TRUE(g.ok()) << g.error().message;
        expectSameSegment(w, k, *g);
    }
}

TEST(SegmentGeometry, RowsAreNamedAfterTheControlsAndPhantoms) {
    std::mt19937 rng(23);
    const Curve cr = mustMake(testing::randomSpec(rng, CurveType::CatmullRom, 4));
    auto first = segmentGeometry(cr, 0);
    ASSERT_TRUE(first.ok());
    EXPECT_EQ(first->names, (std::array<std::string, 4>{"P-1 = 2P0-P1", "P0", "P1", "P2"}));
    auto last = segmentGeometry(cr, 2);
    ASSERT_TRUE(last.ok());
    EXPECT_EQ(last->names[3], "P4 = 2P3-P2");
    CurveSpec zero = cr.spec();
    zero.endTangents = EndTangents::Zero;
    auto flat = segmentGeometry(mustMake(zero), 0);
    ASSERT_TRUE(flat.ok());
    EXPECT_EQ(flat->names[0], "P-1 = P1") << "a zero end tangent";
    EXPECT_EQ(flat->controls[0], zero.points[1]);
    CurveSpec ring = testing::randomSpec(rng, CurveType::CatmullRom, 5, 3, true);
    auto wrapped = segmentGeometry(mustMake(ring), 4);
    ASSERT_TRUE(wrapped.ok());
    EXPECT_EQ(wrapped->names, (std::array<std::string, 4>{"P3", "P4", "P0", "P1"}));
    CurveSpec loop = testing::randomSpec(rng, CurveType::BSpline, 6, 3, true);
    auto seam = segmentGeometry(mustMake(loop), 5);
    ASSERT_TRUE(seam.ok()) << seam.error().message;
    EXPECT_EQ(seam->names, (std::array<std::string, 4>{"P5", "P0", "P1", "P2"}));
    const Curve h = mustMake(testing::randomSpec(rng, CurveType::Hermite, 3, 3, true));
    auto wrap = segmentGeometry(h, 2);
    ASSERT_TRUE(wrap.ok());
    EXPECT_EQ(wrap->names, (std::array<std::string, 4>{"P2", "P0", "m2", "m0"}));
}

TEST(SegmentGeometry, ConvertedToBezierTheControlsAreTheSegmentsOwn) {
    std::mt19937 rng(24);
    for (CurveType type : {CurveType::Hermite, CurveType::CatmullRom}) {
        const Curve c = mustMake(testing::randomSpec(rng, type, 6));
        for (std::size_t k = 0; k < c.segmentCount(); ++k) {
            auto g = segmentGeometry(c, k);
            ASSERT_TRUE(g.ok());
            const Controls4 b = convertControls(g->controls, g->basis, CubicBasis::Bezier);
            const BezierSegment own = c.bezierSegment(k);
            for (int r = 0; r < 4; ++r) EXPECT_LT(glm::length(b[r] - own.points[static_cast<std::size_t>(r)]), 1e-9);
        }
    }
}

TEST(SegmentGeometry, SegmentsWithoutA4x4FormSayWhy) {
    std::mt19937 rng(25);
    auto why = [&](CurveSpec spec, std::size_t k = 0) {
        auto g = segmentGeometry(mustMake(std::move(spec)), k);
        return g ? std::string() : g.error().message;
    };
    EXPECT_NE(why(testing::randomSpec(rng, CurveType::Bezier, 5, 4)).find("degree 4 has a 5x5 Bernstein matrix"), std::string::npos);
    EXPECT_NE(why(testing::randomSpec(rng, CurveType::BSpline, 7, 2)).find("degree 2 is no cubic"), std::string::npos);
    EXPECT_NE(why(testing::randomSpec(rng, CurveType::Nurbs, 7, 3)).find("rational"), std::string::npos);
    EXPECT_NE(why(testing::randomSpec(rng, CurveType::Polyline, 4, 1)).find("2x2"), std::string::npos);
    EXPECT_NE(why(testing::randomSpec(rng, CurveType::Hermite, 3), 5).find("does not exist"), std::string::npos);
    // A NURBS: rational where its segment's own four weights differ, a B-spline segment where
    // they are equal (8 uniform points: segment k has controls k .. k+3).
    CurveSpec heavyEnd = testing::randomSpec(rng, CurveType::Nurbs, 8, 3);
    heavyEnd.knotKind = KnotKind::Uniform;
    heavyEnd.weights = {1, 1, 1, 1, 1, 1, 1, 5};
    const Curve heavy = mustMake(heavyEnd);
    for (std::size_t k = 0; k < heavy.segmentCount(); ++k) {
        auto g = segmentGeometry(heavy, k);
        EXPECT_EQ(g.ok(), k + 3 < 7) << "segment " << k;
        if (g) expectSameSegment(heavy, k, *g);
        else EXPECT_NE(g.error().message.find("weights differ"), std::string::npos);
    }
    // The spacing is named in full, six knots and five steps: the odd one may be the span's own.
    CurveSpec dragged = testing::randomSpec(rng, CurveType::BSpline, 8, 3);
    dragged.knotKind = KnotKind::Explicit;
    dragged.knots = {0, 1, 2, 3, 4.16, 5, 6, 7, 8, 9, 10, 11};
    EXPECT_NE(why(dragged, 1).find("u_2 .. u_7 = 2, 3, 4.16, 5, 6, 7 are not equally spaced (steps 1, 1.16,"), std::string::npos)
        << why(dragged, 1);
    // Far from 0, spacing to the knots' rounding.
    CurveSpec far = testing::randomSpec(rng, CurveType::BSpline, 6, 3);
    far.knotKind = KnotKind::Explicit;
    for (int i = 0; i < 10; ++i) far.knots.push_back(100000.0 + 0.1 * i);
    EXPECT_EQ(why(far, 1), "");
    CurveSpec equal = testing::randomSpec(rng, CurveType::Nurbs, 8, 3);
    equal.knotKind = KnotKind::Uniform;
    std::fill(equal.weights.begin(), equal.weights.end(), 2.0);
    EXPECT_EQ(why(equal), "") << "equal weights: a B-spline";
}

}  // namespace
}  // namespace curvedit::core
