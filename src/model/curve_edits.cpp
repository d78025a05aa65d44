// Pure spec-to-spec edits of one curve; validation (makeCurve) is left to the caller.
#include "model/curve_edits.h"

#include "core/bounds.h"
#include "core/bspline_basis.h"
#include "core/convert.h"
#include "core/knot_insertion.h"
#include "core/knot_removal.h"
#include "core/number_format.h"
#include "core/rounding_noise.h"
#include "core/split_curve.h"
#include "model/joints.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvedit::model {

using core::CurveSpec;
using core::CurveType;
using core::Error;
using core::JointMode;
using core::KnotKind;
using core::Result;
using core::Vec2;

namespace {

bool hasDegree(CurveType t) {
    return t == CurveType::Bezier || t == CurveType::BSpline || t == CurveType::Nurbs;
}
bool hasKnots(CurveType t) { return t == CurveType::BSpline || t == CurveType::Nurbs; }

// Shortest round-trip form, so that a t the user typed reads back exactly as typed ("t = 1e-07").
std::string num(double v) { return core::formatNumber(v); }

Error onlyFor(const char* what, const char* families) {
    return core::makeError(std::string(what) + " apply to " + families + " curves only");
}

/// Joint modes as a full list (an empty one means all free), so that one can be inserted.
std::vector<JointMode> fullJoints(const CurveSpec& spec) {
    std::vector<JointMode> joints = spec.joints;
    if (joints.empty()) joints.assign(jointCount(spec), JointMode::Free);
    return joints;
}

/// Catmull-Rom-like tangents, so that a curve turned Hermite keeps a sensible shape.
std::vector<Vec2> centralTangents(const std::vector<Vec2>& p, bool closed) {
    const std::size_t n = p.size();
    std::vector<Vec2> t(n, Vec2(0.0));
    if (n < 2) return t;
    for (std::size_t i = 0; i < n; ++i) {
        const bool first = i == 0, last = i + 1 == n;
        if (closed) t[i] = (p[(i + 1) % n] - p[(i + n - 1) % n]) * 0.5;
        else if (first) t[i] = p[1] - p[0];
        else if (last) t[i] = p[n - 1] - p[n - 2];
        else t[i] = (p[i + 1] - p[i - 1]) * 0.5;
    }
    return t;
}

/// Index of the control with the largest basis weight at t: where a knot insertion "put" its
/// point, for the selection.
std::size_t strongestControl(const CurveSpec& spec, double t) {
    auto curve = core::makeCurve(spec);
    if (!curve) return 0;
    const std::vector<double> b = curve->basis(t);
    const std::size_t n = std::min(b.size(), spec.points.size());
    return static_cast<std::size_t>(std::max_element(b.begin(), b.begin() + n) - b.begin());
}

}  // namespace

CurveSpec normalized(CurveSpec spec) {
    const CurveSpec defaults;
    if (spec.type != CurveType::Hermite) spec.tangents.clear();
    if (spec.type != CurveType::Bezier) spec.joints.clear();
    if (!hasDegree(spec.type)) spec.degree = defaults.degree;
    if (!hasKnots(spec.type)) spec.knotKind = defaults.knotKind;
    if (spec.knotKind != KnotKind::Explicit) spec.knots.clear();
    if (spec.type != CurveType::Nurbs) spec.weights.clear();
    if (spec.type != CurveType::CatmullRom) spec.endTangents = defaults.endTangents;
    return spec;
}

std::string notInsideDomain(double t, core::Interval domain) {
    return "t = " + num(t) + (t == domain.t0 || t == domain.t1 ? " is an end" : " is outside") +
           " of the curve's domain [" + num(domain.t0) + ", " + num(domain.t1) + "]";
}

Result<InsertedPoint> insertPointAt(const core::Curve& curve, double t) {
    const core::Interval dom = curve.domain();
    if (!std::isfinite(t) || t <= dom.t0 || t >= dom.t1)
        return core::makeError(notInsideDomain(t, dom) + ": a new point goes strictly between its ends");
    const CurveSpec& spec = curve.spec();
    const std::size_t k = curve.segmentAt(t);
    const bool onJoint = curve.segmentInterval(k).t0 == t;
    InsertedPoint out{spec, 0, false, {}};
    CurveSpec& s = out.spec;

    if (hasKnots(spec.type) && !spec.closed) {
        auto inserted = core::insertKnot(curve, t, 1);
        if (!inserted) return inserted.error();
        s = std::move(inserted.value());
        out.point = strongestControl(s, t);
        out.exact = true;
        return out;
    }
    if (hasKnots(spec.type)) {
        // Closed B-spline/NURBS: segment k is shaped by controls k..k+p (mod n); the new
        // control goes between the middle two of them.
        const std::size_t n = spec.points.size();
        const std::size_t j = (k + static_cast<std::size_t>(std::max(spec.degree, 0)) / 2) % n;
        s.points.insert(s.points.begin() + static_cast<std::ptrdiff_t>(j + 1), curve.point(t));
        if (spec.type == CurveType::Nurbs && spec.weights.size() == n) {
            const double w = 0.5 * (spec.weights[j] + spec.weights[(j + 1) % n]);
            s.weights.insert(s.weights.begin() + static_cast<std::ptrdiff_t>(j + 1), w);
        }
        out.point = j + 1;
        // The new control c reshapes the spans it supports, degree + 1 of them around it; a
        // uniform span runs near the middle of its controls, so together they run from near
        // P(c - h) to near P(c + h), h = (degree + 2) / 2 (the linear one from P(c - 1) to
        // P(c + 1) exactly).
        const std::size_t m = s.points.size(), p = static_cast<std::size_t>(std::max(spec.degree, 0));
        const std::size_t c = j + 1, h = (p + 2) / 2;
        out.change = 2 * h + 1 >= m ? ShapeChange{0, 0, true} : ShapeChange{(c + m - h) % m, (c + h) % m, false};
        return out;
    }
    if (onJoint)
        return core::makeError("t = " + num(t) +
                               " is a joint of the curve already: insert between joints");
    const auto at = [&](std::size_t i) { return static_cast<std::ptrdiff_t>(i); };
    switch (spec.type) {
    case CurveType::Polyline:
    case CurveType::Bezier: {
        // core::splitCurve: a vertex p(t), or de Casteljau with the new anchor's mode set from
        // its handles (aligned; mirrored only at u = 1/2 where they are equal).
        auto split = core::splitCurve(curve, t);
        if (!split) return split.error();
        s = std::move(split.value());
        const std::size_t d = spec.type == CurveType::Bezier ? static_cast<std::size_t>(spec.degree) : 1;
        out.point = (k + 1) * d;
        out.exact = true;
        return out;
    }
    case CurveType::CatmullRom: {
        s.points.insert(s.points.begin() + at(k + 1), curve.point(t));
        out.point = k + 1;
        // The tangents at the new point and at both neighbours change, so the four segments
        // from two points before it to two after it do (closed curves wrap round): all of a
        // closed curve of up to 4 points, or an open one whose ends they reach.
        const std::size_t n = s.points.size(), m = out.point;
        if (spec.closed) {
            out.change = n <= 4 ? ShapeChange{0, 0, true} : ShapeChange{(m + n - 2) % n, (m + 2) % n, false};
        } else {
            const std::size_t from = m >= 2 ? m - 2 : 0, to = std::min(m + 2, n - 1);
            out.change = ShapeChange{from, to, from == 0 && to == n - 1};
        }
        return out;
    }
    case CurveType::Hermite:
        s.points.insert(s.points.begin() + at(k + 1), curve.point(t));
        s.tangents.insert(s.tangents.begin() + at(k + 1), curve.derivative(t, 1) * 0.5);
        out.point = k + 1;
        out.change = ShapeChange{k, (k + 2) % s.points.size(), false};  // its neighbours, round the seam
        return out;
    default:
        return core::makeError("cannot insert a point into this curve");
    }
}

Result<CurveSpec> appendPoint(const CurveSpec& spec, Vec2 p) {
    if (!core::isFinite(p)) return core::makeError("the new point must have finite coordinates");
    CurveSpec s = spec;
    const std::size_t n = spec.points.size();
    switch (spec.type) {
    case CurveType::Hermite:
        s.tangents.push_back(n > 0 ? p - spec.points.back() : Vec2(0.0));
        s.points.push_back(p);
        return s;
    case CurveType::Bezier: {
        if (n == 0 || spec.degree < 1 || bezierSegmentCount(spec) == 0)
            return core::makeError("append needs a valid Bézier curve to extend");
        const std::size_t d = static_cast<std::size_t>(spec.degree);
        std::vector<JointMode> joints = spec.joints;
        const std::size_t m = bezierSegmentCount(spec);
        if (!spec.closed) {
            const Vec2 last = spec.points.back();
            for (std::size_t i = 1; i < d; ++i) s.points.push_back(last + (p - last) * (double(i) / double(d)));
            s.points.push_back(p);
            if (!joints.empty()) joints.push_back(JointMode::Free);
        } else {
            const Vec2 first = spec.points.front();
            s.points.push_back(p);
            for (std::size_t i = 1; i < d; ++i) s.points.push_back(p + (first - p) * (double(i) / double(d)));
            // The new anchor is inner joint m-1; the seam's mode stays last.
            if (!joints.empty()) joints.insert(joints.begin() + static_cast<std::ptrdiff_t>(m - 1), JointMode::Free);
        }
        s.joints = std::move(joints);
        return s;
    }
    case CurveType::Nurbs:
    case CurveType::BSpline:
        s.points.push_back(p);
        if (spec.type == CurveType::Nurbs) s.weights.push_back(1.0);
        if (spec.knotKind == KnotKind::Explicit && !s.knots.empty()) {
            // Keep the end group (a clamped end stays clamped): it moves one unit further and
            // its old value stays behind once.
            const double end = s.knots.back();
            const std::size_t group = static_cast<std::size_t>(core::knotMultiplicity(s.knots, end));
            s.knots.insert(s.knots.end() - static_cast<std::ptrdiff_t>(group), end);
            for (std::size_t i = s.knots.size() - group; i < s.knots.size(); ++i) s.knots[i] = end + 1.0;
        }
        return s;
    default:
        s.points.push_back(p);
        return s;
    }
}

Result<CurveSpec> deletePoints(const CurveSpec& spec, std::vector<std::size_t> points) {
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    std::erase_if(points, [&](std::size_t i) { return i >= spec.points.size(); });
    if (spec.type == CurveType::Bezier) {
        std::erase_if(points, [&](std::size_t i) { return !isAnchor(spec, i); });
        if (points.empty())
            return core::makeError("select an anchor to delete: Bézier handles cannot be deleted");
    }
    if (points.empty()) return core::makeError("no point to delete");
    CurveSpec s = spec;
    const auto at = [](std::size_t i) { return static_cast<std::ptrdiff_t>(i); };
    // From the back, so that the indices still to do stay valid.
    for (auto it = points.rbegin(); it != points.rend(); ++it) {
        const std::size_t i = *it;
        if (s.type == CurveType::Bezier) {
            const std::size_t d = static_cast<std::size_t>(s.degree);
            const std::size_t m = bezierSegmentCount(s);
            const std::size_t n = s.points.size();
            if (m <= 1)
                return core::makeError("a Bézier curve needs at least one segment");
            const std::size_t before = (d - 1) / 2, after = d - 1 - before;
            const std::size_t k = i / d;
            std::vector<JointMode> joints = s.joints;
            if (!s.closed && k == 0) {
                s.points.erase(s.points.begin(), s.points.begin() + at(d));
                if (!joints.empty()) joints.erase(joints.begin());
            } else if (!s.closed && k == m) {
                s.points.erase(s.points.end() - at(d), s.points.end());
                if (!joints.empty()) joints.pop_back();
            } else if (k > 0) {
                s.points.erase(s.points.begin() + at(i - before), s.points.begin() + at(i + after + 1));
                if (!joints.empty()) joints.erase(joints.begin() + at(k - 1));
            } else {
                // The seam of a closed curve: the merged segment ends the list, which now starts
                // at the next anchor (points[d]).
                std::vector<Vec2> p(s.points.begin() + at(d), s.points.begin() + at(n - before));
                p.insert(p.end(), s.points.begin() + at(after + 1), s.points.begin() + at(d));
                s.points = std::move(p);
                // Joints: the inner ones of anchors 2d.. keep their order, old anchor d's mode
                // becomes the seam's, the old seam's goes.
                if (!joints.empty()) {
                    std::rotate(joints.begin(), joints.begin() + 1, joints.end() - 1);
                    joints.pop_back();
                }
            }
            s.joints = std::move(joints);
            continue;
        }
        const std::size_t n = s.points.size();
        s.points.erase(s.points.begin() + at(i));
        if (s.type == CurveType::Hermite && i < s.tangents.size())
            s.tangents.erase(s.tangents.begin() + at(i));
        if (s.type == CurveType::Nurbs && i < s.weights.size())
            s.weights.erase(s.weights.begin() + at(i));
        if (hasKnots(s.type) && s.knotKind == KnotKind::Explicit && !s.knots.empty()) {
            // The middle knot of point i's support [u_i, u_{i+p+1}], kept out of the first and
            // last p+1 knots so that clamped ends stay clamped.
            const std::size_t p = static_cast<std::size_t>(std::max(s.degree, 0));
            const std::size_t j = n - 1 >= p + 1 ? std::clamp(i + (p + 1) / 2, p + 1, n - 1)
                                                  : std::min(p, s.knots.size() - 1);
            s.knots.erase(s.knots.begin() + at(j));
        }
    }
    return s;
}

CurveSpec withType(const CurveSpec& spec, CurveType type) {
    CurveSpec s = spec;
    s.type = type;
    const std::size_t n = s.points.size();
    switch (type) {
    case CurveType::Hermite:
        if (s.tangents.size() != n) s.tangents = centralTangents(s.points, s.closed);
        break;
    case CurveType::Bezier: {
        if (bezierSegmentCount(s) == 0) {
            if (!s.closed) {
                s.degree = n >= 2 ? static_cast<int>(n - 1) : 1;
            } else {
                s.degree = n % 3 == 0 ? 3 : n % 2 == 0 ? 2 : 1;
            }
        }
        if (!s.joints.empty() && s.joints.size() != jointCount(s)) s.joints.clear();
        break;
    }
    case CurveType::BSpline:
    case CurveType::Nurbs:
        s.degree = std::max(1, std::min(s.degree, static_cast<int>(n) - 1));
        if (s.knotKind == KnotKind::Explicit && s.knots.size() != n + static_cast<std::size_t>(s.degree) + 1)
            s.knotKind = KnotKind::Clamped;
        if (s.closed) s.knotKind = KnotKind::Uniform;
        if (type == CurveType::Nurbs && s.weights.size() != n) s.weights.assign(n, 1.0);
        break;
    default:
        break;
    }
    return normalized(std::move(s));
}

namespace {

// The values of the piecewise-linear function through (i, v[i]), i = 0..L-1, at count points
// spread evenly from its first to its last index: a non-decreasing sequence stays one, with
// the same first and last values.
std::vector<double> resampled(const std::vector<double>& v, std::size_t count) {
    std::vector<double> out(count);
    const double last = static_cast<double>(v.size() - 1);
    for (std::size_t j = 0; j < count; ++j) {
        const double x = count > 1 ? last * static_cast<double>(j) / static_cast<double>(count - 1) : 0.0;
        const std::size_t i = std::min(static_cast<std::size_t>(x), v.size() - 2);
        const double f = x - static_cast<double>(i);
        out[j] = f == 0.0 ? v[i] : v[i] + (v[i + 1] - v[i]) * f;
    }
    out.back() = v.back();
    return out;
}

// Explicit knots for n points at another degree (n + degree + 1 of them). Clamped ends (the
// old degree's p + 1 equal knots) stay clamped at the new multiplicity; the interior knots,
// which the user may have spaced by hand, are resampled along their old spacing. Anything
// else is resampled whole, keeping its first and last knot.
std::vector<double> knotsForDegree(const std::vector<double>& knots, int oldDegree, std::size_t n, int degree) {
    const std::size_t p = static_cast<std::size_t>(oldDegree), q = static_cast<std::size_t>(degree);
    const std::size_t count = n + q + 1;
    if (knots.size() < 2 || knots.size() != n + p + 1) return knots;  // not ours to mend
    const auto ends = [&](std::size_t group) {
        return knots.size() >= 2 * group &&
               std::all_of(knots.begin(), knots.begin() + static_cast<std::ptrdiff_t>(group),
                           [&](double k) { return k == knots.front(); }) &&
               std::all_of(knots.end() - static_cast<std::ptrdiff_t>(group), knots.end(),
                           [&](double k) { return k == knots.back(); });
    };
    if (!ends(p + 1) || count < 2 * (q + 1)) return resampled(knots, count);
    // [a, interior..., b] resampled to the new interior count plus its two anchors.
    std::vector<double> inner(knots.begin() + static_cast<std::ptrdiff_t>(p), knots.end() - static_cast<std::ptrdiff_t>(p));
    const std::vector<double> middle = resampled(inner, count - 2 * q);
    std::vector<double> out(q, knots.front());
    out.insert(out.end(), middle.begin(), middle.end());
    out.insert(out.end(), q, knots.back());
    return out;
}

}  // namespace

Result<CurveSpec> withDegree(const CurveSpec& spec, int degree) {
    if (!hasDegree(spec.type)) return onlyFor("degrees", "Bézier, B-spline and NURBS");
    // A B-spline of degree 0 (order 1) is the lecture's step function: each piece is a point.
    // A Bézier segment of degree 0 would be nothing at all.
    if (spec.type == CurveType::Bezier && degree < 1)
        return core::makeError("degree 1 is the lowest for a Bézier curve: its curve is the control polygon");
    if (degree < 0) return core::makeError("degree 0 (order 1: each piece a constant, a point) is the lowest");
    CurveSpec s = spec;
    s.degree = degree;
    if (hasKnots(s.type) && s.knotKind == KnotKind::Explicit && static_cast<std::size_t>(degree) < s.points.size())
        s.knots = knotsForDegree(spec.knots, spec.degree, s.points.size(), degree);
    if (s.type == CurveType::Bezier && !s.joints.empty() && s.joints.size() != jointCount(s))
        s.joints.clear();
    return s;
}

core::Status degreeFits(const CurveSpec& spec, int degree) {
    // What setDegree commits, validated as it would be: explicit knots resampled to the new
    // degree can refuse it where the point count alone would not.
    auto asked = withDegree(spec, degree);
    if (!asked) return asked.error();
    if (auto made = core::makeCurve(std::move(asked.value())); !made) return made.error();
    return core::Ok{};
}

std::vector<int> fittingDegrees(const CurveSpec& spec, int most) {
    std::vector<int> out;
    if (!hasDegree(spec.type)) return out;
    for (int d = spec.type == CurveType::Bezier ? 1 : 0; d <= most; ++d)
        if (degreeFits(spec, d)) out.push_back(d);
    return out;
}

Result<CurveSpec> withKnots(const core::Curve& curve, KnotKind kind, std::vector<double> knots) {
    CurveSpec s = curve.spec();
    if (!hasKnots(s.type)) return onlyFor("knots", "B-spline and NURBS");
    s.knotKind = kind;
    if (kind != KnotKind::Explicit) s.knots.clear();
    else s.knots = knots.empty() ? curve.knots() : std::move(knots);
    return s;
}

Result<CurveSpec> withWeights(const CurveSpec& spec, std::vector<double> weights) {
    if (spec.type != CurveType::Nurbs) return onlyFor("weights", "NURBS");
    CurveSpec s = spec;
    s.weights = std::move(weights);
    return s;
}

Result<CurveSpec> withWeight(const CurveSpec& spec, std::size_t i, double w) {
    if (spec.type != CurveType::Nurbs) return onlyFor("weights", "NURBS");
    if (i >= spec.weights.size())
        return core::makeError("weights[" + std::to_string(i) + "] does not exist: the curve has " +
                               std::to_string(spec.weights.size()) + " weights");
    CurveSpec s = spec;
    s.weights[i] = w;
    return s;
}

Result<CurveSpec> withJointMode(const CurveSpec& spec, std::size_t j, JointMode mode) {
    if (spec.type != CurveType::Bezier) return onlyFor("joint modes", "Bézier");
    if (j >= jointCount(spec))
        return core::makeError("joint " + std::to_string(j) + " does not exist: the curve has " +
                               std::to_string(jointCount(spec)) + " joints");
    CurveSpec s = spec;
    s.joints = fullJoints(spec);
    s.joints[j] = mode;
    const DragPlan plan = planJointEnforcement(s, j);
    const std::vector<Vec2> values = dragValues(plan, startValues(plan, s), s, Vec2(0.0));
    for (std::size_t i = 0; i < plan.steps.size(); ++i) s.points[plan.steps[i].control] = values[i];
    return s;
}

Result<CurveSpec> transformControls(const CurveSpec& spec, const std::vector<ControlRef>& controls,
                                    const core::Affine2& map, double tangentScale) {
    if (controls.empty()) return core::makeError("no control to transform");
    for (const ControlRef& ref : controls) {
        if (!isValid(spec, ref)) return core::makeError("control " + std::to_string(ref.index) + " does not exist");
    }
    const bool finite = core::isFinite(map.offset) && core::isFinite(map.linear[0]) && core::isFinite(map.linear[1]);
    if (!finite || !(tangentScale > 0.0)) return core::makeError("the transform must be finite");
    CurveSpec s = spec;
    const DragPlan plan = planDrag(spec, controls);
    const std::vector<Vec2> values = mappedValues(plan, startValues(plan, spec), spec, map, tangentScale);
    for (std::size_t i = 0; i < plan.steps.size(); ++i)
        setControlValue(s, refOfCoreIndex(s, plan.steps[i].control), values[i]);
    if (spec.type == CurveType::Hermite) {
        for (const ControlRef& ref : controls) {
            if (ref.kind == ControlKind::Point) s.tangents[ref.index] = map.applyToVector(spec.tangents[ref.index]);
        }
    }
    for (const Vec2& p : s.points) {
        if (!core::isFinite(p)) return core::makeError("the transform sends a point out of range");
    }
    for (const Vec2& m : s.tangents) {
        if (!core::isFinite(m)) return core::makeError("the transform sends a tangent out of range");
    }
    return s;
}

Result<CurveSpec> withClosed(const CurveSpec& spec, bool closed) {
    CurveSpec s = spec;
    if (spec.closed == closed) return s;
    s.closed = closed;
    if (hasKnots(s.type) && closed) {
        s.knotKind = KnotKind::Uniform;
        s.knots.clear();
    }
    if (s.type != CurveType::Bezier) return s;
    const std::size_t m = bezierSegmentCount(spec);
    if (m == 0) return core::makeError("the Bézier curve's point count does not fit its degree");
    const std::size_t d = static_cast<std::size_t>(spec.degree);
    if (closed) {
        if (s.points.back() == s.points.front()) {
            // The curve ends where it starts: the last point becomes the seam.
            s.points.pop_back();
            if (!s.joints.empty()) s.joints.push_back(JointMode::Free);
        } else {
            const Vec2 last = s.points.back(), first = s.points.front();
            for (std::size_t i = 1; i < d; ++i) s.points.push_back(last + (first - last) * (double(i) / double(d)));
            if (!s.joints.empty()) s.joints.insert(s.joints.end(), 2, JointMode::Free);
        }
    } else {
        // Cut at the seam: points[0] again at the end keeps the shape. (Opening right after
        // closing gives back what closing added: Editor::setClosed remembers it.)
        s.points.push_back(s.points.front());
        if (!s.joints.empty()) s.joints.pop_back();
    }
    return s;
}

Result<CurveSpec> withEndTangents(const CurveSpec& spec, core::EndTangents ends) {
    if (spec.type != CurveType::CatmullRom) return onlyFor("end tangents", "Catmull-Rom");
    CurveSpec s = spec;
    s.endTangents = ends;
    return s;
}

bool tracesAlike(const core::Curve& a, const core::Curve& b) {
    const core::BoundingBox ba = core::boundingBox(a), bb = core::boundingBox(b);
    const double size = std::max(glm::length(ba.max - ba.min), glm::length(bb.max - bb.min));
    const double slack = 1e-9 * std::max(size, 1e-300);
    const core::Interval da = a.domain(), db = b.domain();
    for (int i = 0; i <= 64; ++i) {
        const double f = i / 64.0;
        const Vec2 pa = a.point(da.t0 + f * (da.t1 - da.t0)), pb = b.point(db.t0 + f * (db.t1 - db.t0));
        if (!(glm::length(pa - pb) <= slack)) return false;
    }
    return true;
}

Result<CurveSpec> bsplineFromBezier(const CurveSpec& bezier) {
    const std::size_t m = bezierSegmentCount(bezier);
    if (m == 0) return core::makeError("not a composite Bézier curve whose point count fits its degree");
    const std::size_t d = static_cast<std::size_t>(bezier.degree);
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = bezier.degree;
    s.points = bezier.points;
    if (bezier.closed) s.points.push_back(bezier.points.front());
    s.knotKind = KnotKind::Explicit;
    s.knots.assign(d + 1, 0.0);
    for (std::size_t j = 1; j < m; ++j) s.knots.insert(s.knots.end(), d, double(j));
    s.knots.insert(s.knots.end(), d + 1, double(m));
    return s;
}

namespace {

// A B-spline made from Bézier segments has a knot of multiplicity d at each joint, as if every
// joint were a corner; the knots carry the continuity, so each joint keeps only the
// multiplicity its smoothness needs (d - k at a C^k joint, knot_removal.h). The same curve and
// parameter, fewer controls, and a drag afterwards keeps the smoothness the curve had.
Result<CurveSpec> withFewestKnots(Result<CurveSpec> spec) {
    if (!spec) return spec;
    auto curve = core::makeCurve(*spec);
    if (!curve) return spec;
    auto raw = core::homogeneousSpline(*curve);
    if (!raw) return spec;
    core::HomogeneousSpline fewer = std::move(raw).value();
    core::removeRemovableKnots(fewer, core::kExactnessTolerance * core::controlScale(*spec));
    return core::toSpec(fewer);
}

// Knots that are the clamped preset are that preset: the inspector then says "clamped" (a
// B-spline converted to Bézier and back said "explicit"), and a point added or taken away keeps
// them clamped.
void markClampedPreset(CurveSpec& spec) {
    if (spec.knotKind == KnotKind::Explicit && !spec.closed &&
        spec.knots == core::clampedKnots(spec.points.size(), spec.degree)) {
        spec.knotKind = KnotKind::Clamped;
        spec.knots.clear();
    }
}

}  // namespace

Result<CurveSpec> convertedTo(const core::Curve& curve, CurveType type) {
    const CurveSpec& spec = curve.spec();
    if (spec.type == type) return spec;
    const bool rationalSource =
        spec.type == CurveType::Nurbs &&
        std::any_of(spec.weights.begin(), spec.weights.end(),
                    [&](double w) { return w != spec.weights.front(); });
    auto asBSpline = [&]() -> Result<CurveSpec> {
        if (spec.type == CurveType::Nurbs) {
            if (rationalSource)
                return core::makeError("the NURBS curve has unequal weights: it is rational, and no "
                                       "B-spline is exactly the same curve");
            CurveSpec s = spec;
            s.type = CurveType::BSpline;
            return normalized(std::move(s));
        }
        if (spec.type == CurveType::BSpline) return spec;
        if (curve.degree() == 3 && spec.type != CurveType::Bezier) {
            auto uniform = core::toUniformBSpline(curve);
            if (uniform) return normalized(std::move(uniform.value()));
        }
        if (spec.type == CurveType::Bezier) return withFewestKnots(bsplineFromBezier(spec));
        auto bezier = core::toCompositeCubicBezier(curve);
        if (!bezier) return bezier.error();
        return withFewestKnots(bsplineFromBezier(bezier.value()));
    };
    Result<CurveSpec> out = core::makeError("unknown curve type");
    switch (type) {
    case CurveType::Bezier:
        out = spec.type == CurveType::BSpline ? core::toCompositeBezier(curve)
                                              : core::toCompositeCubicBezier(curve);
        break;
    case CurveType::Hermite: out = core::toHermite(curve); break;
    case CurveType::CatmullRom: out = core::toCatmullRom(curve); break;
    case CurveType::BSpline: out = asBSpline(); break;
    case CurveType::Nurbs: {
        out = asBSpline();
        if (out) {
            out->type = CurveType::Nurbs;
            out->weights.assign(out->points.size(), 1.0);
        }
        break;
    }
    case CurveType::Polyline: {
        if (curve.degree() != 1)
            return core::makeError(std::string("only curves of degree 1 are polylines exactly; this ") +
                                   core::displayName(spec.type) + " curve has degree " +
                                   std::to_string(curve.degree()));
        if (rationalSource)
            return core::makeError("the NURBS curve has unequal weights: its straight pieces are run through at "
                                   "another speed than a polyline's, so no polyline is exactly the same curve");
        CurveSpec s;
        s.type = CurveType::Polyline;
        const auto segments = curve.bezierSegments();
        if (!segments.empty()) s.points.push_back(segments.front().points.front());
        for (std::size_t k = 0; k < segments.size(); ++k) {
            // A jump (a knot of full multiplicity) would be bridged by a line that is no part of the curve.
            if (k > 0 && segments[k].points.front() != segments[k - 1].points.back())
                return core::makeError("the curve jumps at t = " + core::formatNumber(segments[k].interval().t0) +
                                       ": a polyline has no gaps");
            s.points.push_back(segments[k].points.back());
        }
        if (curve.closed() && s.points.size() > 1 && s.points.back() == s.points.front()) {
            s.points.pop_back();
            s.closed = true;
        }
        out = s;
        break;
    }
    }
    if (!out) return out.error();
    // A conversion is exact, but in double its numbers come back with a few ulps of rounding
    // (400.00000000000006 for 400): put back on the decimals they are next to.
    CurveSpec& converted = out.value();
    for (double& v : converted.weights) v = core::withoutRoundingNoise(v);
    // Knots only where the cleaning keeps which of them are equal: two knots a few ulps apart
    // that both went to one decimal would change a multiplicity, and so the curve's smoothness.
    std::vector<double> knots = converted.knots;
    for (double& k : knots) k = core::withoutRoundingNoise(k);
    bool sameRuns = true;
    for (std::size_t i = 1; i < knots.size(); ++i)
        sameRuns = sameRuns && (knots[i] == knots[i - 1]) == (converted.knots[i] == converted.knots[i - 1]);
    if (sameRuns) converted.knots = std::move(knots);
    for (auto* points : {&converted.points, &converted.tangents})
        for (core::Vec2& p : *points) p = {core::withoutRoundingNoise(p.x), core::withoutRoundingNoise(p.y)};
    if (converted.type == CurveType::BSpline || converted.type == CurveType::Nurbs) markClampedPreset(converted);
    return normalized(std::move(converted));
}

}  // namespace curvedit::model
