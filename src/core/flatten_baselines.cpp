// Wang's formula and the lecture's recursive subdivision (see flatten_baselines.h).
//
// The rational bound. On a step [a, b] of u (width D), let H = (h, W) be the homogeneous curve,
// translated so that c is the origin, and H^ its linear interpolation between the step's ends.
// h^/W^ lies on the chord (a positive blend of its two end points), so the deviation is at most
//     |h/W - h^/W^| = |(h - h^) - (h^/W^)(W - W^)| / W
//                  <= (|h - h^| + R |W - W^|) / w_min
//                  <= D^2/8 d(d-1) (M_h + R M_w) / w_min,
// using |h^/W^| <= R (the chord lies in the hull), W >= w_min, and the interpolation error of a
// polynomial, D^2/8 max|f''| with |f''| <= d(d-1) max |second difference| (its hodograph).
#include "core/flatten_baselines.h"

#include "core/flatten_internal.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {
namespace {

using flat::Prepared;
using flat::project;

// Appends one segment's vertices to `out`; the start vertex only for the first segment or
// after a jump (then recorded). emitInterior(out) appends the vertices after the start.
template <class Emit>
void appendSegment(const Prepared& p, std::size_t s, Polyline& out, Emit emitInterior) {
    const Vec3* h = p.ctrl.data() + p.first[s];
    const Vec2 start = project(h[0]);
    if (out.points.empty()) {
        out.points.push_back(start);
        out.params.push_back(p.t0[s]);
    } else if (glm::length(out.points.back() - start) > 1e-12 * (1.0 + p.scale)) {
        out.jumps.push_back(out.points.size() - 1);
        out.points.push_back(start);
        out.params.push_back(p.t0[s]);
    }
    emitInterior(out);
}

double wangCount(const Vec3* h, std::size_t n, double eps) {
    if (n <= 2) return 1.0;
    const double d = static_cast<double>(n - 1);
    bool rational = false;
    for (std::size_t i = 0; i < n; ++i) rational = rational || h[i].z != 1.0;
    double bound = 0.0;
    if (!rational) {
        for (std::size_t i = 0; i + 2 < n; ++i) bound = std::max(bound, glm::length(Vec2(h[i + 2] - 2.0 * h[i + 1] + h[i])));
    } else {
        Vec2 c(0.0);
        double wmin = h[0].z;
        for (std::size_t i = 0; i < n; ++i) c += project(h[i]), wmin = std::min(wmin, h[i].z);
        c /= static_cast<double>(n);
        double r = 0.0;
        for (std::size_t i = 0; i < n; ++i) r = std::max(r, glm::length(project(h[i]) - c));
        double mh = 0.0, mw = 0.0;
        auto shifted = [&](std::size_t i) { return Vec2(h[i]) - c * h[i].z; };
        for (std::size_t i = 0; i + 2 < n; ++i) {
            mh = std::max(mh, glm::length(shifted(i + 2) - 2.0 * shifted(i + 1) + shifted(i)));
            mw = std::max(mw, std::abs(h[i + 2].z - 2.0 * h[i + 1].z + h[i].z));
        }
        bound = (mh + r * mw) / wmin;
    }
    return std::max(1.0, std::ceil(std::sqrt(d * (d - 1.0) * bound / (8.0 * eps))));
}

Result<Polyline> wang(const Prepared& p, double eps) {
    Polyline out;
    if (Status ok = flat::checkTolerance(eps, p.scale); !ok) return ok.error();
    // The counts first, so that the polyline is allocated once (as the adaptive method's is).
    thread_local std::vector<std::size_t> counts;
    counts.resize(p.t0.size());
    double chords = 0.0;
    for (std::size_t s = 0; s < p.t0.size(); ++s) {
        const double steps = wangCount(p.ctrl.data() + p.first[s], p.first[s + 1] - p.first[s], eps);
        if (!(steps <= 1e8)) return makeError("Wang's formula asks for more than 1e8 chords at this tolerance");
        counts[s] = static_cast<std::size_t>(steps);
        chords += steps;
    }
    // In all, as the adaptive method counts them (it refuses more than 1e8 chords too).
    if (!(chords <= 1e8)) return makeError("Wang's formula asks for more than 1e8 chords at this tolerance");
    // The chords' ends, the first vertex, and one more vertex per segment at most for jumps.
    const std::size_t most = static_cast<std::size_t>(chords) + 1 + p.t0.size();
    out.points.reserve(most);
    out.params.reserve(most);
    thread_local std::vector<Vec3> scratch;
    scratch.resize(p.maxControls + 1);
    for (std::size_t s = 0; s < p.t0.size(); ++s) {
        const std::size_t m = counts[s];
        appendSegment(p, s, out, [&](Polyline& o) {
            for (std::size_t j = 1; j <= m; ++j) {
                const double u = static_cast<double>(j) / static_cast<double>(m);
                o.points.push_back(flat::pointOf(p, s, u, scratch.data()));
                o.params.push_back(p.t0[s] + u * (p.t1[s] - p.t0[s]));
            }
        });
    }
    return out;
}

constexpr int kMaxSubdivisionDepth = 40;

// Emits the chords of the piece h over local [u0, u1] of segment s.
void subdivide(Vec3* slots, std::size_t n, int depth, double u0, double u1, double eps, const Prepared& p,
               std::size_t s, Polyline& out) {
    Vec3* h = slots + static_cast<std::size_t>(depth) * 2 * n;
    const Vec2 a = project(h[0]), b = project(h[n - 1]);
    bool flat = true;
    for (std::size_t i = 1; i + 1 < n && flat; ++i) flat = flat::distanceToSegment(project(h[i]), a, b) <= eps;
    if (flat || depth >= kMaxSubdivisionDepth) {
        out.points.push_back(b);
        out.params.push_back(p.t0[s] + u1 * (p.t1[s] - p.t0[s]));
        return;
    }
    Vec3* left = h + 2 * n;   // next level's first slot
    Vec3* right = h + n;      // this level's second slot (kept while the left half recurses)
    std::copy(h, h + n, left);
    std::copy(h, h + n, right);
    flat::keepLeft(left, n, 0.5);
    flat::keepRight(right, n, 0.5);
    const double um = 0.5 * (u0 + u1);
    subdivide(slots, n, depth + 1, u0, um, eps, p, s, out);
    std::copy(right, right + n, left);
    subdivide(slots, n, depth + 1, um, u1, eps, p, s, out);
}

Result<Polyline> subdivision(const Prepared& p, double eps) {
    Polyline out;
    if (Status ok = flat::checkTolerance(eps, p.scale); !ok) return ok.error();
    thread_local std::vector<Vec3> slots;  // kept, as the other methods keep their working memory
    slots.resize((kMaxSubdivisionDepth + 2) * 2 * std::max<std::size_t>(p.maxControls, 1));
    for (std::size_t s = 0; s < p.t0.size(); ++s) {
        const Vec3* h = p.ctrl.data() + p.first[s];
        const std::size_t n = p.first[s + 1] - p.first[s];
        appendSegment(p, s, out, [&](Polyline& o) {
            std::copy(h, h + n, slots.data());
            subdivide(slots.data(), n, 0, 0.0, 1.0, eps * flat::kCertifyFraction, p, s, o);
        });
    }
    return out;
}

}  // namespace

std::size_t wangSegmentCount(const BezierSegment& segment, double tolerance) {
    Result<Prepared> p = flat::prepare(std::span<const BezierSegment>(&segment, 1));
    if (!p || !(tolerance > 0.0) || !std::isfinite(tolerance)) return 0;
    const double n = wangCount(p->ctrl.data(), p->ctrl.size(), tolerance);
    return n <= 1e15 ? static_cast<std::size_t>(n) : 0;
}

namespace {

using Method = Result<Polyline> (*)(const Prepared&, double);

Result<Polyline> onSegments(std::span<const BezierSegment> segments, double tolerance, Method method) {
    // Working memory kept per thread, as the adaptive method keeps its own (flatten.cpp), so
    // that the methods are compared on their work and not on their allocations.
    thread_local Prepared p;
    if (Status ok = flat::prepareInto(segments, p); !ok) return ok.error();
    if (segments.empty()) return Polyline{};
    Result<Polyline> out = method(p, tolerance);
    if (segments.size() > 4096 || p.ctrl.capacity() > (1u << 16)) p = Prepared();  // big curves: let go
    return out;
}

Result<Polyline> onCurve(const Curve& curve, double tolerance, Method method) {
    const std::vector<BezierSegment> segs = curve.bezierSegments();
    return onSegments(segs, tolerance, method);
}

}  // namespace

Result<Polyline> flattenWang(std::span<const BezierSegment> segments, double tolerance) {
    return onSegments(segments, tolerance, &wang);
}
Result<Polyline> flattenWang(const Curve& curve, double tolerance) { return onCurve(curve, tolerance, &wang); }
Result<Polyline> flattenSubdivision(std::span<const BezierSegment> segments, double tolerance) {
    return onSegments(segments, tolerance, &subdivision);
}
Result<Polyline> flattenSubdivision(const Curve& curve, double tolerance) {
    return onCurve(curve, tolerance, &subdivision);
}

}  // namespace curvedit::core
