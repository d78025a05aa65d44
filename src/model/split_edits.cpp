// Cutting curves at t: open curves by core::cutCurve; closed ones opened at the joint that
// core::splitCurve puts at t.
#include "model/split_edits.h"

#include "core/split_curve.h"
#include "model/curve_edits.h"

#include <algorithm>

namespace curvedit::model {

using core::CurveSpec;
using core::CurveType;
using core::Result;

namespace {

/// Closed polyline or Bézier opened at point index a: it starts and ends there.
CutPieces openAt(const CurveSpec& s, std::size_t a) {
    CurveSpec r = s;
    r.closed = false;
    std::rotate(r.points.begin(), r.points.begin() + static_cast<std::ptrdiff_t>(a), r.points.end());
    r.points.push_back(r.points.front());
    if (s.type == CurveType::Bezier && !s.joints.empty()) {
        // Closed joints: anchors d, 2d, ..., (m-1)d, then the seam 0. Opened at anchor a = k d,
        // the inner joints become those of anchors (k+1)d, ..., seam, ..., (k-1)d.
        const std::size_t m = s.joints.size();
        const std::size_t k = a / static_cast<std::size_t>(s.degree);
        std::vector<core::JointMode> cyclic;  // mode of anchor i d, i = 0..m-1
        cyclic.push_back(s.joints[m - 1]);
        cyclic.insert(cyclic.end(), s.joints.begin(), s.joints.end() - 1);
        r.joints.clear();
        for (std::size_t i = 1; i < m; ++i) r.joints.push_back(cyclic[(k + i) % m]);
    }
    return CutPieces{r, std::nullopt};
}

}  // namespace

Result<CutPieces> cutAt(const core::Curve& curve, double t) {
    const core::Interval dom = curve.domain();
    if (!std::isfinite(t) || t <= dom.t0 || t >= dom.t1)
        return core::makeError(notInsideDomain(t, dom) + ": a curve is cut strictly between its ends");
    const CurveSpec& spec = curve.spec();
    if (!spec.closed) {
        auto parts = core::cutCurve(curve, t);
        if (!parts) return parts.error();
        return CutPieces{std::move(parts->first), std::move(parts->second)};
    }
    const bool spline = spec.type == CurveType::BSpline || spec.type == CurveType::Nurbs;
    if (spline) {
        // Knot insertion unwraps the loop into the identical open curve, which cuts at t.
        auto opened = core::splitCurve(curve, t);
        if (!opened) return opened.error();
        auto open = core::makeCurve(std::move(opened.value()));
        if (!open) return open.error();
        return cutAt(open.value(), t);
    }
    // A closed unit-segment curve (Hermite, Catmull-Rom as Bézier) gets a joint at t and is
    // opened there: segment k held t; the joint is at its start if t was one already.
    auto split = core::splitCurveAsBezier(curve, t);
    if (!split) return split.error();
    const CurveSpec& s = split.value();
    const std::size_t k = curve.segmentAt(t);
    const bool onJoint = curve.segmentInterval(k).t0 == t;
    const std::size_t d = s.type == CurveType::Bezier ? static_cast<std::size_t>(s.degree) : 1;
    return openAt(s, ((onJoint ? k : k + 1) * d) % s.points.size());
}

}  // namespace curvedit::model
