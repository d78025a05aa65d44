// Seeded random curves of every family, and small polynomial helpers (power form, Bézier controls,
// degree elevation) for property tests. Header-only, shared by core tests.
#pragma once
#include "core/curve.h"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

namespace curvedit::core::testing {

inline std::vector<Vec2> randomPoints(std::mt19937& rng, std::size_t n, double scale = 100.0) {
    std::uniform_real_distribution<double> d(-scale, scale);
    std::vector<Vec2> pts(n);
    for (auto& p : pts) p = Vec2(d(rng), d(rng));
    return pts;
}

/// One valid spec of the given family with about `n` points (adjusted to what the family needs).
inline CurveSpec randomSpec(std::mt19937& rng, CurveType type, std::size_t n, int degree = 3,
                            bool closed = false) {
    CurveSpec s;
    s.type = type;
    s.degree = degree;
    s.closed = closed;
    if (type == CurveType::Bezier) {
        const std::size_t d = static_cast<std::size_t>(degree);
        const std::size_t m = std::max<std::size_t>(1, (n - 1) / d);
        n = closed ? d * m : d * m + 1;
    }
    s.points = randomPoints(rng, n);
    if (type == CurveType::Hermite) s.tangents = randomPoints(rng, n, 300.0);
    if (type == CurveType::Nurbs) {
        std::uniform_real_distribution<double> w(0.2, 5.0);
        for (std::size_t i = 0; i < n; ++i) s.weights.push_back(w(rng));
    }
    if ((type == CurveType::BSpline || type == CurveType::Nurbs) && closed) s.knotKind = KnotKind::Uniform;
    return s;
}

/// Random explicit non-decreasing knots for n points of degree p (some repeated, clamped ends).
inline std::vector<double> randomKnots(std::mt19937& rng, std::size_t n, int p) {
    std::uniform_real_distribution<double> step(0.0, 2.0);
    std::vector<double> k;
    double v = 0.0;
    for (int i = 0; i <= p; ++i) k.push_back(0.0);
    while (k.size() < n) {
        const double s = step(rng);
        v += s < 0.3 ? 0.0 : s;  // occasional repeated inner knot
        if (k.size() >= static_cast<std::size_t>(p) + 1 &&
            std::count(k.end() - std::min<std::ptrdiff_t>(p, static_cast<std::ptrdiff_t>(k.size())), k.end(), v) >= p)
            v += 1.0;
        k.push_back(v);
    }
    v += 1.0;
    for (int i = 0; i <= p; ++i) k.push_back(v);
    return k;
}

inline Curve mustMake(const CurveSpec& s) {
    auto r = makeCurve(s);
    if (!r) throw std::runtime_error(r.error().message);
    return std::move(r).value();
}

/// The same Bézier curve written with more controls: raised to `degree` by core::elevate, one
/// step at a time.
inline std::vector<Vec2> elevatedControls(std::vector<Vec2> p, std::size_t degree) {
    BezierSegment s;
    s.points = std::move(p);
    while (!s.points.empty() && s.points.size() < degree + 1) s = elevate(s);
    return s.points;
}

/// The m-th u-derivative at u of the polynomial with power coefficients c (p = sum c_k u^k), by
/// Horner: the tests' own evaluation, independent of the flattener's.
inline Vec2 powerAt(const std::vector<Vec2>& c, double u, int m = 0) {
    Vec2 r(0.0);
    for (int k = static_cast<int>(c.size()) - 1; k >= m; --k) {
        double f = 1.0;
        for (int j = 0; j < m; ++j) f *= (k - j);
        r = r * u + f * c[static_cast<std::size_t>(k)];
    }
    return r;
}

/// The Bézier controls of the polynomial with power coefficients c (p = sum c_k u^k), for tests
/// that write a curve down by its derivatives: P_i = sum over k <= i of C(i, k) / C(n, k) c_k.
inline std::vector<Vec2> bezierFromPower(const std::vector<Vec2>& c) {
    auto binomial = [](std::size_t n, std::size_t k) {
        double r = 1.0;
        for (std::size_t i = 1; i <= k; ++i) r = r * static_cast<double>(n - k + i) / static_cast<double>(i);
        return r;
    };
    const std::size_t n = c.empty() ? 0 : c.size() - 1;
    std::vector<Vec2> q(c.size(), Vec2(0.0));
    for (std::size_t i = 0; i < c.size(); ++i)
        for (std::size_t k = 0; k <= i; ++k) q[i] += (binomial(i, k) / binomial(n, k)) * c[k];
    return q;
}

inline double curveSize(const Curve& c) {
    double m = 1.0;
    for (auto p : c.points()) m = std::max({m, std::abs(p.x), std::abs(p.y)});
    return m;
}

}  // namespace curvedit::core::testing
