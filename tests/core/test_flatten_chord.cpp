// The chord measurements the adaptive flattener places and proves by (flatten_chord.h), checked
// against dense samples of the exact curve: exact forms agree with them, bounds never fall below
// them, and the power-form error bound covers what Taylor shifts and Horner actually lose.
#include "core/bezier_segment.h"
#include "core/flatten_chord.h"
#include "core/flatten_internal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace curvedit::core::flat {
namespace {

BezierSegment randomSegment(std::mt19937& rng, std::size_t n, bool rational, double scale = 500.0) {
    std::uniform_real_distribution<double> coord(-scale, scale), weight(0.3, 3.0);
    BezierSegment s;
    for (std::size_t i = 0; i < n; ++i) {
        s.points.push_back({coord(rng), coord(rng)});
        if (rational) s.weights.push_back(weight(rng));
    }
    return s;
}

Prepared prepared(const BezierSegment& s) {
    Result<Prepared> p = prepare(std::span<const BezierSegment>(&s, 1));
    EXPECT_TRUE(p.ok());
    Prepared out = *p;
    computeFormErrors(out);
    return out;
}

// A random piece [u0, u0 + delta] of [0, 1], from tiny to whole.
struct PieceRange {
    double u0, delta;
};
PieceRange randomRange(std::mt19937& rng) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double u0 = 0.8 * unit(rng);
    return {u0, (1.0 - u0) * (0.02 + 0.98 * unit(rng))};
}

struct Dense {
    double line = 0.0;       // largest distance from the chord's line
    double overshoot = 0.0;  // largest distance of a projection beyond the chord's ends
};

// The piece [u0, u0 + delta] of s against the chord a -> b, at 200,001 samples of the exact curve.
Dense dense(const BezierSegment& s, double u0, double delta, Vec2 a, Vec2 b) {
    Dense out;
    const Vec2 d = b - a;
    const double len = glm::length(d);
    for (int j = 0; j <= 200000; ++j) {
        const Vec2 q = evaluate(s, u0 + delta * j / 200000.0) - a;
        out.line = std::max(out.line, std::abs(cross(d, q)) / len);
        const double along = glm::dot(d, q) / len;
        out.overshoot = std::max({out.overshoot, -along, along - len});
    }
    return out;
}

template <class T>
std::vector<T> localPiece(const T* power, std::size_t n, double u0, double delta) {
    std::vector<T> e(power, power + n);
    taylorShift(e.data(), n, u0);
    double f = 1.0;
    for (T& c : e) c *= f, f *= delta;
    return e;
}

TEST(FlattenChord, TaylorShiftKeepsThePolynomial) {
    const double c[4] = {1.5, -2.0, 0.25, 3.0};
    double shifted[4] = {c[0], c[1], c[2], c[3]};
    taylorShift(shifted, 4, 0.3);
    for (double x : {-0.3, 0.0, 0.2, 0.7}) {
        const double u = 0.3 + x;
        const double original = ((c[3] * u + c[2]) * u + c[1]) * u + c[0];
        EXPECT_NEAR(((shifted[3] * x + shifted[2]) * x + shifted[1]) * x + shifted[0], original, 1e-14);
    }
    EXPECT_DOUBLE_EQ(shifted[3], c[3]);  // the leading coefficient does not move
}

// Random cubic pieces, single (chord between the piece's ends) and offset chords (the piece of a
// chord that spans segments does not start at the chord's start).
TEST(FlattenChord, CubicExactMatchesDenseSamplesAndTheSampledBoundCoversIt) {
    std::mt19937 rng(31);
    for (int rep = 0; rep < 60; ++rep) {
        const BezierSegment s = randomSegment(rng, 4, false);
        const Prepared p = prepared(s);
        const auto [u0, delta] = randomRange(rng);
        const std::vector<Vec2> e = localPiece(p.power.data(), 4, u0, delta);
        Vec2 a = evaluate(s, u0), b = evaluate(s, u0 + delta);
        if (rep % 3 == 2) a += Vec2(0.5, -0.25), b += Vec2(-0.3, 0.4);  // an offset chord
        const Chord c(a, b);
        const Dense ref = dense(s, u0, delta, a, b);
        const PieceDeviation exact = cubicPieceDeviation(e.data(), c);
        SCOPED_TRACE(rep);
        EXPECT_NEAR(exact.line, ref.line, 1e-9 * (1.0 + ref.line));
        EXPECT_EQ(exact.lineBound, exact.line);
        EXPECT_GE(exact.overshoot, ref.overshoot - 1e-9 * (1.0 + ref.overshoot));
        const PieceDeviation sampled = cubicPieceSampled(e.data(), c);
        EXPECT_GE(sampled.lineBound, exact.line * (1.0 - 1e-12));
        EXPECT_GE(sampled.overshoot, ref.overshoot - 1e-9 * (1.0 + ref.overshoot));
        // and it is not loose by more than its rise term (N'' / 512 over |d|)
        EXPECT_LE(sampled.lineBound, exact.line + 0.05 * (1.0 + exact.line) + ref.line);
    }
}

TEST(FlattenChord, SampledCubicBoundIsTightOnShortArcs) {
    // A short arc of a circle-like cubic: the bound may exceed the exact value by about 1.6%.
    BezierSegment s;
    s.points = {{1000, 0}, {1000, 552.28}, {552.28, 1000}, {0, 1000}};
    const Prepared p = prepared(s);
    const std::vector<Vec2> e = localPiece(p.power.data(), 4, 0.4, 0.05);
    const Chord c(evaluate(s, 0.4), evaluate(s, 0.45));
    const double exact = cubicPieceDeviation(e.data(), c).line;
    const double bound = cubicPieceSampled(e.data(), c).lineBound;
    EXPECT_GE(bound, exact);
    EXPECT_LE(bound, 1.02 * exact);
}

TEST(FlattenChord, ConicExactMatchesDenseSamples) {
    std::mt19937 rng(5);
    for (int rep = 0; rep < 40; ++rep) {
        const BezierSegment s = randomSegment(rng, 3, true);
        const Prepared p = prepared(s);
        ASSERT_TRUE(p.hasClosed[0]);
        const auto [u0, delta] = randomRange(rng);
        const std::vector<Vec3> e = localPiece(p.closed[0].h, 3, u0, delta);
        Vec2 a = evaluate(s, u0), b = evaluate(s, u0 + delta);
        if (rep % 2) a += Vec2(0.2, 0.1);
        const Chord c(a, b);
        const Dense ref = dense(s, u0, delta, a, b);
        const PieceDeviation pd = conicPieceDeviation(e.data(), c);
        SCOPED_TRACE(rep);
        EXPECT_NEAR(pd.line, ref.line, 1e-8 * (1.0 + ref.line));
        EXPECT_GE(pd.overshoot, ref.overshoot - 1e-8 * (1.0 + ref.overshoot));
    }
}

TEST(FlattenChord, PolynomialBoundCoversDenseSamplesAtEveryDegree) {
    std::mt19937 rng(11);
    for (std::size_t n : {5u, 6u, 8u, 10u, 11u}) {
        for (int rep = 0; rep < 12; ++rep) {
            const BezierSegment s = randomSegment(rng, n, false);
            const Prepared p = prepared(s);
            const auto [u0, delta] = randomRange(rng);
            const std::vector<Vec2> e = localPiece(p.power.data(), n, u0, delta);
            const Vec2 a = evaluate(s, u0), b = evaluate(s, u0 + delta);
            const Chord c(a, b);
            const Dense ref = dense(s, u0, delta, a, b);
            SCOPED_TRACE(::testing::Message() << "n " << n << " rep " << rep);
            for (int intervals : {8, 32}) {
                const PieceDeviation pd = polynomialPieceDeviation(e.data(), n, c, intervals);
                const double slack = 1e-9 * (1.0 + ref.line) + p.formError[0];
                EXPECT_GE(pd.lineBound + slack, ref.line);
                EXPECT_LE(pd.line, ref.line + slack);  // samples are curve points
                EXPECT_GE(pd.overshoot + slack, ref.overshoot);
            }
        }
    }
}

// What Taylor shifts and Horner lose against de Casteljau stays within formError, at degrees
// up to 10, on controls at 1e4 (the house's largest tested coordinates).
TEST(FlattenChord, PowerFormErrorBoundsTheActualError) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t n : {3u, 4u, 8u, 11u}) {
        for (bool rational : {false, true}) {
            if (rational && n > 3) continue;  // rational power forms are kept for conics only
            for (int rep = 0; rep < 20; ++rep) {
                const BezierSegment s = randomSegment(rng, n, rational, 1e4);
                const Prepared p = prepared(s);
                const double u0 = unit(rng), x = (1.0 - u0) * unit(rng);
                double worst = 0.0;
                if (rational) {
                    const std::vector<Vec3> e = localPiece(p.closed[0].h, 3, u0, 1.0);
                    const Vec3 h = (e[2] * x + e[1]) * x + e[0];
                    worst = glm::length(Vec2(h) / h.z - evaluate(s, u0 + x));
                } else {
                    const std::vector<Vec2> e = localPiece(p.power.data(), n, u0, 1.0);
                    Vec2 acc(0.0);
                    for (std::size_t k = n; k-- > 0;) acc = acc * x + e[k];
                    worst = glm::length(acc - evaluate(s, u0 + x));
                }
                EXPECT_LE(worst, p.formError[0]) << "n " << n << " rational " << rational;
                EXPECT_LT(p.formError[0], 1e-6 * 1e4);  // and small enough to matter little
            }
        }
    }
}

}  // namespace
}  // namespace curvedit::core::flat
