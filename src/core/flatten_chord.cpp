// Deviation of a segment piece from a chord, exact for cubics and conics, sampled with a rigorous
// bound otherwise (see flatten_chord.h).
#include "core/flatten_chord.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core::flat {
namespace {

// Roots of k2 v^2 + k1 v + k0 strictly inside (0, 1), into r (at most two); returns the count.
int rootsInUnit(double k2, double k1, double k0, double* r) {
    int count = 0;
    auto keep = [&](double v) {
        if (v > 0.0 && v < 1.0) r[count++] = v;
    };
    const double scale = std::max({std::abs(k2), std::abs(k1), std::abs(k0)});
    if (!(scale > 0.0)) return 0;
    if (std::abs(k2) <= 1e-14 * scale) {
        if (k1 != 0.0) keep(-k0 / k1);
        return count;
    }
    const double disc = k1 * k1 - 4.0 * k2 * k0;
    if (disc < 0.0) return 0;
    // The form without cancellation: q has the sign of k1, so |q| is never a difference.
    const double q = -0.5 * (k1 + std::copysign(std::sqrt(disc), k1));
    keep(q / k2);
    if (q != 0.0) keep(k0 / q);
    return count;
}

double cubicAt(const double* f, double v) { return ((f[3] * v + f[2]) * v + f[1]) * v + f[0]; }
double quadAt(const double* f, double v) { return (f[2] * v + f[1]) * v + f[0]; }

struct Range {
    double lo, hi;
    void add(double x) { lo = std::min(lo, x), hi = std::max(hi, x); }
};

// Range of a cubic over [0, 1]: the ends and the roots of its derivative.
Range cubicRange(const double* f) {
    Range r{f[0], f[0]};
    r.add(f[0] + f[1] + f[2] + f[3]);
    double roots[2];
    for (int i = 0, m = rootsInUnit(3.0 * f[3], 2.0 * f[2], f[1], roots); i < m; ++i) r.add(cubicAt(f, roots[i]));
    return r;
}

// Range of f / w over [0, 1] for quadratics f and w > 0: the ends and the roots of f'w - fw',
// whose cubic terms cancel.
Range conicRange(const double* f, const double* w) {
    Range r{f[0] / w[0], f[0] / w[0]};
    r.add((f[0] + f[1] + f[2]) / (w[0] + w[1] + w[2]));
    double roots[2];
    const int m = rootsInUnit(f[2] * w[1] - f[1] * w[2], 2.0 * (f[2] * w[0] - f[0] * w[2]), f[1] * w[0] - f[0] * w[1], roots);
    for (int i = 0; i < m; ++i) r.add(quadAt(f, roots[i]) / quadAt(w, roots[i]));
    return r;
}

double overshootOf(Range s, const Chord& c) { return std::max({0.0, -s.lo, s.hi - c.dd}) * c.inv; }

}  // namespace

double cubicOvershootHull(const double* s, const Chord& c) {
    // The Bernstein coefficients bound S (convex hull); only when they leave [0, |d|^2] is the
    // exact range needed.
    const double b1 = s[0] + s[1] / 3.0, b2 = s[0] + (2.0 * s[1] + s[2]) / 3.0, b3 = s[0] + s[1] + s[2] + s[3];
    const Range hull{std::min({s[0], b1, b2, b3}), std::max({s[0], b1, b2, b3})};
    if (hull.lo < 0.0 || hull.hi > c.dd) return overshootOf(cubicRange(s), c);
    return 0.0;
}

PieceDeviation cubicPieceDeviation(const Vec2* e, const Chord& c) {
    // N = cross(d, piece - a) is the signed distance to the line times |d|; the projection
    // dot(d, piece - a) is the position along it times |d| (cubicOvershoot).
    double n[4];
    for (int k = 0; k < 4; ++k) n[k] = cross(c.d, k == 0 ? e[0] - c.a : e[k]);
    const Range nr = cubicRange(n);
    PieceDeviation out;
    out.line = out.lineBound = std::max(-nr.lo, nr.hi) * c.inv;
    out.overshoot = cubicOvershoot(e, c);
    return out;
}

PieceDeviation conicPieceDeviation(const Vec3* e, const Chord& c) {
    double n[3], s[3], w[3];
    for (int k = 0; k < 3; ++k) {
        const Vec2 r = Vec2(e[k]) - c.a * e[k].z;
        n[k] = cross(c.d, r), s[k] = glm::dot(c.d, r), w[k] = e[k].z;
    }
    const Range nr = conicRange(n, w);
    PieceDeviation out;
    out.line = out.lineBound = std::max(-nr.lo, nr.hi) * c.inv;
    // S / W is a convex combination of the ratios of their Bernstein coefficients (all weights
    // of a piece of a positive-weight segment are positive).
    // Within [0, |d|^2] when every S_i is within [0, |d|^2 W_i] (no division in the usual case).
    const double sb[3] = {s[0], s[0] + 0.5 * s[1], s[0] + s[1] + s[2]};
    const double wb[3] = {w[0], w[0] + 0.5 * w[1], w[0] + w[1] + w[2]};
    bool inside = true;
    for (int i = 0; i < 3; ++i) inside = inside && sb[i] >= 0.0 && sb[i] <= c.dd * wb[i];
    if (!inside) out.overshoot = overshootOf(conicRange(s, w), c);
    return out;
}

PieceDeviation polynomialPieceDeviation(const Vec2* e, std::size_t n, const Chord& c, int intervals) {
    constexpr std::size_t kMax = 11;
    double nk[kMax], sk[kMax];
    n = std::min(n, kMax);
    double curvature = 0.0;  // sum k (k-1) |N_k| >= max |N''| on [0, 1]
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2 r = k == 0 ? e[0] - c.a : e[k];
        nk[k] = cross(c.d, r), sk[k] = glm::dot(c.d, r);
        curvature += static_cast<double>(k * (k - 1)) * std::abs(nk[k]);
    }
    double worst = 0.0;
    const double h = 1.0 / intervals;
    for (int j = 0; j <= intervals; ++j) {
        const double v = j * h;
        double acc = 0.0;
        for (std::size_t k = n; k-- > 0;) acc = acc * v + nk[k];
        worst = std::max(worst, std::abs(acc));
    }
    PieceDeviation out;
    out.line = worst * c.inv;
    out.lineBound = (worst + curvature * h * h / 8.0) * c.inv;
    // A monotone projection (S' >= s1 - sum k |s_k| > 0) ranges between its ends; else the
    // Bernstein coefficients of S, b_i = sum_{k <= i} C(i, k) / C(d, k) s_k, bound it.
    double slopeLoss = 0.0, total = sk[0];
    for (std::size_t k = 1; k < n; ++k) total += sk[k], slopeLoss += k >= 2 ? static_cast<double>(k) * std::abs(sk[k]) : 0.0;
    if (n >= 2 && sk[1] > slopeLoss) {
        out.overshoot = overshootOf(Range{std::min(sk[0], total), std::max(sk[0], total)}, c);
        return out;
    }
    const std::size_t d = n - 1;
    Range hull{sk[0], sk[0]};
    for (std::size_t i = 1; i <= d; ++i) {
        double b = 0.0, binomI = 1.0, binomD = 1.0;  // C(i, k), C(d, k) from k = 0 upwards
        for (std::size_t k = 0; k <= i; ++k) {
            b += binomI / binomD * sk[k];
            binomI = binomI * static_cast<double>(i - k) / static_cast<double>(k + 1);
            binomD = binomD * static_cast<double>(d - k) / static_cast<double>(k + 1);
        }
        hull.add(b);
    }
    out.overshoot = overshootOf(hull, c);
    return out;
}

double powerFormError(std::size_t degree, double magnitude, double wMin) {
    const double d = static_cast<double>(degree);
    double threeToD = 1.0;  // 3^d, exactly (no pow: this runs once per segment flattened)
    for (std::size_t k = 0; k < degree; ++k) threeToD *= 3.0;
    return 4.0 * (2.0 * d + 2.0) * std::ldexp(1.0, -53) * threeToD * magnitude / wMin;
}

}  // namespace curvedit::core::flat
