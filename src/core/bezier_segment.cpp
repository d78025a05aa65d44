// de Casteljau evaluation, hodograph derivatives, subdivision and degree elevation of one
// (rational) Bézier segment, all in homogeneous coordinates so that one code path serves both.
#include "core/bezier_segment.h"

#include <algorithm>
#include <array>

namespace curvedit::core {
namespace {

// Small fixed buffer for the common low degrees; heap only for high degrees.
class HomogeneousBuffer {
public:
    explicit HomogeneousBuffer(std::size_t n) : m_size(n) {
        if (n > m_small.size()) m_large.resize(n);
    }
    Vec3* data() { return m_size > m_small.size() ? m_large.data() : m_small.data(); }
    Vec3& operator[](std::size_t i) { return data()[i]; }
    std::size_t size() const { return m_size; }

private:
    std::array<Vec3, 16> m_small{};
    std::vector<Vec3> m_large;
    std::size_t m_size;
};

Vec3 homogeneous(const BezierSegment& s, std::size_t i) {
    const double w = s.rational() ? s.weights[i] : 1.0;
    return Vec3(s.points[i] * w, w);
}

void load(const BezierSegment& s, HomogeneousBuffer& h) {
    for (std::size_t i = 0; i < h.size(); ++i) h[i] = homogeneous(s, i);
}

// Collapses h[0..n) in place by de Casteljau; returns the point at u.
Vec3 deCasteljau(Vec3* h, std::size_t n, double u) {
    const double v = 1.0 - u;
    for (std::size_t level = n - 1; level > 0; --level)
        for (std::size_t i = 0; i < level; ++i) h[i] = v * h[i] + u * h[i + 1];
    return h[0];
}

// Replaces h[0..n) by its k-th forward differences scaled to the hodograph of order k:
// d!/(d-k)! * Delta^k q_i, leaving n-k control points.
std::size_t hodograph(Vec3* h, std::size_t n, int k) {
    for (int j = 0; j < k && n > 1; ++j) {
        const double d = static_cast<double>(n - 1);
        for (std::size_t i = 0; i + 1 < n; ++i) h[i] = d * (h[i + 1] - h[i]);
        --n;
    }
    return n;
}

// Homogeneous derivative of order k at u (zero vector above the degree).
Vec3 homogeneousDerivative(const BezierSegment& s, double u, int k) {
    const std::size_t n = s.points.size();
    if (static_cast<std::size_t>(k) >= n) return Vec3(0.0);
    HomogeneousBuffer h(n);
    load(s, h);
    const std::size_t m = hodograph(h.data(), n, k);
    return deCasteljau(h.data(), m, u);
}

BezierSegment fromHomogeneous(const Vec3* h, std::size_t n, bool rational, double t0, double t1) {
    BezierSegment out;
    out.points.resize(n);
    if (rational) out.weights.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        out.points[i] = Vec2(h[i]) / h[i].z;
        if (rational) out.weights[i] = h[i].z;
    }
    out.t0 = t0;
    out.t1 = t1;
    return out;
}

}  // namespace

bool equalWeights(const std::vector<double>& w) {
    if (w.empty()) return true;
    const auto [lo, hi] = std::minmax_element(w.begin(), w.end());
    return *hi - *lo <= 1e-14 * *hi;
}

Vec2 evaluate(const BezierSegment& s, double u) {
    if (s.points.empty()) return Vec2(0.0);
    HomogeneousBuffer h(s.points.size());
    load(s, h);
    const Vec3 p = deCasteljau(h.data(), h.size(), u);
    return Vec2(p) / p.z;
}

Vec2 derivative(const BezierSegment& s, double u, int order) {
    if (s.points.size() < 2 || order < 1 || order > 2) return Vec2(0.0);
    const double span = s.t1 - s.t0;
    const double scale = span > 0.0 ? 1.0 / span : 1.0;
    const Vec3 a0 = [&] {
        HomogeneousBuffer h(s.points.size());
        load(s, h);
        return deCasteljau(h.data(), h.size(), u);
    }();
    const Vec3 a1 = homogeneousDerivative(s, u, 1);
    // C = A/W; C' = (A' - W' C) / W; C'' = (A'' - 2 W' C' - W'' C) / W.
    const Vec2 c = Vec2(a0) / a0.z;
    const Vec2 c1 = (Vec2(a1) - a1.z * c) / a0.z;
    if (order == 1) return c1 * scale;
    const Vec3 a2 = homogeneousDerivative(s, u, 2);
    const Vec2 c2 = (Vec2(a2) - 2.0 * a1.z * c1 - a2.z * c) / a0.z;
    return c2 * (scale * scale);
}

std::vector<double> bernstein(int degree, double u) {
    if (degree < 0) return {};
    std::vector<double> b(static_cast<std::size_t>(degree) + 1, 0.0);
    b[0] = 1.0;
    const double v = 1.0 - u;
    // Row j of Pascal's triangle of (v + u)^j, built in place from the right.
    for (int j = 1; j <= degree; ++j) {
        for (int i = j; i > 0; --i) b[i] = v * b[i] + u * b[i - 1];
        b[0] *= v;
    }
    return b;
}

std::pair<BezierSegment, BezierSegment> split(const BezierSegment& s, double u) {
    const std::size_t n = s.points.size();
    const double tm = s.t0 + u * (s.t1 - s.t0);
    if (n == 0) return {s, s};
    HomogeneousBuffer h(n), left(n), right(n);
    load(s, h);
    const double v = 1.0 - u;
    for (std::size_t level = 0; level < n; ++level) {
        left[level] = h[0];
        right[n - 1 - level] = h[n - 1 - level];
        for (std::size_t i = 0; i + level + 1 < n; ++i) h[i] = v * h[i] + u * h[i + 1];
    }
    return {fromHomogeneous(left.data(), n, s.rational(), s.t0, tm),
            fromHomogeneous(right.data(), n, s.rational(), tm, s.t1)};
}

BezierSegment elevate(const BezierSegment& s) {
    const std::size_t n = s.points.size();
    if (n == 0) return s;
    HomogeneousBuffer h(n), out(n + 1);
    load(s, h);
    const double d1 = static_cast<double>(n);  // new degree d+1
    out[0] = h[0];
    out[n] = h[n - 1];
    for (std::size_t i = 1; i < n; ++i) {
        const double a = static_cast<double>(i) / d1;
        out[i] = a * h[i - 1] + (1.0 - a) * h[i];
    }
    return fromHomogeneous(out.data(), n + 1, s.rational(), s.t0, s.t1);
}

}  // namespace curvedit::core
