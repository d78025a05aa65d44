// Chords four at a time (flatten_blocks.h): every chord a block takes is within the tolerance
// by dense samples of the true curve in both directions (also where the curve doubles back, so
// that only the projection test stands in the way); it takes the leading run of chords that
// run forward, end inside the segment, are proven and in the window, and nothing after the
// first that is not; and flattening with blocks never leaves a segment where the reach shrinks
// (a scan of the family in which a block once did). The curves are evaluated here by their own
// formulas (a circle for the conic), not by the block's arithmetic.
#include "core/flatten_blocks.h"

#include "core/bezier_segment.h"
#include "core/flatten.h"
#include "core/flatten_certificate.h"
#include "core/vec.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace curvedit::core {
namespace {
using flat::BlockWindow;
using flat::conicBlock;
using flat::ConicBlockSegment;
using flat::ConicBlockVertex;
using flat::cubicBlock;
using flat::CubicBlockSegment;
using flat::CubicBlockVertex;
using flat::kBlockChords;

// A cubic in power form from its Bézier controls, proven up to eps.
CubicBlockSegment cubicFrom(Vec2 b0, Vec2 b1, Vec2 b2, Vec2 b3, double eps) {
    CubicBlockSegment s;
    s.c[0] = b0;
    s.c[1] = 3.0 * (b1 - b0);
    s.c[2] = 3.0 * (b2 - 2.0 * b1 + b0);
    s.c[3] = b3 - 3.0 * b2 + 3.0 * b1 - b0;
    s.third = 6.0 * glm::length(s.c[3]);
    s.window = BlockWindow{eps * eps, 0.0};
    return s;
}

// A cubic arch 1000 units wide.
CubicBlockSegment arch(double eps) {
    return cubicFrom(Vec2(0.0, 0.0), Vec2(300.0, 600.0), Vec2(700.0, 600.0), Vec2(1000.0, 0.0), eps);
}

Vec2 cubicAt(const CubicBlockSegment& s, double u, int derivative = 0) {
    const Vec2 c0 = s.c[0], c1 = s.c[1], c2 = s.c[2], c3 = s.c[3];
    if (derivative == 1) return (3.0 * c3 * u + 2.0 * c2) * u + c1;
    if (derivative == 2) return 6.0 * c3 * u + 2.0 * c2;
    return ((c3 * u + c2) * u + c1) * u + c0;
}

CubicBlockVertex cubicVertex(const CubicBlockSegment& s, double u) {
    return CubicBlockVertex{u, cubicAt(s, u), cubicAt(s, u, 1), cubicAt(s, u, 2)};
}

// The parabola estimate's reach at u for a deviation of `aim`: sqrt(8 aim |p'| / |p' x p''|).
double cubicReach(const CubicBlockSegment& s, double u, double aim) {
    const Vec2 d1 = cubicAt(s, u, 1), d2 = cubicAt(s, u, 2);
    return std::sqrt(8.0 * aim * glm::length(d1) / std::abs(cross(d1, d2)));
}

double distanceToSegment(Vec2 q, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double t = std::clamp(glm::dot(q - a, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(q - (a + t * d));
}

// The two-sided distance between the arc over [u0, u1] and the chord a -> b, by dense samples:
// each curve sample's distance to the chord, and each chord sample's distance to the nearest
// curve sample (the curve samples being far denser than the tolerance).
double twoSidedDistance(const std::function<Vec2(double)>& curve, double u0, double u1, Vec2 a, Vec2 b) {
    constexpr int kSamples = 4000;
    std::vector<Vec2> arc(kSamples + 1);
    for (int i = 0; i <= kSamples; ++i) arc[i] = curve(u0 + (u1 - u0) * i / kSamples);
    double worst = 0.0;
    for (Vec2 q : arc) worst = std::max(worst, distanceToSegment(q, a, b));
    for (int i = 0; i <= 200; ++i) {
        const Vec2 q = a + (b - a) * (i / 200.0);
        double nearest = HUGE_VAL;
        for (Vec2 c : arc) nearest = std::min(nearest, glm::length(q - c));
        worst = std::max(worst, nearest);
    }
    return worst;
}

TEST(CubicBlock, TakesFourChordsOnASmoothArcAndEachIsWithinTheTolerance) {
    const double eps = 0.25;
    const CubicBlockSegment s = arch(eps);
    const CubicBlockVertex from = cubicVertex(s, 0.2);
    // The reach and its change over the chord before, as the flattener has them.
    const double reach = cubicReach(s, 0.2, 0.9 * eps), delta = reach - cubicReach(s, 0.2 - reach, 0.9 * eps);
    CubicBlockVertex ends[kBlockChords];
    const int taken = cubicBlock(s, from, reach, delta, ends);
    ASSERT_EQ(taken, kBlockChords);
    CubicBlockVertex a = from;
    for (int j = 0; j < taken; ++j) {
        const CubicBlockVertex& b = ends[j];
        EXPECT_GT(b.u, a.u);
        // The vertex is the curve's point and derivatives at its u.
        EXPECT_LT(glm::length(b.p - cubicAt(s, b.u)), 1e-9);
        EXPECT_LT(glm::length(b.d1 - cubicAt(s, b.u, 1)), 1e-9);
        EXPECT_LT(glm::length(b.d2 - cubicAt(s, b.u, 2)), 1e-9);
        const double err = twoSidedDistance([&](double u) { return cubicAt(s, u); }, a.u, b.u, a.p, b.p);
        EXPECT_LE(err, eps) << "chord " << j;
        EXPECT_GT(err, 0.3 * eps) << "chord " << j << " is far shorter than it could be";
        a = b;
    }
}

TEST(CubicBlock, WhateverItTakesIsWithinTheToleranceHoweverItIsPlaced) {
    // From every start and at every placement, too long ones included: the chords it takes are
    // within eps, and a placement three times too long takes none.
    const double eps = 0.25;
    const CubicBlockSegment s = arch(eps);
    int takenAll = 0;
    for (double u0 : {0.05, 0.2, 0.45, 0.6}) {
        for (double scale : {0.9, 1.0, 1.1, 1.25, 1.5, 3.0}) {
            const double reach = scale * cubicReach(s, u0, eps);
            CubicBlockVertex ends[kBlockChords];
            const int taken = cubicBlock(s, cubicVertex(s, u0), reach, 0.0, ends);
            if (scale == 3.0) {
                EXPECT_EQ(taken, 0) << "from " << u0;
            }
            CubicBlockVertex a = cubicVertex(s, u0);
            for (int j = 0; j < taken; ++j) {
                const double err =
                    twoSidedDistance([&](double u) { return cubicAt(s, u); }, a.u, ends[j].u, a.p, ends[j].p);
                EXPECT_LE(err, eps) << "from " << u0 << " at " << scale << " times the reach, chord " << j;
                a = ends[j];
            }
            takenAll += taken;
        }
    }
    EXPECT_GE(takenAll, 16);  // the test is not vacuous
}

TEST(CubicBlock, TakesNothingWhenTheFirstChordIsBelowTheWindow) {
    const double eps = 0.25;
    CubicBlockSegment s = arch(eps);
    s.window.lo = (0.8 * eps) * (0.8 * eps);
    CubicBlockVertex ends[kBlockChords];
    // Chords a third of the reach deviate by about a ninth of the aim.
    EXPECT_EQ(cubicBlock(s, cubicVertex(s, 0.2), cubicReach(s, 0.2, eps) / 3.0, 0.0, ends), 0);
}

// The scalar certificate's bound (polynomialPieceCertificate, distance units) of each chord a
// block from u0 places; false where one is not certified at all.
bool certifiedBounds(const CubicBlockSegment& s, double u0, double reach, double delta,
                     std::array<double, kBlockChords>& bound) {
    double ua = u0;
    for (int j = 1; j <= kBlockChords; ++j) {
        const double ub = u0 + j * reach + 0.5 * delta * j * j;
        const Vec2 d = cubicAt(s, ub) - cubicAt(s, ua);
        const double len = glm::length(d);
        const double f = flat::polynomialPieceCertificate(d, len, ub - ua, 0.0, 0.0, cubicAt(s, ua, 1),
                                                          cubicAt(s, ua, 2), cubicAt(s, ub, 1), cubicAt(s, ub, 2),
                                                          flat::DerivativeBounds{s.third, 0.0});
        if (!(f >= 0.0)) return false;
        bound[j - 1] = f / len;
        ua = ub;
    }
    return true;
}

TEST(CubicBlock, StopsAtTheFirstChordOutsideTheWindow) {
    // Growing chords (delta > 0): with the window's top between the second and third chord's
    // certified bounds, exactly two are taken.
    const double eps = 0.25;
    CubicBlockSegment s = arch(eps);
    const double u0 = 0.3, reach = 0.5 * cubicReach(s, u0, eps), delta = 0.3 * reach;
    std::array<double, kBlockChords> bound{};
    ASSERT_TRUE(certifiedBounds(s, u0, reach, delta, bound));
    ASSERT_LT(bound[1], bound[2]);
    const double top = 0.5 * (bound[1] + bound[2]);
    s.window.hi = top * top;
    CubicBlockVertex ends[kBlockChords];
    EXPECT_EQ(cubicBlock(s, cubicVertex(s, u0), reach, delta, ends), 2);
}

TEST(CubicBlock, TakesNothingAfterAChordOutsideTheWindowEvenWhereLaterOnesFitIt) {
    // Shrinking chords (delta < 0): with the window's top between the first and second chord's
    // certified bounds, the first fails and so nothing is taken, though three would fit.
    const double eps = 0.25;
    CubicBlockSegment s = arch(eps);
    const double u0 = 0.3, reach = 0.5 * cubicReach(s, u0, eps), delta = -0.2 * reach;
    std::array<double, kBlockChords> bound{};
    ASSERT_TRUE(certifiedBounds(s, u0, reach, delta, bound));
    ASSERT_GT(bound[0], bound[1]);
    ASSERT_GT(bound[1], bound[3]);
    const double top = 0.5 * (bound[0] + bound[1]);
    s.window.hi = top * top;
    CubicBlockVertex ends[kBlockChords];
    EXPECT_EQ(cubicBlock(s, cubicVertex(s, u0), reach, delta, ends), 0);
}

// A cubic along the x axis that runs forward, back and forward again (x' < 0 around u = 1/2):
// every chord lies on the curve's line, so only the projection test keeps a chord from
// spanning the part that doubles back (the polyline would then miss the overshoot).
CubicBlockSegment doublingBack() {
    return cubicFrom(Vec2(0.0, 0.0), Vec2(600.0, 0.0), Vec2(-200.0, 0.0), Vec2(400.0, 0.0), 1.0);
}

TEST(CubicBlock, NeverSpansWhereTheCurveDoublesBack) {
    const CubicBlockSegment s = doublingBack();
    int takenAll = 0;
    for (double u0 : {0.05, 0.15, 0.25}) {
        for (double reach : {0.02, 0.05, 0.1, 0.15}) {
            CubicBlockVertex ends[kBlockChords];
            const int taken = cubicBlock(s, cubicVertex(s, u0), reach, 0.0, ends);
            CubicBlockVertex a = cubicVertex(s, u0);
            for (int j = 0; j < taken; ++j) {
                const double err =
                    twoSidedDistance([&](double u) { return cubicAt(s, u); }, a.u, ends[j].u, a.p, ends[j].p);
                EXPECT_LE(err, 1.0) << "from " << u0 << " with reach " << reach << ", chord " << j;
                a = ends[j];
            }
            takenAll += taken;
        }
    }
    EXPECT_GE(takenAll, 4);  // chords before the turn are taken
}

TEST(CubicBlock, DeclinesABlockThatWouldRunPastTheSegmentsEnd) {
    const double eps = 0.25;
    const CubicBlockSegment s = arch(eps);
    CubicBlockVertex ends[kBlockChords];
    // Four chords of 0.05 from u = 0.85 end at 1.05.
    EXPECT_EQ(cubicBlock(s, cubicVertex(s, 0.85), 0.05, 0.0, ends), 0);
}

TEST(CubicBlock, SeesAProjectionThatTurnsBackBetweenTheChordEnds) {
    // x' = S - K u (h - u): speed S at both ends of the block's first chord [0, h], but
    // negative in between (K h^2 / 4 > S), so x runs past x(h) and back. Only the projection
    // test's rise term (du^2 / 8 |p'''|) sees it. Without the turn the chord is taken.
    const double eps = 1.0, h = 0.2, S = 1000.0, K = 5.9 * S / (h * h);
    auto firstChord = [&](Vec2 c2, Vec2 c3, int& taken) {
        CubicBlockSegment s;
        s.c[0] = Vec2(0.0), s.c[1] = Vec2(S, 0.0), s.c[2] = c2, s.c[3] = c3;
        s.third = 6.0 * glm::length(c3);
        s.window = BlockWindow{eps * eps, 0.0};
        CubicBlockVertex ends[kBlockChords];
        taken = cubicBlock(s, cubicVertex(s, 0.0), h, 0.0, ends);
        return twoSidedDistance([&](double u) { return cubicAt(s, u); }, 0.0, h, cubicAt(s, 0.0), cubicAt(s, h));
    };
    int taken = 0;
    EXPECT_LE(firstChord(Vec2(0.0, 8.0 * 0.6 * eps / (h * h) / 2.0), Vec2(0.0), taken), eps);
    EXPECT_GE(taken, 1) << "a plain arc of 0.6 eps is in the window";
    const double err = firstChord(Vec2(-K * h / 2.0, 0.0), Vec2(K / 3.0, 0.0), taken);
    EXPECT_GT(err, 10.0 * eps);  // the turn is real: about 0.08 S h beyond the chord's end
    EXPECT_EQ(taken, 0) << "a first chord " << err << " away was taken";
}

// A degree-5 wave (a polynomial above cubic, certified the Hermite way) in power form.
struct Quintic {
    Vec2 c[6];
    flat::HigherDerivativeBounds higher;
    Quintic()
        : Quintic({Vec3(0, 0, 1), Vec3(200, 500, 1), Vec3(400, -300, 1), Vec3(600, 400, 1), Vec3(800, -200, 1),
                   Vec3(1000, 100, 1)}) {}
    explicit Quintic(std::array<Vec3, 6> b) {
        // c_k = C(5, k) sum_i (-1)^(k - i) C(k, i) b_i.
        const double binom5[6] = {1, 5, 10, 10, 5, 1};
        for (int k = 0; k < 6; ++k) {
            Vec2 sum(0.0);
            double ck = 1.0;  // C(k, i)
            for (int i = 0; i <= k; ++i) {
                sum += (((k - i) % 2) ? -ck : ck) * Vec2(b[i]);
                ck = ck * (k - i) / (i + 1);
            }
            c[k] = binom5[k] * sum;
        }
        higher = flat::higherDerivativeBounds(b.data(), 6);
    }
    Vec2 at(double u, int m = 0) const {
        Vec2 r(0.0);
        for (int k = 5; k >= m; --k) {
            double f = 1.0;
            for (int j = 0; j < m; ++j) f *= (k - j);
            r = r * u + f * c[k];
        }
        return r;
    }
    flat::PolynomialBlockVertex vertex(double u) const { return {u, at(u), at(u, 1), at(u, 2), at(u, 3)}; }
    double reach(double u, double aim) const {
        return std::sqrt(8.0 * aim * glm::length(at(u, 1)) / std::abs(cross(at(u, 1), at(u, 2))));
    }
};

TEST(PolynomialBlock, WhateverItTakesIsWithinTheToleranceAndASmoothStretchTakesFour) {
    const double eps = 0.1;
    const Quintic w;
    flat::PolynomialBlockSegment s;
    s.c = w.c, s.n = 6, s.fifth = w.higher.fifth, s.sixth = w.higher.sixth;
    s.window = BlockWindow{eps * eps, 0.0};
    int full = 0, takenAll = 0;
    for (double u0 : {0.05, 0.15, 0.3, 0.55, 0.7}) {
        for (double scale : {0.8, 0.9, 1.0, 1.2, 1.5, 3.0}) {
            const double reach = scale * w.reach(u0, 0.9 * eps);
            const double delta = scale * (w.reach(u0, 0.9 * eps) - w.reach(u0 - reach / scale, 0.9 * eps));
            flat::PolynomialBlockVertex ends[kBlockChords];
            const int taken = flat::polynomialBlock(s, w.vertex(u0), reach, delta, ends);
            if (scale == 3.0) {
                EXPECT_EQ(taken, 0) << "from " << u0;
            }
            flat::PolynomialBlockVertex a = w.vertex(u0);
            for (int j = 0; j < taken; ++j) {
                const flat::PolynomialBlockVertex& b = ends[j];
                EXPECT_LT(glm::length(b.p - w.at(b.u)), 1e-8);
                EXPECT_LT(glm::length(b.d3 - w.at(b.u, 3)), 1e-6);
                const double err = twoSidedDistance([&](double u) { return w.at(u); }, a.u, b.u, a.p, b.p);
                EXPECT_LE(err, eps) << "from " << u0 << " at " << scale << " times the reach, chord " << j;
                a = b;
            }
            takenAll += taken;
            full += taken == kBlockChords;
        }
    }
    EXPECT_GE(full, 3);  // not vacuous: some smooth stretches go four at a time
    EXPECT_GE(takenAll, 16);
}

TEST(PolynomialBlock, NeverSpansWhereTheCurveDoublesBack) {
    // The doubling-back cubic of CubicBlock.NeverSpans... raised to degree 5.
    const std::vector<Vec2> p =
        testing::elevatedControls({Vec2(0, 0), Vec2(600, 0), Vec2(-200, 0), Vec2(400, 0)}, 5);
    std::array<Vec3, 6> controls;
    for (int i = 0; i < 6; ++i) controls[i] = Vec3(p[i], 1.0);
    const Quintic w(controls);
    flat::PolynomialBlockSegment s;
    s.c = w.c, s.n = 6, s.fifth = w.higher.fifth, s.sixth = w.higher.sixth;
    s.window = BlockWindow{1.0, 0.0};
    int takenAll = 0;
    for (double u0 : {0.05, 0.15, 0.25}) {
        for (double reach : {0.02, 0.05, 0.1, 0.15}) {
            flat::PolynomialBlockVertex ends[kBlockChords];
            const int taken = flat::polynomialBlock(s, w.vertex(u0), reach, 0.0, ends);
            flat::PolynomialBlockVertex a = w.vertex(u0);
            for (int j = 0; j < taken; ++j) {
                const double err = twoSidedDistance([&](double u) { return w.at(u); }, a.u, ends[j].u, a.p, ends[j].p);
                EXPECT_LE(err, 1.0) << "from " << u0 << " with reach " << reach << ", chord " << j;
                a = ends[j];
            }
            takenAll += taken;
        }
    }
    EXPECT_GE(takenAll, 4);
}

// A polynomial written down by its power coefficients, with its whole segment's fifth and sixth
// derivative bounds (from its Bézier controls, as the flattener takes them).
struct PowerCurve {
    std::vector<Vec2> c;
    flat::HigherDerivativeBounds higher;
    explicit PowerCurve(std::vector<Vec2> power) : c(std::move(power)) {
        std::vector<Vec3> q;
        for (Vec2 p : testing::bezierFromPower(c)) q.emplace_back(p, 1.0);
        higher = flat::higherDerivativeBounds(q.data(), q.size());
    }
    Vec2 at(double u, int m = 0) const { return testing::powerAt(c, u, m); }
    flat::PolynomialBlockVertex vertex(double u) const { return {u, at(u), at(u, 1), at(u, 2), at(u, 3)}; }
    flat::PolynomialBlockSegment segment(double eps) const {
        flat::PolynomialBlockSegment s;
        s.c = c.data(), s.n = static_cast<int>(c.size()), s.fifth = higher.fifth, s.sixth = higher.sixth;
        s.window = BlockWindow{eps * eps, 0.0};
        return s;
    }
};

// x = 1000 u and y'' = the polynomial g (power coefficients), y(0) = y'(0) = 0.
PowerCurve withCurvature(const std::vector<double>& g) {
    std::vector<Vec2> c(g.size() + 2, Vec2(0.0));
    c[1].x = 1000.0;
    for (std::size_t k = 0; k < g.size(); ++k) c[k + 2].y = g[k] / static_cast<double>((k + 1) * (k + 2));
    return PowerCurve(std::move(c));
}

TEST(PolynomialBlock, SeesWhatTheChordEndsCannot) {
    // The block's first chord, [0, h], on curves whose extra part leaves nothing at that chord's
    // ends (f'' there, or f''' too, or the projection's speed and slope) and yet moves the curve
    // by 0.8 eps: only the certificate's smaller terms (the sixth-derivative remainder, the
    // Hermite correction, the fifth-derivative term of the projection test) see it. Without
    // the extra part the chord is taken (so the window lets it in); with it, whatever is taken
    // must still be within eps.
    const double eps = 1.0, h = 0.2;
    const double C = 8.0 * 0.6 * eps / (h * h);  // y'' = C alone: a 0.6 eps arc over the chord
    auto firstChord = [&](const PowerCurve& w, int& taken) {
        flat::PolynomialBlockVertex ends[kBlockChords];
        taken = flat::polynomialBlock(w.segment(eps), w.vertex(0.0), h, 0.0, ends);
        return twoSidedDistance([&](double u) { return w.at(u); }, 0.0, h, w.at(0.0), w.at(h));
    };
    int taken = 0;
    EXPECT_LE(firstChord(withCurvature({C}), taken), eps);
    EXPECT_GE(taken, 1) << "the visible part alone is in the window";
    struct Case {
        const char* term;
        PowerCurve curve;
    };
    // u^2 (u - h)^2, u (u - h)^2 and u^2 (h - u) vanish at both ends (the first with its slope,
    // the other two with it at one end); scaled so that their bulge over the chord is 0.8 eps
    // (maxima 0.005729 h^6 and 0.0132263 h^5).
    const double kBulge = 0.8 * eps / (0.005729 * std::pow(h, 6)), kSlope = 0.8 * eps / (0.0132263 * std::pow(h, 5));
    // x' = S (1 - 29 v^2 (1 - v)^2), v = u / h: speed S and slope 0 at both ends of the chord,
    // but x runs past both of its ends (by 0.117 S h, the chord being S h / 30 long) and back.
    // Degree 5, so that no sixth-derivative remainder refuses it first.
    const double S = 1000.0, M = 29.0 * S / std::pow(h, 4);
    std::vector<Vec2> overshoot(6, Vec2(0.0));
    overshoot[1].x = S;
    overshoot[3].x = -M * h * h / 3.0, overshoot[4].x = M * 2.0 * h / 4.0, overshoot[5].x = -M / 5.0;
    const Case cases[] = {
        {"the sixth-derivative remainder", withCurvature({C, 0.0, kBulge * h * h, -2.0 * kBulge * h, kBulge})},
        {"the Hermite correction (alpha)", withCurvature({C, kSlope * h * h, -2.0 * kSlope * h, kSlope})},
        {"the Hermite correction (beta)", withCurvature({C, 0.0, kSlope * h, -kSlope})},  // u^2 (h - u)
        {"the fifth-derivative term of the projection test", PowerCurve(overshoot)},
    };
    for (const Case& c : cases) {
        const double err = firstChord(c.curve, taken);
        EXPECT_GT(err, eps) << c.term << ": not the case it is meant to be";
        EXPECT_EQ(taken, 0) << c.term << ": a first chord " << err << " away was taken";
    }
}

// The unit circle's quarter from (1, 0) to (0, 1), as a rational quadratic with weights
// (1, 1/sqrt 2, 1), scaled to radius 500: homogeneous power form h0 + h1 u + h2 u^2.
ConicBlockSegment quarterCircle(double eps) {
    const double r = 500.0, w = 1.0 / std::sqrt(2.0);
    const Vec3 p0(r, 0.0, 1.0), p1(r * w, r * w, w), p2(0.0, r, 1.0);
    ConicBlockSegment s;
    s.h[0] = p0;
    s.h[1] = 2.0 * (p1 - p0);
    s.h[2] = p2 - 2.0 * p1 + p0;
    s.window = BlockWindow{eps * eps, 0.0};
    return s;
}

Vec3 homogeneousAt(const ConicBlockSegment& s, double u) { return (s.h[2] * u + s.h[1]) * u + s.h[0]; }

// The circle's distance from the chord a -> b in both directions: the arc between them by angle
// (exact, not the conic's formula) against the chord, by dense samples.
double circleChordDistance(double radius, Vec2 a, Vec2 b) {
    const double t0 = std::atan2(a.y, a.x), t1 = std::atan2(b.y, b.x);
    return twoSidedDistance(
        [&](double v) { return radius * Vec2(std::cos(t0 + (t1 - t0) * v), std::sin(t0 + (t1 - t0) * v)); }, 0.0,
        1.0, a, b);
}

// The reach in u for a chord deviating by `aim` at u: on a circle a chord of angle theta
// deviates by r (1 - cos(theta / 2)); theta per unit u from the conic's own speed there.
double circleReach(const ConicBlockSegment& s, double radius, double u, double aim) {
    const double theta = 2.0 * std::acos(1.0 - aim / radius);
    const Vec3 H = homogeneousAt(s, u), D = 2.0 * s.h[2] * u + s.h[1];
    const double speed = glm::length((Vec2(D) * H.z - Vec2(H) * D.z) / (H.z * H.z));  // |p'|
    return theta * radius / speed;
}

TEST(ConicBlock, TakesFourChordsOnACircleAndEachIsWithinTheTolerance) {
    const double eps = 0.1, radius = 500.0;
    const ConicBlockSegment s = quarterCircle(eps);
    const double u0 = 0.3;
    const Vec3 H = homogeneousAt(s, u0);
    const ConicBlockVertex from{u0, Vec2(H) / H.z, H};
    ConicBlockVertex ends[kBlockChords];
    const int taken = conicBlock(s, from, circleReach(s, radius, u0, 0.8 * eps), 0.0, ends);
    ASSERT_EQ(taken, kBlockChords);
    ConicBlockVertex a = from;
    for (int j = 0; j < taken; ++j) {
        const ConicBlockVertex& b = ends[j];
        const Vec3 Hb = homogeneousAt(s, b.u);
        EXPECT_LT(glm::length(b.p - Vec2(Hb) / Hb.z), 1e-9);
        EXPECT_NEAR(glm::length(b.p), radius, 1e-9) << "the vertex lies on the circle";
        EXPECT_LE(circleChordDistance(radius, a.p, b.p), eps) << "chord " << j;
        a = b;
    }
}

TEST(ConicBlock, WhateverItTakesIsWithinTheToleranceHoweverItIsPlaced) {
    const double eps = 0.1, radius = 500.0;
    const ConicBlockSegment s = quarterCircle(eps);
    int takenAll = 0;
    for (double u0 : {0.02, 0.3, 0.6}) {
        for (double scale : {0.9, 1.0, 1.1, 1.25, 1.5, 2.0, 3.0}) {
            const Vec3 H = homogeneousAt(s, u0);
            const ConicBlockVertex from{u0, Vec2(H) / H.z, H};
            ConicBlockVertex ends[kBlockChords];
            const int taken = conicBlock(s, from, scale * circleReach(s, radius, u0, eps), 0.0, ends);
            if (scale == 3.0) {
                EXPECT_EQ(taken, 0) << "from " << u0;
            }
            ConicBlockVertex a = from;
            for (int j = 0; j < taken; ++j) {
                EXPECT_LE(circleChordDistance(radius, a.p, ends[j].p), eps)
                    << "from " << u0 << " at " << scale << " times the reach, chord " << j;
                a = ends[j];
            }
            takenAll += taken;
        }
    }
    EXPECT_GE(takenAll, 12);  // the test is not vacuous
}

TEST(ConicBlock, TakesNothingWhenTheFirstChordIsTooLongOrTheBlockRunsPastTheEnd) {
    const double eps = 0.1;
    const ConicBlockSegment s = quarterCircle(eps);
    const Vec3 H = homogeneousAt(s, 0.3);
    const ConicBlockVertex from{0.3, Vec2(H) / H.z, H};
    ConicBlockVertex ends[kBlockChords];
    EXPECT_EQ(conicBlock(s, from, 0.1, 0.0, ends), 0);   // chords of 0.1 deviate by about 3 units
    EXPECT_EQ(conicBlock(s, from, 0.2, 0.0, ends), 0);   // and these would end at u = 1.1
}

TEST(ConicBlock, SeesTheWeightDipBetweenTheChordEnds) {
    // w = 1 - 1.2 v + 1.2 v^2 (v = u / h) is 1 at both ends of the block's first chord [0, h]
    // and 0.7 in its middle, so the curve there lies 1 / 0.7 farther out than w at the ends
    // suggests. Only the certificate's dip term (h2.z du^2 / 4) sees it. H = (0.4 L v + 0.6 L
    // v^2, k u (u - h), w): the chord runs from (0, 0) to (L, 0), and its end values put the
    // arc at 0.9 eps. With w = 1 throughout the chord is taken.
    const double eps = 1.0, h = 0.2, L = 200.0, k = 4.0 * 0.9 * eps / (h * h);
    auto firstChord = [&](double dip, int& taken) {
        ConicBlockSegment s;
        s.h[0] = Vec3(0.0, 0.0, 1.0);
        s.h[1] = Vec3(0.4 * L / h, -k * h, -4.0 * dip / h);
        s.h[2] = Vec3(0.6 * L / (h * h), k, 4.0 * dip / (h * h));
        s.window = BlockWindow{eps * eps, 0.0};
        ConicBlockVertex ends[kBlockChords];
        taken = conicBlock(s, ConicBlockVertex{0.0, Vec2(0.0), s.h[0]}, h, 0.0, ends);
        auto at = [&](double u) {
            const Vec3 H = homogeneousAt(s, u);
            return Vec2(H) / H.z;
        };
        return twoSidedDistance(at, 0.0, h, at(0.0), at(h));
    };
    int taken = 0;
    EXPECT_LE(firstChord(0.0, taken), eps);
    EXPECT_GE(taken, 1) << "the arc with w = 1 is in the window";
    const double err = firstChord(0.3, taken);
    EXPECT_GT(err, 1.2 * eps);
    EXPECT_EQ(taken, 0) << "a first chord " << err << " away was taken";
}

TEST(CubicBlock, TakesOnlyChordsThatRunForwardAndEndInsideTheSegment) {
    // A reach shrinking fast: chord j is r + (j - 1/2) delta long, so the third ends at
    // u = 1.015 and the fourth, shorter than nothing, back at 0.97. With a tolerance that
    // proves anything, only the geometry of the placement stops a chord.
    CubicBlockSegment s = arch(1000.0);
    const double u0 = 0.73, reach = 0.2, delta = -0.07;
    CubicBlockVertex ends[kBlockChords];
    const int taken = cubicBlock(s, cubicVertex(s, u0), reach, delta, ends);
    EXPECT_EQ(taken, 2);
    double u = u0;
    for (int j = 0; j < taken; ++j) {
        EXPECT_GT(ends[j].u, u);
        EXPECT_LT(ends[j].u, 1.0);
        u = ends[j].u;
    }
}

// A parabola from far out on one arm to near its vertex, (s^2 / 2, e s) for s in [s0, s1], as a
// quadratic Bézier, raised to `degree` or made rational with middle weight w: its reach
// shrinks chord by chord towards the vertex, the pattern in which chained blocks once placed a
// chord past the segment's end (a vertex off the curve).
BezierSegment towardsTheVertex(double s0, double s1, double e, int degree, double w = 1.0) {
    const double length = s1 - s0;
    const Vec2 c0(s0 * s0 / 2.0, e * s0), c1(s0 * length, e * length), c2(length * length / 2.0, 0.0);
    BezierSegment b;
    b.points = {c0, c0 + c1 / 2.0, c0 + c1 + c2};
    if (w != 1.0) b.weights = {1.0, w, 1.0};
    while (b.degree() < degree) b = elevate(b);
    return b;
}

TEST(Blocks, FlatteningNeverLeavesTheSegmentWhereTheReachShrinks) {
    const double eps = 0.01;
    struct Case {
        double s0, s1;
        int degree;
        double w;
    };
    // Cases that a block once ended past u = 1 (found by a scan of 800,000; the last three by
    // 0.13, 0.015 and 6.9 units off the curve), and their neighbourhoods.
    const Case cases[] = {{-288.705, -0.019, 5, 1.0}, {-289.132, -0.513, 5, 1.0}, {-289.132, -0.513, 3, 1.0},
                          {-294.832, -0.209, 2, 1.001}, {-440.04, -5.111, 2, 1.001}};
    int flattened = 0;
    for (const Case& c : cases) {
        for (int k = -20; k <= 20; ++k) {
            const std::vector<BezierSegment> segs{towardsTheVertex(c.s0 * (1.0 + 1e-4 * k), c.s1, 0.01, c.degree, c.w)};
            const Result<Polyline> line = flatten(std::span<const BezierSegment>(segs), eps);
            ASSERT_TRUE(line);
            ++flattened;
            double previous = -1.0;
            for (double t : line->params) {
                ASSERT_GE(t, previous) << "degree " << c.degree << ", s0 " << c.s0 * (1.0 + 1e-4 * k);
                ASSERT_LE(t, 1.0) << "degree " << c.degree << ", s0 " << c.s0 * (1.0 + 1e-4 * k);
                previous = t;
            }
            if (k == 0) {
                EXPECT_LE(measureDeviation(segs, *line, 100000).max(), eps);
            }
        }
    }
    EXPECT_EQ(flattened, 5 * 41);
}

TEST(Blocks, ASeededScanOfShrinkingReachesNeverLeavesTheSegment) {
    // The family above across its parameters (a grid like the one the bug was found with,
    // thinned and jittered by a fixed seed), for a cubic, a quintic and a conic: every
    // vertex's parameter rises and stays inside [0, 1]. Where it did not, a vertex was off
    // the curve.
    std::mt19937 rng(20261217);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double eps = 0.01, aim = 0.95 * eps;
    int runs = 0;
    for (int family = 0; family < 3; ++family) {
        const int degree = family == 0 ? 3 : family == 1 ? 5 : 2;
        const double w = family == 2 ? 1.0 + 0.01 * unit(rng) : 1.0;
        for (int k = 0; k < 6000; ++k) {
            const double e = unit(rng) < 0.5 ? 1e-2 : 3e-3;
            const double s0 = -(300.0 + 300.0 * unit(rng)) * aim / e, s1 = -8.0 * aim / e * unit(rng);
            const std::vector<BezierSegment> segs{towardsTheVertex(s0, s1, e, degree, w)};
            const Result<Polyline> line = flatten(std::span<const BezierSegment>(segs), eps);
            ASSERT_TRUE(line);
            ++runs;
            double previous = -1.0;
            for (double t : line->params) {
                ASSERT_TRUE(t >= previous && t <= 1.0)
                    << "degree " << degree << " w " << w << " e " << e << " s0 " << s0 << " s1 " << s1;
                previous = t;
            }
        }
    }
    EXPECT_EQ(runs, 18000);
}

}  // namespace
}  // namespace curvedit::core
