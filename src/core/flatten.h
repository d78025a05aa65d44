// Adaptive flattening: the shortest polyline we can find that is provably within a tolerance of
// a curve, in both directions, and the measurements that check such claims.
//
// The problem. Given a curve and eps > 0 (document units), find a polyline P with
//     every curve point within eps of P   and   every point of P within eps of the curve
// (the two-sided Hausdorff distance is at most eps) and with as few chords as possible.
//
// The target. A chord of length L across an arc of curvature kappa deviates from it by about
// kappa L^2 / 8 (the parabola estimate), so a chord may span sqrt(kappa) L = sqrt(8 eps) of the
// measure  I = integral of sqrt(|kappa|) ds  and no polyline with its vertices on the curve does
// much better than
//     N_opt = I / sqrt(8 eps)  chords                         (optimalSegmentCount below).
// This is the estimate of R. Levien's flattening work. It is parameter-free: I does not depend
// on how the curve is parameterised. Corners (tangent jumps at joints) are free in this count.
//
// The method (flatten):
//  1. Split the curve into runs at corners, cusp joints and gaps; a run is G1 inside.
//  2. Walk each run chord by chord. The next end comes from the parabola estimate at the chord's
//     start: a chord of parameter length du deviates by about G du^2, G = |p' x p''| / (8 |p'|)
//     (derivatives in u), so it may reach du = sqrt(f eps / G), f = placementFraction * 0.97.
//     That reach is extrapolated to the chord's middle from how it changed over the last
//     chord; a chord that runs past its segment's end spends the rest of its share in the
//     next segments by their end reaches. No table: the estimate costs two approximate
//     reciprocal square roots per chord (12 bits are plenty to place by), and it only places
//     (the proofs do not trust it).
//     Chords inside one cubic or one conic segment, nearly all of them at fine tolerances,
//     are placed and certified (step 3) in a tight loop over that segment's constants. There
//     the reach comes from the last two chord starts, extrapolated 1.5 chords on, rather than
//     from this one: each chord's end then waits for the evaluation two chords back, not the
//     one just made, and the processor overlaps consecutive chords (about 30% faster).
//     Where the estimate changes slowly, inside any polynomial or conic segment, chords go four
//     at a time (flatten_blocks.h): placed together from the reach and its change per chord,
//     then evaluated and certified side by side in the lanes of a vector, with the same
//     certificates; the chain from chord to chord then runs once per block.
//  3. Certify each chord as it comes. The certificate (flatten_certificate.h) bounds a chord's
//     deviation from the second derivatives at its two ends alone: nearly exact on cubic
//     pieces, a few dozen multiplications, no search. Above cubics the third derivatives at
//     the ends join them (a cubic Hermite model of the curvature term, whose remainder is
//     bounded once per segment), still one pass per chord and no sub-pieces. Where the estimate is wrong (curvature
//     changing fast within a chord: joints, the shoulders of a tall arch, inflections, near
//     cusps) a chord fails its certificate, or proves far inside the target; its length is
//     then rescaled by the certified bound (which grows like length^2) and certified again.
//     Only where the certificate does not apply (rational pieces other than one conic, a
//     projection it cannot show monotone, a chord of no length) or keeps failing, step 4
//     measures the chord and a greedy search (secant on log deviation vs log length,
//     bracketed) finds the farthest end within the target.
//  4. The measured proof of a chord on each segment piece it spans. The piece's local power form comes
//     from a Taylor shift of the segment's power form at the chord's start (once per start; a
//     trial end only rescales it), and N(v) = cross(b - a, piece(v) - a) is the distance to
//     the chord's line times |b - a|:
//     - cubics: N at v = j/8 plus (1/16)^2/2 max |N''| (exact: N'' is linear) bounds max |N|
//       (the largest value is a critical point, within 1/16 of a sample); about 1.6% above
//       the exact value on an arc. No square root or division before the comparison.
//     - conics: the extrema of N/W, exactly, from the roots of the quadratic N'W - NW'.
//     - polynomials of degree 4..10: samples plus sum k(k-1)|N_k| / (8 m^2) (m = 8, else 32).
//     - the projection dot(b - a, piece - a) must stay within the chord: a monotone test on
//       its derivative's power coefficients, else the Bernstein hull, else exact ranges; any
//       overshoot is added to the bound.
//     - Horner and Taylor rounding: a bound powerFormError (3^d units of the controls' size
//       per step) is added too.
//     Where none of this proves the chord (rational cubics and up, a chord of no length, a
//     loose bound), the general proof: the sub-arc is cut out exactly by de Casteljau, and by
//     the convex hull property (positive weights included) its distance to the chord *segment*
//     is at most the largest distance of its control points; where that bound is too loose the
//     sub-arc is halved (branch and bound) until every piece is proven within eps or a curve
//     point is found beyond eps.
//     All bound the distance to the chord segment; since the sub-arc runs from one end of the
//     chord to the other, every chord point has a curve point at the same projection no farther
//     than that: the bound covers both directions. Proofs use eps (1 - 1e-7) against rounding.
//  5. A chord the search placed that still fails is split at its parameter middle and both
//     halves are proven again.
// The certificate and every proof bound the distance to the chord *segment* from an upper
// bound on the distance to its line and a monotone projection, so they hold in both directions.
// Every vertex lies on the curve (evaluated in double: Horner on the power forms, de Casteljau
// otherwise, segment end points exactly).
#pragma once
#include "core/bezier_segment.h"
#include "core/curve.h"
#include "core/result.h"
#include "core/vec.h"

#include <cstddef>
#include <span>
#include <vector>

namespace curvedit::core {

/// A polyline with the curve parameter of each vertex.
struct Polyline {
    std::vector<Vec2> points;   ///< vertices in curve order, document units
    std::vector<double> params; ///< curve parameter t of each vertex, non-decreasing
    /// Indices i at which the chord points[i] -> points[i+1] is not part of the curve but bridges
    /// a jump of a discontinuous curve (degree 0, or a knot of full multiplicity). Usually empty.
    std::vector<std::size_t> jumps;

    std::size_t chordCount() const { return points.empty() ? 0 : points.size() - 1 - jumps.size(); }
};

/// Options of the adaptive method; the defaults are what the benchmark measures.
struct FlattenOptions {
    /// Chords are placed for a deviation of this fraction of eps (steps 3 and the search's
    /// target). Lower means fewer failed proofs but more chords; the proof in step 4 always uses
    /// eps itself.
    double placementFraction = 0.98;
};

/// Adaptive flattening of a whole curve (any family, any degree, rational too).
/// tolerance: eps in document units, finite and > 0, and at least 1e-9 times the largest control
/// coordinate (below that double precision cannot prove anything).
/// Returns the polyline from domain().t0 to domain().t1, or an Error naming the bad tolerance.
/// Cost: O(segments) plus about one estimate and one proof per chord (O(1) on cubics and conics,
/// O(degree * 8) on higher degrees), more where the estimate misses (step 3).
Result<Polyline> flatten(const Curve& curve, double tolerance, FlattenOptions options = {});

/// The same for consecutive Bézier segments (each starting at the parameter where the previous
/// ends). Segments whose start point differs from the previous end point produce a jump.
/// An empty span gives an empty polyline.
Result<Polyline> flatten(std::span<const BezierSegment> segments, double tolerance,
                         FlattenOptions options = {});

/// N_opt = (integral of sqrt(|kappa|) ds) / sqrt(8 eps) over all segments, by adaptive quadrature
/// to a relative accuracy of about 1e-9. tolerance > 0 (document units); returns 0 for an empty
/// span or a bad tolerance.
double optimalSegmentCount(std::span<const BezierSegment> segments, double tolerance);

/// The integral of sqrt(|kappa|) ds of one segment (units: sqrt(document units)), to about 1e-9
/// relative. Cusps (s'(u) = 0) contribute their finite limit.
double sqrtCurvatureIntegral(const BezierSegment& segment);

/// Two-sided deviation of a polyline from the curve it approximates, measured, not proven.
struct Deviation {
    double curveToPolyline = 0.0;  ///< max over dense curve samples of the distance to the polyline
    double polylineToCurve = 0.0;  ///< max over dense chord samples of the distance to the curve
    double max() const { return curveToPolyline > polylineToCurve ? curveToPolyline : polylineToCurve; }
};

/// Measures a polyline of `segments` (its params must name the curve parameter of each vertex)
/// against at least `samples` curve points in double, spread over the segments in proportion to
/// their parameter length and at least 8 per segment. Curve to polyline: each sample's distance
/// to the chord whose parameter range holds it (an upper bound of the distance to the polyline).
/// Polyline to curve: points along each chord (at least 8 per chord, samples in total), each
/// projected onto the sub-arc of that chord by a local search from the nearest sample (an upper
/// bound of the distance to the curve, up to the search's 1e-12 relative accuracy).
/// Jump chords are skipped. Cost: O(samples * log N).
Deviation measureDeviation(std::span<const BezierSegment> segments, const Polyline& polyline,
                           std::size_t samples);

}  // namespace curvedit::core
