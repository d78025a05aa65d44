// Curve queries for every family: segments as exact Bézier pieces, evaluation, basis functions
// and local support. Index arithmetic of closed curves wraps modulo the point count.
#include "core/bspline_basis.h"
#include "core/curve.h"
#include "core/number_format.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace curvedit::core {
namespace {

// The Hermite basis on u in [0,1]: weights of p0, p1, v0, v1 (the lecture's matrix columns).
std::array<double, 4> hermiteBasis(double u) {
    const double u2 = u * u, u3 = u2 * u;
    return {2 * u3 - 3 * u2 + 1, -2 * u3 + 3 * u2, u3 - 2 * u2 + u, u3 - u2};
}

// A Catmull-Rom tangent as a combination of up to two points: sum coef * points[index].
struct TangentTerms {
    std::size_t index[2] = {0, 0};
    double coef[2] = {0.0, 0.0};
};

TangentTerms catmullRomTangent(const CurveSpec& s, std::size_t k) {
    const std::size_t n = s.points.size();
    TangentTerms t;
    if (s.closed) {
        t.index[0] = (k + 1) % n;
        t.index[1] = (k + n - 1) % n;
        t.coef[0] = 0.5;
        t.coef[1] = -0.5;
    } else if (k == 0 || k == n - 1) {
        // Phantom point 2p[0] - p[1] gives (p[1] - (2p[0] - p[1]))/2 = p[1] - p[0]; zero: none.
        if (s.endTangents == EndTangents::Extrapolate) {
            t.index[0] = k == 0 ? 1 : n - 1;
            t.index[1] = k == 0 ? 0 : n - 2;
            t.coef[0] = 1.0;
            t.coef[1] = -1.0;
        }
    } else {
        t.index[0] = k + 1;
        t.index[1] = k - 1;
        t.coef[0] = 0.5;
        t.coef[1] = -0.5;
    }
    return t;
}

Vec2 combine(const CurveSpec& s, const TangentTerms& t) {
    return t.coef[0] * s.points[t.index[0]] + t.coef[1] * s.points[t.index[1]];
}

std::size_t wrap(std::size_t i, std::size_t n) { return i % n; }

}  // namespace

int Curve::degree() const {
    switch (m_spec.type) {
        case CurveType::Polyline: return 1;
        case CurveType::Hermite:
        case CurveType::CatmullRom: return 3;
        default: return m_spec.degree;
    }
}

Interval Curve::segmentInterval(std::size_t k) const {
    const double t0 = m_segmentStarts[k];
    const double t1 = k + 1 < m_segmentStarts.size() ? m_segmentStarts[k + 1] : m_domain.t1;
    return {t0, t1};
}

std::size_t Curve::segmentAt(double t) const {
    const auto it = std::upper_bound(m_segmentStarts.begin(), m_segmentStarts.end(), t);
    if (it == m_segmentStarts.begin()) return 0;
    return static_cast<std::size_t>(it - m_segmentStarts.begin()) - 1;
}

std::vector<double> Curve::joints() const {
    return {m_segmentStarts.begin() + (m_segmentStarts.empty() ? 0 : 1), m_segmentStarts.end()};
}

std::size_t Curve::controlCount() const {
    const std::size_t n = m_spec.points.size();
    return m_spec.type == CurveType::Hermite ? 2 * n : n;
}

std::vector<Vec2> Curve::effectivePoints() const {
    std::vector<Vec2> pts = m_spec.points;
    if ((type() == CurveType::BSpline || type() == CurveType::Nurbs) && closed())
        for (int i = 0; i < m_spec.degree; ++i) pts.push_back(m_spec.points[static_cast<std::size_t>(i)]);
    return pts;
}

std::vector<double> Curve::effectiveWeights() const {
    if (type() != CurveType::Nurbs) return {};
    std::vector<double> w = m_spec.weights;
    if (closed())
        for (int i = 0; i < m_spec.degree; ++i) w.push_back(m_spec.weights[static_cast<std::size_t>(i)]);
    return w;
}

BezierSegment Curve::bezierSegment(std::size_t k) const {
    const Interval iv = segmentInterval(k);
    BezierSegment seg;
    seg.t0 = iv.t0;
    seg.t1 = iv.t1;
    const auto& pts = m_spec.points;
    const std::size_t n = pts.size();
    switch (m_spec.type) {
        case CurveType::Polyline:
            seg.points = {pts[k], pts[wrap(k + 1, n)]};
            break;
        case CurveType::Hermite: {
            // Bézier from Hermite (the lecture): q1 = p0 + v0/3, q2 = p1 - v1/3 on a unit segment.
            const std::size_t k1 = wrap(k + 1, n);
            const Vec2 p0 = pts[k], p1 = pts[k1];
            seg.points = {p0, p0 + m_spec.tangents[k] / 3.0, p1 - m_spec.tangents[k1] / 3.0, p1};
            break;
        }
        case CurveType::Bezier: {
            const std::size_t d = static_cast<std::size_t>(m_spec.degree);
            seg.points.resize(d + 1);
            for (std::size_t i = 0; i <= d; ++i) seg.points[i] = pts[wrap(d * k + i, n)];
            break;
        }
        case CurveType::CatmullRom: {
            const std::size_t k1 = wrap(k + 1, n);
            const Vec2 m0 = combine(m_spec, catmullRomTangent(m_spec, k));
            const Vec2 m1 = combine(m_spec, catmullRomTangent(m_spec, k1));
            seg.points = {pts[k], pts[k] + m0 / 3.0, pts[k1] - m1 / 3.0, pts[k1]};
            break;
        }
        case CurveType::BSpline:
        case CurveType::Nurbs: {
            const int p = m_spec.degree;
            const std::size_t j = m_spanOfSegment[k];
            const bool rational = m_spec.type == CurveType::Nurbs;
            const auto control = [&](std::size_t e) {
                const std::size_t i = wrap(e, n);
                const double w = rational ? m_spec.weights[i] : 1.0;
                return Vec3(pts[i] * w, w);
            };
            const std::size_t count = static_cast<std::size_t>(p) + 1;
            std::vector<Vec3> scratch(count);
            std::vector<double> args(count);
            seg.points.resize(count);
            if (rational) seg.weights.resize(count);
            for (std::size_t i = 0; i < count; ++i) {
                // Bézier control i of [a, b] is the blossom f(a^(p-i), b^i).
                for (std::size_t r = 0; r + 1 < count; ++r) args[r] = r < count - 1 - i ? iv.t0 : iv.t1;
                const Vec3 h = blossom(m_knots, p, j, args.data(), control, scratch.data());
                seg.points[i] = Vec2(h) / h.z;
                if (rational) seg.weights[i] = h.z;
            }
            break;
        }
    }
    return seg;
}

std::vector<BezierSegment> Curve::bezierSegments() const {
    std::vector<BezierSegment> out;
    out.reserve(segmentCount());
    for (std::size_t k = 0; k < segmentCount(); ++k) out.push_back(bezierSegment(k));
    return out;
}

Vec2 Curve::point(double t) const {
    if (!std::isfinite(t)) t = m_domain.t0;
    t = std::clamp(t, m_domain.t0, m_domain.t1);
    const std::size_t k = segmentAt(t);
    const BezierSegment seg = bezierSegment(k);
    return evaluate(seg, std::clamp(seg.localU(t), 0.0, 1.0));
}

Result<Vec2> Curve::pointChecked(double t) const {
    if (!std::isfinite(t) || !m_domain.contains(t))
        return makeError("t = " + formatNumber(t) + " is outside the domain [" + formatNumber(m_domain.t0) +
                         ", " + formatNumber(m_domain.t1) + "]");
    return point(t);
}

Vec2 Curve::derivative(double t, int order) const { return derivativeSided(t, order, +1); }

Vec2 Curve::derivativeSided(double t, int order, int side) const {
    if (!std::isfinite(t)) t = m_domain.t0;
    t = std::clamp(t, m_domain.t0, m_domain.t1);
    const std::size_t last = segmentCount() - 1;
    std::size_t k = segmentAt(t);
    double u = 0.0;
    if (side < 0 && t == segmentInterval(k).t0) {
        // From the left of a joint: the end of the previous segment (the last one across the
        // seam of a closed curve; the first segment's start otherwise).
        if (k > 0) {
            k -= 1;
            u = 1.0;
        } else if (closed()) {
            k = last;
            u = 1.0;
        }
    } else if (side > 0 && t == m_domain.t1 && closed()) {
        k = 0;
        u = 0.0;
    } else {
        const BezierSegment seg = bezierSegment(k);
        return core::derivative(seg, std::clamp(seg.localU(t), 0.0, 1.0), order);
    }
    return core::derivative(bezierSegment(k), u, order);
}

std::vector<double> Curve::basis(double t) const {
    if (!std::isfinite(t)) t = m_domain.t0;
    t = std::clamp(t, m_domain.t0, m_domain.t1);
    const std::size_t n = m_spec.points.size();
    std::vector<double> b(controlCount(), 0.0);
    const std::size_t k = segmentAt(t);
    const double u = std::clamp(t - segmentInterval(k).t0, 0.0, 1.0);  // unit segments
    switch (m_spec.type) {
        case CurveType::Polyline:
            b[k] += 1.0 - u;
            b[wrap(k + 1, n)] += u;
            break;
        case CurveType::Hermite: {
            const auto h = hermiteBasis(u);
            const std::size_t k1 = wrap(k + 1, n);
            b[k] += h[0];
            b[k1] += h[1];
            b[n + k] += h[2];
            b[n + k1] += h[3];
            break;
        }
        case CurveType::Bezier: {
            const std::size_t d = static_cast<std::size_t>(m_spec.degree);
            const auto bern = bernstein(m_spec.degree, u);
            for (std::size_t i = 0; i <= d; ++i) b[wrap(d * k + i, n)] += bern[i];
            break;
        }
        case CurveType::CatmullRom: {
            const auto h = hermiteBasis(u);
            const std::size_t k1 = wrap(k + 1, n);
            b[k] += h[0];
            b[k1] += h[1];
            for (const auto& [weight, tangent] : {std::pair{h[2], catmullRomTangent(m_spec, k)},
                                                  std::pair{h[3], catmullRomTangent(m_spec, k1)}})
                for (int i = 0; i < 2; ++i) b[tangent.index[i]] += weight * tangent.coef[i];
            break;
        }
        case CurveType::BSpline:
        case CurveType::Nurbs: {
            const int p = m_spec.degree;
            const std::size_t j = m_spanOfSegment[k];
            std::vector<double> local(static_cast<std::size_t>(p) + 1);
            nonZeroBasis(m_knots, p, j, t, local.data());
            if (m_spec.type == CurveType::Nurbs) {
                double sum = 0.0;
                for (int i = 0; i <= p; ++i) {
                    local[i] *= m_spec.weights[wrap(j - p + static_cast<std::size_t>(i), n)];
                    sum += local[i];
                }
                if (sum > 0.0)
                    for (double& v : local) v /= sum;
            }
            for (int i = 0; i <= p; ++i) b[wrap(j - p + static_cast<std::size_t>(i), n)] += local[i];
            break;
        }
    }
    return b;
}

std::vector<std::size_t> Curve::supportSegments(std::size_t control) const {
    std::vector<std::size_t> segs;
    const std::size_t n = m_spec.points.size();
    const std::size_t count = segmentCount();
    if (control >= controlCount()) return segs;
    // Candidate segment indices as signed offsets from the control, wrapped when closed.
    auto addRange = [&](long first, long last) {
        for (long k = first; k <= last; ++k) {
            long kk = k;
            if (closed()) kk = ((k % static_cast<long>(count)) + static_cast<long>(count)) % static_cast<long>(count);
            if (kk >= 0 && kk < static_cast<long>(count)) segs.push_back(static_cast<std::size_t>(kk));
        }
    };
    const long i = static_cast<long>(control % n);
    switch (m_spec.type) {
        case CurveType::Polyline:
        case CurveType::Hermite: addRange(i - 1, i); break;
        case CurveType::Bezier: {
            const long d = m_spec.degree;
            if (i % d == 0) addRange(i / d - 1, i / d);
            else addRange(i / d, i / d);
            break;
        }
        case CurveType::CatmullRom:
            // Segment k uses points k-1..k+2; an open end's tangent uses p[0], p[1] (p[n-2], p[n-1]).
            addRange(i - 2, i + 1);
            break;
        case CurveType::BSpline:
        case CurveType::Nurbs: {
            // Effective control e shapes the spans j in [e, e+p]; a closed curve's first p points
            // appear twice (e = i and e = i + n).
            const std::size_t p = static_cast<std::size_t>(m_spec.degree);
            for (std::size_t e = static_cast<std::size_t>(i); e < n + (closed() ? p : 0); e += n) {
                const auto lo = std::lower_bound(m_spanOfSegment.begin(), m_spanOfSegment.end(), e);
                const auto hi = std::upper_bound(m_spanOfSegment.begin(), m_spanOfSegment.end(), e + p);
                for (auto it = lo; it != hi; ++it) segs.push_back(static_cast<std::size_t>(it - m_spanOfSegment.begin()));
                if (!closed()) break;
            }
            break;
        }
    }
    std::sort(segs.begin(), segs.end());
    segs.erase(std::unique(segs.begin(), segs.end()), segs.end());
    return segs;
}

std::vector<std::size_t> idleControls(const Curve& curve) {
    std::vector<std::size_t> idle;
    if (curve.type() != CurveType::BSpline && curve.type() != CurveType::Nurbs) return idle;
    for (std::size_t i = 0; i < curve.controlCount(); ++i)
        if (curve.supportSegments(i).empty()) idle.push_back(i);
    return idle;
}

std::string describeIdleControls(const Curve& curve) {
    const std::vector<std::size_t> idle = idleControls(curve);
    if (idle.empty()) return "";
    // Runs of consecutive indices as "P4-P6" (a knot vector idles whole runs at an end).
    std::string names;
    for (std::size_t k = 0; k < idle.size();) {
        std::size_t last = k;
        while (last + 1 < idle.size() && idle[last + 1] == idle[last] + 1) ++last;
        if (!names.empty()) names += ", ";
        names += "P" + std::to_string(idle[k]);
        if (last > k) names += (last == k + 1 ? ", P" : "-P") + std::to_string(idle[last]);
        k = last + 1;
    }
    const bool one = idle.size() == 1;
    return names + (one ? " has" : " have") + " no effect: " + (one ? "its basis function is" : "their basis functions are") +
           " zero on the whole domain [" + formatNumber(curve.domain().t0) + ", " + formatNumber(curve.domain().t1) + "]";
}

Interval Curve::support(std::size_t control) const {
    const auto segs = supportSegments(control);
    if (segs.empty()) return {m_domain.t0, m_domain.t0};
    // Non-contiguous (wrapping) support of a closed curve: report the whole domain.
    if (segs.back() - segs.front() + 1 != segs.size()) return m_domain;
    return {segmentInterval(segs.front()).t0, segmentInterval(segs.back()).t1};
}

Status Curve::moveControl(std::size_t control, Vec2 value) {
    if (!isFinite(value))
        return makeError("control " + std::to_string(control) + " = " + formatPoint(value) +
                         ": coordinates must be finite numbers");
    // makeCurve's limit too, or a moved point would make a curve no document can hold.
    if (!withinCoordinateLimit(value))
        return makeError("control " + std::to_string(control) + " = " + formatPoint(value) + ": " + kCoordinateLimitRule);
    if (control >= controlCount())
        return makeError("control " + std::to_string(control) + " does not exist: the curve has " +
                         std::to_string(controlCount()) + " controls");
    const std::size_t n = m_spec.points.size();
    if (control < n) m_spec.points[control] = value;
    else m_spec.tangents[control - n] = value;
    return Ok{};
}

}  // namespace curvedit::core
