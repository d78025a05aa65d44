// Signed curvature from the first two derivatives of a Bézier segment, and the curvature comb.
#include "core/curvature.h"

#include "core/bounds.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {

namespace {

// Speeds at or below this fraction of (control polygon size / parameter length) count as halting.
constexpr double kHaltRelative = 1e-12;

struct Frame {
    Vec2 point;
    Vec2 d1;
    double kappa;
};

Frame frameAt(const BezierSegment& s, double u) {
    Frame f{evaluate(s, u), derivative(s, u, 1), 0.0};
    const double len = s.t1 > s.t0 ? s.t1 - s.t0 : 1.0;
    const double haltSpeed = kHaltRelative * controlBox(s).diagonal() / len;
    const double v = glm::length(f.d1);
    if (v > haltSpeed && v > 0.0) f.kappa = cross(f.d1, derivative(s, u, 2)) / (v * v * v);
    return f;
}

}  // namespace

double curvature(const BezierSegment& s, double u) { return frameAt(s, u).kappa; }

double curvature(const Curve& curve, double t) {
    const Interval d = curve.domain();
    const double tc = std::clamp(t, d.t0, d.t1);
    const BezierSegment s = curve.bezierSegment(curve.segmentAt(tc));
    return frameAt(s, s.localU(tc)).kappa;
}

std::vector<CombTooth> curvatureComb(const Curve& curve, int samplesPerSegment, double scale) {
    const int n = std::clamp(samplesPerSegment, 1, 10000);
    if (!std::isfinite(scale)) scale = 0.0;
    std::vector<CombTooth> teeth;
    teeth.reserve(curve.segmentCount() * static_cast<std::size_t>(n + 1));
    for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
        const BezierSegment s = curve.bezierSegment(k);
        for (int i = 0; i <= n; ++i) {
            const double u = static_cast<double>(i) / n;
            const Frame f = frameAt(s, u);
            CombTooth tooth;
            tooth.t = s.t0 + u * (s.t1 - s.t0);
            tooth.base = f.point;
            tooth.curvature = f.kappa;
            tooth.tip = f.point;
            const double v = glm::length(f.d1);
            if (f.kappa != 0.0 && v > 0.0) {
                const Vec2 normal = Vec2(-f.d1.y, f.d1.x) / v;  // left of the direction of travel
                tooth.tip = f.point - normal * (f.kappa * scale);
            }
            teeth.push_back(tooth);
        }
    }
    return teeth;
}

}  // namespace curvedit::core
