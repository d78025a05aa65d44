// Convex hull (monotone chain with a rounding-aware orientation test), distance to a hull, and
// the exact hull-containment check of a curve segment by segment.
#include "core/hull.h"

#include "core/bernstein_poly.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {

namespace {

// See the header: above Shewchuk's worst-case rounding bound of ~3.3e-16 for this determinant.
constexpr double kOrientationMargin = 1e-15;

// True when a -> b -> c turns left by more than rounding could explain.
bool leftTurn(Vec2 a, Vec2 b, Vec2 c) {
    const double l = (b.x - a.x) * (c.y - a.y);
    const double r = (b.y - a.y) * (c.x - a.x);
    return l - r > kOrientationMargin * (std::abs(l) + std::abs(r));
}

Vec2 closestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 e = b - a;
    const double len2 = glm::dot(e, e);
    const double s = len2 > 0.0 ? std::clamp(glm::dot(p - a, e) / len2, 0.0, 1.0) : 0.0;
    return a + s * e;
}

// Appends the roots of f to `out`.
void addRoots(std::vector<double>& out, const std::vector<double>& f) {
    const std::vector<double> r = bernsteinRoots(f);
    out.insert(out.end(), r.begin(), r.end());
}

struct Edge {
    Vec2 a;
    Vec2 normal;  // outward unit normal
};

// The edges of a hull with outward normals. A two-point hull (a segment) has both directions, so
// that its tolerance offset (a stadium) is bounded by two lines and two half circles.
std::vector<Edge> hullEdges(const std::vector<Vec2>& hull) {
    std::vector<Edge> edges;
    if (hull.size() < 2) return edges;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const Vec2 a = hull[i];
        const Vec2 b = hull[(i + 1) % hull.size()];
        const Vec2 e = b - a;
        const double len = glm::length(e);
        if (len > 0.0) edges.push_back({a, Vec2(e.y, -e.x) / len});  // right of a CCW edge
    }
    return edges;
}

// Signed distance of the segment to an edge's line, as a homogeneous numerator over W, shifted
// by `offset`: coefficients w_i (dot(q_i - a, n) - offset).
std::vector<double> edgeDistanceNumerator(const HomogeneousPolys& h, const Edge& e, double offset) {
    std::vector<double> f(h.x.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
        f[i] = (h.x[i] - e.a.x * h.w[i]) * e.normal.x + (h.y[i] - e.a.y * h.w[i]) * e.normal.y -
               offset * h.w[i];
    }
    return f;
}

// |s(u) - v|^2 - r^2 times W^2: its roots are where the segment crosses the circle (v, r).
std::vector<double> circleCrossingNumerator(const HomogeneousPolys& h, Vec2 v, double r) {
    std::vector<double> ax(h.x.size());
    std::vector<double> ay(h.y.size());
    for (std::size_t i = 0; i < ax.size(); ++i) {
        ax[i] = h.x[i] - v.x * h.w[i];
        ay[i] = h.y[i] - v.y * h.w[i];
    }
    std::vector<double> f = bernsteinProduct(ax, ax);
    const std::vector<double> fy = bernsteinProduct(ay, ay);
    const std::vector<double> w2 = bernsteinProduct(h.w, h.w);
    for (std::size_t i = 0; i < f.size(); ++i) f[i] += fy[i] - r * r * w2[i];
    return f;
}

}  // namespace

std::vector<Vec2> convexHull(std::span<const Vec2> points) {
    std::vector<Vec2> p;
    p.reserve(points.size());
    for (Vec2 q : points) {
        if (isFinite(q)) p.push_back(q);
    }
    const auto lexLess = [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
    std::sort(p.begin(), p.end(), lexLess);
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() <= 2) return p;

    // Andrew's monotone chain: the lower chain left to right, then the upper one right to left;
    // popping every non-left turn removes collinear and (near-)duplicate points as well.
    std::vector<Vec2> hull;
    hull.reserve(2 * p.size());
    for (int pass = 0; pass < 2; ++pass) {
        const std::size_t start = hull.size();
        for (std::size_t j = 0; j < p.size(); ++j) {
            const Vec2 q = pass == 0 ? p[j] : p[p.size() - 1 - j];
            while (hull.size() >= start + 2 && !leftTurn(hull[hull.size() - 2], hull.back(), q)) {
                hull.pop_back();
            }
            hull.push_back(q);
        }
        hull.pop_back();  // the last point of each chain starts the other one
    }
    return hull;
}

Vec2 closestPointOfHull(std::span<const Vec2> hull, Vec2 p) {
    if (hull.empty()) return p;
    if (hull.size() == 1) return hull[0];
    bool inside = hull.size() > 2;
    for (std::size_t i = 0; i < hull.size() && inside; ++i) {
        const Vec2 a = hull[i];
        const Vec2 b = hull[(i + 1) % hull.size()];
        if (cross(b - a, p - a) < 0.0) inside = false;
    }
    if (inside) return p;
    // A segment has one edge; a polygon closes back to its first vertex.
    const std::size_t edges = hull.size() == 2 ? 1 : hull.size();
    Vec2 best = hull[0];
    double bestDistance = HUGE_VAL;
    for (std::size_t i = 0; i < edges; ++i) {
        const Vec2 q = closestOnSegment(p, hull[i], hull[(i + 1) % hull.size()]);
        const double d = glm::length(p - q);
        if (d < bestDistance) bestDistance = d, best = q;
    }
    return best;
}

double distanceToHull(std::span<const Vec2> hull, Vec2 p) {
    if (hull.empty()) return 0.0;
    return glm::length(p - closestPointOfHull(hull, p));
}

HullContainment checkCurveInHull(const Curve& curve, double tolerance) {
    HullContainment out;
    out.hull = convexHull(curve.points());
    out.maxOutsideT = curve.domain().t0;
    const double tol = std::isfinite(tolerance) ? std::max(tolerance, 0.0) : 0.0;
    const std::vector<Edge> edges = hullEdges(out.hull);

    for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
        const BezierSegment seg = curve.bezierSegment(k);
        const auto toT = [&](double u) { return seg.t0 + u * (seg.t1 - seg.t0); };
        // The segment lies in the hull of its own controls, and the tol-offset of the curve's
        // hull is convex: controls within 0 (or tol) of the hull put the segment within 0 (or tol).
        double controlDistance = 0.0;
        for (Vec2 q : seg.points) controlDistance = std::max(controlDistance, distanceToHull(out.hull, q));
        if (controlDistance == 0.0) continue;
        const bool controlsInside = controlDistance <= tol;
        const HomogeneousPolys h = homogeneousPolys(seg);

        // Largest distance: at the ends or at a critical point of the distance to an edge line
        // or to a vertex (the distance to a convex set is C1 outside it, so a maximum is one).
        std::vector<double> critical{0.0, 1.0};
        for (const Edge& e : edges) {
            addRoots(critical, quotientDerivativeNumerator(h, edgeDistanceNumerator(h, e, 0.0)));
        }
        for (Vec2 v : out.hull) addRoots(critical, projectionPolynomial(h, v));
        for (double u : critical) {
            const double d = distanceToHull(out.hull, evaluate(seg, u));
            const double t = toT(u);
            if (d > out.maxOutsideDistance) {
                out.maxOutsideDistance = d;
                out.maxOutsideT = t;
            }
        }
        if (controlsInside || out.firstExitT) continue;

        // First exit: the distance minus tol changes sign only where the segment crosses the
        // boundary of the tol-offset hull, which lies on the offset edge lines and vertex circles.
        std::vector<double> cuts{0.0, 1.0};
        for (const Edge& e : edges) addRoots(cuts, edgeDistanceNumerator(h, e, tol));
        for (Vec2 v : out.hull) addRoots(cuts, circleCrossingNumerator(h, v, tol));
        std::sort(cuts.begin(), cuts.end());
        const auto outside = [&](double u) { return distanceToHull(out.hull, evaluate(seg, u)) > tol; };
        if (outside(0.0)) {
            out.firstExitT = toT(0.0);
            continue;
        }
        // Walk the pieces between cuts; the first piece whose middle is outside holds the exit
        // between the last middle found inside and its own middle. Bisection pins it down, since
        // a cut may be blurred (a circle crossing of radius tol is only as sharp as tol^2 against
        // the coordinates squared).
        double inside = 0.0;
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
            if (cuts[i + 1] <= cuts[i]) continue;
            double out_u = 0.5 * (cuts[i] + cuts[i + 1]);
            if (!outside(out_u)) {
                inside = out_u;
                continue;
            }
            for (int iter = 0; iter < 200 && out_u - inside > 1e-16; ++iter) {
                const double m = 0.5 * (inside + out_u);
                (outside(m) ? out_u : inside) = m;
            }
            out.firstExitT = toT(out_u);
            break;
        }
    }
    out.inside = !out.firstExitT.has_value();
    return out;
}

std::vector<std::vector<Vec2>> segmentControlHulls(const Curve& curve) {
    std::vector<std::vector<Vec2>> hulls;
    hulls.reserve(curve.segmentCount());
    for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
        hulls.push_back(convexHull(curve.bezierSegment(k).points));
    }
    return hulls;
}

std::vector<std::vector<Vec2>> segmentInfluenceHulls(const Curve& curve) {
    std::vector<std::vector<Vec2>> influencing(curve.segmentCount());
    const std::vector<Vec2>& pts = curve.points();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        for (std::size_t k : curve.supportSegments(i)) {
            if (k < influencing.size()) influencing[k].push_back(pts[i]);
        }
    }
    std::vector<std::vector<Vec2>> hulls;
    hulls.reserve(influencing.size());
    for (const std::vector<Vec2>& pk : influencing) hulls.push_back(convexHull(pk));
    return hulls;
}

}  // namespace curvedit::core
