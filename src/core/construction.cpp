// de Casteljau and de Boor levels, in homogeneous coordinates so rational curves work too.
#include "core/construction.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {
namespace {

std::vector<Vec2> project(const std::vector<Vec3>& h) {
    std::vector<Vec2> out(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) out[i] = Vec2(h[i]) / h[i].z;
    return out;
}

}  // namespace

Construction deCasteljauLevels(const BezierSegment& s, double u) {
    u = std::clamp(u, 0.0, 1.0);
    Construction c;
    c.t = s.t0 + u * (s.t1 - s.t0);
    std::vector<Vec3> level(s.points.size());
    for (std::size_t i = 0; i < level.size(); ++i) {
        const double w = s.rational() ? s.weights[i] : 1.0;
        level[i] = Vec3(s.points[i] * w, w);
    }
    while (!level.empty()) {
        c.levels.push_back(project(level));
        for (std::size_t i = 0; i + 1 < level.size(); ++i) level[i] = (1.0 - u) * level[i] + u * level[i + 1];
        level.pop_back();
    }
    return c;
}

Construction constructionAt(const Curve& curve, double t) {
    const Interval d = curve.domain();
    t = std::clamp(std::isfinite(t) ? t : d.t0, d.t0, d.t1);
    const std::size_t k = curve.segmentAt(t);
    if (curve.type() != CurveType::BSpline && curve.type() != CurveType::Nurbs) {
        const BezierSegment seg = curve.bezierSegment(k);
        return deCasteljauLevels(seg, seg.localU(t));
    }
    const int p = curve.degree();
    const auto& knots = curve.knots();
    const auto pts = curve.effectivePoints();
    const auto weights = curve.effectiveWeights();
    // The span of segment k: the knot index j with knots[j] = segment start and knots[j+1] > it.
    const double start = curve.segmentInterval(k).t0;
    std::size_t j = static_cast<std::size_t>(std::upper_bound(knots.begin(), knots.end(), start) - knots.begin()) - 1;
    Construction c;
    c.t = t;
    std::vector<Vec3> level(static_cast<std::size_t>(p) + 1);
    for (int i = 0; i <= p; ++i) {
        const std::size_t e = j - static_cast<std::size_t>(p - i);
        const double w = weights.empty() ? 1.0 : weights[e];
        level[static_cast<std::size_t>(i)] = Vec3(pts[e] * w, w);
    }
    c.levels.push_back(project(level));
    for (int r = 1; r <= p; ++r) {
        // Level r keeps indices r..p of the previous level, combined right to left.
        for (int i = p; i >= r; --i) {
            const std::size_t e = j - static_cast<std::size_t>(p - i);
            const double lo = knots[e], hi = knots[e + static_cast<std::size_t>(p + 1 - r)];
            const double a = hi > lo ? (t - lo) / (hi - lo) : 0.0;
            level[static_cast<std::size_t>(i)] = (1.0 - a) * level[static_cast<std::size_t>(i - 1)] + a * level[static_cast<std::size_t>(i)];
        }
        c.levels.push_back(project(std::vector<Vec3>(level.begin() + r, level.end())));
    }
    return c;
}

}  // namespace curvedit::core
