// Boehm knot insertion on homogeneous controls, and Bézier decomposition by inserting every
// domain knot to multiplicity p.
#include "core/knot_insertion.h"

#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvedit::core {

Result<HomogeneousSpline> homogeneousSpline(const Curve& curve) {
    if (curve.type() != CurveType::BSpline && curve.type() != CurveType::Nurbs)
        return makeError(std::string("knot operations need a B-spline or NURBS, got ") +
                         displayName(curve.type()));
    HomogeneousSpline s;
    s.degree = curve.spec().degree;
    s.knots = curve.knots();
    s.rational = curve.type() == CurveType::Nurbs;
    const std::vector<Vec2> pts = curve.effectivePoints();
    const std::vector<double> w = curve.effectiveWeights();
    s.controls.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const double wi = s.rational ? w[i] : 1.0;
        s.controls.push_back(Vec3(pts[i] * wi, wi));
    }
    return s;
}

CurveSpec toSpec(const HomogeneousSpline& spline) {
    CurveSpec spec;
    spec.type = spline.rational ? CurveType::Nurbs : CurveType::BSpline;
    spec.degree = spline.degree;
    spec.knotKind = KnotKind::Explicit;
    spec.knots = spline.knots;
    spec.closed = false;
    spec.points.reserve(spline.controls.size());
    for (const Vec3& h : spline.controls) {
        // A polynomial spline keeps w = 1 only up to rounding: ignore it rather than divide.
        spec.points.push_back(spline.rational ? Vec2(h) / h.z : Vec2(h));
        if (spline.rational) spec.weights.push_back(h.z);
    }
    return spec;
}

int knotMultiplicity(const std::vector<double>& knots, double t) {
    return static_cast<int>(std::count(knots.begin(), knots.end(), t));
}

namespace {

// One Boehm insertion of t; t must satisfy knots[p] <= t <= knots[n] and have multiplicity
// below p, so that first <= last and every alpha's denominator u_{i+p} - u_i >= u_{k+1} - t > 0.
void insertOnce(HomogeneousSpline& s, double t) {
    const int p = s.degree;
    const std::size_t n = s.controls.size();
    // k: the last knot index with u_k <= t < u_{k+1}. t >= u_p gives k >= p; t <= u_n with
    // multiplicity s <= p gives k - s <= n - 1, so every control read below exists.
    const auto upper = std::upper_bound(s.knots.begin(), s.knots.end(), t);
    const std::size_t k = static_cast<std::size_t>(upper - s.knots.begin()) - 1;
    const int mult = knotMultiplicity(s.knots, t);
    const std::size_t first = k + 1 - static_cast<std::size_t>(p);  // k-p+1 >= 1 since k >= p
    const std::size_t last = k - static_cast<std::size_t>(mult);    // k-s
    std::vector<Vec3> out;
    out.reserve(n + 1);
    for (std::size_t i = 0; i < first; ++i) out.push_back(s.controls[i]);
    for (std::size_t i = first; i <= last; ++i) {
        const double lo = s.knots[i];
        const double hi = s.knots[i + static_cast<std::size_t>(p)];
        const double a = (t - lo) / (hi - lo);
        out.push_back(a * s.controls[i] + (1.0 - a) * s.controls[i - 1]);
    }
    for (std::size_t i = last + 1; i <= n; ++i) out.push_back(s.controls[i - 1]);
    s.controls = std::move(out);
    s.knots.insert(s.knots.begin() + static_cast<std::ptrdiff_t>(k) + 1, t);
}

// A knot of a degree-p curve takes copies up to p (the curve stays continuous there); one with
// p + 1 already (a clamped end, or a jump) takes none. Two wordings, so that neither says "at
// most 3" right after "has 4".
std::string multiplicityError(double t, int have, int times, int p, bool domainEnd) {
    const std::string knot = "knot t = " + formatNumber(t);
    if (have > p)
        return knot + " has multiplicity " + std::to_string(have) + " already, degree + 1 (" +
               (domainEnd ? "a clamped end of the domain" : "a jump in the curve") + "): inserting it adds nothing";
    const std::string how = times == 1 ? "once more" : std::to_string(times) + " times more";
    return knot + " has multiplicity " + std::to_string(have) + " already; inserting it " + how + " would make " +
           std::to_string(have + times) + ", and a knot inside a degree-" + std::to_string(p) +
           " curve can have at most " + std::to_string(p);
}

}  // namespace

Status insertKnot(HomogeneousSpline& spline, double t, int times) {
    if (times < 0) return makeError("cannot insert a knot a negative number of times");
    const std::size_t n = spline.controls.size();
    const std::size_t pu = static_cast<std::size_t>(std::max(spline.degree, 0));
    if (spline.degree < 0 || n < pu + 1 || spline.knots.size() != n + pu + 1)
        return makeError("malformed spline: " + std::to_string(spline.knots.size()) + " knots for " +
                         std::to_string(n) + " controls of degree " + std::to_string(spline.degree));
    if (!std::isfinite(t) || t < spline.knots[pu] || t > spline.knots[n])
        return makeError("t = " + formatNumber(t) + " is outside the domain [" +
                         formatNumber(spline.knots[pu]) + ", " + formatNumber(spline.knots[n]) + "]");
    const int have = knotMultiplicity(spline.knots, t);
    if (have + times > spline.degree)
        return makeError(multiplicityError(t, have, times, spline.degree, t == spline.knots[pu] || t == spline.knots[n]));
    for (int r = 0; r < times; ++r) insertOnce(spline, t);
    return Ok{};
}

Result<CurveSpec> insertKnot(const Curve& curve, double t, int times) {
    Result<HomogeneousSpline> s = homogeneousSpline(curve);
    if (!s) return s.error();
    // pointChecked refuses a t outside the domain with the curve's own message.
    if (Result<Vec2> inside = curve.pointChecked(t); !inside) return inside.error();
    if (times < 1)
        return makeError("a knot is inserted at least once, got times = " + std::to_string(times));
    if (Status st = insertKnot(s.value(), t, times); !st) return st.error();
    return toSpec(*s);
}

namespace {

// The Bézier segment of span j: the span's own window (controls j-p..j, knots j-p..j+p+1) is
// a spline whose domain is exactly that span; inserting both span ends to multiplicity p
// there leaves p+1 controls between them, the Bézier controls. Knot insertion is local, so
// this is the global refinement done one span at a time, O(p^2) per span instead of O(n).
BezierSegment spanSegment(const HomogeneousSpline& s, std::size_t j) {
    const std::size_t pu = static_cast<std::size_t>(s.degree);
    HomogeneousSpline w;
    w.degree = s.degree;
    w.rational = s.rational;
    w.controls.assign(s.controls.begin() + static_cast<std::ptrdiff_t>(j - pu),
                      s.controls.begin() + static_cast<std::ptrdiff_t>(j + 1));
    w.knots.assign(s.knots.begin() + static_cast<std::ptrdiff_t>(j - pu),
                   s.knots.begin() + static_cast<std::ptrdiff_t>(j + pu + 2));
    const double a = s.knots[j], b = s.knots[j + 1];
    for (double u : {a, b}) {
        const int missing = s.degree - knotMultiplicity(w.knots, u);
        if (missing > 0) insertKnot(w, u, missing);  // cannot fail: u is a window end, mult <= p
    }
    // The window's span [a, b] now has a (p times) before it and b (p times) after it.
    const std::size_t last = static_cast<std::size_t>(
        std::upper_bound(w.knots.begin(), w.knots.end(), a) - w.knots.begin()) - 1;
    BezierSegment seg;
    seg.t0 = a;
    seg.t1 = b;
    for (std::size_t i = last - pu; i <= last; ++i) {
        const Vec3& h = w.controls[i];
        seg.points.push_back(s.rational ? Vec2(h) / h.z : Vec2(h));
        if (s.rational) seg.weights.push_back(h.z);
    }
    return seg;
}

}  // namespace

Result<std::vector<BezierSegment>> bezierSegmentsByKnotInsertion(const Curve& curve) {
    Result<HomogeneousSpline> r = homogeneousSpline(curve);
    if (!r) return r.error();
    const HomogeneousSpline& s = *r;
    const std::size_t pu = static_cast<std::size_t>(s.degree);
    std::vector<BezierSegment> out;
    for (std::size_t j = pu; j < s.controls.size(); ++j)
        if (s.knots[j] < s.knots[j + 1]) out.push_back(spanSegment(s, j));
    return out;
}

}  // namespace curvedit::core
