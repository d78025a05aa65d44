// Whole-curve conversions: cubic families through their geometry matrices, splines through
// Bézier segments, and the checked way back (C1 for Hermite, C2 for B-splines, Catmull-Rom
// tangents).
#include "core/convert.h"

#include "core/knot_insertion.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace curvedit::core {
namespace {

bool isUniformCubicBSpline(const Curve& c) {
    return c.type() == CurveType::BSpline && c.spec().degree == 3 &&
           c.spec().knotKind == KnotKind::Uniform;
}

BezierSegment cubicFromMatrix(const Curve& curve, std::size_t k, const Controls4& controls) {
    const Interval iv = curve.segmentInterval(k);
    const CubicBasis basis = curve.type() == CurveType::Hermite      ? CubicBasis::Hermite
                             : curve.type() == CurveType::CatmullRom ? CubicBasis::CatmullRom
                                                                     : CubicBasis::UniformBSpline;
    const Controls4 q = convertControls(controls, basis, CubicBasis::Bezier);
    BezierSegment seg;
    seg.points.assign(q.begin(), q.end());
    seg.t0 = iv.t0;
    seg.t1 = iv.t1;
    return seg;
}

Vec2 firstDerivativeAtStart(const BezierSegment& s) { return 3.0 * (s.points[1] - s.points[0]); }
Vec2 firstDerivativeAtEnd(const BezierSegment& s) { return 3.0 * (s.points[3] - s.points[2]); }
Vec2 secondDerivativeAtStart(const BezierSegment& s) {
    return 6.0 * (s.points[0] - 2.0 * s.points[1] + s.points[2]);
}
Vec2 secondDerivativeAtEnd(const BezierSegment& s) {
    return 6.0 * (s.points[1] - 2.0 * s.points[2] + s.points[3]);
}

// The joints of m unit segments: (left segment, right segment, joint index, is the seam).
struct Joint {
    std::size_t left, right, index;
    bool seam;
};

std::vector<Joint> jointsOf(std::size_t m, bool closed) {
    std::vector<Joint> out;
    for (std::size_t j = 0; j + 1 < m; ++j) out.push_back({j, j + 1, j + 1, false});
    if (closed && m > 0) out.push_back({m - 1, 0, m, true});
    return out;
}

// "joint 2 (t = 5)", in the parameter of the curve the segments came from (their t0, t1).
std::string jointName(const Joint& J, const std::vector<BezierSegment>& segs) {
    return J.seam ? "the seam joint (t = " + formatNumber(segs[J.left].t1) + ", back to t = " +
                        formatNumber(segs[J.right].t0) + ")"
                  : "joint " + std::to_string(J.index) + " (t = " + formatNumber(segs[J.right].t0) + ")";
}

Status checkTangentContinuity(const std::vector<BezierSegment>& segs, bool closed, double eps,
                              const char* why) {
    for (const Joint& J : jointsOf(segs.size(), closed)) {
        const Vec2 a = firstDerivativeAtEnd(segs[J.left]);
        const Vec2 b = firstDerivativeAtStart(segs[J.right]);
        if (glm::length(a - b) > eps)
            return makeError(jointName(J, segs) + ": the tangent jumps from " +
                             formatReadablePoint(a) + " to " + formatReadablePoint(b) + " (by " +
                             formatReadable(glm::length(a - b)) + "): " + why);
    }
    return Ok{};
}

// A converted spec is valid by construction except when the numbers overflow or a closed
// curve is too short for its new family; makeCurve says which.
Result<CurveSpec> validated(CurveSpec spec) {
    if (Result<Curve> c = makeCurve(spec); !c)
        return makeError(std::string("the converted ") + displayName(spec.type) +
                         " curve is not valid: " + c.error().message);
    return spec;
}

// The curve's composite cubic segments (unit-spaced: the exactness checks compare handles
// there), checked to be C1 at every joint, which every way back requires.
struct C1Segments {
    std::vector<BezierSegment> segs;
    bool closed = false;
    double eps = 0.0;  // absolute tolerance, document units
};

Result<C1Segments> c1Segments(const Curve& curve, double relativeTolerance, const char* family,
                              std::size_t minClosedSegments, const char* why) {
    Result<CurveSpec> bez = toCompositeCubicBezier(curve, relativeTolerance);
    if (!bez) return bez.error();
    Result<Curve> unit = makeCurve(*bez);
    if (!unit) return unit.error();
    C1Segments out{unit->bezierSegments(), bez->closed,
                   relativeTolerance * controlScale(curve.spec())};
    // Segment k is the source's segment k (toCompositeCubicBezier): messages name its t.
    if (out.segs.size() == curve.segmentCount()) {
        for (std::size_t k = 0; k < out.segs.size(); ++k) {
            out.segs[k].t0 = curve.segmentInterval(k).t0;
            out.segs[k].t1 = curve.segmentInterval(k).t1;
        }
    }
    if (out.closed && out.segs.size() < minClosedSegments)
        return makeError(std::string("a closed ") + family + " needs at least " +
                         std::to_string(minClosedSegments) + " points, i.e. as many segments; " +
                         "the curve has " + std::to_string(out.segs.size()));
    if (Status s = checkTangentContinuity(out.segs, out.closed, out.eps, why); !s) return s.error();
    return out;
}

}  // namespace

double controlScale(const CurveSpec& spec) {
    if (spec.points.empty()) return 1.0;
    Vec2 lo = spec.points[0], hi = spec.points[0];
    double largest = 0.0;
    for (Vec2 p : spec.points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        largest = std::max({largest, std::fabs(p.x), std::fabs(p.y)});
    }
    if (spec.type == CurveType::Hermite)
        for (std::size_t i = 0; i < spec.tangents.size() && i < spec.points.size(); ++i) {
            const Vec2 h = spec.points[i] + spec.tangents[i] / 3.0;
            lo = glm::min(lo, h);
            hi = glm::max(hi, h);
        }
    const double diagonal = glm::length(hi - lo);
    return std::max({diagonal, largest, 1e-300});
}

std::optional<std::pair<Vec2, Vec2>> catmullRomPhantoms(const CurveSpec& spec) {
    const std::vector<Vec2>& p = spec.points;
    const std::size_t n = p.size();
    if (spec.type != CurveType::CatmullRom || spec.closed || n < 2) return std::nullopt;
    if (spec.endTangents == EndTangents::Zero) return std::pair{p[1], p[n - 2]};
    return std::pair{2.0 * p[0] - p[1], 2.0 * p[n - 1] - p[n - 2]};
}

Result<Controls4> segmentControls(const Curve& curve, std::size_t k) {
    if (k >= curve.segmentCount())
        return makeError("segment " + std::to_string(k) + " does not exist: the curve has " +
                         std::to_string(curve.segmentCount()) + " segments");
    const CurveSpec& s = curve.spec();
    const std::vector<Vec2>& p = s.points;
    const std::size_t n = p.size();
    switch (s.type) {
        case CurveType::Hermite: {
            const std::size_t k1 = (k + 1) % n;
            return Controls4{p[k], p[k1], s.tangents[k], s.tangents[k1]};
        }
        case CurveType::CatmullRom: {
            // q(i) for i in [-1, n]: wrapped when closed, phantom points at the open ends.
            const auto phantoms = catmullRomPhantoms(s);
            const auto q = [&](long i) -> Vec2 {
                const long nn = static_cast<long>(n);
                if (s.closed) return p[static_cast<std::size_t>(((i % nn) + nn) % nn)];
                if (i < 0) return phantoms->first;
                if (i >= nn) return phantoms->second;
                return p[static_cast<std::size_t>(i)];
            };
            const long kk = static_cast<long>(k);
            return Controls4{q(kk - 1), q(kk), q(kk + 1), q(kk + 2)};
        }
        case CurveType::BSpline: {
            if (!isUniformCubicBSpline(curve))
                return makeError("only a uniform cubic B-spline has a geometry matrix; this one has "
                                 "degree " + std::to_string(s.degree) + " and " +
                                 toString(s.knotKind) + " knots");
            // Segment k is the knot span [3 + k, 4 + k]: effective controls k .. k+3.
            const std::vector<Vec2> e = curve.effectivePoints();
            return Controls4{e[k], e[k + 1], e[k + 2], e[k + 3]};
        }
        default:
            return makeError(std::string("a ") + displayName(s.type) +
                             " curve has no 4x4 geometry matrix of its own");
    }
}

Result<std::vector<BezierSegment>> toCubicBezierSegments(const Curve& curve) {
    const CurveType type = curve.type();
    if (curve.degree() > 3)
        return makeError("a curve of degree " + std::to_string(curve.degree()) +
                         " is not a cubic: it has no exact cubic Bézier segments");
    std::vector<BezierSegment> out;
    out.reserve(curve.segmentCount());
    const bool viaMatrix = type == CurveType::Hermite || type == CurveType::CatmullRom ||
                           isUniformCubicBSpline(curve);
    for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
        if (viaMatrix) {
            Result<Controls4> controls = segmentControls(curve, k);
            if (!controls) return controls.error();
            out.push_back(cubicFromMatrix(curve, k, *controls));
            continue;
        }
        BezierSegment seg = curve.bezierSegment(k);
        if (seg.rational()) {
            if (!equalWeights(seg.weights))
                return makeError("segment " + std::to_string(k) +
                                 " is rational (unequal NURBS weights): it has no exact "
                                 "polynomial Bézier form");
            seg.weights.clear();
        }
        while (seg.degree() < 3) seg = elevate(seg);
        out.push_back(std::move(seg));
    }
    return out;
}

JointMode jointModeOf(Vec2 in, Vec2 out, double eps) {
    if (glm::length(in - out) <= eps) return JointMode::Mirrored;
    const double li = glm::length(in), lo = glm::length(out);
    // |cross| / max length is the sideways offset of the shorter handle's direction.
    if (li > eps && lo > eps && std::fabs(cross(in, out)) <= eps * std::max(li, lo) &&
        glm::dot(in, out) > 0.0)
        return JointMode::Aligned;
    return JointMode::Free;
}

Result<CurveSpec> compositeBezierFromSegments(const std::vector<BezierSegment>& segs, bool closed,
                                              double scale, double relativeTolerance) {
    if (!std::isfinite(relativeTolerance) || relativeTolerance < 0.0 || !std::isfinite(scale) ||
        scale < 0.0)
        return makeError("tolerance " + formatNumber(relativeTolerance) + " times scale " +
                         formatNumber(scale) + ": both must be finite and not negative");
    if (segs.empty()) return makeError("no segments to join");
    const int d = segs[0].degree();
    if (d < 1) return makeError("a composite Bézier needs degree at least 1, got " + std::to_string(d));
    for (std::size_t j = 0; j < segs.size(); ++j) {
        if (segs[j].degree() != d)
            return makeError("segment " + std::to_string(j) + " has degree " +
                             std::to_string(segs[j].degree()) + ", segment 0 has " + std::to_string(d));
        if (segs[j].rational() && !equalWeights(segs[j].weights))
            return makeError("segment " + std::to_string(j) + " is rational: a composite Bézier "
                             "curve has no weights");
        for (Vec2 q : segs[j].points)
            if (!isFinite(q))
                return makeError("segment " + std::to_string(j) + " has a control " + formatReadablePoint(q) +
                                 ": coordinates must be finite numbers");
    }
    const double eps = relativeTolerance * scale;
    CurveSpec spec;
    spec.type = CurveType::Bezier;
    spec.degree = d;
    spec.closed = closed;
    const std::size_t du = static_cast<std::size_t>(d);
    for (const BezierSegment& s : segs) spec.points.insert(spec.points.end(), s.points.begin(), s.points.end() - 1);
    if (!closed) spec.points.push_back(segs.back().points[du]);
    for (const Joint& J : jointsOf(segs.size(), closed)) {
        const BezierSegment& a = segs[J.left];
        const BezierSegment& b = segs[J.right];
        const Vec2 gap = b.points[0] - a.points[du];
        if (glm::length(gap) > eps)
            return makeError(jointName(J, segs) + ": the curve jumps by " +
                             formatReadable(glm::length(gap)) + " from " + formatReadablePoint(a.points[du]) +
                             " to " + formatReadablePoint(b.points[0]) +
                             ": a composite Bézier curve is continuous");
        spec.joints.push_back(
            jointModeOf(a.points[du] - a.points[du - 1], b.points[1] - b.points[0], eps));
    }
    return validated(std::move(spec));
}

Result<CurveSpec> toCompositeCubicBezier(const Curve& curve, double relativeTolerance) {
    Result<std::vector<BezierSegment>> segs = toCubicBezierSegments(curve);
    if (!segs) return segs.error();
    Result<CurveSpec> out = compositeBezierFromSegments(*segs, curve.closed(),
                                                        controlScale(curve.spec()), relativeTolerance);
    // A Bézier source keeps the modes its user chose (elevation keeps them valid): a Free
    // joint that happens to look aligned must not become constrained.
    if (out && curve.type() == CurveType::Bezier) out.value().joints = curve.spec().joints;
    return out;
}

Result<CurveSpec> toCompositeBezier(const Curve& curve, double relativeTolerance) {
    switch (curve.type()) {
        case CurveType::Bezier: return curve.spec();
        case CurveType::Nurbs:
            return makeError("a NURBS is rational: a composite Bézier curve has no weights (use "
                             "Curve::bezierSegments for rational Bézier segments)");
        case CurveType::BSpline: {
            Result<std::vector<BezierSegment>> segs = bezierSegmentsByKnotInsertion(curve);
            if (!segs) return segs.error();
            return compositeBezierFromSegments(*segs, curve.closed(), controlScale(curve.spec()),
                                               relativeTolerance);
        }
        default: {
            // Polyline (degree 1), Hermite and Catmull-Rom (degree 3).
            std::vector<BezierSegment> segs = curve.bezierSegments();
            return compositeBezierFromSegments(segs, curve.closed(), controlScale(curve.spec()),
                                               relativeTolerance);
        }
    }
}

Result<CurveSpec> toHermite(const Curve& curve, double relativeTolerance) {
    Result<C1Segments> r = c1Segments(curve, relativeTolerance, "Hermite curve", 2,
                                      "a Hermite curve has one tangent per point (C1 needed)");
    if (!r) return r.error();
    const std::vector<BezierSegment>& segs = r->segs;
    const bool closed = r->closed;
    CurveSpec spec;
    spec.type = CurveType::Hermite;
    spec.closed = closed;
    const std::size_t m = segs.size();
    for (std::size_t j = 0; j < m; ++j) {
        spec.points.push_back(segs[j].points[0]);
        // Inner joints: both sides agree to the tolerance; their mean halves the rounding.
        const bool hasLeft = j > 0 || closed;
        const Vec2 right = firstDerivativeAtStart(segs[j]);
        const Vec2 left = hasLeft ? firstDerivativeAtEnd(segs[(j + m - 1) % m]) : right;
        spec.tangents.push_back(0.5 * (left + right));
    }
    if (!closed) {
        spec.points.push_back(segs[m - 1].points[3]);
        spec.tangents.push_back(firstDerivativeAtEnd(segs[m - 1]));
    }
    return validated(std::move(spec));
}

Result<CurveSpec> toUniformBSpline(const Curve& curve, double relativeTolerance) {
    const char* why = "a uniform cubic B-spline is C2 at every joint";
    Result<C1Segments> r = c1Segments(curve, relativeTolerance, "uniform cubic B-spline", 4, why);
    if (!r) return r.error();
    const std::vector<BezierSegment>& segs = r->segs;
    const bool closed = r->closed;
    const std::size_t m = segs.size();
    for (const Joint& J : jointsOf(m, closed)) {
        const Vec2 a = secondDerivativeAtEnd(segs[J.left]);
        const Vec2 b = secondDerivativeAtStart(segs[J.right]);
        if (glm::length(a - b) > r->eps)
            return makeError(jointName(J, segs) + ": the second derivative jumps from " +
                             formatReadablePoint(a) + " to " + formatReadablePoint(b) + " (by " +
                             formatReadable(glm::length(a - b)) + "): " + why);
    }
    // C2 everywhere: the B-spline controls implied by neighbouring segments coincide, so each
    // segment contributes its first control (and the last open segment all four).
    std::vector<Controls4> d(m);
    for (std::size_t j = 0; j < m; ++j) {
        const Controls4 q{segs[j].points[0], segs[j].points[1], segs[j].points[2], segs[j].points[3]};
        d[j] = convertControls(q, CubicBasis::Bezier, CubicBasis::UniformBSpline);
    }
    CurveSpec spec;
    spec.type = CurveType::BSpline;
    spec.degree = 3;
    spec.knotKind = KnotKind::Uniform;
    spec.closed = closed;
    for (std::size_t j = 0; j < m; ++j) spec.points.push_back(d[j][0]);
    if (!closed)
        for (int i = 1; i < 4; ++i) spec.points.push_back(d[m - 1][i]);
    return validated(std::move(spec));
}

Result<CurveSpec> toCatmullRom(const Curve& curve, double relativeTolerance) {
    Result<C1Segments> r = c1Segments(curve, relativeTolerance, "Catmull-Rom curve", 3,
                                      "a Catmull-Rom curve is C1");
    if (!r) return r.error();
    const std::vector<BezierSegment>& segs = r->segs;
    const bool closed = r->closed;
    const double eps = r->eps;
    const std::size_t m = segs.size();
    CurveSpec spec;
    spec.type = CurveType::CatmullRom;
    spec.closed = closed;
    for (const BezierSegment& s : segs) spec.points.push_back(s.points[0]);
    if (!closed) spec.points.push_back(segs[m - 1].points[3]);
    const std::vector<Vec2>& p = spec.points;
    const std::size_t n = p.size();
    // Tangent at point k as the curve has it: from the segment starting there (the last point:
    // the end of the last segment).
    const auto tangentAt = [&](std::size_t k) {
        return k < m ? firstDerivativeAtStart(segs[k]) : firstDerivativeAtEnd(segs[m - 1]);
    };
    const std::size_t firstInner = closed ? 0 : 1;
    const std::size_t lastInner = closed ? n : n - 1;
    for (std::size_t k = firstInner; k < lastInner; ++k) {
        const Vec2 expected = 0.5 * (p[(k + 1) % n] - p[(k + n - 1) % n]);
        const Vec2 have = tangentAt(k);
        if (glm::length(have - expected) > eps)
            return makeError("not a Catmull-Rom curve: at the joint at t = " +
                             formatNumber(k < m ? segs[k].t0 : segs[m - 1].t1) + " its tangent is " +
                             formatReadablePoint(have) +
                             " per segment, where a Catmull-Rom through the joints has (p[k+1] - p[k-1]) / 2 = " +
                             formatReadablePoint(expected) + ", " + formatReadable(glm::length(have - expected)) +
                             " away");
    }
    if (!closed) {
        const Vec2 v0 = tangentAt(0), v1 = tangentAt(n - 1);
        const Vec2 e0 = p[1] - p[0], e1 = p[n - 1] - p[n - 2];
        if (glm::length(v0) <= eps && glm::length(v1) <= eps) {
            spec.endTangents = EndTangents::Zero;
        } else if (glm::length(v0 - e0) <= eps && glm::length(v1 - e1) <= eps) {
            spec.endTangents = EndTangents::Extrapolate;
        } else {
            return makeError("the end tangents " + formatReadablePoint(v0) + " and " + formatReadablePoint(v1) +
                             " match neither Catmull-Rom end condition: zero, or extrapolated " +
                             formatReadablePoint(e0) + " and " + formatReadablePoint(e1));
        }
    }
    return validated(std::move(spec));
}

}  // namespace curvedit::core
