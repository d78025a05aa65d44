// Splitting a curve at t: de Casteljau on the Bézier segment, knot insertion to multiplicity p
// for B-splines, a new vertex for polylines; Hermite and Catmull-Rom through a Bézier.
#include "core/split_curve.h"

#include "core/knot_insertion.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvedit::core {
namespace {

std::ptrdiff_t at(std::size_t i) { return static_cast<std::ptrdiff_t>(i); }

// De Casteljau shortens the split segment's end handles by u and 1 - u (never 1: t is inside
// the segment), so a mirrored joint at either end of it keeps opposite handles of unequal
// length: G1, and C1 no more in the unit-segment parameter. It is then Aligned, which holds by
// construction (no measuring, which rounding near a joint could fool), rather than Mirrored,
// which would throw the other handle on the next drag.
void settleMirroredJoint(std::vector<JointMode>& joints, std::size_t j) {
    if (j < joints.size() && joints[j] == JointMode::Mirrored) joints[j] = JointMode::Aligned;
}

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
    // The joints at the split segment's ends: the one before it (a closed curve's seam before
    // segment 0 is the last) and the one after it, one place on for the new joint.
    const std::size_t total = out.joints.size();
    if (k > 0) settleMirroredJoint(out.joints, k - 1);
    else if (spec.closed) settleMirroredJoint(out.joints, total - 1);
    settleMirroredJoint(out.joints, k + 1);
    return out;
}

// Always the explicit open form, even when t is already of multiplicity p: a closed curve
// then still comes back opened, so that a caller can rely on the seam being gone.
Result<CurveSpec> splitSpline(const Curve& curve, double t) {
    const int p = curve.spec().degree;
    const int have = knotMultiplicity(curve.knots(), t);
    if (have >= p) return toSpec(homogeneousSpline(curve).value());
    return insertKnot(curve, t, p - have);
}


using Parts = std::pair<CurveSpec, CurveSpec>;

// The two sides of a spline that has t at multiplicity p (a C0 joint, the curve point there
// is a control) or p+1 (a jump): each side is clamped at t.
Parts cutSpline(const Curve& curve, double t) {
    HomogeneousSpline h = homogeneousSpline(curve).value();  // the caller checked the family
    const int p = h.degree;
    const int have = knotMultiplicity(h.knots, t);
    if (have < p) insertKnot(h, t, p - have);  // cannot fail: t inside, multiplicity <= p
    const int mult = knotMultiplicity(h.knots, t);
    const std::size_t r = static_cast<std::size_t>(
        std::lower_bound(h.knots.begin(), h.knots.end(), t) - h.knots.begin());
    const std::size_t pu = static_cast<std::size_t>(p);
    // Multiplicity p: control r-1 is the curve point at t and both sides share it; p+1: the
    // sides are already separate (controls r-1 and r are the two limits).
    const std::size_t rightFirst = mult > p ? r : r - 1;
    HomogeneousSpline left = h, right = h;
    left.controls.assign(h.controls.begin(), h.controls.begin() + at(r));
    // knots r .. r+p-1 are t; one more makes the left side end clamped (p+1 copies).
    left.knots.assign(h.knots.begin(), h.knots.begin() + at(r + pu));
    left.knots.push_back(t);
    right.controls.assign(h.controls.begin() + at(rightFirst), h.controls.end());
    right.knots.assign(h.knots.begin() + at(r), h.knots.end());
    if (mult == p) right.knots.insert(right.knots.begin(), t);
    return {toSpec(left), toSpec(right)};
}

Parts cutPolyline(const Curve& curve, std::size_t k, bool atJoint, Vec2 q) {
    const std::vector<Vec2>& pts = curve.points();
    CurveSpec left = curve.spec(), right = curve.spec();
    left.points.assign(pts.begin(), pts.begin() + at(k + 1));
    right.points.assign(pts.begin() + at(k + (atJoint ? 0 : 1)), pts.end());
    if (!atJoint) {
        left.points.push_back(q);
        right.points.insert(right.points.begin(), q);
    }
    return {left, right};
}

Parts cutBezier(const Curve& curve, std::size_t k, double u, bool atJoint) {
    const CurveSpec& spec = curve.spec();
    const std::size_t d = static_cast<std::size_t>(spec.degree);
    const std::vector<Vec2>& pts = spec.points;
    CurveSpec left = spec, right = spec;
    if (atJoint) {
        // t is the anchor d k between segments k-1 and k; joint k-1 becomes two ends.
        left.points.assign(pts.begin(), pts.begin() + at(d * k + 1));
        right.points.assign(pts.begin() + at(d * k), pts.end());
        if (!spec.joints.empty()) {
            left.joints.assign(spec.joints.begin(), spec.joints.begin() + at(k - 1));
            right.joints.assign(spec.joints.begin() + at(k), spec.joints.end());
        }
        return {left, right};
    }
    const auto [a, b] = split(curve.bezierSegment(k), u);
    left.points.assign(pts.begin(), pts.begin() + at(d * k));
    left.points.insert(left.points.end(), a.points.begin(), a.points.end());
    right.points = b.points;
    right.points.insert(right.points.end(), pts.begin() + at(d * (k + 1) + 1), pts.end());
    if (!spec.joints.empty()) {
        left.joints.assign(spec.joints.begin(), spec.joints.begin() + at(k));
        right.joints.assign(spec.joints.begin() + at(k), spec.joints.end());
        // The joints next to the cut lost part of a handle (settleMirroredJoint).
        if (k > 0) settleMirroredJoint(left.joints, k - 1);
        settleMirroredJoint(right.joints, 0);
    }
    return {left, right};
}

}  // namespace

Result<CurveSpec> splitCurve(const Curve& curve, double t) {
    // pointChecked refuses a t outside the domain with the curve's own message.
    if (Result<Vec2> inside = curve.pointChecked(t); !inside) return inside.error();
    const CurveType type = curve.type();
    if (type == CurveType::Hermite || type == CurveType::CatmullRom)
        return makeError(std::string("a ") + displayName(type) +
                         " curve cannot be split exactly in its own family: the halves of a "
                         "segment run at different speeds, so the new point would need two "
                         "tangents; split it as a composite Bézier (splitCurveAsBezier)");
    if (type == CurveType::BSpline || type == CurveType::Nurbs) return splitSpline(curve, t);
    if (t == curve.domain().t0 || t == curve.domain().t1) return curve.spec();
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

Result<std::pair<CurveSpec, CurveSpec>> cutCurve(const Curve& curve, double t) {
    if (Result<Vec2> inside = curve.pointChecked(t); !inside) return inside.error();
    const Interval dom = curve.domain();
    if (t == dom.t0 || t == dom.t1)
        return makeError("cutting at t = " + formatNumber(t) +
                         ", an end of the domain, leaves nothing on one side");
    if (curve.closed())
        return makeError("a closed curve has one side only: it cannot be cut in two");
    const CurveType type = curve.type();
    if (type == CurveType::Hermite || type == CurveType::CatmullRom) {
        Result<CurveSpec> bezier = toCompositeCubicBezier(curve);
        if (!bezier) return bezier.error();
        Result<Curve> c = makeCurve(*bezier);
        if (!c) return c.error();
        return cutCurve(*c, t);  // same unit segments: t keeps its value
    }
    if (type == CurveType::BSpline || type == CurveType::Nurbs) return cutSpline(curve, t);
    const std::size_t k = curve.segmentAt(t);
    const Interval iv = curve.segmentInterval(k);
    const bool atJoint = t == iv.t0;
    if (type == CurveType::Polyline) return cutPolyline(curve, k, atJoint, curve.point(t));
    return cutBezier(curve, k, (t - iv.t0) / iv.length(), atJoint);
}

}  // namespace curvedit::core
