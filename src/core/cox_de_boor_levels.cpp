// The Cox-de Boor recurrence level by level (see cox_de_boor_levels.h).
#include "core/cox_de_boor_levels.h"

#include "core/bernstein_poly.h"
#include "core/bspline_basis.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {
namespace {

// u_i - u_j for the recurrence's denominators; exactly 0 only where the knots coincide.
double gapOf(const std::vector<double>& u, std::size_t hi, std::size_t lo) { return u[hi] - u[lo]; }

// The knots of a composite Bézier of `segments` segments of degree d: each joint d times, the
// ends d+1 times, so that N_{i,d+1} on span j is the Bernstein polynomial of control i there.
std::vector<double> bezierKnots(std::size_t segments, int d) {
    std::vector<double> u(static_cast<std::size_t>(d) + 1, 0.0);
    for (std::size_t j = 1; j < segments; ++j) u.insert(u.end(), static_cast<std::size_t>(d), static_cast<double>(j));
    u.insert(u.end(), static_cast<std::size_t>(d) + 1, static_cast<double>(segments));
    return u;
}

}  // namespace

Result<RecurrenceKnots> recurrenceKnots(const Curve& curve) {
    switch (curve.type()) {
        case CurveType::BSpline:
        case CurveType::Nurbs:
            return RecurrenceKnots{curve.knots(), curve.degree() + 1};
        case CurveType::Bezier:
        case CurveType::Polyline:
            if (curve.closed())
                return makeError("a closed " + std::string(curve.type() == CurveType::Bezier ? "Bézier" : "polyline") +
                                 "'s last segment ends at its first point, which no knot vector of its points gives");
            return RecurrenceKnots{bezierKnots(curve.segmentCount(), curve.degree()), curve.degree() + 1};
        case CurveType::Hermite:
            return makeError("Hermite's basis weighs tangents as well as points: it is no B-spline basis");
        case CurveType::CatmullRom:
            return makeError("Catmull-Rom's basis functions dip below 0: they are no B-splines");
    }
    return makeError("unknown curve family");
}

std::vector<std::vector<RecurrenceValue>> recurrenceTriangle(const std::vector<double>& knots, int order, double t) {
    std::vector<std::vector<RecurrenceValue>> rows;
    if (order < 1 || knots.size() <= static_cast<std::size_t>(order)) return rows;
    const std::size_t m = knots.size() - 1;
    t = std::clamp(t, knots.front(), knots.back());
    const std::optional<std::size_t> span = boxSpan(knots, t);
    if (!span) return rows;
    const std::size_t j = *span;
    rows.resize(static_cast<std::size_t>(order));
    rows[0].push_back({j, 1, 1.0, {}, {}});
    // N_{i,r-1}(t) from the row below: 0 outside the functions not zero at t.
    auto below = [&](int r, std::size_t i) {
        for (const RecurrenceValue& v : rows[static_cast<std::size_t>(r - 2)])
            if (v.index == i) return v.value;
        return 0.0;
    };
    for (int r = 2; r <= order; ++r) {
        const std::size_t ur = static_cast<std::size_t>(r);
        for (std::size_t i = j + 1 >= ur ? j + 1 - ur : 0; i <= j; ++i) {
            if (i + ur > m) break;  // its knots run past the vector's end
            RecurrenceValue v{i, r, 0.0, {}, {}};
            const double d1 = gapOf(knots, i + ur - 1, i), d2 = gapOf(knots, i + ur, i + 1);
            v.left = {d1 != 0.0 ? (t - knots[i]) / d1 : 0.0, below(r, i), d1 == 0.0};
            v.right = {d2 != 0.0 ? (knots[i + ur] - t) / d2 : 0.0, below(r, i + 1), d2 == 0.0};
            v.value = v.left.value() + v.right.value();
            rows[ur - 1].push_back(v);
        }
    }
    return rows;
}

Result<Polyline> plotRecurrenceFunction(const std::vector<double>& knots, std::size_t index, int order, double from,
                                        double to, PlotFrame frame, double tolerance) {
    if (order < 1 || index + static_cast<std::size_t>(order) >= knots.size())
        return makeError("N_{" + std::to_string(index) + "," + std::to_string(order) + "} needs knots u_" +
                         std::to_string(index) + " to u_" + std::to_string(index + static_cast<std::size_t>(std::max(order, 0))) +
                         ", the vector has " + std::to_string(knots.size()));
    if (!isFinite(frame.origin) || !isFinite(frame.scale) || frame.scale.x == 0.0 || frame.scale.y == 0.0)
        return makeError("plot frame needs a finite origin and finite, non-zero scales");
    const std::size_t k = static_cast<std::size_t>(order);
    std::vector<BezierSegment> graphs;
    for (std::size_t s = index; s < index + k; ++s) {
        const double a = std::max(knots[s], from), b = std::min(knots[s + 1], to);
        if (!(knots[s] < knots[s + 1]) || !(a < b)) continue;
        // Bernstein coefficients on [a, b] of N_{i,q}, i = index .. index + k - q, order by order:
        // the boxes are 1 on span s only, and each ramp is a linear polynomial on [a, b].
        std::vector<std::vector<double>> level(k);
        for (std::size_t i = 0; i < k; ++i) level[i] = {index + i == s ? 1.0 : 0.0};
        for (std::size_t q = 2; q <= k; ++q) {
            for (std::size_t i = 0; i + q <= k; ++i) {
                const std::size_t g = index + i;
                const double d1 = gapOf(knots, g + q - 1, g), d2 = gapOf(knots, g + q, g + 1);
                const std::vector<double> up = d1 != 0.0 ? std::vector<double>{(a - knots[g]) / d1, (b - knots[g]) / d1}
                                                         : std::vector<double>{0.0, 0.0};
                const std::vector<double> down = d2 != 0.0
                                                     ? std::vector<double>{(knots[g + q] - a) / d2, (knots[g + q] - b) / d2}
                                                     : std::vector<double>{0.0, 0.0};
                std::vector<double> sum = bernsteinProduct(up, level[i]);
                const std::vector<double> right = bernsteinProduct(down, level[i + 1]);
                for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += right[c];
                level[i] = std::move(sum);
            }
        }
        const std::vector<double>& c = level[0];
        BezierSegment g;
        g.t0 = a;
        g.t1 = b;
        auto px = [&](double x) { return frame.origin.x + frame.scale.x * x; };
        auto py = [&](double y) { return frame.origin.y + frame.scale.y * y; };
        const std::size_t d = c.size() - 1;
        if (d == 0) {
            g.points = {{px(a), py(c[0])}, {px(b), py(c[0])}};
        } else {
            for (std::size_t e = 0; e <= d; ++e)
                g.points.push_back({px(a + (b - a) * static_cast<double>(e) / static_cast<double>(d)), py(c[e])});
        }
        graphs.push_back(std::move(g));
    }
    if (graphs.empty()) return Polyline{};
    return flatten(graphs, tolerance);
}

std::string explainRecurrence(const std::vector<double>& knots, const RecurrenceValue& v, double t) {
    auto num = [](double x) { return formatReadable(x); };
    auto u = [](std::size_t i) { return "u_" + std::to_string(i); };
    auto n = [](std::size_t i, int r) { return "N_{" + std::to_string(i) + "," + std::to_string(r) + "}"; };
    const std::string head = n(v.index, v.order) + "(" + num(t) + ")";
    if (v.order == 1) {
        const std::size_t i = v.index;
        return head + " = " + num(v.value) + ": the box of the span [" + u(i) + ", " + u(i + 1) + ") = [" +
               formatNumber(knots[i]) + ", " + formatNumber(knots[i + 1]) + "), which holds t";
    }
    const std::size_t i = v.index, r = static_cast<std::size_t>(v.order);
    std::string s = head + " = (t - " + u(i) + ")/(" + u(i + r - 1) + " - " + u(i) + ") " + n(i, v.order - 1) +
                    " + (" + u(i + r) + " - t)/(" + u(i + r) + " - " + u(i + 1) + ") " + n(i + 1, v.order - 1) + "\n";
    // The knots put in, then the ramps worked out: a student can follow each step.
    const std::string tt = num(t);
    auto knot = [&](std::size_t j) { return formatNumber(knots[j]); };
    auto substituted = [&](const RecurrenceTerm& term, const std::string& top, std::size_t hi, std::size_t lo) {
        if (term.zeroOverZero) return std::string("0/0");
        return "(" + top + ")/(" + knot(hi) + " - " + knot(lo) + ") * " + num(term.below);
    };
    s += "  = " + substituted(v.left, tt + " - " + knot(i), i + r - 1, i) + " + " +
         substituted(v.right, knot(i + r) + " - " + tt, i + r, i + 1) + "\n";
    auto term = [&](const RecurrenceTerm& term) {
        return term.zeroOverZero ? std::string("0/0") : num(term.ramp) + " * " + num(term.below);
    };
    s += "  = " + term(v.left) + " + " + term(v.right) + " = " + num(v.value);
    auto zero = [&](const RecurrenceTerm& term, std::size_t hi, std::size_t lo, std::size_t below) {
        if (!term.zeroOverZero) return;
        s += "\n" + u(hi) + " = " + u(lo) + " = " + formatNumber(knots[lo]) + ": " + n(below, v.order - 1) +
             " has no support and is 0 everywhere, and its ramp divides by 0: 0/0, taken as 0";
    };
    zero(v.left, i + r - 1, i, i);
    zero(v.right, i + r, i + 1, i + 1);
    return s;
}

}  // namespace curvedit::core
