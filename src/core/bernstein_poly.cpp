// Scalar Bernstein polynomials: evaluation, derivative, product and certain root isolation by
// subdivision (see bernstein_poly.h for why this form).
#include "core/bernstein_poly.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {

namespace {

// A coefficient below this fraction of the largest one is treated as zero: that is where
// rounding in the products and subdivisions (a few ulps per step) could have made up its sign.
constexpr double kZeroRelative = 1e-14;
// Subdivision stops below this width in u (a few ulps at u = 1).
constexpr double kWidthU = 1e-15;
constexpr int kMaxDepth = 80;
// Roots closer than this in u are reported once: a double root, or a root on a split point,
// is otherwise found from both sides.
constexpr double kMergeU = 1e-10;

// Row n of Pascal's triangle, by the multiplicative formula (a few ulps of relative error).
std::vector<double> binomialRow(std::size_t n) {
    std::vector<double> row(n + 1, 1.0);
    for (std::size_t k = 1; k <= n; ++k) {
        row[k] = row[k - 1] * static_cast<double>(n - k + 1) / static_cast<double>(k);
    }
    return row;
}

// The two halves of f on [0, 1/2] and [1/2, 1], as Bernstein coefficients on [0, 1] each.
void splitHalf(const std::vector<double>& c, std::vector<double>& left, std::vector<double>& right) {
    const std::size_t n = c.size();
    std::vector<double> level = c;
    left.resize(n);
    right.resize(n);
    for (std::size_t r = 0; r < n; ++r) {
        left[r] = level[0];
        right[n - 1 - r] = level[n - 1 - r];
        for (std::size_t i = 0; i + 1 < n - r; ++i) level[i] = 0.5 * (level[i] + level[i + 1]);
    }
}

// f(u) and f'(u) together: the last de Casteljau level holds two points whose difference is
// the derivative.
void valueAndSlope(const std::vector<double>& c, double u, double& f, double& df) {
    const std::size_t n = c.size() - 1;
    if (n == 0) {
        f = c[0];
        df = 0.0;
        return;
    }
    std::vector<double> level = c;
    for (std::size_t r = n; r > 1; --r) {
        for (std::size_t i = 0; i < r; ++i) level[i] = (1.0 - u) * level[i] + u * level[i + 1];
    }
    f = (1.0 - u) * level[0] + u * level[1];
    df = static_cast<double>(n) * (level[1] - level[0]);
}

// The single root in (0, 1) of f, whose end values have opposite signs and whose coefficients
// change sign once: safeguarded Newton (bisection whenever Newton leaves the bracket).
double refineSingleRoot(const std::vector<double>& c) {
    const double f0 = c.front();
    const double f1 = c.back();
    double lo = 0.0;
    double hi = 1.0;
    double x = f0 / (f0 - f1);  // regula falsi start; f0 and f1 have opposite signs
    for (int iter = 0; iter < 200; ++iter) {
        double f = 0.0;
        double df = 0.0;
        valueAndSlope(c, x, f, df);
        if (f == 0.0) return x;
        if ((f > 0.0) == (f0 > 0.0)) {
            lo = x;
        } else {
            hi = x;
        }
        double next = df != 0.0 ? x - f / df : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 1e-17 || hi - lo <= 1e-16) return next;
        x = next;
    }
    return x;
}

struct RootIsolator {
    double zero = 0.0;
    std::vector<double> roots;

    bool isZero(double v) const { return std::abs(v) <= zero; }

    void solve(const std::vector<double>& c, double a, double b, int depth) {
        int changes = 0;
        int lastSign = 0;
        bool allZero = true;
        bool tinyInside = false;
        for (std::size_t i = 0; i < c.size(); ++i) {
            const double v = c[i];
            if (isZero(v)) {
                tinyInside |= i > 0 && i + 1 < c.size();
                continue;
            }
            allZero = false;
            const int s = v > 0.0 ? 1 : -1;
            if (lastSign != 0 && s != lastSign) ++changes;
            lastSign = s;
        }
        if (allZero) {  // f vanishes on [a, b] within rounding: report its middle once
            roots.push_back(0.5 * (a + b));
            return;
        }
        if (isZero(c.front())) roots.push_back(a);
        if (isZero(c.back())) roots.push_back(b);
        // No sign change and no tiny inner coefficient: f keeps one sign, clear of zero. A tiny
        // inner coefficient means f may touch zero inside (an even root): look closer.
        if (changes == 0 && !tinyInside) return;
        if (b - a <= kWidthU || depth >= kMaxDepth) {
            const double mid = 0.5 * (a + b);
            if (changes > 0 || isZero(bernsteinValue(c, 0.5))) roots.push_back(mid);
            return;
        }
        if (changes == 1 && !isZero(c.front()) && !isZero(c.back()) &&
            (c.front() > 0.0) != (c.back() > 0.0)) {
            // One sign change and opposite ends: exactly one simple root inside.
            roots.push_back(a + (b - a) * refineSingleRoot(c));
            return;
        }
        std::vector<double> left;
        std::vector<double> right;
        splitHalf(c, left, right);
        const double mid = 0.5 * (a + b);
        solve(left, a, mid, depth + 1);
        solve(right, mid, b, depth + 1);
    }
};

}  // namespace

double bernsteinValue(std::span<const double> c, double u) {
    if (c.empty()) return 0.0;
    std::vector<double> level(c.begin(), c.end());
    for (std::size_t r = level.size() - 1; r > 0; --r) {
        for (std::size_t i = 0; i < r; ++i) level[i] = (1.0 - u) * level[i] + u * level[i + 1];
    }
    return level[0];
}

std::vector<double> bernsteinDerivative(std::span<const double> c) {
    if (c.size() < 2) return {};
    const double n = static_cast<double>(c.size() - 1);
    std::vector<double> d(c.size() - 1);
    for (std::size_t i = 0; i + 1 < c.size(); ++i) d[i] = n * (c[i + 1] - c[i]);
    return d;
}

std::vector<double> bernsteinProduct(std::span<const double> f, std::span<const double> g) {
    if (f.empty() || g.empty()) return {};
    const std::size_t m = f.size() - 1;
    const std::size_t n = g.size() - 1;
    const std::vector<double> cm = binomialRow(m);
    const std::vector<double> cn = binomialRow(n);
    const std::vector<double> cmn = binomialRow(m + n);
    std::vector<double> h(m + n + 1, 0.0);
    for (std::size_t i = 0; i <= m; ++i) {
        for (std::size_t j = 0; j <= n; ++j) h[i + j] += cm[i] * cn[j] * f[i] * g[j];
    }
    for (std::size_t k = 0; k <= m + n; ++k) h[k] /= cmn[k];
    return h;
}

std::vector<double> bernsteinRoots(std::span<const double> c) {
    if (c.empty()) return {};
    double scale = 0.0;
    for (double v : c) {
        if (!std::isfinite(v)) return {};
        scale = std::max(scale, std::abs(v));
    }
    if (scale == 0.0) return {};
    RootIsolator iso;
    iso.zero = kZeroRelative * scale;
    iso.solve(std::vector<double>(c.begin(), c.end()), 0.0, 1.0, 0);
    std::vector<double>& r = iso.roots;
    std::sort(r.begin(), r.end());
    std::vector<double> merged;
    for (double u : r) {
        if (merged.empty() || u - merged.back() > kMergeU) merged.push_back(std::clamp(u, 0.0, 1.0));
    }
    return merged;
}

HomogeneousPolys homogeneousPolys(const BezierSegment& s) {
    HomogeneousPolys h;
    h.rational = s.rational();
    const std::size_t n = s.points.size();
    h.x.resize(n);
    h.y.resize(n);
    h.w.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double w = h.rational ? s.weights[i] : 1.0;
        h.x[i] = w * s.points[i].x;
        h.y[i] = w * s.points[i].y;
        h.w[i] = w;
    }
    return h;
}

std::vector<double> quotientDerivativeNumerator(const HomogeneousPolys& h, std::span<const double> n) {
    if (!h.rational) return bernsteinDerivative(n);
    const std::vector<double> dn = bernsteinDerivative(n);
    const std::vector<double> dw = bernsteinDerivative(h.w);
    std::vector<double> a = bernsteinProduct(dn, h.w);
    const std::vector<double> b = bernsteinProduct(n, dw);
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) a[i] -= b[i];
    return a;
}

std::vector<double> projectionPolynomial(const HomogeneousPolys& h, Vec2 p) {
    // With A = P - pW (the homogeneous s - p), A'W - AW' = P'W - PW', so s' = (A'W - AW') / W^2
    // and dot(s - p, s') = dot(A, A'W - AW') / W^3.
    std::vector<double> ax(h.x.size());
    std::vector<double> ay(h.y.size());
    for (std::size_t i = 0; i < h.x.size(); ++i) {
        ax[i] = h.x[i] - p.x * h.w[i];
        ay[i] = h.y[i] - p.y * h.w[i];
    }
    std::vector<double> gx = bernsteinProduct(ax, quotientDerivativeNumerator(h, ax));
    const std::vector<double> gy = bernsteinProduct(ay, quotientDerivativeNumerator(h, ay));
    for (std::size_t i = 0; i < gx.size() && i < gy.size(); ++i) gx[i] += gy[i];
    return gx;
}

}  // namespace curvedit::core
