// makeCurve: validates a CurveSpec family by family and sets up domain, segments and knots.
// Every rejection names the control or knot, what it is and what was expected.
#include "core/bspline_basis.h"
#include "core/curve.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvedit::core {
namespace {

std::string count(std::size_t n) { return std::to_string(n); }

Status checkFinite(const std::vector<Vec2>& values, const char* name) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!isFinite(values[i]))
            return makeError(std::string(name) + "[" + count(i) + "] = " + formatPoint(values[i]) +
                             ": coordinates must be finite numbers");
        // Squares and sums of coordinates near 1e308 overflow: such a curve evaluates to inf
        // and draws nothing. Far below that, 1e15 still keeps whole units exact in double.
        if (!withinCoordinateLimit(values[i]))
            return makeError(std::string(name) + "[" + count(i) + "] = " + formatPoint(values[i]) + ": " +
                             kCoordinateLimitRule);
    }
    return Ok{};
}

Status needPoints(const char* family, std::size_t have, std::size_t need, const char* why = "") {
    if (have >= need) return Ok{};
    return makeError(std::string(family) + " needs at least " + count(need) + " points" + why +
                     ", got " + count(have));
}

Status checkKnots(const std::vector<double>& knots, std::size_t n, int p) {
    const std::size_t expected = n + static_cast<std::size_t>(p) + 1;
    if (knots.size() != expected)
        return makeError("wrong knot count: " + count(knots.size()) + " knots for " + count(n) +
                         " points of degree " + std::to_string(p) + ", expected n + degree + 1 = " +
                         count(expected));
    std::size_t run = 1;
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i]))
            return makeError("knots[" + count(i) + "] = " + formatNumber(knots[i]) +
                             ": knots must be finite numbers");
        if (i == 0) continue;
        if (knots[i] < knots[i - 1])
            return makeError("knots[" + count(i) + "] = " + formatNumber(knots[i]) + " < knots[" +
                             count(i - 1) + "] = " + formatNumber(knots[i - 1]) +
                             ": knots must not decrease");
        run = knots[i] == knots[i - 1] ? run + 1 : 1;
        if (run > static_cast<std::size_t>(p) + 1)
            return makeError("knots[" + count(i) + "] = " + formatNumber(knots[i]) +
                             " has multiplicity " + count(run) + ": at most degree + 1 = " +
                             std::to_string(p + 1) + " equal knots are allowed");
    }
    if (!(knots[static_cast<std::size_t>(p)] < knots[n]))
        return makeError("empty domain: knots[" + std::to_string(p) + "] = " +
                         formatNumber(knots[static_cast<std::size_t>(p)]) + " must be less than knots[" +
                         count(n) + "] = " + formatNumber(knots[n]));
    // A domain whose width overflows (knots near +-1e308) makes every t NaN; one narrower than
    // double can step through (5e-324) makes the basis infinite.
    const double lo = knots[static_cast<std::size_t>(p)], hi = knots[n];
    const double width = hi - lo, size = std::max({1.0, std::abs(lo), std::abs(hi)});
    if (!std::isfinite(width) || width < 1e-12 * size)
        return makeError("domain [" + formatNumber(lo) + ", " + formatNumber(hi) +
                         "] (knots[" + std::to_string(p) + "] to knots[" + count(n) +
                         "]): its width must be finite and at least 1e-12 of its largest end (or of 1)");
    return Ok{};
}

Status checkWeights(const std::vector<double>& weights, std::size_t n) {
    if (weights.size() != n)
        return makeError("NURBS needs one weight per point: " + count(n) + " points, " +
                         count(weights.size()) + " weights");
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(weights[i]) || !(weights[i] > 0.0))
            return makeError("weights[" + count(i) + "] = " + formatNumber(weights[i]) +
                             ": weights must be finite and greater than 0");
        // Weights only matter relative to each other, and a ratio past about 1e12 squeezes part
        // of the curve into a parameter interval double precision cannot resolve (flattening
        // then takes minutes); tiny equal weights underflow the denominator to 0.
        if (weights[i] < kMinWeight || weights[i] > kMaxWeight)
            return makeError("weights[" + count(i) + "] = " + formatNumber(weights[i]) +
                             ": weights must be from 1e-6 to 1e6");
    }
    return Ok{};
}

// Unit segments k on [k, k+1].
void setUnitSegments(std::vector<double>& starts, Interval& domain, std::size_t segments) {
    starts.resize(segments);
    for (std::size_t k = 0; k < segments; ++k) starts[k] = static_cast<double>(k);
    domain = {0.0, static_cast<double>(segments)};
}

}  // namespace

Result<Curve> makeCurve(CurveSpec spec) {
    if (auto s = checkFinite(spec.points, "points"); !s) return s.error();
    const std::size_t n = spec.points.size();
    Curve c;
    switch (spec.type) {
        case CurveType::Polyline: {
            if (auto s = needPoints("a polyline", n, spec.closed ? 3 : 2); !s) return s.error();
            setUnitSegments(c.m_segmentStarts, c.m_domain, spec.closed ? n : n - 1);
            break;
        }
        case CurveType::Hermite: {
            if (auto s = needPoints("a Hermite curve", n, 2); !s) return s.error();
            if (spec.tangents.size() != n)
                return makeError("a Hermite curve needs one tangent per point: " + count(n) +
                                 " points, " + count(spec.tangents.size()) + " tangents");
            if (auto s = checkFinite(spec.tangents, "tangents"); !s) return s.error();
            setUnitSegments(c.m_segmentStarts, c.m_domain, spec.closed ? n : n - 1);
            break;
        }
        case CurveType::Bezier: {
            const int d = spec.degree;
            if (d < 1) return makeError("Bézier degree must be at least 1, got " + std::to_string(d));
            const std::size_t du = static_cast<std::size_t>(d);
            std::size_t segments = 0;
            if (spec.closed) {
                if (n < std::max<std::size_t>(du, 2) || n % du != 0)
                    return makeError("a closed Bézier curve of degree " + std::to_string(d) +
                                     " needs a multiple of " + std::to_string(d) +
                                     " points (at least " + count(std::max<std::size_t>(du, 2)) +
                                     "), got " + count(n));
                segments = n / du;
            } else {
                if (n < du + 1 || (n - 1) % du != 0)
                    return makeError("a Bézier curve of degree " + std::to_string(d) + " needs " +
                                     std::to_string(d) + "*m+1 points (" + count(du + 1) + ", " +
                                     count(2 * du + 1) + ", ...), got " + count(n));
                segments = (n - 1) / du;
            }
            const std::size_t innerJoints = spec.closed ? segments : segments - 1;
            if (!spec.joints.empty() && spec.joints.size() != innerJoints)
                return makeError("a Bézier curve of " + count(segments) + " segments has " +
                                 count(innerJoints) + " joints, got " + count(spec.joints.size()) +
                                 " joint modes");
            setUnitSegments(c.m_segmentStarts, c.m_domain, segments);
            break;
        }
        case CurveType::CatmullRom: {
            if (auto s = needPoints("a Catmull-Rom curve", n, spec.closed ? 3 : 2); !s) return s.error();
            setUnitSegments(c.m_segmentStarts, c.m_domain, spec.closed ? n : n - 1);
            break;
        }
        case CurveType::BSpline:
        case CurveType::Nurbs: {
            const bool rational = spec.type == CurveType::Nurbs;
            const char* family = rational ? "NURBS" : "B-spline";
            const int p = spec.degree;
            if (p < 0) return makeError(std::string(family) + " degree must be at least 0, got " + std::to_string(p));
            const std::size_t order = static_cast<std::size_t>(p) + 1;
            if (n < order)
                return makeError(std::string("a ") + family + " of degree " + std::to_string(p) +
                                 " needs at least " + count(order) + " points, got " + count(n));
            if (rational)
                if (auto s = checkWeights(spec.weights, n); !s) return s.error();
            std::size_t effective = n;
            if (spec.closed) {
                if (spec.knotKind != KnotKind::Uniform)
                    return makeError(std::string("a closed ") + family +
                                     " uses uniform (periodic) knots; got " + toString(spec.knotKind) +
                                     " knots");
                if (n < 2) return makeError(std::string("a closed ") + family + " needs at least 2 points, got " + count(n));
                effective = n + static_cast<std::size_t>(p);
            }
            switch (spec.knotKind) {
                case KnotKind::Clamped: c.m_knots = clampedKnots(effective, p); break;
                case KnotKind::Uniform: c.m_knots = uniformKnots(effective, p); break;
                case KnotKind::Explicit:
                    if (auto s = checkKnots(spec.knots, n, p); !s) return s.error();
                    c.m_knots = spec.knots;
                    break;
            }
            const std::size_t pu = static_cast<std::size_t>(p);
            c.m_domain = {c.m_knots[pu], c.m_knots[effective]};
            for (std::size_t j = pu; j < effective; ++j) {
                if (c.m_knots[j] < c.m_knots[j + 1]) {
                    c.m_segmentStarts.push_back(c.m_knots[j]);
                    c.m_spanOfSegment.push_back(j);
                }
            }
            break;
        }
        default:
            return makeError("unknown curve type " + std::to_string(static_cast<int>(spec.type)));
    }
    c.m_spec = std::move(spec);
    return c;
}

}  // namespace curvedit::core
