// Degree elevation: per segment for Bézier curves, by blossoms on the knot vector with
// multiplicities raised by one for B-splines and NURBS.
#include "core/degree_elevation.h"

#include "core/bspline_basis.h"
#include "core/knot_insertion.h"

#include <string>

namespace curvedit::core {
namespace {

CurveSpec elevateBezier(const Curve& curve, int times) {
    CurveSpec out = curve.spec();
    out.points.clear();
    out.degree = curve.spec().degree + times;
    for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
        BezierSegment s = curve.bezierSegment(k);
        for (int r = 0; r < times; ++r) s = elevate(s);
        // Every segment but the last of an open curve leaves its end anchor to the next one.
        const bool keepEnd = !out.closed && k + 1 == curve.segmentCount();
        out.points.insert(out.points.end(), s.points.begin(), s.points.end() - (keepEnd ? 0 : 1));
    }
    return out;
}

// One elevation of a raw spline, restricted to its domain [u_p, u_n].
HomogeneousSpline elevateOnce(const HomogeneousSpline& s) {
    const int p = s.degree;
    const std::size_t pu = static_cast<std::size_t>(p);
    const std::size_t n = s.controls.size();
    const double a = s.knots[pu], b = s.knots[n];
    HomogeneousSpline out;
    out.degree = p + 1;
    out.rational = s.rational;
    // Clamped ends (p+2 copies), every interior knot value once more than before.
    out.knots.assign(pu + 2, a);
    for (std::size_t i = pu + 1; i < n; ++i) {
        const double v = s.knots[i];
        if (v <= a || v >= b) continue;
        out.knots.push_back(v);
        if (s.knots[i + 1] != v) out.knots.push_back(v);  // the last copy: one extra
    }
    out.knots.insert(out.knots.end(), pu + 2, b);
    const std::size_t q = pu + 1;  // new degree
    const std::size_t count = out.knots.size() - q - 1;
    out.controls.resize(count);
    std::vector<Vec3> scratch(pu + 1);
    std::vector<double> window(q), args(pu + 1);
    const auto control = [&](std::size_t e) { return s.controls[e]; };
    for (std::size_t k = 0; k < count; ++k) {
        // A non-empty new span in the support of control k: [u'_i, u'_{i+1}], k <= i <= k+q.
        std::size_t i = std::max(k, q);
        while (i + 1 < count && !(out.knots[i] < out.knots[i + 1])) ++i;
        const double mid = 0.5 * (out.knots[i] + out.knots[i + 1]);
        const std::size_t j = findSpan(s.knots, p, n, mid);  // the old span holding it
        for (std::size_t r = 0; r < q; ++r) window[r] = out.knots[k + 1 + r];
        Vec3 sum(0.0);
        for (std::size_t drop = 0; drop < q; ++drop) {
            std::size_t m = 0;
            for (std::size_t r = 0; r < q; ++r)
                if (r != drop) args[m++] = window[r];
            sum += blossom(s.knots, p, j, args.data(), control, scratch.data());
        }
        out.controls[k] = sum / static_cast<double>(q);
    }
    return out;
}

}  // namespace

Result<CurveSpec> elevateDegree(const Curve& curve, int times) {
    if (times < 0)
        return makeError("degree elevation raises the degree: times must be at least 0, got " +
                         std::to_string(times));
    if (times == 0) return curve.spec();
    switch (curve.type()) {
        case CurveType::Bezier: return elevateBezier(curve, times);
        case CurveType::BSpline:
        case CurveType::Nurbs: {
            Result<HomogeneousSpline> s = homogeneousSpline(curve);
            if (!s) return s.error();
            HomogeneousSpline h = std::move(s).value();
            for (int r = 0; r < times; ++r) h = elevateOnce(h);
            return toSpec(h);
        }
        default:
            return makeError(std::string("a ") + displayName(curve.type()) +
                             " curve has a fixed degree: convert it to a Bézier curve "
                             "(toCompositeCubicBezier) to elevate it");
    }
}

}  // namespace curvedit::core
