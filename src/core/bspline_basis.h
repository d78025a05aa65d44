// B-spline basis machinery: knot vectors, knot spans, the non-zero basis functions of a span
// and the blossom (polar form) that turns a span into exact Bézier controls.
//
// For a B-spline of degree p with controls P_0..P_{n-1} and knots u_0..u_{n+p}, the curve on
// the span [u_j, u_{j+1}] (p <= j <= n-1) depends only on P_{j-p}..P_j: local control.
#pragma once
#include "core/vec.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace curvedit::core {

/// The clamped (open) knot vector of n points of degree p: p+1 zeros, 1..n-p-1, p+1 times n-p.
std::vector<double> clampedKnots(std::size_t n, int p);
/// The uniform (periodic) knot vector 0, 1, ..., n+p.
std::vector<double> uniformKnots(std::size_t n, int p);

/// The span j in [p, n-1] with u_j <= t < u_{j+1}; t at or past the domain's end gives the last
/// non-empty span, t before its start the first. Requires a valid knot vector.
std::size_t findSpan(const std::vector<double>& knots, int p, std::size_t n, double t);

/// The box of order 1 that holds t: the span i with u_i <= t < u_{i+1}, or where t is at or past
/// the last knot, the last non-empty span (so that clamped curves reach their end point); none
/// for t before the first knot or an empty vector. Any knot vector, no degree needed.
std::optional<std::size_t> boxSpan(const std::vector<double>& knots, double t);

/// The p+1 non-zero basis functions N_{j-p,p}(t)..N_{j,p}(t) on span j (the triangular form of
/// Cox-de Boor; no 0/0 arises inside a non-empty span). out must hold p+1 values.
void nonZeroBasis(const std::vector<double>& knots, int p, std::size_t j, double t, double* out);

/// The blossom f(a_1..a_p) of the span j of a curve with homogeneous controls H, by de Boor's
/// algorithm with a different argument at each level. f(t,...,t) = the curve point at t, and
/// f(a^(p-i), b^i) are the Bézier controls of the span [a, b] = [u_j, u_{j+1}].
/// `control(e)` returns H_e for e in [j-p, j].
template <class ControlFn>
Vec3 blossom(const std::vector<double>& knots, int p, std::size_t j, const double* args,
             ControlFn control, Vec3* scratch) {
    for (int i = 0; i <= p; ++i) scratch[i] = control(j - p + static_cast<std::size_t>(i));
    for (int r = 1; r <= p; ++r) {
        for (int i = p; i >= r; --i) {
            const std::size_t e = j - p + static_cast<std::size_t>(i);
            const double lo = knots[e];
            const double hi = knots[e + static_cast<std::size_t>(p + 1 - r)];
            const double alpha = hi > lo ? (args[r - 1] - lo) / (hi - lo) : 0.0;
            scratch[i] = (1.0 - alpha) * scratch[i - 1] + alpha * scratch[i];
        }
    }
    return scratch[p];
}

}  // namespace curvedit::core
