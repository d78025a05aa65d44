// Splitting a curve at t: de Casteljau on the Bézier segment, knot insertion to multiplicity p
// for B-splines, a new vertex for polylines; Hermite and Catmull-Rom through a Bézier.
#include "core/split_curve.h"

#include "core/knot_insertion.h"
#include "core/number_format.h"

#include <cmath>
#include <string>

namespace curvedit::core {
namespace {

std::ptrdiff_t at(std::size_t i) { return static_cast<std::ptrdiff_t>(i); }

Result<CurveSpec> splitBezier(const Curve& curve, std::size_t k, double u) {
    const CurveSpec& spec = curve.spec();
    const std::size_t d = static_cast<std::size_t>(spec.degree);
    const auto [left, right] = split(curve.bezierSegment(k), u);
    // Segment k's inner points d k + 1 .. d k + d - 1 give way to left's inner points, the new
    // anchor and right's inner points; its end anchor (points[0] at a closed seam) stays.
    std::vector<Vec2> middle(left.points.begin() + 1, left.points.end());
    middle.insert(middle.end(), right.points.begin() + 1, right.points.end() - 1);
    CurveSpec out = spec;
    const auto first = out.points.begin() + at(d * k + 1);
    out.points.erase(first, first + at(d - 1));
    out.points.insert(out.points.begin() + at(d * k + 1), middle.begin(), middle.end());
    std::vector<JointMode> joints = spec.joints;
    const std::size_t count = curve.segmentCount() - (spec.closed ? 0 : 1);
    if (joints.empty()) joints.assign(count, JointMode::Free);
    const Vec2 in = left.points[d] - left.points[d - 1];
    const Vec2 outHandle = right.points[1] - right.points[0];
    const double eps = kExactnessTolerance * controlScale(spec);
    joints.insert(joints.begin() + at(k), jointModeOf(in, outHandle, eps));
    out.joints = std::move(joints);
    return out;
}

Result<CurveSpec> splitSpline(const Curve& curve, double t) {
    const int p = curve.spec().degree;
    const int have = knotMultiplicity(curve.knots(), t);
    if (have >= p) return curve.spec();  // already a C0 (or weaker) joint
    return insertKnot(curve, t, p - have);
}

}  // namespace

Result<CurveSpec> splitCurve(const Curve& curve, double t) {
    // pointChecked refuses a t outside the domain with the curve's own message.
    if (Result<Vec2> inside = curve.pointChecked(t); !inside) return inside.error();
    const CurveType type = curve.type();
    if (type == CurveType::Hermite || type == CurveType::CatmullRom)
        return makeError(std::string("a ") + toString(type) +
                         " curve cannot be split exactly in its own family: the halves of a "
                         "segment run at different speeds, so the new point would need two "
                         "tangents; split it as a composite Bézier (splitCurveAsBezier)");
    if (t == curve.domain().t0 || t == curve.domain().t1) return curve.spec();
    if (type == CurveType::BSpline || type == CurveType::Nurbs) return splitSpline(curve, t);
    const std::size_t k = curve.segmentAt(t);
    const Interval iv = curve.segmentInterval(k);
    if (t == iv.t0) return curve.spec();  // already a joint
    const double u = (t - iv.t0) / iv.length();
    if (type == CurveType::Polyline) {
        CurveSpec out = curve.spec();
        out.points.insert(out.points.begin() + at(k + 1), curve.point(t));
        return out;
    }
    return splitBezier(curve, k, u);
}

Result<CurveSpec> splitCurveAsBezier(const Curve& curve, double t) {
    if (curve.type() != CurveType::Hermite && curve.type() != CurveType::CatmullRom)
        return splitCurve(curve, t);
    // pointChecked refuses a t outside the domain with the curve's own message.
    if (Result<Vec2> inside = curve.pointChecked(t); !inside) return inside.error();
    Result<CurveSpec> bezier = toCompositeCubicBezier(curve);
    if (!bezier) return bezier.error();
    Result<Curve> c = makeCurve(*bezier);
    if (!c) return c.error();
    return splitCurve(*c, t);  // the same unit segments: t keeps its value
}

}  // namespace curvedit::core
