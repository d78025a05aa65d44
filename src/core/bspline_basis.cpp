// Knot vectors, span search, the non-zero basis functions of a span and the Cox-de Boor
// reference recurrence of the lecture.
#include "core/bspline_basis.h"
#include "core/curve.h"

#include <algorithm>

namespace curvedit::core {

std::vector<double> clampedKnots(std::size_t n, int p) {
    const std::size_t order = static_cast<std::size_t>(p) + 1;
    std::vector<double> knots;
    knots.reserve(n + order);
    const double last = static_cast<double>(n - order + 1);
    for (std::size_t i = 0; i < order; ++i) knots.push_back(0.0);
    for (std::size_t i = 1; i + order <= n; ++i) knots.push_back(static_cast<double>(i));
    for (std::size_t i = 0; i < order; ++i) knots.push_back(last);
    return knots;
}

std::vector<double> uniformKnots(std::size_t n, int p) {
    std::vector<double> knots(n + static_cast<std::size_t>(p) + 1);
    for (std::size_t i = 0; i < knots.size(); ++i) knots[i] = static_cast<double>(i);
    return knots;
}

std::size_t findSpan(const std::vector<double>& knots, int p, std::size_t n, double t) {
    const std::size_t lo = static_cast<std::size_t>(p);
    std::size_t hi = n - 1;
    // The last non-empty span of the domain ends at u_n.
    while (hi > lo && !(knots[hi] < knots[hi + 1])) --hi;
    if (t >= knots[hi]) return hi;
    if (t <= knots[lo]) {
        std::size_t j = lo;
        while (j < hi && !(knots[j] < knots[j + 1])) ++j;
        return j;
    }
    // Largest j in [lo, hi] with knots[j] <= t (then knots[j] < knots[j+1] automatically).
    const auto first = knots.begin() + static_cast<std::ptrdiff_t>(lo);
    const auto last = knots.begin() + static_cast<std::ptrdiff_t>(hi) + 1;
    const auto it = std::upper_bound(first, last, t);
    return static_cast<std::size_t>(it - knots.begin()) - 1;
}

void nonZeroBasis(const std::vector<double>& knots, int p, std::size_t j, double t, double* out) {
    // left[r] = t - u_{j+1-r}, right[r] = u_{j+r} - t; fixed storage for common degrees.
    std::vector<double> left(static_cast<std::size_t>(p) + 1), right(static_cast<std::size_t>(p) + 1);
    out[0] = 1.0;
    for (int r = 1; r <= p; ++r) {
        left[r] = t - knots[j + 1 - static_cast<std::size_t>(r)];
        right[r] = knots[j + static_cast<std::size_t>(r)] - t;
        double saved = 0.0;
        for (int k = 0; k < r; ++k) {
            const double denom = right[k + 1] + left[r - k];
            const double temp = denom != 0.0 ? out[k] / denom : 0.0;
            out[k] = saved + right[k + 1] * temp;
            saved = left[r - k] * temp;
        }
        out[r] = saved;
    }
}

std::optional<std::size_t> boxSpan(const std::vector<double>& knots, double t) {
    const std::size_t m = knots.size();
    for (std::size_t i = 0; i + 1 < m; ++i)
        if (knots[i] <= t && t < knots[i + 1]) return i;
    for (std::size_t i = m; i-- > 1;)
        if (knots[i - 1] < knots[i] && t >= knots[i]) return i - 1;
    return std::nullopt;
}

std::vector<double> coxDeBoor(const std::vector<double>& knots, int degree, double t) {
    if (degree < 0 || knots.size() < static_cast<std::size_t>(degree) + 2) return {};
    const std::size_t m = knots.size();
    // Order 1 (degree 0): the indicator of the one span holding t. At the very last knot the
    // last non-empty span is used, so that clamped curves reach their end point.
    std::vector<double> n(m - 1, 0.0);
    if (const auto span = boxSpan(knots, t)) n[*span] = 1.0;
    // N_{i,k} = (t - u_i)/(u_{i+k} - u_i) N_{i,k-1} + (u_{i+k+1} - t)/(u_{i+k+1} - u_{i+1}) N_{i+1,k-1},
    // with 0/0 taken as 0.
    for (int k = 1; k <= degree; ++k) {
        const std::size_t count = m - 1 - static_cast<std::size_t>(k);
        for (std::size_t i = 0; i < count; ++i) {
            const double d1 = knots[i + k] - knots[i];
            const double d2 = knots[i + k + 1] - knots[i + 1];
            const double a = d1 != 0.0 ? (t - knots[i]) / d1 * n[i] : 0.0;
            const double b = d2 != 0.0 ? (knots[i + k + 1] - t) / d2 * n[i + 1] : 0.0;
            n[i] = a + b;
        }
        n.resize(count);
    }
    return n;
}

}  // namespace curvedit::core
