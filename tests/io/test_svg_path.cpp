// SVG path data: every command, absolute and relative, implicit repeats, the compact number
// forms real files use, strict errors, and the exactness of the elliptical arc conversions.
#include "io/svg_path.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace curvedit::io {
namespace {

using core::Vec2;
using Kind = PathSegment::Kind;

std::vector<Subpath> parsed(const std::string& d) {
    auto r = parsePathData(d);
    EXPECT_TRUE(r.ok()) << d << ": " << (r.ok() ? "" : r.error().message);
    return r.ok() ? r.value() : std::vector<Subpath>{};
}

std::string errorOf(const std::string& d) {
    auto r = parsePathData(d);
    EXPECT_FALSE(r.ok()) << d;
    return r.ok() ? "" : r.error().message;
}

TEST(SvgPath, EveryAbsoluteCommand) {
    const auto p = parsed("M10 20 L30 40 H50 V60 C1 2 3 4 5 6 S7 8 9 10 Q11 12 13 14 T15 16 A5 6 30 1 0 25 16 Z");
    ASSERT_EQ(p.size(), 1u);
    const auto& s = p[0].segments;
    ASSERT_EQ(s.size(), 9u);  // 8 drawing commands and the closing line back to (10, 20)
    EXPECT_TRUE(p[0].closed);
    EXPECT_EQ(s[0].kind, Kind::Line);
    EXPECT_EQ(s[0].points[0], Vec2(10, 20));
    EXPECT_EQ(s[0].points[1], Vec2(30, 40));
    EXPECT_EQ(s[1].points[1], Vec2(50, 40));
    EXPECT_EQ(s[2].points[1], Vec2(50, 60));
    EXPECT_EQ(s[3].kind, Kind::Cubic);
    EXPECT_EQ(s[3].points[0], Vec2(50, 60));
    EXPECT_EQ(s[3].points[3], Vec2(5, 6));
    EXPECT_EQ(s[4].points[1], Vec2(7, 8));  // S reflects (3,4) about (5,6)
    EXPECT_EQ(s[5].kind, Kind::Quadratic);
    EXPECT_EQ(s[6].points[1], Vec2(15, 16));  // T reflects (11,12) about (13,14)
    EXPECT_EQ(s[7].kind, Kind::Arc);
    EXPECT_EQ(s[7].radii, Vec2(5, 6));
    EXPECT_EQ(s[7].rotationDegrees, 30);
    EXPECT_TRUE(s[7].largeArc);
    EXPECT_FALSE(s[7].sweep);
    EXPECT_EQ(s[8].points[1], Vec2(10, 20));
}

TEST(SvgPath, RelativeCommandsMatchTheirAbsoluteForms) {
    const auto a = parsed("M10 20 L30 40 H50 V60 C51 62 53 64 55 66 S57 68 59 70 Q61 72 63 74 T65 76 A5 6 30 0 1 75 76 Z");
    const auto r = parsed("m10 20 l20 20 h20 v20 c1 2 3 4 5 6 s2 2 4 4 q2 2 4 4 t2 2 a5 6 30 0 1 10 0 z");
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(r.size(), 1u);
    ASSERT_EQ(a[0].segments.size(), r[0].segments.size());
    for (std::size_t i = 0; i < a[0].segments.size(); ++i) {
        EXPECT_EQ(a[0].segments[i].kind, r[0].segments[i].kind) << i;
        for (int k = 0; k < 4; ++k) EXPECT_EQ(a[0].segments[i].points[k], r[0].segments[i].points[k]) << i << " " << k;
    }
}

TEST(SvgPath, ImplicitRepeatsAndCompactNumbers) {
    auto p = parsed("M0 0 10 0 10 10");  // after M: implicit L
    ASSERT_EQ(p.size(), 1u);
    ASSERT_EQ(p[0].segments.size(), 2u);
    EXPECT_EQ(p[0].segments[1].points[1], Vec2(10, 10));
    p = parsed("m1 1 10 0 0 10");  // after m: implicit l
    EXPECT_EQ(p[0].segments[1].points[1], Vec2(11, 11));
    EXPECT_CONTAINS(errorOf("M1.5.5-2-3e1,+4E-1"), "ends where a number of 'L' was expected");  // odd count
    EXPECT_TRUE(parsed("M 5 5").empty()) << "a lone moveto draws nothing";
    p = parsed("M1.5.5-2-3e1");
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].segments[0].points[0], Vec2(1.5, 0.5));
    EXPECT_EQ(p[0].segments[0].points[1], Vec2(-2, -30));
    p = parsed("M0,0a5,5 0 1010,0");  // flags without separators: large 1, sweep 0, then 10,0
    ASSERT_EQ(p[0].segments.size(), 1u);
    EXPECT_TRUE(p[0].segments[0].largeArc);
    EXPECT_FALSE(p[0].segments[0].sweep);
    EXPECT_EQ(p[0].segments[0].points[1], Vec2(10, 0));
    p = parsed("  M 0 0\n\tL 1 1 , 2 2  ");
    EXPECT_EQ(p[0].segments.size(), 2u);
    EXPECT_TRUE(parsed("").empty());
}

TEST(SvgPath, SeveralSubpathsAndWhatFollowsZ) {
    const auto p = parsed("M0 0 L10 0 L10 10 Z L20 20 M100 100 L110 100 M5 5");
    ASSERT_EQ(p.size(), 3u);
    EXPECT_TRUE(p[0].closed);
    EXPECT_EQ(p[0].segments.back().points[1], Vec2(0, 0));  // the closing line
    EXPECT_FALSE(p[1].closed);
    EXPECT_EQ(p[1].segments[0].points[0], Vec2(0, 0)) << "after Z the pen is back at the start";
    EXPECT_EQ(p[2].segments[0].points[0], Vec2(100, 100));
    // Z at the start point needs no closing line.
    const auto q = parsed("M0 0 L10 0 L0 0 Z");
    EXPECT_EQ(q[0].segments.size(), 2u);
    EXPECT_TRUE(q[0].closed);
}

TEST(SvgPath, ReflectionOnlyAfterTheSameFamily) {
    auto p = parsed("M0 0 L10 10 S20 0 30 0");  // S after L: the first control is the pen
    EXPECT_EQ(p[0].segments[1].points[1], Vec2(10, 10));
    p = parsed("M0 0 C0 10 10 10 10 0 T20 0");  // T after C: the control is the pen
    EXPECT_EQ(p[0].segments[1].points[1], Vec2(10, 0));
}

TEST(SvgPath, StrictErrorsWithOffsets) {
    EXPECT_CONTAINS(errorOf("L 10 10"), "path data at offset 0: path data must start with a moveto");
    EXPECT_CONTAINS(errorOf("M 10"), "ends where a number of 'M' was expected");
    EXPECT_CONTAINS(errorOf("M 0 0 L 1 x"), "path data at offset 10: expected a number after 'L', found 'x'");
    EXPECT_CONTAINS(errorOf("M 1e999 0"), "the number 1e999 is malformed or out of range");
    EXPECT_CONTAINS(errorOf("M 0 0 X 1"), "unexpected 'X'");
    EXPECT_CONTAINS(errorOf("M 0 0 L 1 1 Z 5"), "a number without a command");
    EXPECT_CONTAINS(errorOf("M 0 0 A 1 1 0 2 0 5 5"), "expected an arc flag, 0 or 1");
    EXPECT_CONTAINS(errorOf("M 0 0 L 1 1,"), "expected a number after ','");
    EXPECT_CONTAINS(errorOf("M 0 0 \x01"), "unexpected '\\x01'");
    auto r = parsePathData("M0 0 L1 1 2 2 3 3", 2);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "more than 2 path segments");
}

PathSegment arc(Vec2 from, Vec2 radii, double rotation, bool large, bool sweep, Vec2 to) {
    PathSegment s;
    s.kind = Kind::Arc;
    s.points[0] = from;
    s.points[1] = to;
    s.radii = radii;
    s.rotationDegrees = rotation;
    s.largeArc = large;
    s.sweep = sweep;
    return s;
}

TEST(SvgArc, HalfCircleSidesFollowTheSweepFlag) {
    // From (0,0) to (20,0) with radius 10: the centre is (10,0). In SVG's y-down frame sweep=1
    // runs through increasing angles: pi to 2pi, so via (10,-10).
    for (const bool sweep : {true, false}) {
        const auto pieces = arcToRationalQuadratics(arc({0, 0}, {10, 10}, 0, false, sweep, {20, 0}));
        ASSERT_EQ(pieces.size(), 2u);
        const Vec2 mid = pieces[0].points.back();
        EXPECT_NEAR(mid.x, 10.0, 1e-12);
        EXPECT_NEAR(mid.y, sweep ? -10.0 : 10.0, 1e-12);
    }
}

TEST(SvgArc, RationalQuadraticsAreExactlyOnTheRotatedEllipse) {
    // End points taken on a known ellipse: centre (50, 40), radii 30 and 10, rotated 25 degrees.
    const Vec2 centre{50, 40};
    const double rx = 30, ry = 10, phi = 25 * M_PI / 180, c = std::cos(phi), s = std::sin(phi);
    const auto on = [&](double a) { return centre + rx * std::cos(a) * Vec2(c, s) + ry * std::sin(a) * Vec2(-s, c); };
    // (large 0, sweep 1) runs 0.3 -> 2.5; (large 1, sweep 0) the rest of the same ellipse.
    for (const auto& [large, sweep] : {std::pair{false, true}, std::pair{true, false}}) {
        const auto pieces = arcToRationalQuadratics(arc(on(0.3), {rx, ry}, 25, large, sweep, on(2.5)));
        ASSERT_EQ(pieces.size(), large ? 3u : 2u);
        EXPECT_EQ(pieces.front().points.front(), on(0.3));
        EXPECT_EQ(pieces.back().points.back(), on(2.5));
        for (const auto& piece : pieces) {
            EXPECT_TRUE(piece.rational());
            for (int i = 0; i <= 20; ++i) {
                const Vec2 d = core::evaluate(piece, i / 20.0) - centre;
                const Vec2 local{c * d.x + s * d.y, -s * d.x + c * d.y};
                EXPECT_NEAR(local.x * local.x / (rx * rx) + local.y * local.y / (ry * ry), 1.0, 1e-12);
            }
        }
        // Which side: the small arc passes angle 1.4, the large one angle 1.4 + pi.
        const Vec2 mid = core::evaluate(pieces[large ? 1 : 0], large ? 0.5 : 1.0);
        EXPECT_NEAR(glm::length(mid - on(large ? 1.4 + M_PI : 1.4)), 0.0, 1e-9);
    }
}

TEST(SvgArc, RadiiTooSmallAreScaledUp) {
    const auto pieces = arcToRationalQuadratics(arc({0, 0}, {1, 1}, 0, false, true, {20, 0}));
    for (const auto& piece : pieces)
        for (int i = 0; i <= 10; ++i) EXPECT_NEAR(glm::length(core::evaluate(piece, i / 10.0) - Vec2(10, 0)), 10.0, 1e-12);
}

TEST(SvgArc, DegenerateArcs) {
    EXPECT_TRUE(arcToRationalQuadratics(arc({5, 5}, {3, 3}, 0, false, true, {5, 5})).empty());
    const auto line = arcToRationalQuadratics(arc({0, 0}, {0, 3}, 0, false, true, {5, 5}));
    ASSERT_EQ(line.size(), 1u);
    EXPECT_EQ(line[0].degree(), 1);
    EXPECT_EQ(arcToCubics(arc({0, 0}, {3, 0}, 0, false, true, {5, 5}), 0.01).size(), 1u);
}

TEST(SvgArc, ExtremeRadiiGiveFinitePieces) {
    // Squaring radii of 1e-300 or 1e300 underflows or overflows (the fuzzer found the NaN that
    // followed); the scaled formulas give the same arcs, or the straight line SVG prescribes.
    for (const auto& a : {arc({0, 0}, {1e-300, 1e-300}, 0, true, true, {20, 20}), arc({1e300, 0}, {1e300, 1e300}, 90, false, false, {-1e300, 1e300}),
                          arc({0, 0}, {1e300, 1e-300}, 30, true, false, {1, 1})}) {
        for (const auto& pieces : {arcToRationalQuadratics(a), arcToCubics(a, 0.01)}) {
            ASSERT_FALSE(pieces.empty());
            EXPECT_EQ(pieces.front().points.front(), a.points[0]);
            EXPECT_EQ(pieces.back().points.back(), a.points[1]);
            for (const auto& piece : pieces)
                for (const Vec2 p : piece.points) EXPECT_TRUE(core::isFinite(p)) << p.x << " " << p.y;
        }
    }
    // Tiny radii scale up to the half chord: a half circle of radius |(20,20)|/2.
    const auto tiny = arcToRationalQuadratics(arc({0, 0}, {1e-300, 1e-300}, 0, false, true, {20, 20}));
    for (const auto& piece : tiny)
        for (int i = 0; i <= 10; ++i) EXPECT_NEAR(glm::length(core::evaluate(piece, i / 10.0) - Vec2(10, 10)), std::sqrt(200.0), 1e-12);
}

TEST(SvgArc, CubicsStayWithinTheTolerance) {
    // Three quarters of the circle of radius 100 around the origin, the long way round.
    const PathSegment full = arc({100, 0}, {100, 100}, 0, true, true, {0, -100});
    std::size_t previous = 0;
    for (const double tolerance : {1e-1, 1e-3, 1e-5, 1e-7}) {
        const auto pieces = arcToCubics(full, tolerance);
        EXPECT_GE(pieces.size(), previous);
        previous = pieces.size();
        EXPECT_NEAR(glm::length(core::evaluate(pieces.front(), 0.0) - Vec2(100, 0)), 0.0, 1e-12);
        double worst = 0;
        for (const auto& piece : pieces)
            for (int i = 0; i <= 50; ++i) worst = std::max(worst, std::abs(glm::length(core::evaluate(piece, i / 50.0)) - 100.0));
        EXPECT_LE(worst, tolerance) << tolerance;
        EXPECT_GT(worst, tolerance / 1000) << "suspiciously many pieces at " << tolerance;
    }
}

}  // namespace
}  // namespace curvedit::io
