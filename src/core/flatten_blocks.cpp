// Chords four at a time (see flatten_blocks.h), in GCC's vector extension: one lane of double
// per chord. target_clones builds each function for AVX2 and for the baseline and picks one
// when the program loads; the arithmetic is the same in both (no contraction into fused
// multiply-adds without "fma" in the target), so they give the same vertices.
#include "core/flatten_blocks.h"

#include "core/flatten_certificate.h"

// The lanes never cross a call (the helpers are always inlined), so the ABI of passing them
// is moot.
#pragma GCC diagnostic ignored "-Wpsabi"

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define CURVEDIT_BLOCK_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CURVEDIT_BLOCK_CLONES
#endif

namespace curvedit::core::flat {
namespace {

typedef double Lanes __attribute__((vector_size(8 * kBlockChords)));

// Inlined into each clone (always_inline: a call would pass the lanes through memory).
#define CURVEDIT_LANES_INLINE inline __attribute__((always_inline))
CURVEDIT_LANES_INLINE Lanes splat(double x) { return Lanes{x, x, x, x}; }
CURVEDIT_LANES_INLINE Lanes absOf(Lanes x) { return x < 0.0 ? -x : x; }
CURVEDIT_LANES_INLINE Lanes minOf(Lanes a, Lanes b) { return a < b ? a : b; }
CURVEDIT_LANES_INLINE Lanes maxOf(Lanes a, Lanes b) { return a > b ? a : b; }
// The lanes moved one up with `first` in lane 0: each chord's start from the ends before it.
CURVEDIT_LANES_INLINE Lanes starts(double first, Lanes x) { return Lanes{first, x[0], x[1], x[2]}; }
// arcBoundFromEnds lane by lane.
CURVEDIT_LANES_INLINE Lanes arcBound(Lanes a, Lanes b) {
    const Lanes oneSided = kLinearCurvatureArc * (absOf(a) + absOf(b));
    const Lanes symmetric = maxOf(absOf(2.0 * a + b), absOf(a + 2.0 * b)) * (1.0 / 24.0);
    return minOf(oneSided, symmetric);
}
// The chords that run forward and end inside the segment. The placement rises only while
// the reach it extrapolates stays positive (a later block from a shrinking one need not), so
// every lane is checked, not just the last.
CURVEDIT_LANES_INLINE auto inside(Lanes u, Lanes du) { return (du > 0.0) & (u < 1.0); }
// How many lanes from the first are true: the chords a block takes.
template <class Mask>
CURVEDIT_LANES_INLINE int leading(const Mask& ok) {
    int n = 0;
    while (n < kBlockChords && ok[n]) ++n;
    return n;
}
// The chords' ends: u_j = u_0 + j r + delta j^2 / 2.
CURVEDIT_LANES_INLINE Lanes placed(double u0, double reach, double delta) {
    const Lanes j = {1.0, 2.0, 3.0, 4.0};
    return splat(u0) + j * reach + (0.5 * delta) * (j * j);
}

}  // namespace

CURVEDIT_BLOCK_CLONES
int cubicBlock(const CubicBlockSegment& seg, const CubicBlockVertex& from, double reach, double delta,
               CubicBlockVertex out[kBlockChords]) {
    const Lanes u = placed(from.u, reach, delta);
    if (!(u[3] < 1.0)) return 0;
    const Vec2 c0 = seg.c[0], c1 = seg.c[1], c2 = seg.c[2], c3 = seg.c[3];
    const Lanes px = ((c3.x * u + c2.x) * u + c1.x) * u + c0.x;
    const Lanes py = ((c3.y * u + c2.y) * u + c1.y) * u + c0.y;
    const Lanes d1x = ((3.0 * c3.x) * u + 2.0 * c2.x) * u + c1.x;
    const Lanes d1y = ((3.0 * c3.y) * u + 2.0 * c2.y) * u + c1.y;
    const Lanes d2x = (6.0 * c3.x) * u + 2.0 * c2.x;
    const Lanes d2y = (6.0 * c3.y) * u + 2.0 * c2.y;
    const Lanes dx = px - starts(from.p.x, px), dy = py - starts(from.p.y, py);
    const Lanes dd = dx * dx + dy * dy;
    const Lanes du = u - starts(from.u, u), du2 = du * du;
    // The projection rises: min(d . p'(start), d . p'(end)) > du^2 / 8 |p'''| |d|, in squares.
    const Lanes q = minOf(dx * starts(from.d1.x, d1x) + dy * starts(from.d1.y, d1y), dx * d1x + dy * d1y);
    const Lanes rise = du2 * (0.125 * seg.third);
    // f from the ends' du^2 cross(d, p''): arcBoundFromEnds.
    const Lanes a = du2 * (dx * starts(from.d2.y, d2y) - dy * starts(from.d2.x, d2x));
    const Lanes b = du2 * (dx * d2y - dy * d2x);
    const Lanes f = arcBound(a, b), f2 = f * f;
    const auto ok = inside(u, du) & (dd > 0.0) & (q > 0.0) & (q * q > rise * rise * dd) &
                    (f2 < seg.window.hi * dd) & (f2 >= seg.window.lo * dd);
    const int taken = leading(ok);
    for (int i = 0; i < taken; ++i)
        out[i] = CubicBlockVertex{u[i], Vec2(px[i], py[i]), Vec2(d1x[i], d1y[i]), Vec2(d2x[i], d2y[i])};
    return taken;
}

CURVEDIT_BLOCK_CLONES
int conicBlock(const ConicBlockSegment& seg, const ConicBlockVertex& from, double reach, double delta,
               ConicBlockVertex out[kBlockChords]) {
    const Lanes u = placed(from.u, reach, delta);
    if (!(u[3] < 1.0)) return 0;
    const Vec3 h0 = seg.h[0], h1 = seg.h[1], h2 = seg.h[2];
    const Lanes hx = (h2.x * u + h1.x) * u + h0.x;
    const Lanes hy = (h2.y * u + h1.y) * u + h0.y;
    const Lanes hz = (h2.z * u + h1.z) * u + h0.z;
    const Lanes px = hx / hz, py = hy / hz;
    const Lanes ax = starts(from.p.x, px), ay = starts(from.p.y, py), u0 = starts(from.u, u);
    const Lanes dx = px - ax, dy = py - ay;
    const Lanes dd = dx * dx + dy * dy;
    const Lanes du = u - u0, du2 = du * du;
    // conicCertificate with both ends on the chord: w's lowest value over the piece ...
    const Lanes wMin = minOf(starts(from.H.z, hz), hz) - (h2.z > 0.0 ? 0.25 * h2.z : 0.0) * du2;
    // ... the projection's rise, M'W - MW' with M = d . (H.xy - a H.z), quadratic in u ...
    const Lanes m0 = dx * (h0.x - ax * h0.z) + dy * (h0.y - ay * h0.z);
    const Lanes m1 = dx * (h1.x - ax * h1.z) + dy * (h1.y - ay * h1.z);
    const Lanes m2 = dx * (h2.x - ax * h2.z) + dy * (h2.y - ay * h2.z);
    const Lanes q0c = m1 * h0.z - m0 * h1.z, q1c = 2.0 * (m2 * h0.z - m0 * h2.z), q2c = m2 * h1.z - m1 * h2.z;
    const Lanes qa = (q2c * u0 + q1c) * u0 + q0c, qb = (q2c * u + q1c) * u + q0c;
    const Lanes slope = 2.0 * q2c * u0 + q1c;
    // ... and the distance N / W with N = k (u - u0)(u - u1): f = |k| du^2 / 4 / wMin.
    const Lanes k = absOf(dx * (h2.y - ay * h2.z) - dy * (h2.x - ax * h2.z)) * du2 * 0.25;
    const Lanes k2 = k * k, w2dd = wMin * wMin * dd;
    const auto ok = inside(u, du) & (dd > 0.0) & (wMin > 0.0) & (qa > 0.0) & (qb > 0.0) &
                    (qa + 0.5 * du * slope > 0.0) & (k2 < seg.window.hi * w2dd) & (k2 >= seg.window.lo * w2dd);
    const int taken = leading(ok);
    for (int i = 0; i < taken; ++i) out[i] = ConicBlockVertex{u[i], Vec2(px[i], py[i]), Vec3(hx[i], hy[i], hz[i])};
    return taken;
}

CURVEDIT_BLOCK_CLONES
int polynomialBlock(const PolynomialBlockSegment& seg, const PolynomialBlockVertex& from, double reach, double delta,
                    PolynomialBlockVertex out[kBlockChords]) {
    const Lanes u = placed(from.u, reach, delta);
    if (!(u[3] < 1.0)) return 0;
    // Horner with the derivatives: after the loop px = p, d1x = p', d2x = p'', d3x = p'''.
    Lanes px = splat(0.0), py = px, d1x = px, d1y = px, d2x = px, d2y = px, d3x = px, d3y = px;
    for (int k = seg.n - 1; k >= 0; --k) {
        d3x = d3x * u + 3.0 * d2x, d3y = d3y * u + 3.0 * d2y;
        d2x = d2x * u + 2.0 * d1x, d2y = d2y * u + 2.0 * d1y;
        d1x = d1x * u + px, d1y = d1y * u + py;
        px = px * u + seg.c[k].x, py = py * u + seg.c[k].y;
    }
    const Lanes dx = px - starts(from.p.x, px), dy = py - starts(from.p.y, py);
    const Lanes dd = dx * dx + dy * dy;
    Lanes len;
    for (int i = 0; i < kBlockChords; ++i) len[i] = __builtin_sqrt(dd[i]);
    const Lanes du = u - starts(from.u, u), du2 = du * du, du4 = du2 * du2;
    auto dot = [&](Lanes x, Lanes y) { return dx * x + dy * y; };
    auto crossed = [&](Lanes x, Lanes y) { return dx * y - dy * x; };
    // hermitePieceCertificate with both ends on the chord (fa = fb = 0), lane by lane. The
    // projection's rise: its Hermite interpolant's Bernstein coefficients, less the remainder.
    const Lanes psi0 = dot(starts(from.d1.x, d1x), starts(from.d1.y, d1y)), psi1 = dot(d1x, d1y);
    const Lanes slope0 = du * dot(starts(from.d2.x, d2x), starts(from.d2.y, d2y)), slope1 = du * dot(d2x, d2y);
    const Lanes lowest = minOf(minOf(psi0, psi1), minOf(psi0 + slope0 * (1.0 / 3.0), psi1 - slope1 * (1.0 / 3.0)));
    const Lanes q = lowest - du4 * (1.0 / 384.0) * len * seg.fifth;
    // The distance: the arc of the ends' f'', the Hermite correction and the remainder ...
    const Lanes a = du2 * crossed(starts(from.d2.x, d2x), starts(from.d2.y, d2y)), b = du2 * crossed(d2x, d2y);
    const Lanes a1 = du2 * du * crossed(starts(from.d3.x, d3x), starts(from.d3.y, d3y));
    const Lanes b1 = du2 * du * crossed(d3x, d3y);
    const Lanes al = a1 - (b - a), be = (b - a) - b1;
    const Lanes alpha = absOf(al), beta = absOf(be);
    const Lanes correction =
        minOf((alpha + beta) * kHermiteCorrectionArc, maxOf(alpha, beta) * (5.0 / 192.0));
    const Lanes remainder = du4 * du2 * (1.0 / 3072.0) * len * seg.sixth;
    const Lanes quick = arcBound(a, b) + correction + remainder;
    // ... or, tighter, f with f'' = the Hermite interpolant at v = j/8, plus what lies between.
    Lanes most = splat(0.0);
    for (int j = 0; j < 7; ++j) {
        const Lanes value = a * kHermiteSamples.arcA[j] + b * kHermiteSamples.arcB[j] + al * kHermiteSamples.g1[j] +
                            be * kHermiteSamples.g2[j];
        most = maxOf(most, absOf(value));
    }
    const Lanes hMax = maxOf(absOf(a), absOf(b)) + (4.0 / 27.0) * (alpha + beta);
    const Lanes f = minOf(quick, most + hMax * (1.0 / 512.0) + remainder), f2 = f * f;
    const auto ok =
        inside(u, du) & (dd > 0.0) & (q > 0.0) & (f2 < seg.window.hi * dd) & (f2 >= seg.window.lo * dd);
    const int taken = leading(ok);
    for (int i = 0; i < taken; ++i)
        out[i] = PolynomialBlockVertex{u[i], Vec2(px[i], py[i]), Vec2(d1x[i], d1y[i]), Vec2(d2x[i], d2y[i]),
                                       Vec2(d3x[i], d3y[i])};
    return taken;
}

}  // namespace curvedit::core::flat
