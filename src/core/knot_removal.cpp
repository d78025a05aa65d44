// Knot removal (see knot_removal.h).
#include "core/knot_removal.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {

bool removeKnot(HomogeneousSpline& spline, double t, double tolerance) {
    const std::vector<double>& U = spline.knots;
    const std::vector<Vec3>& d = spline.controls;
    const int p = spline.degree;
    const std::size_t n = d.size();
    if (p < 1 || U.size() != n + static_cast<std::size_t>(p) + 1 || !std::isfinite(t)) return false;
    const std::size_t pp = static_cast<std::size_t>(p);
    if (!(U[pp] < t && t < U[n])) return false;
    const int s = knotMultiplicity(U, t);
    if (s < 1 || s > p) return false;  // (at multiplicity p+1 the curve may jump there)
    // r: the last occurrence of t, the one removed; k = r - 1 is t's span on the reduced knots.
    const std::size_t r = static_cast<std::size_t>(std::upper_bound(U.begin(), U.end(), t) - U.begin()) - 1;
    const std::size_t k = r - 1, left = static_cast<std::size_t>(s) - 1;  // s' = s - 1
    const auto reduced = [&](std::size_t j) { return j < r ? U[j] : U[j + 1]; };
    const auto alpha = [&](std::size_t i) { return (t - reduced(i)) / (reduced(i + pp) - reduced(i)); };

    // q_i = d_i up to k-p, q_i = d_{i+1} from k-s' on; the window between is solved.
    std::vector<Vec3> q(n - 1);
    const std::size_t lo = k - pp + 1, hi = k - left;  // the equations' indices
    for (std::size_t i = 0; i < lo; ++i) q[i] = d[i];
    for (std::size_t i = hi; i + 1 < n; ++i) q[i] = d[i + 1];
    // Unknowns q_lo .. q_{hi-1}: from the left up to the middle, from the right down to it.
    const std::size_t mid = (lo + hi) / 2;
    for (std::size_t i = lo; i < mid; ++i) q[i] = (d[i] - (1.0 - alpha(i)) * q[i - 1]) / alpha(i);
    for (std::size_t i = hi; i > mid; --i) q[i - 1] = (d[i] - alpha(i) * q[i]) / (1.0 - alpha(i));

    HomogeneousSpline candidate;
    candidate.degree = p;
    candidate.rational = spline.rational;
    candidate.knots = U;
    candidate.knots.erase(candidate.knots.begin() + static_cast<std::ptrdiff_t>(r));
    candidate.controls = q;
    // The removal stands if inserting t again gives the old controls back.
    HomogeneousSpline back = candidate;
    if (!insertKnot(back, t, 1) || back.controls.size() != n) return false;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(glm::length(back.controls[i] - d[i]) <= tolerance)) return false;
    }
    if (spline.rational) {
        for (const Vec3& c : q) {
            if (!(c.z > 0.0)) return false;  // a weight must stay positive
        }
    }
    spline = std::move(candidate);
    return true;
}

void removeRemovableKnots(HomogeneousSpline& spline, double tolerance) {
    if (spline.degree < 1 || spline.controls.empty()) return;
    const std::size_t p = static_cast<std::size_t>(spline.degree);
    // The distinct interior knots, taken before any goes (removal moves the others' indices).
    std::vector<double> interior;
    for (std::size_t j = p + 1; j < spline.controls.size(); ++j) {
        const double u = spline.knots[j];
        if (u > spline.knots[p] && u < spline.knots[spline.controls.size()] && (interior.empty() || interior.back() != u))
            interior.push_back(u);
    }
    for (const double u : interior) {
        while (removeKnot(spline, u, tolerance)) {
        }
    }
}

}  // namespace curvedit::core
