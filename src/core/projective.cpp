// Projective images of curves as NURBS, by mapping homogeneous control points.
#include "core/projective.h"
#include "core/number_format.h"

#include <cmath>
#include <string>

namespace curvedit::core {

Vec2 Homography::apply(Vec2 p) const {
    const double X = h[0][0] * p.x + h[0][1] * p.y + h[0][2];
    const double Y = h[1][0] * p.x + h[1][1] * p.y + h[1][2];
    const double W = w(p);
    return Vec2(X / W, Y / W);
}

bool isConvexQuad(const Vec2 c[4]) {
    int sign = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        const Vec2 a = c[(i + 1) % 4] - c[i], b = c[(i + 2) % 4] - c[(i + 1) % 4];
        const double turn = a.x * b.y - a.y * b.x;
        if (!(std::abs(turn) > 1e-9 * glm::length(a) * glm::length(b))) return false;
        const int s = turn > 0 ? 1 : -1;
        if (sign != 0 && s != sign) return false;
        sign = s;
    }
    return true;
}

Result<Homography> homographyFromSquare(const Vec2 c[4]) {
    // Standard construction (Heckbert): solve for the map of the unit square in closed form.
    const double dx1 = c[1].x - c[2].x, dx2 = c[3].x - c[2].x, sx = c[0].x - c[1].x + c[2].x - c[3].x;
    const double dy1 = c[1].y - c[2].y, dy2 = c[3].y - c[2].y, sy = c[0].y - c[1].y + c[2].y - c[3].y;
    const double det = dx1 * dy2 - dx2 * dy1;
    for (int i = 0; i < 4; ++i) {
        const Vec2 a = c[(i + 1) % 4] - c[i], b = c[(i + 2) % 4] - c[i];
        if (!isFinite(c[i]) || std::abs(cross(a, b)) <= 1e-12 * (glm::dot(a, a) + glm::dot(b, b)))
            return makeError("perspective frame corners " + std::to_string(i) + ", " + std::to_string((i + 1) % 4) +
                             " and " + std::to_string((i + 2) % 4) + " are collinear or not finite");
    }
    if (det == 0.0) return makeError("perspective frame is degenerate");
    const double g = (sx * dy2 - dx2 * sy) / det;
    const double hh = (dx1 * sy - sx * dy1) / det;
    Homography H;
    // Columns map (x, y, 1) of the square; row-major storage.
    H.h[0][0] = c[1].x - c[0].x + g * c[1].x;
    H.h[0][1] = c[3].x - c[0].x + hh * c[3].x;
    H.h[0][2] = c[0].x;
    H.h[1][0] = c[1].y - c[0].y + g * c[1].y;
    H.h[1][1] = c[3].y - c[0].y + hh * c[3].y;
    H.h[1][2] = c[0].y;
    H.h[2][0] = g;
    H.h[2][1] = hh;
    H.h[2][2] = 1.0;
    return H;
}

namespace {

// The curve as one NURBS spec in the plane (points, weights, knots), then its points mapped by
// H; the weights are multiplied by each point's W when `exact`, else kept.
Result<CurveSpec> projected(const Curve& curve, const Homography& H, bool exact) {
    CurveSpec out;
    out.type = CurveType::Nurbs;
    std::vector<Vec2> pts;
    std::vector<double> weights;
    if (curve.type() == CurveType::BSpline || curve.type() == CurveType::Nurbs) {
        const CurveSpec& s = curve.spec();
        out.degree = s.degree;
        out.closed = s.closed;
        out.knotKind = s.knotKind;
        out.knots = s.knots;
        pts = s.points;
        weights = s.type == CurveType::Nurbs ? s.weights : std::vector<double>(pts.size(), 1.0);
    } else {
        // Chain the exact Bézier segments into one clamped NURBS with knots of multiplicity d
        // at the joints: the same curve, segment k still on [k, k+1].
        const int d = curve.degree();
        out.degree = d;
        out.knotKind = KnotKind::Explicit;
        for (int i = 0; i <= d; ++i) out.knots.push_back(0.0);
        for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
            const BezierSegment seg = curve.bezierSegment(k);
            for (std::size_t i = (k == 0 ? 0 : 1); i < seg.points.size(); ++i) {
                pts.push_back(seg.points[i]);
                weights.push_back(seg.rational() ? seg.weights[i] : 1.0);
            }
            const double end = curve.segmentInterval(k).t1;
            for (int i = 0; i < (k + 1 == curve.segmentCount() ? d + 1 : d); ++i) out.knots.push_back(end);
        }
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const double W = H.w(pts[i]);
        if (!(W > 0.0) || !std::isfinite(W))
            return makeError("points[" + std::to_string(i) + "] = " + formatPoint(pts[i]) +
                             " lies on or beyond the horizon of the perspective map (w = " + formatNumber(W) + ")");
        out.points.push_back(H.apply(pts[i]));
        out.weights.push_back(exact ? weights[i] * W : weights[i]);
    }
    return out;
}

}  // namespace

Result<CurveSpec> projectCurve(const Curve& curve, const Homography& H) { return projected(curve, H, true); }

Result<CurveSpec> projectPointsKeepingWeights(const Curve& curve, const Homography& H) {
    return projected(curve, H, false);
}

}  // namespace curvedit::core
