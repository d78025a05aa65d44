// Nearest point on a curve: all critical points of the distance per Bézier segment, with
// control-box pruning across segments.
#include "core/nearest.h"

#include "core/bernstein_poly.h"
#include "core/bounds.h"
#include "core/number_format.h"

#include <cmath>
#include <limits>

namespace curvedit::core {

namespace {

// Best point over all segments whose control box is within `limit` of p.
std::optional<NearestPoint> searchSegments(const Curve& curve, Vec2 p, double limit) {
    std::optional<NearestPoint> best;
    for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
        const BezierSegment seg = curve.bezierSegment(k);
        const double bound = best ? best->distance : limit;
        if (controlBox(seg).distanceTo(p) > bound) continue;
        NearestPoint n = nearestOnSegment(seg, p);
        if (n.distance > limit) continue;
        // Strictly nearer only: among equal distances the earlier segment (smaller t) stays.
        if (!best || n.distance < best->distance) {
            n.segment = k;
            best = n;
        }
    }
    return best;
}

}  // namespace

NearestPoint nearestOnSegment(const BezierSegment& s, Vec2 p) {
    NearestPoint best;
    best.distance = std::numeric_limits<double>::infinity();
    const auto consider = [&](double u) {
        const Vec2 q = evaluate(s, u);
        const double d = glm::length(q - p);
        if (d < best.distance) {
            best.u = u;
            best.t = s.t0 + u * (s.t1 - s.t0);
            best.point = q;
            best.distance = d;
        }
    };
    consider(0.0);
    // Roots come ascending and the end u = 1 last, so ties keep the smallest u.
    for (double u : bernsteinRoots(projectionPolynomial(homogeneousPolys(s), p))) consider(u);
    consider(1.0);
    return best;
}

Result<NearestPoint> nearestPoint(const Curve& curve, Vec2 p) {
    if (!isFinite(p)) {
        return makeError("query point " + formatPoint(p) + " must have finite coordinates");
    }
    std::optional<NearestPoint> best = searchSegments(curve, p, std::numeric_limits<double>::infinity());
    if (!best) return makeError("curve has no segments");  // a valid Curve always has one
    return *best;
}

std::optional<NearestPoint> nearestWithin(const Curve& curve, Vec2 p, double radius) {
    if (!isFinite(p) || !(radius >= 0.0)) return std::nullopt;
    return searchSegments(curve, p, radius);
}

}  // namespace curvedit::core
