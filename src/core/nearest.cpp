// Nearest point on a curve: all critical points of the distance per Bézier segment, with
// control-box pruning across segments.
#include "core/nearest.h"

#include "core/bernstein_poly.h"
#include "core/bounds.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include <limits>

namespace curvedit::core {

namespace {

// Best point over all segments whose control box is within `limit` of p. Segments are solved
// nearest box first, so that the best distance found early prunes the others.
std::optional<NearestPoint> searchSegments(const Curve& curve, Vec2 p, double limit) {
    struct Candidate {
        double boxDistance;
        std::size_t index;
        BezierSegment segment;
    };
    std::vector<Candidate> candidates;
    for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
        BezierSegment seg = curve.bezierSegment(k);
        const double d = controlBox(seg).distanceTo(p);
        if (d <= limit) candidates.push_back({d, k, std::move(seg)});
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.boxDistance < b.boxDistance; });
    std::optional<NearestPoint> best;
    for (const Candidate& c : candidates) {
        if (best && c.boxDistance > best->distance) break;  // this and every later box is farther
        NearestPoint n = nearestOnSegment(c.segment, p);
        if (n.distance > limit) continue;
        n.segment = c.index;
        if (!best || n.distance < best->distance || (n.distance == best->distance && n.t < best->t)) best = n;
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

double followParameter(const Curve& before, double t, const Curve& after) {
    const Interval from = before.domain(), to = after.domain();
    t = std::clamp(t, from.t0, from.t1);
    const Vec2 target = before.point(t);
    double size = 1.0;
    for (const Vec2& q : before.points()) size = std::max({size, std::abs(q.x), std::abs(q.y)});
    const double tolerance = 1e-9 * size;
    auto reaches = [&](double s) { return glm::length(after.point(s) - target) <= tolerance; };
    if (t >= to.t0 && t <= to.t1 && reaches(t)) return t;
    if (before.segmentCount() == after.segmentCount()) {
        const std::size_t k = before.segmentAt(t);
        const Interval a = before.segmentInterval(k), b = after.segmentInterval(k);
        const double u = a.length() > 0.0 ? (t - a.t0) / a.length() : 0.0;
        const double s = std::clamp(b.t0 + u * b.length(), to.t0, to.t1);
        if (reaches(s)) return s;
    }
    if (auto nearest = nearestPoint(after, target); nearest && nearest->distance <= tolerance) return nearest->t;
    return std::clamp(t, to.t0, to.t1);
}

}  // namespace curvedit::core
