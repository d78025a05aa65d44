// The renderer's vertex array of one curve and its incremental update (see tessellation.h).
#include "core/tessellation.h"

#include "core/flatten_internal.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvedit::core {

struct TessellatedCurve::Scratch {
    flat::Flattener flattener;
    std::vector<Polyline> polys;  // one per segment being updated
};

namespace {

// Slack slots a block gets when it is (re)sized: a drag's count changes then rarely shift.
std::uint32_t slack(std::size_t count) { return static_cast<std::uint32_t>(std::max<std::size_t>(4, count / 4)); }

// How far float32 can move a vertex whose coordinates are at most m from the origin.
double floatRounding(double m) { return std::sqrt(2.0) * std::ldexp(m, -24); }

// The largest coordinate of s's controls about `origin` (they bound the segment: convex hull).
double extent(const BezierSegment& s, Vec2 origin) {
    double m = 0.0;
    for (Vec2 p : s.points) m = std::max({m, std::abs(p.x - origin.x), std::abs(p.y - origin.y)});
    return m;
}

}  // namespace

TessellatedCurve::TessellatedCurve(Curve curve, double tolerance, Vec2 origin, FlattenOptions options)
    : m_curve(std::move(curve)), m_tolerance(tolerance), m_origin(origin), m_options(options),
      m_scratch(std::make_unique<Scratch>()) {}

TessellatedCurve::TessellatedCurve(TessellatedCurve&&) noexcept = default;
TessellatedCurve& TessellatedCurve::operator=(TessellatedCurve&&) noexcept = default;
TessellatedCurve::~TessellatedCurve() = default;

Result<TessellatedCurve> TessellatedCurve::make(Curve curve, double tolerance, Vec2 origin, FlattenOptions options) {
    if (Status ok = flat::checkTolerance(tolerance, 0.0); !ok) return ok.error();
    if (!isFinite(origin)) return makeError("the vertex origin " + formatPoint(origin) + " is not finite");
    TessellatedCurve tc(std::move(curve), tolerance, origin, options);
    const std::size_t n = tc.m_curve.segmentCount();
    tc.m_blocks.resize(n);
    tc.m_scratch->polys.resize(1);
    for (std::size_t k = 0; k < n; ++k) {
        if (Status ok = tc.flattenSegment(k, tc.m_scratch->polys[0]); !ok) return ok.error();
        Block& b = tc.m_blocks[k];
        b.first = tc.m_vertices.size();
        b.count = 0;
        b.capacity = static_cast<std::uint32_t>(tc.m_scratch->polys[0].points.size()) +
                     slack(tc.m_scratch->polys[0].points.size());
        tc.m_vertices.resize(b.first + b.capacity);
        tc.writeBlock(k, tc.m_scratch->polys[0]);
    }
    for (std::size_t k = 0; k < n; ++k) tc.markGapAfter(k);
    tc.m_lastChange = {0, tc.m_vertices.size()};
    return tc;
}

VertexRange TessellatedCurve::segmentRange(std::size_t k) const {
    if (k >= m_blocks.size()) return {m_vertices.size(), 0};
    return {m_blocks[k].first, m_blocks[k].count};
}

double TessellatedCurve::toleranceFloor(double fromOrigin, double absolute) {
    // Half the budget goes to float32 (about the origin); the other half must still be provable
    // in double at the absolute coordinates (flatten's own floor).
    return 2.0 * std::max(floatRounding(fromOrigin), flat::kProvableFraction * absolute);
}

double TessellatedCurve::smallestTolerance(const Curve& curve, Vec2 origin) {
    if (curve.type() != CurveType::Hermite && curve.type() != CurveType::CatmullRom) {
        // Every basis function is non-negative: each segment's Bezier controls are convex
        // combinations of the curve's points (of the weighted points, for a NURBS), so the points
        // bound them and no segment need be extracted (for a million points that took half as
        // long as the tessellation itself). The margin covers an extraction's rounding, which
        // can put a control an ulp or so past its points.
        constexpr double kRounding = 1.0 + 1e-12;
        double fromOrigin = 0.0, absolute = 0.0;
        for (const Vec2& p : curve.points()) {
            fromOrigin = std::max({fromOrigin, std::abs(p.x - origin.x), std::abs(p.y - origin.y)});
            absolute = std::max({absolute, std::abs(p.x), std::abs(p.y)});
        }
        return toleranceFloor(kRounding * fromOrigin, kRounding * absolute);
    }
    // Hermite and Catmull-Rom handles, p +- m/3, reach past their points: from the segments.
    double most = 0.0;
    for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
        const BezierSegment s = curve.bezierSegment(k);
        most = std::max(most, toleranceFloor(extent(s, origin), extent(s, Vec2(0.0))));
    }
    return most;
}

Status TessellatedCurve::flattenSegment(std::size_t k, Polyline& out) {
    const BezierSegment s = m_curve.bezierSegment(k);
    const double eps = m_tolerance - floatRounding(extent(s, m_origin));
    if (eps < 0.5 * m_tolerance)
        return makeError("tolerance " + formatNumber(m_tolerance) + " is below float32 resolution at the " +
                         "coordinates of segment " + std::to_string(k));
    return m_scratch->flattener.flatten(std::span<const BezierSegment>(&s, 1), eps, m_options, out);
}

void TessellatedCurve::writeBlock(std::size_t k, const Polyline& poly) {
    Block& b = m_blocks[k];
    m_vertexCount -= b.count;
    b.count = static_cast<std::uint32_t>(poly.points.size());
    m_vertexCount += b.count;
    TessVertex* v = m_vertices.data() + b.first;
    for (std::size_t i = 0; i < poly.points.size(); ++i)
        v[i] = {static_cast<float>(poly.points[i].x - m_origin.x), static_cast<float>(poly.points[i].y - m_origin.y),
                static_cast<float>(poly.params[i])};
    std::fill(v + b.count, v + b.capacity, v[b.count - 1]);
    b.head = poly.points.front();
    b.tail = poly.points.back();
}

void TessellatedCurve::markGapAfter(std::size_t k) {
    const Block& b = m_blocks[k];
    TessVertex& slot = m_vertices[b.first + b.capacity - 1];
    slot = m_vertices[b.first + b.count - 1];
    if (k + 1 >= m_blocks.size()) return;
    // Consecutive segments of a continuous curve meet to rounding (each is extracted on its
    // own); a jump is what is visibly more.
    const Vec2 next = m_blocks[k + 1].head;
    const double scale = 1.0 + std::max({std::abs(b.tail.x), std::abs(b.tail.y), std::abs(next.x), std::abs(next.y)});
    if (glm::length(next - b.tail) > 1e-12 * scale) slot.t = kBreakT;
}

Status TessellatedCurve::moveControl(std::size_t control, Vec2 value) {
    const CurveSpec& spec = m_curve.spec();
    const std::size_t n = spec.points.size();
    if (control >= m_curve.controlCount())
        return m_curve.moveControl(control, value);  // the Curve's own error message
    const Vec2 old = control < n ? spec.points[control] : spec.tangents[control - n];
    if (Status ok = m_curve.moveControl(control, value); !ok) return ok;

    // Flatten everything first, so that a failure changes nothing.
    const std::vector<std::size_t> segs = m_curve.supportSegments(control);
    if (m_scratch->polys.size() < segs.size()) m_scratch->polys.resize(segs.size());
    for (std::size_t j = 0; j < segs.size(); ++j) {
        if (Status ok = flattenSegment(segs[j], m_scratch->polys[j]); !ok) {
            (void)m_curve.moveControl(control, old);
            return ok;
        }
    }

    bool shifted = false;
    for (std::size_t j = 0; j < segs.size(); ++j) {
        const std::size_t k = segs[j];
        const std::size_t count = m_scratch->polys[j].points.size();
        Block& b = m_blocks[k];
        if (count >= b.capacity) {
            // Outgrown: give the block new slack and shift the tail (the one O(n) step).
            const std::uint32_t grown = static_cast<std::uint32_t>(count) + slack(count);
            const std::size_t delta = grown - b.capacity;
            m_vertices.insert(m_vertices.begin() + static_cast<std::ptrdiff_t>(b.first + b.capacity), delta, TessVertex{});
            for (std::size_t later = k + 1; later < m_blocks.size(); ++later) m_blocks[later].first += delta;
            b.capacity = grown;
            shifted = true;
        }
        writeBlock(k, m_scratch->polys[j]);
    }
    // A rewritten segment's ends decide the gaps on both its sides.
    for (const std::size_t k : segs) {
        if (k > 0) markGapAfter(k - 1);
        markGapAfter(k);
    }

    m_lastShifted = shifted;
    if (segs.empty()) {
        m_lastChange = {0, 0};
    } else {
        // segs ascend; the block before the first holds its gap slot at its end.
        const std::size_t lo = segs.front() > 0 ? m_blocks[segs.front()].first - 1 : 0;
        const Block& last = m_blocks[segs.back()];
        const std::size_t hi = shifted ? m_vertices.size() : last.first + last.capacity;
        m_lastChange = {lo, hi - lo};
    }
    return Ok{};
}

}  // namespace curvedit::core
