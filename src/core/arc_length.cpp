// Arc length by adaptive Gauss-Legendre quadrature of the speed, per Bézier segment, and its
// inverse (the parameter at a given length) by safeguarded Newton on the length.
#include "core/arc_length.h"

#include "core/number_format.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace curvedit::core {

namespace {

constexpr int kNodes = 10;
constexpr int kMaxDepth = 50;
constexpr double kRoundingFloor = 1e-14;

struct GaussLegendre {
    std::array<double, kNodes> x{};  // nodes on [-1, 1]
    std::array<double, kNodes> w{};  // weights, summing to 2
};

// The nodes are the roots of the Legendre polynomial P_n, found by Newton from Chebyshev-like
// starting guesses (computed rather than typed in, so that no digit can be mistyped).
GaussLegendre makeRule() {
    GaussLegendre g;
    for (int i = 0; i < kNodes; ++i) {
        double x = std::cos(std::numbers::pi * (i + 0.75) / (kNodes + 0.5));
        double dp = 1.0;
        for (int iter = 0; iter < 100; ++iter) {
            double p0 = 1.0;
            double p1 = x;
            for (int k = 2; k <= kNodes; ++k) {
                const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = kNodes * (x * p1 - p0) / (x * x - 1.0);
            const double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16) break;
        }
        g.x[i] = x;
        g.w[i] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
    return g;
}

const GaussLegendre& rule() {
    static const GaussLegendre g = makeRule();
    return g;
}

double speed(const BezierSegment& s, double t) { return glm::length(derivative(s, s.localU(t), 1)); }

double gauss(const BezierSegment& s, double a, double b) {
    const GaussLegendre& g = rule();
    const double half = 0.5 * (b - a);
    const double mid = 0.5 * (a + b);
    double sum = 0.0;
    for (int i = 0; i < kNodes; ++i) sum += g.w[i] * speed(s, mid + half * g.x[i]);
    return sum * half;
}

double adapt(const BezierSegment& s, double a, double b, double whole, double tol, int depth) {
    const double mid = 0.5 * (a + b);
    const double left = gauss(s, a, mid);
    const double right = gauss(s, mid, b);
    if (depth >= kMaxDepth || std::abs(left + right - whole) <= tol) return left + right;
    return adapt(s, a, mid, left, 0.5 * tol, depth + 1) + adapt(s, mid, b, right, 0.5 * tol, depth + 1);
}

double polygonLength(const BezierSegment& s) {
    double len = 0.0;
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i) len += glm::length(s.points[i + 1] - s.points[i]);
    return len;
}

// Length of s over t in [a, b] (inside [s.t0, s.t1]) to within tol (raised to the floor).
double integrate(const BezierSegment& s, double a, double b, double tol) {
    if (!(b > a)) return 0.0;
    const double floor = kRoundingFloor * polygonLength(s);
    if (!(tol >= floor)) tol = floor;  // also catches NaN
    if (tol == 0.0) return 0.0;        // a segment collapsed to a point
    return adapt(s, a, b, gauss(s, a, b), tol, 0);
}

Status checkAccuracy(double accuracy) {
    if (!std::isfinite(accuracy) || accuracy <= 0.0) {
        return makeError("accuracy = " + formatNumber(accuracy) + ": must be a finite number > 0");
    }
    return Ok{};
}

// Sum over the segments overlapping [a, b], each with its share of the accuracy.
double lengthOver(const Curve& c, double a, double b, double accuracy) {
    const double span = b - a;
    double total = 0.0;
    for (std::size_t k = 0; k < c.segmentCount(); ++k) {
        const Interval iv = c.segmentInterval(k);
        const double lo = std::max(a, iv.t0);
        const double hi = std::min(b, iv.t1);
        if (!(hi > lo)) continue;
        total += integrate(c.bezierSegment(k), lo, hi, accuracy * (hi - lo) / span);
    }
    return total;
}

}  // namespace

double arcLength(const BezierSegment& s, double accuracy) { return integrate(s, s.t0, s.t1, accuracy); }

Result<double> arcLength(const Curve& curve, double accuracy) {
    return arcLength(curve, curve.domain(), accuracy);
}

Result<double> arcLength(const Curve& curve, Interval range, double accuracy) {
    if (Status st = checkAccuracy(accuracy); !st) return st.error();
    const Interval d = curve.domain();
    for (double t : {range.t0, range.t1}) {
        if (!std::isfinite(t) || t < d.t0 || t > d.t1) {
            return makeError("t = " + formatNumber(t) + " is outside the domain [" + formatNumber(d.t0) + ", " + formatNumber(d.t1) + "]");
        }
    }
    if (range.t1 < range.t0) {
        return makeError("range [" + formatNumber(range.t0) + ", " + formatNumber(range.t1) + "] is reversed: t1 must not be below t0");
    }
    if (range.t1 == range.t0) return 0.0;
    return lengthOver(curve, range.t0, range.t1, accuracy);
}

Result<double> parameterAtLength(const Curve& curve, double length, double accuracy) {
    if (Status st = checkAccuracy(accuracy); !st) return st.error();
    if (!std::isfinite(length) || length < 0.0) {
        return makeError("length = " + formatNumber(length) + ": must be a finite number >= 0");
    }
    // Lengths of the segments, each to a small share of the accuracy, so that the search below
    // starts from a cumulative length that is good to accuracy / 4.
    const std::size_t n = curve.segmentCount();
    const Interval dom = curve.domain();
    double before = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const BezierSegment seg = curve.bezierSegment(k);
        const double share = 0.25 * accuracy * seg.interval().length() / dom.length();
        const double len = integrate(seg, seg.t0, seg.t1, share);
        if (before + len < length && k + 1 < n) {
            before += len;
            continue;
        }
        if (before + len < length - accuracy) {
            return makeError("length = " + formatNumber(length) + " is beyond the curve's length " + formatNumber(before + len));
        }
        // Inside this segment: solve L(t) = length - before with Newton steps (L' = speed),
        // kept inside a bracket that bisection shrinks when Newton would leave it.
        const double target = std::min(length - before, len);
        double lo = seg.t0;
        double hi = seg.t1;
        double t = seg.t0 + (seg.t1 - seg.t0) * (len > 0.0 ? target / len : 0.0);
        for (int iter = 0; iter < 200; ++iter) {
            const double f = integrate(seg, seg.t0, t, 0.25 * accuracy) - target;
            if (std::abs(f) <= 0.5 * accuracy) return t;
            if (f < 0.0) {
                lo = t;
            } else {
                hi = t;
            }
            const double v = speed(seg, t);
            double next = v > 0.0 ? t - f / v : 0.5 * (lo + hi);
            if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
            if (next == t) return t;
            t = next;
        }
        return t;
    }
    return dom.t1;
}

}  // namespace curvedit::core
