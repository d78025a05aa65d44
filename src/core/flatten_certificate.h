// The cheap chord certificate: a proof that a chord is within eps of its sub-arc built from what
// the flattener already has at the chord's two ends (the points and their first two
// derivatives), a couple of dozen multiplications and no square root of its own. Where it
// proves a chord, the exact measurements of flatten_chord.h are never run. Not public API.
//
// The idea. Let the sub-arc run over v in [0, 1] from the chord's start a to its end a + d, and
// let f(v) = cross(d, p(v) - a): the distance from the chord's *line* times |d|. Both ends lie on
// the curve, so f(0) = f(1) = 0, and f'' = cross(d, p''). A function that vanishes at both ends
// is bounded by its second derivative alone:
//   - if f'' is linear, from A at v = 0 to B at v = 1 (a cubic piece), then exactly
//         f(v) = -v (1 - v) / 6 * (A (2 - v) + B (1 + v)),
//     so  |f| <= min(c (|A| + |B|), max(|2A + B|, |A + 2B|) / 24),  c = max v(1-v)(2-v)/6
//     = 1 / (9 sqrt 3); the second form is exact on a circle-like arc (A = B: |f| = |A| / 8),
//     the first when one end is an inflection (A = 0);
//   - whatever f'' is,  |f| <= max|f''| / 8  (linear interpolation error), so a part of f''
//     that is not linear adds at most max|r| / 8, where r is f'' minus its linear interpolant,
//     itself at most max|r''| / 8 = max|cross(d, p'''')| / 8;
//   - a chord across segment joints is taken piece by piece: on each piece f is its linear
//     interpolant between its end values (at a joint, cross(d, joint - a), exact from the
//     segment's end control) plus a function that vanishes at both ends, bounded as above; the
//     sum is a concave cubic whose largest value has a closed form (concaveArcMax).
// The distance to the chord *segment* equals the distance to its line when the sub-arc's
// projection onto the chord runs monotonically from 0 to |d|^2: dot(d, p') > 0 all along, which
// a lower bound through the third derivative shows. Then every chord point also has a curve
// point at the same projection within the bound: the bound holds in both directions.
//
// A conic piece (rational quadratic, homogeneous h(u) = (w x, w y, w)) has N(u) = cross(d,
// h(u) - a w(u)) quadratic and zero at both ends, so N = K (u - u0)(u - u1) and the distance is
// at most |K| du^2 / 4 / (|d| min w): exact up to how much w varies over the piece.
#pragma once
#include "core/vec.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace curvedit::core::flat {

/// max over v in [0,1] of v (1 - v)(2 - v) / 6 = 1 / (9 sqrt 3), rounded up.
inline constexpr double kLinearCurvatureArc = 0.06415002990995843;
/// The largest |f| on [0, 1] for f(0) = f(1) = 0 and f'' linear from a to b (see above).
inline double arcBoundFromEnds(double a, double b) {
    const double oneSided = kLinearCurvatureArc * (std::abs(a) + std::abs(b));
    const double symmetric = std::max(std::abs(2.0 * a + b), std::abs(a + 2.0 * b)) * (1.0 / 24.0);
    return std::min(oneSided, symmetric);
}

/// The largest value on [0, 1] of
///     h(v) = (1 - v) P + v Q + v (1 - v) (a (2 - v) + b (1 + v)) / 6      (P, Q, a, b >= 0),
/// which bounds |f| when |f| is at most P and Q at the ends and f'' is linear from +-a to +-b.
/// h is concave (h'' = -(a (1 - v) + b v)), so the largest value is at the root of h' or an end.
inline double concaveArcMax(double P, double Q, double a, double b) {
    auto h = [&](double v) { return (1.0 - v) * P + v * Q + v * (1.0 - v) * (a * (2.0 - v) + b * (1.0 + v)) * (1.0 / 6.0); };
    // h'(v) = c0 + c1 v + c2 v^2, falling from c0 to c0 + c1 + c2.
    const double c0 = (Q - P) + (2.0 * a + b) * (1.0 / 6.0), c1 = -a, c2 = 0.5 * (a - b);
    if (c0 <= 0.0) return P;
    if (c0 + c1 + c2 >= 0.0) return Q;
    double v;
    if (std::abs(c2) <= 1e-12 * (std::abs(c1) + std::abs(c0))) {
        v = -c0 / c1;
    } else {
        // The root in (0, 1), in the form without cancellation.
        const double q = -0.5 * (c1 + std::copysign(std::sqrt(std::max(0.0, c1 * c1 - 4.0 * c2 * c0)), c1));
        const double r1 = q / c2, r2 = q != 0.0 ? c0 / q : r1;
        v = r1 > 0.0 && r1 < 1.0 ? r1 : r2;
    }
    return h(std::clamp(v, 0.0, 1.0));
}

/// Bounds of the third and fourth u-derivatives of a polynomial segment over u in [0, 1].
struct DerivativeBounds {
    double third = 0.0, fourth = 0.0;
};

/// The third derivative of a polynomial Bézier segment of degree d is a Bézier curve of degree
/// d - 3 whose controls are d (d - 1)(d - 2) times the third differences of q[0..n): into
/// out[0..n-3), as homogeneous points (w = 1) so that de Casteljau can cut them. n >= 4.
inline void thirdDerivativeControls(const Vec3* q, std::size_t n, Vec3* out) {
    const double d = static_cast<double>(n - 1);
    auto at = [&](std::size_t i) { return Vec2(q[i]); };
    for (std::size_t i = 0; i + 3 < n; ++i)
        out[i] = Vec3(d * (d - 1.0) * (d - 2.0) * (at(i + 3) - 3.0 * at(i + 2) + 3.0 * at(i + 1) - at(i)), 1.0);
}

/// The bounds over a piece whose third derivative has the Bézier controls t[0..h) in a parameter
/// w with d/du = scale d/dw: the curve lies in their hull, and its derivative, the fourth, has
/// the controls (h - 1) scale (t_{i+1} - t_i).
inline DerivativeBounds hodographBounds(const Vec3* t, std::size_t h, double scale) {
    DerivativeBounds b;
    for (std::size_t i = 0; i < h; ++i) {
        b.third = std::max(b.third, glm::length(Vec2(t[i])));
        if (i + 1 < h)
            b.fourth = std::max(b.fourth, static_cast<double>(h - 1) * scale * glm::length(Vec2(t[i + 1]) - Vec2(t[i])));
    }
    return b;
}

/// The bounds of a whole segment from its Bézier controls q[0..n).
inline DerivativeBounds derivativeBounds(const Vec3* q, std::size_t n) {
    if (n < 4) return {};
    constexpr std::size_t kMost = 64;
    if (n - 3 > kMost) return {HUGE_VAL, HUGE_VAL};  // nothing provable: never claim too little
    Vec3 third[kMost];
    thirdDerivativeControls(q, n, third);
    return hodographBounds(third, n - 3, 1.0);
}

/// A polynomial piece p(u), u in [u0, u0 + du], of one segment, against the chord a -> a + d,
/// given fa and fb, |d| times its signed distances from the chord's line at its ends (both 0
/// when the piece is the whole chord), its ends' first and second u-derivatives and its
/// segment's bounds. Returns an upper bound of |d| times the piece's distance to the chord's
/// line, or a negative value when its projection onto the chord cannot be shown to rise
/// (then nothing is proven). When every piece of a chord rises, together they run from 0 to
/// |d|^2 and the bound is one of the distance to the chord segment. len = |d|.
/// enough: where the quick bound (the larger end plus the arc) is already at most this, it is
/// returned without the tighter concave one (callers that only need a proof pass their target).
inline double polynomialPieceCertificate(Vec2 d, double len, double du, double fa, double fb, Vec2 d1a, Vec2 d2a,
                                         Vec2 d1b, Vec2 d2b, const DerivativeBounds& bounds, double enough = -1.0) {
    const double du2 = du * du;
    // Projection speed: dot(d, p') is at least its linear interpolant less du^2/8 max|dot(d, p''')|.
    const double q = std::min(glm::dot(d, d1a), glm::dot(d, d1b)) - du2 * 0.125 * len * bounds.third;
    if (!(q > 0.0)) return -1.0;
    // f = (the linear interpolant of fa, fb) + g, where g vanishes at both ends and g'' = f''.
    const double a = du2 * cross(d, d2a), b = du2 * cross(d, d2b);
    const double P = std::abs(fa), Q = std::abs(fb);
    const double rest = du2 * du2 * (1.0 / 64.0) * len * bounds.fourth;
    const double quick = std::max(P, Q) + arcBoundFromEnds(a, b) + rest;
    if (P == 0.0 && Q == 0.0) return quick;
    if (quick <= enough) return quick;
    return std::min(quick, concaveArcMax(P, Q, std::abs(a), std::abs(b)) + rest);
}

/// Bounds of the fifth and sixth u-derivatives of a polynomial segment over u in [0, 1], for
/// hermitePieceCertificate: the k-th derivative of a Bézier curve of degree d is one of degree
/// d - k whose controls are d!/(d - k)! times the k-th differences of the controls, and it lies
/// in their hull. Both are 0 up to degree 4 (the fifth) and 5 (the sixth).
struct HigherDerivativeBounds {
    double fifth = 0.0, sixth = 0.0;
};
inline HigherDerivativeBounds higherDerivativeBounds(const Vec3* q, std::size_t n) {
    HigherDerivativeBounds b;
    constexpr std::size_t kMost = 64;
    if (n < 6) return b;
    if (n > kMost) return {HUGE_VAL, HUGE_VAL};  // nothing provable: never claim too little
    Vec2 diff[kMost];
    for (std::size_t i = 0; i < n; ++i) diff[i] = Vec2(q[i]);
    const double d = static_cast<double>(n - 1);
    double factor = 1.0;  // d! / (d - k)! after k differences
    for (std::size_t k = 1; k <= 6 && k < n; ++k) {
        for (std::size_t i = 0; i + k < n; ++i) diff[i] = diff[i + 1] - diff[i];
        factor *= d - static_cast<double>(k - 1);
        if (k < 5) continue;
        double most2 = 0.0;
        for (std::size_t i = 0; i + k < n; ++i) most2 = std::max(most2, glm::dot(diff[i], diff[i]));
        (k == 5 ? b.fifth : b.sixth) = factor * std::sqrt(most2);
    }
    return b;
}

/// The values at v = j/8, j = 1..7, of the parts of g (g'' = f'', zero ends) in
/// hermitePieceCertificate: the arc of A and of B (linear f'' from 1 to 0 and from 0 to 1) and
/// G1, G2 (f'' = v (1 - v)^2 and v^2 (1 - v)).
struct HermiteSampleTable {
    double arcA[7]{}, arcB[7]{}, g1[7]{}, g2[7]{};
    constexpr HermiteSampleTable() {
        auto G1 = [](double v) { return v * v * v / 6.0 - v * v * v * v / 6.0 + v * v * v * v * v / 20.0 - v / 20.0; };
        for (int j = 1; j <= 7; ++j) {
            const double v = j / 8.0;
            arcA[j - 1] = -v * (1.0 - v) * (2.0 - v) / 6.0;
            arcB[j - 1] = -v * (1.0 - v) * (1.0 + v) / 6.0;
            g1[j - 1] = G1(v);
            g2[j - 1] = G1(1.0 - v);
        }
    }
};
inline constexpr HermiteSampleTable kHermiteSamples{};

/// max over v in [0,1] of |G(v)| for G'' = v (1 - v)^2, G(0) = G(1) = 0 (at v = 0.4445), rounded up.
inline constexpr double kHermiteCorrectionArc = 0.01322631;

/// polynomialPieceCertificate for polynomial pieces of any degree, from the ends' first three
/// u-derivatives instead of bounds of the third and fourth over the piece. Where f'' is not
/// linear (above cubics), its cubic Hermite interpolant from f'' and f''' at both ends is
///     H = L + alpha v (1 - v)^2 + beta v^2 (1 - v),   alpha = A' - (B - A),  beta = (B - A) - B'
/// (L linear from A to B, the ends' f''; A', B' their f'''), and |f'' - H| <= max|f^(6)| / 384.
/// So the g with g'' = f'' and g = 0 at both ends has
///     |g| <= arcBoundFromEnds(A, B) + |alpha G1 + beta G2| + max|f^(6)| / (384 * 8),
/// where G1, G2 <= 0 solve G'' = v (1 - v)^2 and its mirror with zero ends, and G1 + G2 solves
/// G'' = v (1 - v) (largest |.| 5/192): |alpha G1 + beta G2| is at most
/// min((|alpha| + |beta|) kHermiteCorrectionArc, max(|alpha|, |beta|) 5/192).
/// The projection speed psi = dot(d, p') the same way: its Hermite interpolant from psi and psi'
/// at both ends has the Bernstein coefficients psi0, psi0 + psi0'/3, psi1 - psi1'/3, psi1 (its
/// smallest value is at least theirs), and psi is within max|psi''''| / 384 of it.
/// The remainders need only the whole segment's fifth and sixth derivative bounds, which are
/// tiny beside a chord's share (they come with du^4 and du^6); up to degree 5 the interpolants
/// are exact. Where that quick bound is not enough, the part of f with f'' = H is evaluated at
/// v = j/8 from tabled values, plus (1/8)^2 / 8 max|H| for between the samples: within about 2%
/// of the truth on short pieces. No sub-pieces, no search. Returns what
/// polynomialPieceCertificate returns.
inline double hermitePieceCertificate(Vec2 d, double len, double du, double fa, double fb, Vec2 d1a, Vec2 d2a,
                                      Vec2 d3a, Vec2 d1b, Vec2 d2b, Vec2 d3b, const HigherDerivativeBounds& bounds,
                                      double enough = -1.0) {
    const double du2 = du * du, du4 = du2 * du2;
    const double psi0 = glm::dot(d, d1a), psi1 = glm::dot(d, d1b);
    const double slope0 = du * glm::dot(d, d2a), slope1 = du * glm::dot(d, d2b);
    const double lowest = std::min(std::min(psi0, psi1), std::min(psi0 + slope0 * (1.0 / 3.0), psi1 - slope1 * (1.0 / 3.0)));
    const double q = lowest - du4 * (1.0 / 384.0) * len * bounds.fifth;
    if (!(q > 0.0)) return -1.0;
    const double a = du2 * cross(d, d2a), b = du2 * cross(d, d2b);
    const double a1 = du2 * du * cross(d, d3a), b1 = du2 * du * cross(d, d3b);
    const double al = a1 - (b - a), be = (b - a) - b1;  // alpha and beta above, signed
    const double alpha = std::abs(al), beta = std::abs(be);
    const double correction = std::min((alpha + beta) * kHermiteCorrectionArc, std::max(alpha, beta) * (5.0 / 192.0));
    const double remainder = du4 * du2 * (1.0 / 3072.0) * len * bounds.sixth;
    const double P = std::abs(fa), Q = std::abs(fb);
    const double quick = std::max(P, Q) + arcBoundFromEnds(a, b) + correction + remainder;
    if (quick <= enough) return quick;
    // Tighter: f with f'' = H itself at v = j/8 (the end values' line plus the tabled parts),
    // and between samples at most (1/8)^2 / 8 max|H| more.
    double most = std::max(P, Q);
    for (int j = 0; j < 7; ++j) {
        const double v = (j + 1) / 8.0;
        const double value = fa + (fb - fa) * v + a * kHermiteSamples.arcA[j] + b * kHermiteSamples.arcB[j] +
                             al * kHermiteSamples.g1[j] + be * kHermiteSamples.g2[j];
        most = std::max(most, std::abs(value));
    }
    const double hMax = std::max(std::abs(a), std::abs(b)) + (4.0 / 27.0) * (alpha + beta);
    return std::min(quick, most + hMax * (1.0 / 512.0) + remainder);
}

/// A conic piece, homogeneous power form h[0..3) in u, over [u0, u1], against the chord a -> a + d,
/// with fa, fb as for polynomialPieceCertificate, and what it returns means the same.
inline double conicCertificate(const Vec3* h, Vec2 a, Vec2 d, double u0, double u1, double fa, double fb) {
    const double du = u1 - u0;
    auto w = [&](double u) { return (h[2].z * u + h[1].z) * u + h[0].z; };
    // w is quadratic: at least its linear interpolant, less du^2/4 w_2 where it is convex.
    const double wMin = std::min(w(u0), w(u1)) - std::max(0.0, h[2].z) * du * du * 0.25;
    if (!(wMin > 0.0)) return -1.0;
    // The projection dot(d, h - a w) / w rises where M'w - M w' > 0, a quadratic in u (the cubic
    // terms cancel); positive Bernstein coefficients over [u0, u1] show it. (The two ends alone
    // already do: the piece is itself a conic arc, with positive weights w_i and control steps
    // e_i = dot(d, P_(i+1) - P_i), and the coefficients are 2 w0 w1 e0, w0 w2 (e0 + e2) and
    // 2 w1 w2 e2, so positive ends make a positive middle. That test is a redundant guard, kept
    // because it is one comparison; in rounding it can only refuse a chord.)
    const double m0 = glm::dot(d, Vec2(h[0]) - a * h[0].z), m1 = glm::dot(d, Vec2(h[1]) - a * h[1].z),
                 m2 = glm::dot(d, Vec2(h[2]) - a * h[2].z);
    const double q0c = m1 * h[0].z - m0 * h[1].z, q1c = 2.0 * (m2 * h[0].z - m0 * h[2].z), q2c = m2 * h[1].z - m1 * h[2].z;
    const double qa = (q2c * u0 + q1c) * u0 + q0c, qb = (q2c * u1 + q1c) * u1 + q0c;
    const double slope = 2.0 * q2c * u0 + q1c;
    if (!(qa > 0.0 && qb > 0.0 && qa + 0.5 * du * slope > 0.0)) return -1.0;
    // N = w f is quadratic: its linear interpolant plus k (u - u0)(u - u1).
    const double k = cross(d, Vec2(h[2]) - a * h[2].z);
    const double ends = std::max(std::abs(w(u0) * fa), std::abs(w(u1) * fb));
    return (ends + std::abs(k) * du * du * 0.25) / wMin;
}

}  // namespace curvedit::core::flat
