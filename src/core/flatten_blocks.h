// Chords four at a time inside one polynomial or conic segment. Not public API.
//
// Why. Placing chords one after another is a chain: each end waits for the estimate at the
// chord before, so the processor works on one chord at a time however many units it has.
// Where the estimate changes slowly (most of any smooth curve), four chords can be placed
// together from the reach at the last vertex and its change per chord, then evaluated and
// certified side by side in the lanes of a vector. The chain then runs once per block.
//
// Placement. With r the reach at the block's start and delta its change per chord, chord j
// (j = 1..4) gets the reach at its middle, r + (j - 1/2) delta, so it ends at
//     u_j = u_0 + j r + delta j^2 / 2.
// Certificate. Exactly the certificates of the one-chord-at-a-time paths, lane by lane: for a
// cubic the one-cubic case of polynomialPieceCertificate, above cubics hermitePieceCertificate,
// for a conic conicCertificate, all with the chord's ends on the curve (flatten_certificate.h). A chord counts only
// where it is proven and inside the acceptance window. The caller takes the leading run of such
// chords and goes on from the first that is not, one chord at a time.
//
// The same code is compiled for AVX2 and for the baseline instruction set, with no fused
// multiply-adds in either, so every processor gets the same vertices (the goldens depend on it).
#pragma once
#include "core/vec.h"

namespace curvedit::core::flat {

/// Chords per block.
inline constexpr int kBlockChords = 4;

/// The acceptance window in squares: with f = |d| times a chord's distance bound, the chord is
/// proven when f^2 < hi |d|^2 and far too short when f^2 < lo |d|^2.
struct BlockWindow {
    double hi = 0.0, lo = 0.0;
};

/// One polynomial cubic p(u) = c0 + c1 u + c2 u^2 + c3 u^3.
struct CubicBlockSegment {
    Vec2 c[4]{Vec2(0.0), Vec2(0.0), Vec2(0.0), Vec2(0.0)};
    double third = 0.0;  ///< |p'''| = 6 |c3|
    BlockWindow window;
};

/// A vertex of a cubic: the point and the first two derivatives in u.
struct CubicBlockVertex {
    double u = 0.0;
    Vec2 p{0.0}, d1{0.0}, d2{0.0};
};

/// Places, evaluates and certifies four chords from `from`, the reach there being `reach` and
/// changing by `delta` per chord. Returns how many leading chords run forward, end inside the
/// segment (u < 1) and are proven and in the window (0 to 4), their ends in out[0..k); 0
/// without trying when the last end would reach the segment's end.
int cubicBlock(const CubicBlockSegment& seg, const CubicBlockVertex& from, double reach, double delta,
               CubicBlockVertex out[kBlockChords]);

/// One conic, homogeneous power form H(u) = h0 + h1 u + h2 u^2 (point H.xy / H.z).
struct ConicBlockSegment {
    Vec3 h[3]{Vec3(0.0), Vec3(0.0), Vec3(0.0)};
    BlockWindow window;
};

/// A vertex of a conic: its point and homogeneous point.
struct ConicBlockVertex {
    double u = 0.0;
    Vec2 p{0.0};
    Vec3 H{0.0};
};

/// cubicBlock for a conic.
int conicBlock(const ConicBlockSegment& seg, const ConicBlockVertex& from, double reach, double delta,
               ConicBlockVertex out[kBlockChords]);

/// One polynomial segment of degree 4 to kMaxPowerDegree, p(u) = sum c_k u^k, with the bounds of
/// its fifth and sixth derivatives over the segment (hermitePieceCertificate's remainders).
struct PolynomialBlockSegment {
    const Vec2* c = nullptr;
    int n = 0;  ///< number of coefficients (degree + 1)
    double fifth = 0.0, sixth = 0.0;
    BlockWindow window;
};

/// A vertex of a polynomial: the point and the first three derivatives in u.
struct PolynomialBlockVertex {
    double u = 0.0;
    Vec2 p{0.0}, d1{0.0}, d2{0.0}, d3{0.0};
};

/// cubicBlock for a polynomial above cubic, certified by hermitePieceCertificate (both its
/// bounds, the quick one and the sampled one, and the smaller kept).
int polynomialBlock(const PolynomialBlockSegment& seg, const PolynomialBlockVertex& from, double reach, double delta,
                    PolynomialBlockVertex out[kBlockChords]);

}  // namespace curvedit::core::flat
