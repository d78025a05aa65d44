// Continuity classes at joints: C2 for cubic B-splines, C1 for Catmull-Rom, Hermite and mirrored
// Bézier joints, the lecture's G1-not-C1 and C1-not-G1 cases, corners, gaps, knot multiplicity,
// closed seams, and invariance under scaling of the drawing.
#include "core/continuity.h"

#include "analysis_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace curvedit::core {
namespace {
using testing::bezierSpec;
using testing::mustMake;
using testing::randomPoints;
using testing::randomSpec;

std::vector<JointContinuity> analyze(const CurveSpec& s) { return analyzeContinuity(mustMake(s)); }

// Two cubic Bézier segments q0..q6 meeting at q3.
CurveSpec twoCubics(std::mt19937& rng) { return bezierSpec(randomPoints(rng, 7), 3); }

CurveSpec scaled(CurveSpec s, double f) {
    for (Vec2& p : s.points) p *= f;
    for (Vec2& v : s.tangents) v *= f;
    return s;
}

TEST(Continuity, CubicBSplineJointsAreC2) {
    std::mt19937 rng(71);
    for (KnotKind kind : {KnotKind::Uniform, KnotKind::Clamped}) {
        CurveSpec s = randomSpec(rng, CurveType::BSpline, 9, 3);
        s.knotKind = kind;
        const auto joints = analyze(s);
        ASSERT_FALSE(joints.empty());
        for (const JointContinuity& j : joints) {
            EXPECT_TRUE(j.c2 && j.g1) << describeContinuity(j);
            EXPECT_EQ(continuityLabel(j), "C2");
            EXPECT_FALSE(j.seam);
        }
    }
    // Closed: the seam is reported and is C2 too.
    const auto closed = analyze(randomSpec(rng, CurveType::BSpline, 7, 3, true));
    ASSERT_FALSE(closed.empty());
    EXPECT_TRUE(closed.back().seam);
    for (const JointContinuity& j : closed) EXPECT_EQ(continuityLabel(j), "C2") << describeContinuity(j);
}

TEST(Continuity, KnotMultiplicityLowersTheClass) {
    std::mt19937 rng(72);
    CurveSpec s = randomSpec(rng, CurveType::BSpline, 8, 3);
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 0, 1, 2, 2, 3, 4, 4, 4, 4};  // double knot at 2
    auto j = analyze(s);
    ASSERT_EQ(j.size(), 3u);
    EXPECT_EQ(continuityLabel(j[0]), "C2");
    EXPECT_EQ(j[1].t, 2.0);
    EXPECT_TRUE(j[1].c1);
    EXPECT_FALSE(j[1].c2);
    EXPECT_EQ(continuityLabel(j[1]), "C1");
    s.knots = {0, 0, 0, 0, 1, 2, 2, 2, 3, 3, 3, 3};  // triple knot at 2: the curve goes through a control
    j = analyze(s);
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(continuityLabel(j[1]), "C0");
    // Degree 1 with a double inner knot: the curve jumps from points[1] to points[2].
    CurveSpec g = randomSpec(rng, CurveType::BSpline, 4, 1);
    g.knotKind = KnotKind::Explicit;
    g.knots = {0, 0, 1, 1, 2, 2};
    j = analyze(g);
    ASSERT_EQ(j.size(), 1u);
    EXPECT_FALSE(j[0].c0);
    EXPECT_EQ(continuityLabel(j[0]), "gap");
    EXPECT_NEAR(j[0].positionJump, glm::length(g.points[2] - g.points[1]), 1e-12);
}

TEST(Continuity, CatmullRomAndHermiteAreC1) {
    std::mt19937 rng(73);
    for (bool closed : {false, true}) {
        for (CurveType type : {CurveType::CatmullRom, CurveType::Hermite}) {
            const Curve c = mustMake(randomSpec(rng, type, 7, 3, closed));
            const auto joints = analyzeContinuity(c);
            EXPECT_EQ(joints.size(), c.joints().size() + (closed ? 1 : 0));
            for (const JointContinuity& j : joints) {
                EXPECT_EQ(continuityLabel(j), "C1") << toString(type) << " " << describeContinuity(j);
                EXPECT_NEAR(j.tangentAngle, 0.0, 1e-12);
                EXPECT_NEAR(j.tangentLengthRatio, 1.0, 1e-12);
            }
            if (closed) {
                EXPECT_TRUE(joints.back().seam);
            }
        }
    }
}

TEST(Continuity, HermiteTangentsFarLongerThanTheDrawingStayC1) {
    std::mt19937 rng(78);
    CurveSpec s = randomSpec(rng, CurveType::Hermite, 6);
    for (Vec2& v : s.tangents) v *= 1e9;
    // (Their curvature is about 1e-9 per unit on both sides, a jump far below 1e-9 / S: some
    // joints read "C1 G2", which is not what this test is about.)
    for (const JointContinuity& j : analyze(s)) {
        EXPECT_TRUE(j.c1) << describeContinuity(j);
        EXPECT_FALSE(j.c2) << describeContinuity(j);
    }
}

TEST(Continuity, MirroredBezierJointIsC1) {
    std::mt19937 rng(74);
    for (int trial = 0; trial < 10; ++trial) {
        CurveSpec s = twoCubics(rng);
        s.points[4] = 2.0 * s.points[3] - s.points[2];
        const auto j = analyze(s);
        ASSERT_EQ(j.size(), 1u);
        EXPECT_EQ(continuityLabel(j[0]), "C1") << describeContinuity(j[0]);
        EXPECT_NEAR(j[0].tangentLengthRatio, 1.0, 1e-12);
    }
}

TEST(Continuity, AlignedHandlesOfDifferentLengthsAreG1NotC1) {
    std::mt19937 rng(75);
    for (int trial = 0; trial < 10; ++trial) {
        CurveSpec s = twoCubics(rng);
        s.points[4] = s.points[3] + 2.5 * (s.points[3] - s.points[2]);
        const auto j = analyze(s);
        ASSERT_EQ(j.size(), 1u);
        EXPECT_TRUE(j[0].g1);
        EXPECT_FALSE(j[0].c1);
        EXPECT_EQ(continuityLabel(j[0]), "G1") << describeContinuity(j[0]);
        EXPECT_NEAR(j[0].tangentLengthRatio, 2.5, 1e-12);
        EXPECT_NEAR(j[0].tangentAngle, 0.0, 1e-12);
        EXPECT_GT(j[0].firstDerivativeJump, 0.0);
    }
}

TEST(Continuity, TheLecturesC1NotG1HaltingJoint) {
    // Both handles pulled onto the joint: p'(t) = 0 from both sides, so the derivatives agree
    // (C1), but the curve stops and leaves in another direction (a cusp): not G1.
    CurveSpec s = bezierSpec({{0, 0}, {1, 2}, {3, 3}, {3, 3}, {3, 3}, {5, 3}, {6, 0}}, 3);
    const auto j = analyze(s);
    ASSERT_EQ(j.size(), 1u);
    EXPECT_TRUE(j[0].c1);
    EXPECT_FALSE(j[0].g1);
    EXPECT_TRUE(j[0].halts);
    EXPECT_EQ(j[0].leftSpeed, 0.0);
    EXPECT_EQ(j[0].rightSpeed, 0.0);
    EXPECT_EQ(continuityLabel(j[0]), "C1 !G1") << describeContinuity(j[0]);
    // Arriving along (3,3)-(1,2), leaving along (5,3)-(3,3).
    const double expected = std::acos(glm::dot(glm::normalize(Vec2(2, 1)), Vec2(1, 0)));
    EXPECT_NEAR(j[0].tangentAngle, expected, 1e-12);
    EXPECT_EQ(j[0].tangentLengthRatio, 1.0);
    // Turning right back on itself, symmetrically: p(1 - s) = p(1 + s), so even the second
    // derivatives agree (C2), yet the direction flips by pi.
    const auto back = analyze(bezierSpec({{0, 0}, {1, 0}, {2, 0}, {2, 0}, {2, 0}, {1, 0}, {0, 0}}, 3));
    EXPECT_NEAR(back[0].tangentAngle, std::numbers::pi, 1e-12);
    EXPECT_EQ(continuityLabel(back[0]), "C2 !G1");
    // Halting but going straight on: C1 and G1, flagged as a halt.
    const auto straight = analyze(bezierSpec({{0, 0}, {1, 0}, {2, 0}, {2, 0}, {2, 0}, {3, 0}, {4, 0}}, 3));
    EXPECT_TRUE(straight[0].g1);
    EXPECT_EQ(continuityLabel(straight[0]), "C1 halt") << describeContinuity(straight[0]);
}

TEST(Continuity, FreeJointsAreCorners) {
    std::mt19937 rng(76);
    for (int trial = 0; trial < 10; ++trial) {
        const auto j = analyze(twoCubics(rng));
        ASSERT_EQ(j.size(), 1u);
        EXPECT_EQ(continuityLabel(j[0]), "C0") << describeContinuity(j[0]);
        EXPECT_GT(j[0].tangentAngle, 1e-6);
    }
    CurveSpec poly;
    poly.type = CurveType::Polyline;
    poly.points = {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}};
    const auto p = analyze(poly);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(continuityLabel(p[0]), "C0");
    EXPECT_NEAR(p[0].tangentAngle, std::numbers::pi / 2, 1e-15);
    EXPECT_EQ(continuityLabel(p[2]), "C2");  // straight on at equal spacing
}

// G2: the curvature agrees across the joint, whatever the speeds. Arriving at (0, 0) along +x
// with a handle of length 1 and leaving with one of length 2 (G1, not C1): the curvature of a
// cubic's end is (2/3) cross(handle, next leg) / |handle|^3, so the second segment's next control
// must sit 4 times as far off the line, on the same side of the turn.
TEST(Continuity, CurvatureContinuityIsG2WhateverTheSpeeds) {
    auto joint = [](double b) {
        return analyze(bezierSpec({{-3, 1}, {-2, 1}, {-1, 0}, {0, 0}, {2, 0}, {4, b}, {6, b}}, 3)).at(0);
    };
    const JointContinuity g2 = joint(4.0);
    EXPECT_EQ(continuityLabel(g2), "G2") << describeContinuity(g2);
    EXPECT_NEAR(g2.curvatureJump, 0.0, 1e-12);
    EXPECT_EQ(continuityLabel(joint(3.0)), "G1") << "the curvature jumps by 1/6";
    EXPECT_NEAR(joint(3.0).curvatureJump, 1.0 / 6.0, 1e-12);
    EXPECT_EQ(continuityLabel(joint(-4.0)), "G1") << "the same size, turning the other way";

    // The exact NURBS circle: p'' jumps at every joint (C1 only), the curvature 1/r does not.
    CurveSpec circle;
    circle.type = CurveType::Nurbs;
    circle.degree = 2;
    circle.closed = false;
    circle.points = {{250, 0}, {250, 250}, {0, 250}, {-250, 250}, {-250, 0}, {-250, -250}, {0, -250}, {250, -250}, {250, 0}};
    const double h = std::numbers::sqrt2 / 2.0;
    circle.weights = {1, h, 1, h, 1, h, 1, h, 1};
    circle.knotKind = KnotKind::Explicit;
    circle.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    const auto joints = analyze(circle);
    ASSERT_EQ(joints.size(), 3u);
    for (const JointContinuity& j : joints) {
        EXPECT_EQ(continuityLabel(j), "C1 G2") << describeContinuity(j);
        EXPECT_GT(j.secondDerivativeJump, 100.0);
    }
    // C2 joints say C2 alone, and a halting joint has no curvature to compare.
    std::mt19937 rng(79);
    for (const JointContinuity& j : analyze(randomSpec(rng, CurveType::BSpline, 8, 3))) EXPECT_EQ(continuityLabel(j), "C2");
    const JointContinuity halt = analyze(bezierSpec({{0, 0}, {1, 2}, {3, 3}, {3, 3}, {3, 3}, {5, 3}, {6, 0}}, 3)).at(0);
    EXPECT_TRUE(halt.halts);
    EXPECT_FALSE(halt.g2);

    // The badges' explanations say it in words, with the figures.
    EXPECT_EQ(explainContinuity(g2), "The joint at t = 1 (segments 0 and 1).\n"
                                     "G1: the direction of travel agrees, but p' jumps by 3 (the speed changes by a "
                                     "factor 2), so not C1.\n"
                                     "G2: the curvature agrees on both sides: only the speed along the curve changes, "
                                     "the shape is curvature-continuous.");
    EXPECT_NE(explainContinuity(joint(3.0)).find("Not G2: the curvature jumps by 0.1667"), std::string::npos);
    EXPECT_NE(explainContinuity(joints[0]).find("C1: p and p' agree; p'' jumps by"), std::string::npos);
    EXPECT_NE(explainContinuity(halt).find("!G1: p' vanishes here"), std::string::npos) << explainContinuity(halt);
    // Words that fit: a C2 joint that halts is not called as smooth as a segment's inside, and a
    // side with no direction gets no made-up angle.
    JointContinuity c2halt;
    c2halt.c0 = c2halt.c1 = c2halt.c2 = true;
    c2halt.halts = true;
    EXPECT_EQ(explainContinuity(c2halt).find("as smooth"), std::string::npos) << explainContinuity(c2halt);
    JointContinuity undirected;
    undirected.c0 = true;
    undirected.tangentDefined = false;
    undirected.tangentAngle = std::numbers::pi;
    EXPECT_NE(explainContinuity(undirected).find("no direction of travel"), std::string::npos);
    EXPECT_EQ(explainContinuity(undirected).find("degrees"), std::string::npos);
}

TEST(Continuity, VerdictsDoNotChangeWhenTheDrawingIsScaled) {
    std::mt19937 rng(77);
    std::vector<CurveSpec> specs;
    CurveSpec mirrored = twoCubics(rng);
    mirrored.points[4] = 2.0 * mirrored.points[3] - mirrored.points[2];
    specs.push_back(mirrored);
    CurveSpec aligned = twoCubics(rng);
    aligned.points[4] = aligned.points[3] + 0.4 * (aligned.points[3] - aligned.points[2]);
    specs.push_back(aligned);
    specs.push_back(bezierSpec({{0, 0}, {1, 2}, {3, 3}, {3, 3}, {3, 3}, {5, 3}, {6, 0}}, 3));
    specs.push_back(twoCubics(rng));
    specs.push_back(bezierSpec({{-3, 1}, {-2, 1}, {-1, 0}, {0, 0}, {2, 0}, {4, 4}, {6, 4}}, 3));  // G2
    specs.push_back(randomSpec(rng, CurveType::BSpline, 8, 3));
    specs.push_back(randomSpec(rng, CurveType::CatmullRom, 6, 3, true));
    for (const CurveSpec& s : specs) {
        const auto base = analyze(s);
        for (double f : {1e-6, 1e6}) {
            const auto other = analyze(scaled(s, f));
            ASSERT_EQ(other.size(), base.size());
            for (std::size_t i = 0; i < base.size(); ++i)
                EXPECT_EQ(continuityLabel(other[i]), continuityLabel(base[i])) << "scale " << f;
        }
    }
}

TEST(Continuity, TolerancesAreOptionsWithSaneFallbacks) {
    // Aligned handles 1 + 1e-6 apart in length: C1 only for a coarse relative tolerance.
    std::mt19937 rng(79);
    CurveSpec s = twoCubics(rng);
    s.points[4] = s.points[3] + (1.0 + 1e-6) * (s.points[3] - s.points[2]);
    const Curve c = mustMake(s);
    EXPECT_EQ(continuityLabel(analyzeContinuity(c)[0]), "G1");
    EXPECT_EQ(continuityLabel(analyzeContinuity(c, {1e-3, 1e-8})[0]), "C1");
    // Nonsense tolerances fall back to the defaults instead of poisoning every comparison.
    EXPECT_EQ(continuityLabel(analyzeContinuity(c, {NAN, -1.0})[0]), "G1");
    EXPECT_EQ(continuityLabel(analyzeContinuity(c, {INFINITY, NAN})[0]), "G1");
}

TEST(Continuity, SingleSegmentHasNoJointsAndDescribeNamesTheFigures) {
    EXPECT_TRUE(analyze(bezierSpec({{0, 0}, {1, 2}, {3, 2}, {4, 0}}, 3)).empty());
    const auto j = analyze(bezierSpec({{0, 0}, {1, 2}, {3, 3}, {3, 3}, {3, 3}, {5, 3}, {6, 0}}, 3));
    const std::string line = describeContinuity(j[0]);
    EXPECT_NE(line.find("t=1 C1 !G1"), std::string::npos) << line;
    EXPECT_NE(line.find("angle=none (halts)"), std::string::npos) << "no angle where p' = 0: " << line;
    EXPECT_EQ(line.find("3.14159"), std::string::npos) << line;
}

}  // namespace
}  // namespace curvedit::core
