// How far a piece of a segment strays from a chord: the measurement the adaptive flattener places
// its chords by and the proof it keeps them by (see flatten.h, steps 3 and 4). Not public API.
//
// A piece is described by its local power form: the segment over u = u0 + v * delta, v in [0, 1],
// written as sum_k e_k v^k (homogeneous for conics). The coefficients come from a Taylor shift of
// the segment's power form at u0, done once per chord start; every trial chord end then only
// rescales them by delta^k. That is what makes a trial cheap enough to try several per chord.
#pragma once
#include "core/vec.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace curvedit::core::flat {

/// In place: the power coefficients c[0..n) of a polynomial in u become those of the same
/// polynomial in (u - u0), i.e. c_k = p^(k)(u0) / k!. O(n^2). T is double, Vec2 or Vec3.
template <class T>
void taylorShift(T* c, std::size_t n, double u0) {
    if (u0 == 0.0) return;
    for (std::size_t k = 0; k + 1 < n; ++k)
        for (std::size_t j = n - 1; j > k; --j) c[j - 1] += u0 * c[j];
}

/// The chord a -> a + d, with |d|^2, |d| and 1 / |d| precomputed (|d| > 0).
struct Chord {
    Vec2 a{0.0}, d{0.0};
    double dd = 0.0, len = 0.0, inv = 0.0;
    Chord(Vec2 from, Vec2 to) : a(from), d(to - from), dd(glm::dot(d, d)), len(std::sqrt(dd)), inv(1.0 / len) {}
};

/// What one piece contributes to a chord's deviation.
///   line:      largest distance of the piece from the chord's line (exact, or the largest of
///              the samples for sampled pieces);
///   lineBound: an upper bound of that (equal to line when exact);
///   overshoot: an upper bound of how far the piece's projection onto the line leaves the chord
///              (0 in the usual case). Distance to the chord segment <= lineBound + overshoot.
struct PieceDeviation {
    double line = 0.0;
    double lineBound = 0.0;
    double overshoot = 0.0;
};

/// Exact deviation of a polynomial piece of degree <= 3: e[0..4) are its local power
/// coefficients (positions, not relative to the chord).
PieceDeviation cubicPieceDeviation(const Vec2* e, const Chord& c);

/// The same bounded from 9 samples v = j / 8 and the rise bound of polynomialPieceDeviation
/// (N'' is linear here, so max |N''| is exact): line = lineBound = the largest sample plus
/// max |N''| / 512, above the exact value by at most that (about 1.6% of a symmetric arc's
/// deviation). Placing by this bound makes every placed chord proven; it needs no square root
/// or division before the comparison with a target, so trials are cheap.
/// How far the projection of a cubic piece leaves the chord when it is not plainly monotone
/// (s: the projection's power coefficients, times |d|).
double cubicOvershootHull(const double* s, const Chord& c);

/// The overshoot of a cubic piece: in the usual case its projection is monotone
/// (S' >= s1 - 2 |s2| - 3 |s3| > 0) and ranges between its ends.
inline double cubicOvershoot(const Vec2* e, const Chord& c) {
    const double s[4] = {glm::dot(c.d, e[0] - c.a), glm::dot(c.d, e[1]), glm::dot(c.d, e[2]), glm::dot(c.d, e[3])};
    if (!(s[1] > 2.0 * std::abs(s[2]) + 3.0 * std::abs(s[3]))) return cubicOvershootHull(s, c);
    const double end = s[0] + s[1] + s[2] + s[3];
    return std::max({0.0, -s[0], -end, s[0] - c.dd, end - c.dd}) * c.inv;
}

// Inline: this is the flattener's inner loop.
inline PieceDeviation cubicPieceSampled(const Vec2* e, const Chord& c) {
    const double n0 = cross(c.d, e[0] - c.a), n1 = cross(c.d, e[1]), n2 = cross(c.d, e[2]), n3 = cross(c.d, e[3]);
    // Samples at v = j / 8 (no branches: the largest by max).
    double top = std::max(std::abs(n0), std::abs(n0 + n1 + n2 + n3));
    for (int j = 1; j < 8; ++j) {
        const double v = j * 0.125;
        top = std::max(top, std::abs(((n3 * v + n2) * v + n1) * v + n0));
    }
    // N'' is linear: its largest magnitude on [0, 1] is at an end. Rise between samples:
    // (h/2)^2 / 2 max |N''| with h = 1/8.
    const double curvature = std::max(std::abs(2.0 * n2), std::abs(2.0 * n2 + 6.0 * n3));
    PieceDeviation out;
    out.line = out.lineBound = (top + curvature / 512.0) * c.inv;
    out.overshoot = cubicOvershoot(e, c);
    return out;
}

/// Exact deviation of a rational piece of degree <= 2 (a conic arc), e[0..3) homogeneous
/// (w x, w y, w) local power coefficients with w > 0 on [0, 1].
PieceDeviation conicPieceDeviation(const Vec3* e, const Chord& c);

/// A polynomial piece of any degree (e[0..n), n <= 11): line is the largest |distance| at the
/// samples v = j / intervals, j = 0..intervals, and lineBound adds the most the polynomial can
/// rise between samples: at an interior maximum v* the derivative vanishes, so a sample within
/// h/2 of it is lower by at most (h/2)^2 / 2 * max |N''|, h = 1 / intervals, with max |N''| <=
/// sum k (k-1) |N_k| on [0, 1]. The overshoot comes from the convex hull of the projection's
/// Bernstein coefficients. Cost: O(n * intervals + n^2).
PieceDeviation polynomialPieceDeviation(const Vec2* e, std::size_t n, const Chord& c, int intervals);

/// A bound on how far a value computed from the power form of a degree-d segment (through Taylor
/// shifts and Horner evaluation, as above) can be from the exact curve point, for controls of
/// magnitude up to `magnitude` (homogeneous coordinates for rational segments) and smallest weight
/// wMin. Power coefficients are sums of up to 3^d-weighted controls, each step rounding by at
/// most (2d + 2) units in the last place of that.
double powerFormError(std::size_t degree, double magnitude, double wMin);

}  // namespace curvedit::core::flat
