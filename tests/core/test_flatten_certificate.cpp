// The chord certificate (flatten_certificate.h) against dense samples: every bound it returns is
// checked to be at least the sampled truth (it is a proof, so it may never be below), not
// absurdly above it where it claims to be exact or tight, and negative where the projection
// really does go backwards. The curves are evaluated by this file's own power-form code
// (cross-checked against de Casteljau), not by the header's arithmetic.
#include "core/flatten_certificate.h"
#include "core/vec.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace curvedit::core {
namespace {
using flat::arcBoundFromEnds;
using flat::concaveArcMax;
using flat::conicCertificate;
using flat::DerivativeBounds;
using flat::derivativeBounds;
using flat::polynomialPieceCertificate;

// ---------------------------------------------------------------------------------------------
// The test's own curve code.

double binomial(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

/// A polynomial Bézier curve over u in [0, 1] with its power coefficients c_k (p = sum c_k u^k).
struct Bezier {
    std::vector<Vec2> ctrl;
    std::vector<Vec2> power;

    explicit Bezier(std::vector<Vec2> controls) : ctrl(std::move(controls)) {
        const int n = static_cast<int>(ctrl.size()) - 1;
        power.assign(ctrl.size(), Vec2(0.0));
        // c_k = C(n, k) sum_{i <= k} (-1)^(k - i) C(k, i) P_i.
        for (int k = 0; k <= n; ++k) {
            Vec2 s(0.0);
            for (int i = 0; i <= k; ++i) s += (((k - i) % 2) ? -1.0 : 1.0) * binomial(k, i) * ctrl[i];
            power[k] = binomial(n, k) * s;
        }
    }
    /// The m-th u-derivative at u, by Horner on the power form.
    Vec2 at(double u, int m = 0) const { return testing::powerAt(power, u, m); }
    Vec2 deCasteljau(double u) const {
        std::vector<Vec2> p = ctrl;
        for (std::size_t r = 1; r < p.size(); ++r)
            for (std::size_t i = 0; i + r < p.size(); ++i) p[i] = (1.0 - u) * p[i] + u * p[i + 1];
        return p[0];
    }
    DerivativeBounds bounds() const {
        std::vector<Vec3> q;
        for (Vec2 p : ctrl) q.emplace_back(p.x, p.y, 1.0);
        return derivativeBounds(q.data(), q.size());
    }
};

Bezier randomBezier(std::mt19937& rng, int degree) {
    std::uniform_real_distribution<double> coord(-1.0, 1.0);
    std::vector<Vec2> c;
    for (int i = 0; i <= degree; ++i) c.emplace_back(coord(rng), coord(rng));
    return Bezier(std::move(c));
}

/// A rational quadratic from Bézier controls and weights, with its homogeneous power form
/// h0 = P0, h1 = 2 (P1 - P0), h2 = P2 - 2 P1 + P0 (P_i = (w x, w y, w)).
struct Conic {
    Vec3 h[3];
    Conic(Vec2 p0, Vec2 p1, Vec2 p2, double w0, double w1, double w2) {
        const Vec3 P0(w0 * p0.x, w0 * p0.y, w0), P1(w1 * p1.x, w1 * p1.y, w1), P2(w2 * p2.x, w2 * p2.y, w2);
        h[0] = P0;
        h[1] = 2.0 * (P1 - P0);
        h[2] = P2 - 2.0 * P1 + P0;
    }
    Vec2 at(double u) const {
        const Vec3 p = (h[2] * u + h[1]) * u + h[0];
        return Vec2(p.x / p.z, p.y / p.z);
    }
};

double segmentDistance(Vec2 p, Vec2 a, Vec2 d) {
    const double t = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(p - (a + t * d));
}

/// Dense samples of a piece u in [u0, u1] against the chord a -> a + d.
struct Sampled {
    double segment = 0.0;  // largest distance to the chord segment
    double line = 0.0;     // largest distance to the chord's line
    bool monotone = true;  // the projection onto d never decreases (up to rounding)
};
template <class Eval>
Sampled sampleAgainstChord(const Eval& eval, double u0, double u1, Vec2 a, Vec2 d, int samples = 4000) {
    Sampled s;
    const double dd = glm::dot(d, d), len = std::sqrt(dd);
    double prev = -INFINITY;
    for (int j = 0; j <= samples; ++j) {
        const double u = j == samples ? u1 : u0 + (u1 - u0) * j / samples;
        const Vec2 p = eval(u);
        s.segment = std::max(s.segment, segmentDistance(p, a, d));
        s.line = std::max(s.line, std::abs(cross(d, p - a)) / len);
        const double proj = glm::dot(d, p - a);
        if (proj < prev - 1e-12 * dd) s.monotone = false;
        prev = std::max(prev, proj);
    }
    return s;
}

/// f(v) of arcBoundFromEnds: f(0) = f(1) = 0, f'' linear from a to b.
double arcF(double a, double b, double v) { return -(v * (1.0 - v) / 6.0) * (a * (2.0 - v) + b * (1.0 + v)); }
double sampledArcMax(double a, double b, int samples) {
    double m = 0.0;
    for (int j = 0; j <= samples; ++j) m = std::max(m, std::abs(arcF(a, b, static_cast<double>(j) / samples)));
    return m;
}

// ---------------------------------------------------------------------------------------------
// 1. arcBoundFromEnds

TEST(FlattenCertificate, ArcBoundFromEndsBoundsTheSampledArc) {
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> mag(-3.0, 3.0), unit(-1.0, 1.0);
    double worstRatio = 1e300, loosest = 0.0;
    for (int trial = 0; trial < 2000; ++trial) {
        const double scale = std::pow(10.0, mag(rng));
        double a = scale * unit(rng), b = scale * unit(rng);
        switch (trial % 6) {  // the special families among the random ones
            case 0: b = a; break;
            case 1: a = 0.0; break;
            case 2: b = -a; break;
            case 3: b = 0.0; break;
            default: break;
        }
        const double bound = arcBoundFromEnds(a, b);
        const double truth = sampledArcMax(a, b, 2000);
        ASSERT_GE(bound, truth * (1.0 - 1e-12)) << "a " << a << " b " << b;
        if (truth > 0.0) {
            worstRatio = std::min(worstRatio, bound / truth);
            loosest = std::max(loosest, bound / truth);
            // The worst case is a = -b (an S-shaped arc): max |v(1-v)(1-2v)| / 6 against 1 / 24,
            // a factor 3 sqrt(3) / 2 = 2.598.
            EXPECT_LE(bound / truth, 2.6) << "a " << a << " b " << b;
        }
        if (a == b) {
            EXPECT_NEAR(bound, std::abs(a) / 8.0, 1e-12 * std::abs(a)) << "a = b = " << a;
        }
        if (a == 0.0) {
            EXPECT_NEAR(bound, truth, 1e-3 * truth) << "a = 0, b = " << b;
        }
    }
    std::printf("arcBoundFromEnds: bound / sampled max in [%.9f, %.6f]\n", worstRatio, loosest);
    EXPECT_EQ(arcBoundFromEnds(0.0, 0.0), 0.0);
    EXPECT_GT(loosest, 2.5);  // the a = -b family was hit
}

// ---------------------------------------------------------------------------------------------
// 2. concaveArcMax

TEST(FlattenCertificate, ConcaveArcMaxIsTheExactMax) {
    std::mt19937 rng(7031);
    std::uniform_real_distribution<double> unit(0.0, 1.0), mag(-2.0, 2.0);
    auto h = [](double P, double Q, double a, double b, double v) {
        return (1.0 - v) * P + v * Q + v * (1.0 - v) * (a * (2.0 - v) + b * (1.0 + v)) / 6.0;
    };
    double worst = 0.0;
    int interior = 0;
    const int samples = 10000;
    for (int trial = 0; trial < 1500; ++trial) {
        double P = std::pow(10.0, mag(rng)) * unit(rng), Q = std::pow(10.0, mag(rng)) * unit(rng);
        double a = std::pow(10.0, mag(rng)) * unit(rng), b = std::pow(10.0, mag(rng)) * unit(rng);
        switch (trial % 8) {
            case 0: b = a; break;            // h' linear (c2 = 0)
            case 1: a = 0.0; break;
            case 2: b = 0.0; break;
            case 3: P = 0.0; break;
            case 4: Q = 0.0; break;
            case 5: a = b = 0.0; break;      // a straight line: max at an end
            case 6: P = Q; break;
            default: break;
        }
        const double got = concaveArcMax(P, Q, a, b);
        double truth = 0.0;
        int arg = 0;
        for (int j = 0; j <= samples; ++j) {
            const double hv = h(P, Q, a, b, static_cast<double>(j) / samples);
            if (hv > truth) truth = hv, arg = j;
        }
        if (arg > 0 && arg < samples) ++interior;
        const double scale = std::max({truth, 1e-300});
        worst = std::max(worst, std::abs(got - truth) / scale);
        ASSERT_NEAR(got, truth, 1e-6 * scale) << "P " << P << " Q " << Q << " a " << a << " b " << b;
        // It is the value of h somewhere in [0, 1], so never above the true max; and never below
        // any sample (it is used as a bound).
        ASSERT_GE(got, truth * (1.0 - 1e-12)) << "P " << P << " Q " << Q << " a " << a << " b " << b;
    }
    std::printf("concaveArcMax: worst |got - sampled max| / max = %.3g, %d interior maxima\n", worst, interior);
    EXPECT_GT(interior, 300);
}

// ---------------------------------------------------------------------------------------------
// 3. derivativeBounds

TEST(FlattenCertificate, PowerFormMatchesDeCasteljau) {
    // Guards this file's own evaluation code.
    std::mt19937 rng(11);
    for (int degree : {3, 5, 7}) {
        const Bezier c = randomBezier(rng, degree);
        for (double u : {0.0, 0.13, 0.5, 0.77, 1.0}) {
            EXPECT_NEAR(glm::length(c.at(u) - c.deCasteljau(u)), 0.0, 1e-12);
            // First derivative against a central difference.
            const double h = 1e-5;
            const Vec2 fd = (c.at(u + h) - c.at(u - h)) / (2.0 * h);
            EXPECT_NEAR(glm::length(c.at(u, 1) - fd), 0.0, 1e-7);
        }
        // Ends: p'(0) = n (P1 - P0), p''(0) = n (n - 1)(P2 - 2 P1 + P0).
        const double n = degree;
        EXPECT_NEAR(glm::length(c.at(0.0, 1) - n * (c.ctrl[1] - c.ctrl[0])), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(c.at(0.0, 2) - n * (n - 1) * (c.ctrl[2] - 2.0 * c.ctrl[1] + c.ctrl[0])), 0.0, 1e-11);
    }
}

TEST(FlattenCertificate, DerivativeBoundsHoldOnDenseSamples) {
    std::mt19937 rng(424242);
    for (int degree : {3, 4, 5, 7}) {
        double ratio3 = 1e300, ratio4 = 1e300;
        for (int trial = 0; trial < 100; ++trial) {
            const Bezier c = randomBezier(rng, degree);
            const DerivativeBounds b = c.bounds();
            double m3 = 0.0, m4 = 0.0;
            for (int j = 0; j <= 2000; ++j) {
                const double u = j / 2000.0;
                m3 = std::max(m3, glm::length(c.at(u, 3)));
                m4 = std::max(m4, glm::length(c.at(u, 4)));
            }
            ASSERT_LE(m3, b.third * (1.0 + 1e-12) + 1e-12) << "degree " << degree << " trial " << trial;
            ASSERT_LE(m4, b.fourth * (1.0 + 1e-12) + 1e-12) << "degree " << degree << " trial " << trial;
            if (degree == 3) {
                // p''' is constant: the bound is exact, and p'''' = 0.
                EXPECT_NEAR(b.third, m3, 1e-12 * m3);
                EXPECT_EQ(b.fourth, 0.0);
            }
            if (degree == 4) {
                EXPECT_NEAR(b.fourth, m4, 1e-12 * m4);  // p'''' constant
            }
            if (m3 > 0) ratio3 = std::min(ratio3, b.third / m3);
            if (m4 > 0) ratio4 = std::min(ratio4, b.fourth / m4);
        }
        std::printf("derivativeBounds degree %d: tightest bound / sampled max: third %.6f, fourth %.6f\n", degree,
                    ratio3, degree >= 4 ? ratio4 : 0.0);
    }
    // Fewer than 4 controls: the third and fourth derivatives vanish.
    const Vec3 q[3] = {{0, 0, 1}, {1, 2, 1}, {3, -1, 1}};
    const DerivativeBounds b = derivativeBounds(q, 3);
    EXPECT_EQ(b.third, 0.0);
    EXPECT_EQ(b.fourth, 0.0);
}

// ---------------------------------------------------------------------------------------------
// 4. polynomialPieceCertificate

/// The certificate of the piece [u0, u1] of c against the chord a -> a + d, given f at its ends.
double pieceCert(const Bezier& c, const DerivativeBounds& b, Vec2 d, double u0, double u1, double fa, double fb) {
    return polynomialPieceCertificate(d, glm::length(d), u1 - u0, fa, fb, c.at(u0, 1), c.at(u0, 2), c.at(u1, 1),
                                      c.at(u1, 2), b);
}

struct RatioStats {
    double tightest = 1e300, loosest = 0.0;
    int checked = 0;
    void add(double bound, double truth) {
        ++checked;
        if (truth > 1e-14) {
            tightest = std::min(tightest, bound / truth);
            loosest = std::max(loosest, bound / truth);
        }
    }
};

TEST(FlattenCertificate, PolynomialPieceBoundsDenseSamples) {
    std::mt19937 rng(90210);
    std::uniform_real_distribution<double> unit(0.0, 1.0), logDu(std::log(1e-3), 0.0);
    for (int degree : {3, 5}) {
        RatioStats whole, split;
        int wholeTrials = 0, splitTrials = 0, lineOnly = 0;
        for (int curve = 0; curve < 60; ++curve) {
            const Bezier c = randomBezier(rng, degree);
            const DerivativeBounds bounds = c.bounds();
            auto eval = [&](double u) { return c.at(u); };
            for (int trial = 0; trial < 12; ++trial) {
                const double u0 = unit(rng) * 0.999;
                const double du = std::min(std::exp(logDu(rng)), 1.0 - u0);
                const double u2 = u0 + du;
                const Vec2 a = c.at(u0), d = c.at(u2) - a;
                const double len = glm::length(d);
                if (len < 1e-9) continue;
                // The whole piece: fa = fb = 0.
                ++wholeTrials;
                const double cert = pieceCert(c, bounds, d, u0, u2, 0.0, 0.0);
                if (cert >= 0.0) {
                    const Sampled s = sampleAgainstChord(eval, u0, u2, a, d);
                    ASSERT_TRUE(s.monotone) << "degree " << degree << " curve " << curve << " [" << u0 << ", " << u2
                                            << "]: certified, but the projection goes backwards";
                    ASSERT_LE(s.segment * len, cert * (1.0 + 1e-9) + 1e-14 * len)
                        << "degree " << degree << " curve " << curve << " [" << u0 << ", " << u2 << "] bound "
                        << cert << " true " << s.segment * len;
                    whole.add(cert, s.segment * len);
                }
                // Two consecutive pieces of the same chord, split at u1.
                const double u1 = u0 + du * (0.1 + 0.8 * unit(rng));
                ++splitTrials;
                const double f1 = cross(d, c.at(u1) - a);
                const double c1 = pieceCert(c, bounds, d, u0, u1, 0.0, f1);
                const double c2 = pieceCert(c, bounds, d, u1, u2, f1, 0.0);
                const bool both = c1 >= 0.0 && c2 >= 0.0;
                const double pieces[2][3] = {{u0, u1, c1}, {u1, u2, c2}};
                for (const auto& piece : pieces) {
                    if (piece[2] < 0.0) continue;
                    const Sampled s = sampleAgainstChord(eval, piece[0], piece[1], a, d);
                    ASSERT_TRUE(s.monotone) << "degree " << degree << " curve " << curve << " piece [" << piece[0]
                                            << ", " << piece[1] << "] of [" << u0 << ", " << u2 << "]";
                    // Alone, a piece is proven against the chord's line; with its neighbour also
                    // proven the chord's projection is monotone and the bound holds for the segment.
                    const double truth = (both ? s.segment : s.line) * len;
                    ASSERT_LE(truth, piece[2] * (1.0 + 1e-9) + 1e-14 * len)
                        << "degree " << degree << " curve " << curve << " piece [" << piece[0] << ", " << piece[1]
                        << "] of [" << u0 << ", " << u2 << "] fa/fb " << f1 << " bound " << piece[2] << " true "
                        << truth;
                    if (both) split.add(piece[2], truth);
                    else ++lineOnly;
                }
            }
        }
        std::printf("polynomialPieceCertificate degree %d: whole %d/%d certified, bound/true in [%.6f, %.3f]; "
                    "split pieces %d certified in pairs of %d chords (+%d alone), bound/true in [%.6f, %.3f]\n",
                    degree, whole.checked, wholeTrials, whole.tightest, whole.loosest, split.checked, splitTrials,
                    lineOnly, split.tightest, split.loosest);
        // Not vacuous: most short pieces are proven.
        EXPECT_GT(whole.checked, wholeTrials / 3);
        EXPECT_GT(split.checked, splitTrials / 3);
    }
}

/// The cubic Bézier approximating the unit quarter circle from (1, 0) to (0, 1).
Bezier circleCubic() {
    const double k = 4.0 / 3.0 * (std::sqrt(2.0) - 1.0);
    return Bezier({{1, 0}, {1, k}, {k, 1}, {0, 1}});
}

TEST(FlattenCertificate, PolynomialPieceIsTightOnACircularArc) {
    const Bezier c = circleCubic();
    const DerivativeBounds bounds = c.bounds();
    auto eval = [&](double u) { return c.at(u); };
    double worstWhole = 0.0, worstSplit = 0.0;
    for (double du : {0.02, 0.05, 0.1}) {
        for (double u0 = 0.0; u0 + du <= 1.0 + 1e-12; u0 += 0.07) {
            const double u2 = u0 + du;
            const Vec2 a = c.at(u0), d = c.at(u2) - a;
            const double len = glm::length(d);
            const double cert = pieceCert(c, bounds, d, u0, u2, 0.0, 0.0);
            ASSERT_GE(cert, 0.0) << "a short circular piece [" << u0 << ", " << u2 << "] is not proven";
            const double truth = sampleAgainstChord(eval, u0, u2, a, d).segment * len;
            ASSERT_GE(cert, truth * (1.0 - 1e-9));
            EXPECT_LE(cert, 1.1 * truth) << "[" << u0 << ", " << u2 << "]";
            worstWhole = std::max(worstWhole, cert / truth);
            // Split in the middle: the larger of the two pieces' bounds against the chord's truth.
            const double u1 = 0.5 * (u0 + u2);
            const double f1 = cross(d, c.at(u1) - a);
            const double c1 = pieceCert(c, bounds, d, u0, u1, 0.0, f1);
            const double c2 = pieceCert(c, bounds, d, u1, u2, f1, 0.0);
            ASSERT_GE(c1, 0.0);
            ASSERT_GE(c2, 0.0);
            const double splitBound = std::max(c1, c2);
            ASSERT_GE(splitBound, truth * (1.0 - 1e-9));
            EXPECT_LE(splitBound, 1.1 * truth) << "split [" << u0 << ", " << u1 << ", " << u2 << "]";
            worstSplit = std::max(worstSplit, splitBound / truth);
        }
    }
    std::printf("circular arc: worst bound/true whole %.6f, split in two %.6f\n", worstWhole, worstSplit);
}

TEST(FlattenCertificate, PolynomialPieceRefusesABackwardProjection) {
    // A loop: the chord (0,0) -> (1,0) with x running 0 -> beyond 1 -> below 0 -> 1. Both ends'
    // projection speeds are positive (9), so only the third-derivative term can refuse it.
    {
        const Bezier c({{0, 0}, {3, 1}, {-2, 1}, {1, 0}});
        const Vec2 a = c.at(0.0), d = c.at(1.0) - a;
        ASSERT_GT(glm::dot(d, c.at(0.0, 1)), 0.0);
        ASSERT_GT(glm::dot(d, c.at(1.0, 1)), 0.0);
        ASSERT_FALSE(sampleAgainstChord([&](double u) { return c.at(u); }, 0.0, 1.0, a, d).monotone);
        EXPECT_LT(pieceCert(c, c.bounds(), d, 0.0, 1.0, 0.0, 0.0), 0.0);
    }
    // A cusp: x' = 3 (1 - 2u)^2 vanishes at u = 1/2; the projection stalls, not proven.
    {
        const Bezier c({{0, 0}, {1, 1}, {0, 1}, {1, 0}});
        const Vec2 a = c.at(0.0), d = c.at(1.0) - a;
        EXPECT_NEAR(glm::length(c.at(0.5, 1)), 0.0, 1e-12);
        EXPECT_LT(pieceCert(c, c.bounds(), d, 0.0, 1.0, 0.0, 0.0), 0.0);
    }
    // A hairpin of degree 5 whose chord runs against its middle; and a piece whose end already
    // runs backwards.
    {
        const Bezier c({{0, 0}, {2, 0.5}, {2, 1}, {-1.5, 1}, {-1.5, 0.5}, {1, 0}});
        const Vec2 a = c.at(0.0), d = c.at(1.0) - a;
        ASSERT_GT(glm::dot(d, c.at(0.0, 1)), 0.0);
        ASSERT_GT(glm::dot(d, c.at(1.0, 1)), 0.0);
        ASSERT_FALSE(sampleAgainstChord([&](double u) { return c.at(u); }, 0.0, 1.0, a, d).monotone);
        EXPECT_LT(pieceCert(c, c.bounds(), d, 0.0, 1.0, 0.0, 0.0), 0.0);
        const double u1 = 0.5, f1 = cross(d, c.at(u1) - a);
        ASSERT_LT(glm::dot(d, c.at(u1, 1)), 0.0);
        EXPECT_LT(pieceCert(c, c.bounds(), d, 0.0, u1, 0.0, f1), 0.0);
        EXPECT_LT(pieceCert(c, c.bounds(), d, u1, 1.0, f1, 0.0), 0.0);
    }
}

// ---------------------------------------------------------------------------------------------
// 4b. hermitePieceCertificate (pieces above cubics)

flat::HigherDerivativeBounds higherBounds(const Bezier& c) {
    std::vector<Vec3> q;
    for (Vec2 p : c.ctrl) q.emplace_back(p.x, p.y, 1.0);
    return flat::higherDerivativeBounds(q.data(), q.size());
}

double hermiteCert(const Bezier& c, const flat::HigherDerivativeBounds& b, Vec2 d, double u0, double u1, double fa,
                   double fb) {
    return flat::hermitePieceCertificate(d, glm::length(d), u1 - u0, fa, fb, c.at(u0, 1), c.at(u0, 2), c.at(u0, 3),
                                         c.at(u1, 1), c.at(u1, 2), c.at(u1, 3), b);
}

TEST(FlattenCertificate, HigherDerivativeBoundsHoldOnDenseSamples) {
    std::mt19937 rng(4242);
    for (int degree : {4, 5, 6, 7, 10}) {
        for (int curve = 0; curve < 20; ++curve) {
            const Bezier c = randomBezier(rng, degree);
            const flat::HigherDerivativeBounds b = higherBounds(c);
            double fifth = 0.0, sixth = 0.0;
            for (int j = 0; j <= 2000; ++j) {
                const double u = j / 2000.0;
                fifth = std::max(fifth, glm::length(c.at(u, 5)));
                sixth = std::max(sixth, glm::length(c.at(u, 6)));
            }
            ASSERT_GE(b.fifth, fifth * (1.0 - 1e-12)) << "degree " << degree;
            ASSERT_GE(b.sixth, sixth * (1.0 - 1e-12)) << "degree " << degree;
            if (degree < 5) {
                EXPECT_EQ(b.fifth, 0.0);
            }
            if (degree < 6) {
                EXPECT_EQ(b.sixth, 0.0);
            }
            if (degree == 6) {
                EXPECT_NEAR(b.sixth, sixth, 1e-9 * sixth);  // constant: exact
            }
        }
    }
}

TEST(FlattenCertificate, HermitePieceBoundsDenseSamples) {
    std::mt19937 rng(5150);
    std::uniform_real_distribution<double> unit(0.0, 1.0), logDu(std::log(1e-3), std::log(0.5));
    for (int degree : {4, 5, 7, 10}) {
        RatioStats whole, split, tight;
        int wholeTrials = 0, splitTrials = 0;
        for (int curve = 0; curve < 60; ++curve) {
            const Bezier c = randomBezier(rng, degree);
            const flat::HigherDerivativeBounds bounds = higherBounds(c);
            auto eval = [&](double u) { return c.at(u); };
            for (int trial = 0; trial < 12; ++trial) {
                const double du = std::exp(logDu(rng));
                const double u0 = unit(rng) * (1.0 - du), u2 = u0 + du;
                const Vec2 a = c.at(u0), d = c.at(u2) - a;
                const double len = glm::length(d);
                if (len < 1e-9) continue;
                ++wholeTrials;
                const double cert = hermiteCert(c, bounds, d, u0, u2, 0.0, 0.0);
                if (cert >= 0.0) {
                    const Sampled s = sampleAgainstChord(eval, u0, u2, a, d);
                    ASSERT_TRUE(s.monotone) << "degree " << degree << " curve " << curve << " [" << u0 << ", " << u2
                                            << "]: certified, but the projection goes backwards";
                    ASSERT_LE(s.segment * len, cert * (1.0 + 1e-9) + 1e-14 * len)
                        << "degree " << degree << " curve " << curve << " [" << u0 << ", " << u2 << "]";
                    whole.add(cert, s.segment * len);
                    if (du < 0.05) tight.add(cert, s.segment * len);
                }
                const double u1 = u0 + du * (0.1 + 0.8 * unit(rng));
                ++splitTrials;
                const double f1 = cross(d, c.at(u1) - a);
                const double c1 = hermiteCert(c, bounds, d, u0, u1, 0.0, f1);
                const double c2 = hermiteCert(c, bounds, d, u1, u2, f1, 0.0);
                const bool both = c1 >= 0.0 && c2 >= 0.0;
                const double pieces[2][3] = {{u0, u1, c1}, {u1, u2, c2}};
                for (const auto& piece : pieces) {
                    if (piece[2] < 0.0) continue;
                    const Sampled s = sampleAgainstChord(eval, piece[0], piece[1], a, d);
                    ASSERT_TRUE(s.monotone) << "degree " << degree << " piece [" << piece[0] << ", " << piece[1] << "]";
                    const double truth = (both ? s.segment : s.line) * len;
                    ASSERT_LE(truth, piece[2] * (1.0 + 1e-9) + 1e-14 * len)
                        << "degree " << degree << " curve " << curve << " piece [" << piece[0] << ", " << piece[1]
                        << "] of [" << u0 << ", " << u2 << "]";
                    if (both) split.add(piece[2], truth);
                }
            }
        }
        std::printf("hermitePieceCertificate degree %d: whole %d/%d certified, bound/true in [%.6f, %.3f] "
                    "(du < 0.05: up to %.4f); split pieces %d of %d chords, bound/true in [%.6f, %.3f]\n",
                    degree, whole.checked, wholeTrials, whole.tightest, whole.loosest, tight.loosest, split.checked,
                    splitTrials, split.tightest, split.loosest);
        EXPECT_GT(whole.checked, wholeTrials / 3);
        EXPECT_GT(split.checked, splitTrials / 3);
        // Short pieces are nearly exact: the Hermite remainders fall with du^4 and du^6.
        EXPECT_LT(tight.loosest, 1.5) << "degree " << degree;
    }
}

TEST(FlattenCertificate, HermitePieceIsExactOnCubicsWrittenAsQuintics) {
    // A cubic arc degree-elevated twice: f'' is linear, so alpha = beta = 0, there is no
    // remainder, and the bound is at most what polynomialPieceCertificate gives for the cubic
    // itself and within the samples' 2% of the truth.
    const Bezier cubic = circleCubic();
    std::vector<Vec2> q = cubic.ctrl;
    for (int e = 0; e < 2; ++e) {
        const std::size_t n = q.size();
        std::vector<Vec2> up(n + 1);
        up[0] = q[0], up[n] = q[n - 1];
        for (std::size_t i = 1; i < n; ++i)
            up[i] = (static_cast<double>(i) / n) * q[i - 1] + (1.0 - static_cast<double>(i) / n) * q[i];
        q = up;
    }
    const Bezier quintic(q);
    for (double u0 : {0.0, 0.3, 0.6}) {
        const double u1 = u0 + 0.25;
        const Vec2 a = cubic.at(u0), d = cubic.at(u1) - a;
        const double h = hermiteCert(quintic, higherBounds(quintic), d, u0, u1, 0.0, 0.0);
        const double p = pieceCert(cubic, cubic.bounds(), d, u0, u1, 0.0, 0.0);
        const double truth = sampleAgainstChord([&](double u) { return cubic.at(u); }, u0, u1, a, d).segment *
                             glm::length(d);
        EXPECT_LE(h, p * (1.0 + 1e-9)) << u0;
        EXPECT_GE(h, truth * (1.0 - 1e-9)) << u0;
        EXPECT_LE(h, truth * 1.02) << u0;
    }
}

// Pieces whose chord ends show little of what happens between them: f'' is zero at both ends
// (and f''' too, for the bulge), or the projection's speed and slope are those of an evenly run
// chord. Only one of the certificate's smaller terms stands between each of them and a bound of
// 0 (or a projection claimed to rise), so each of those terms is tested here: without it the
// bound falls below the sampled truth.
TEST(FlattenCertificate, HermitePieceSeesWhatTheEndsCannot) {
    struct Outcome {
        double cert;
        Sampled s;
    };
    auto check = [](const char* what, const std::vector<Vec2>& power) {
        const Bezier c(testing::bezierFromPower(power));
        EXPECT_LT(glm::length(c.deCasteljau(0.37) - c.at(0.37)), 1e-12) << what;
        const Vec2 a = c.at(0.0), d = c.at(1.0) - a;
        const double cert = hermiteCert(c, higherBounds(c), d, 0.0, 1.0, 0.0, 0.0);
        return Outcome{cert, sampleAgainstChord([&](double u) { return c.at(u); }, 0.0, 1.0, a, d, 20000)};
    };
    {
        // f'' = K u^2 (1 - u)^2: zero with its slope at both ends, so the Hermite interpolant of
        // f'' is 0 and the sixth-derivative remainder (max|f^(6)| / 3072 = 24 K / 3072) is the
        // whole bound. Degree 6: y = K (u^4/12 - u^5/10 + u^6/30 - u/60), x = u.
        const double K = 1.0;
        const Outcome o = check("bulge", {Vec2(0.0), Vec2(1.0, -K / 60.0), Vec2(0.0), Vec2(0.0),
                                          Vec2(0.0, K / 12.0), Vec2(0.0, -K / 10.0), Vec2(0.0, K / 30.0)});
        EXPECT_NEAR(o.s.segment, 0.005729 * K, 1e-6);
        EXPECT_GE(o.cert, o.s.segment * (1.0 - 1e-9)) << "the remainder term (sixth derivative)";
        EXPECT_LE(o.cert, 1.5 * o.s.segment);
    }
    {
        // f'' = K u (1 - u)^2: zero at both ends, slope K at u = 0 and 0 at u = 1, so
        // alpha = K and beta = 0, and the Hermite correction |alpha| kHermiteCorrectionArc is
        // the whole bound (degree 5: no remainder). y = K (u^3/6 - u^4/6 + u^5/20 - u/20), x = u.
        const double K = 1.0;
        const Outcome o = check("slope", {Vec2(0.0), Vec2(1.0, -K / 20.0), Vec2(0.0), Vec2(0.0, K / 6.0),
                                          Vec2(0.0, -K / 6.0), Vec2(0.0, K / 20.0)});
        EXPECT_NEAR(o.s.segment, 0.0132263 * K, 1e-6);
        EXPECT_GE(o.cert, o.s.segment * (1.0 - 1e-9)) << "the Hermite correction (alpha)";
        EXPECT_LE(o.cert, 1.05 * o.s.segment);
    }
    {
        // Its mirror, f'' = K u^2 (1 - u): the slope -K at u = 1, so alpha = 0 and beta = K.
        // y = K (u^4/12 - u^5/20 - u/30), x = u.
        const double K = 1.0;
        const Outcome o = check("slope at the end", {Vec2(0.0), Vec2(1.0, -K / 30.0), Vec2(0.0), Vec2(0.0),
                                                     Vec2(0.0, K / 12.0), Vec2(0.0, -K / 20.0)});
        EXPECT_NEAR(o.s.segment, 0.0132263 * K, 1e-6);
        EXPECT_GE(o.cert, o.s.segment * (1.0 - 1e-9)) << "the Hermite correction (beta)";
        EXPECT_LE(o.cert, 1.05 * o.s.segment);
    }
    {
        // x' = 1 - 70 u^4 (1 - u)^2 on the x axis: speed 1 and slope 0 at both ends, but it runs
        // past its end (x = 0.35 near u = 0.48, against x(1) = 1/3) and back. Only the
        // fifth-derivative term of the projection test sees it, and the certificate must refuse.
        // x = u - 70 (u^5/5 - u^6/3 + u^7/7).
        const Outcome o = check("overshoot", {Vec2(0.0), Vec2(1.0, 0.0), Vec2(0.0), Vec2(0.0), Vec2(0.0),
                                              Vec2(-14.0, 0.0), Vec2(70.0 / 3.0, 0.0), Vec2(-10.0, 0.0)});
        EXPECT_FALSE(o.s.monotone);
        EXPECT_GT(o.s.segment, 0.015);  // beyond the chord's end, though on its line
        EXPECT_LT(o.cert, 0.0) << "the fifth-derivative term of the projection test";
    }
}

// ---------------------------------------------------------------------------------------------
// 5. conicCertificate

Conic quarterCircle() { return Conic({1, 0}, {1, 1}, {0, 1}, 1.0, std::sqrt(0.5), 1.0); }

TEST(FlattenCertificate, ConicQuarterCircle) {
    const Conic c = quarterCircle();
    auto eval = [&](double u) { return c.at(u); };
    ASSERT_NEAR(glm::length(c.at(0.37)), 1.0, 1e-14);  // really the unit circle
    std::mt19937 rng(314159);
    std::uniform_real_distribution<double> unit(0.0, 1.0), logDu(std::log(1e-3), 0.0);
    RatioStats stats;
    int trials = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const double u0 = unit(rng) * 0.999;
        const double u1 = u0 + std::min(std::exp(logDu(rng)), 1.0 - u0);
        const Vec2 a = c.at(u0), d = c.at(u1) - a;
        const double len = glm::length(d);
        ++trials;
        const double cert = conicCertificate(c.h, a, d, u0, u1, 0.0, 0.0);
        if (cert < 0.0) continue;
        const Sampled s = sampleAgainstChord(eval, u0, u1, a, d);
        ASSERT_TRUE(s.monotone);
        const double truth = s.segment * len;
        ASSERT_LE(truth, cert * (1.0 + 1e-9) + 1e-14 * len) << "[" << u0 << ", " << u1 << "]";
        // Against the closed form: a chord of length len of the unit circle has sagitta
        // (len^2 / 4) / (1 + sqrt(1 - len^2 / 4)).
        const double sagitta = (len * len / 4.0) / (1.0 + std::sqrt(1.0 - len * len / 4.0));
        ASSERT_LE(sagitta * len, cert * (1.0 + 1e-9)) << "[" << u0 << ", " << u1 << "]";
        stats.add(cert, sagitta * len);
    }
    std::printf("conic quarter circle: %d/%d certified, bound/sagitta in [%.6f, %.4f]\n", stats.checked, trials,
                stats.tightest, stats.loosest);
    EXPECT_EQ(stats.checked, trials);  // every arc of a quarter circle projects monotonically

    // Short arcs: within 1% of the sagitta.
    double worstShort = 0.0;
    for (double u0 = 0.0; u0 <= 0.99; u0 += 0.03) {
        const double u1 = u0 + 0.01;
        const Vec2 a = c.at(u0), d = c.at(u1) - a;
        const double len = glm::length(d);
        const double cert = conicCertificate(c.h, a, d, u0, u1, 0.0, 0.0);
        ASSERT_GE(cert, 0.0);
        const double sagitta = (len * len / 4.0) / (1.0 + std::sqrt(1.0 - len * len / 4.0));
        EXPECT_GE(cert, sagitta * len * (1.0 - 1e-9));
        EXPECT_LE(cert, 1.01 * sagitta * len) << "[" << u0 << ", " << u1 << "]";
        worstShort = std::max(worstShort, cert / (sagitta * len));
    }
    std::printf("conic quarter circle, du = 0.01: worst bound/sagitta %.6f\n", worstShort);
}

TEST(FlattenCertificate, ConicRandomPositiveWeights) {
    std::mt19937 rng(27182818);
    std::uniform_real_distribution<double> coord(-1.0, 1.0), unit(0.0, 1.0), logW(std::log(0.05), std::log(5.0)),
        logDu(std::log(1e-3), 0.0);
    RatioStats whole, split;
    int wholeTrials = 0, splitTrials = 0, lineOnly = 0;
    for (int curve = 0; curve < 80; ++curve) {
        const Conic c({coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)},
                      std::exp(0.5 * logW(rng)), std::exp(logW(rng)), std::exp(0.5 * logW(rng)));
        auto eval = [&](double u) { return c.at(u); };
        for (int trial = 0; trial < 10; ++trial) {
            const double u0 = unit(rng) * 0.999;
            const double u2 = u0 + std::min(std::exp(logDu(rng)), 1.0 - u0);
            const Vec2 a = c.at(u0), d = c.at(u2) - a;
            const double len = glm::length(d);
            if (len < 1e-9) continue;
            ++wholeTrials;
            const double cert = conicCertificate(c.h, a, d, u0, u2, 0.0, 0.0);
            if (cert >= 0.0) {
                const Sampled s = sampleAgainstChord(eval, u0, u2, a, d);
                ASSERT_TRUE(s.monotone) << "conic " << curve << " [" << u0 << ", " << u2 << "]";
                ASSERT_LE(s.segment * len, cert * (1.0 + 1e-9) + 1e-14 * len)
                    << "conic " << curve << " [" << u0 << ", " << u2 << "] bound " << cert << " true "
                    << s.segment * len;
                whole.add(cert, s.segment * len);
            }
            const double u1 = u0 + (u2 - u0) * (0.1 + 0.8 * unit(rng));
            ++splitTrials;
            const double f1 = cross(d, c.at(u1) - a);
            const double c1 = conicCertificate(c.h, a, d, u0, u1, 0.0, f1);
            const double c2 = conicCertificate(c.h, a, d, u1, u2, f1, 0.0);
            const bool both = c1 >= 0.0 && c2 >= 0.0;
            const double pieces[2][3] = {{u0, u1, c1}, {u1, u2, c2}};
            for (const auto& piece : pieces) {
                if (piece[2] < 0.0) continue;
                const Sampled s = sampleAgainstChord(eval, piece[0], piece[1], a, d);
                ASSERT_TRUE(s.monotone) << "conic " << curve << " piece [" << piece[0] << ", " << piece[1] << "]";
                const double truth = (both ? s.segment : s.line) * len;
                ASSERT_LE(truth, piece[2] * (1.0 + 1e-9) + 1e-14 * len)
                    << "conic " << curve << " piece [" << piece[0] << ", " << piece[1] << "] of [" << u0 << ", "
                    << u2 << "] bound " << piece[2] << " true " << truth;
                if (both) split.add(piece[2], truth);
                else ++lineOnly;
            }
        }
    }
    std::printf("conic random: whole %d/%d certified, bound/true in [%.6f, %.3f]; split pieces %d in pairs of %d "
                "chords (+%d alone), bound/true in [%.6f, %.3f]\n",
                whole.checked, wholeTrials, whole.tightest, whole.loosest, split.checked, splitTrials, lineOnly,
                split.tightest, split.loosest);
    EXPECT_GT(whole.checked, wholeTrials / 3);
    EXPECT_GT(split.checked, splitTrials / 3);
}

}  // namespace
}  // namespace curvedit::core
