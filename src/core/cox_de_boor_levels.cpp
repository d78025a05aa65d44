// The Cox-de Boor recurrence level by level (see cox_de_boor_levels.h).
#include "core/cox_de_boor_levels.h"

#include "core/bernstein_poly.h"
#include "core/bspline_basis.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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
    // Inside the domain of a curve of this order, the span that curve uses (at its end the last
    // non-empty span of the domain, not one past it); elsewhere the box that holds t.
    const std::size_t k = static_cast<std::size_t>(order), n = knots.size() - k;
    const bool inDomain = knots[k - 1] < knots[n] && t >= knots[k - 1] && t <= knots[n];
    const std::optional<std::size_t> span = inDomain ? std::optional(findSpan(knots, order - 1, n, t)) : boxSpan(knots, t);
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

namespace {

using Coefficients = std::vector<double>;  // Bernstein form on one span; empty: zero there

// The Bernstein coefficients on [a, b] (inside the non-empty span s) of every function of
// every order that is not zero there: row q-1 holds N_{s-q+1,q} .. N_{s,q} (empty where the
// index is below 0 or its knots run past the vector's end). The boxes are 1 on span s only and
// each ramp is a linear polynomial on [a, b]: O(order^3) for the whole triangle.
std::vector<std::vector<Coefficients>> spanTriangle(const std::vector<double>& u, std::size_t k, std::size_t s,
                                                    double a, double b) {
    const std::size_t m = u.size() - 1;
    std::vector<std::vector<Coefficients>> rows(k);
    rows[0] = {{1.0}};
    for (std::size_t q = 2; q <= k; ++q) {
        rows[q - 1].resize(q);
        for (std::size_t e = 0; e < q; ++e) {
            if (s + 1 + e < q) continue;  // index below 0
            const std::size_t i = s + 1 + e - q;
            if (i + q > m) continue;
            static const Coefficients kZero;
            const Coefficients& lower = e >= 1 ? rows[q - 2][e - 1] : kZero;  // N_{i,q-1}
            const Coefficients& upper = e + 1 < q ? rows[q - 2][e] : kZero;   // N_{i+1,q-1}
            const double d1 = gapOf(u, i + q - 1, i), d2 = gapOf(u, i + q, i + 1);
            Coefficients sum;
            if (d1 != 0.0 && !lower.empty())
                sum = bernsteinProduct(std::vector<double>{(a - u[i]) / d1, (b - u[i]) / d1}, lower);
            if (d2 != 0.0 && !upper.empty()) {
                const Coefficients right =
                    bernsteinProduct(std::vector<double>{(u[i + q] - a) / d2, (u[i + q] - b) / d2}, upper);
                if (sum.empty()) sum = right;
                else for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += right[c];
            }
            rows[q - 1][e] = std::move(sum);
        }
    }
    return rows;
}

// One span's piece of a graph in plot units: a Bézier graph (t_j, c_j), t_j evenly spaced.
BezierSegment graphPiece(const Coefficients& c, double a, double b, PlotFrame f) {
    BezierSegment g;
    g.t0 = a;
    g.t1 = b;
    auto px = [&](double x) { return f.origin.x + f.scale.x * x; };
    auto py = [&](double y) { return f.origin.y + f.scale.y * y; };
    const std::size_t d = c.size() - 1;
    if (d == 0) {
        g.points = {{px(a), py(c[0])}, {px(b), py(c[0])}};
        return g;
    }
    for (std::size_t e = 0; e <= d; ++e)
        g.points.push_back({px(a + (b - a) * static_cast<double>(e) / static_cast<double>(d)), py(c[e])});
    return g;
}

Status checkFrame(PlotFrame frame) {
    if (!isFinite(frame.origin) || !isFinite(frame.scale) || frame.scale.x == 0.0 || frame.scale.y == 0.0)
        return makeError("plot frame needs a finite origin and finite, non-zero scales");
    return Ok{};
}

}  // namespace

Result<Polyline> plotRecurrenceFunction(const std::vector<double>& knots, std::size_t index, int order, double from,
                                        double to, PlotFrame frame, double tolerance) {
    if (order < 1 || index + static_cast<std::size_t>(order) >= knots.size())
        return makeError("N_{" + std::to_string(index) + "," + std::to_string(order) + "} needs knots u_" +
                         std::to_string(index) + " to u_" + std::to_string(index + static_cast<std::size_t>(std::max(order, 0))) +
                         ", the vector has " + std::to_string(knots.size()));
    if (auto ok = checkFrame(frame); !ok) return ok.error();
    const std::size_t k = static_cast<std::size_t>(order);
    std::vector<BezierSegment> graphs;
    for (std::size_t s = index; s < index + k; ++s) {
        const double a = std::max(knots[s], from), b = std::min(knots[s + 1], to);
        if (!(knots[s] < knots[s + 1]) || !(a < b)) continue;
        const auto tri = spanTriangle(knots, k, s, a, b);
        const Coefficients& c = tri[k - 1][index + k - 1 - s];
        if (!c.empty()) graphs.push_back(graphPiece(c, a, b, frame));
    }
    if (graphs.empty()) return Polyline{};
    return flatten(graphs, tolerance);
}

Result<std::vector<std::vector<Polyline>>> plotRecurrenceLevels(const std::vector<double>& knots, int order,
                                                                double from, double to,
                                                                std::span<const PlotFrame> frames, double tolerance) {
    if (order < 1 || knots.size() <= static_cast<std::size_t>(order))
        return makeError("order " + std::to_string(order) + " needs more than " + std::to_string(order) +
                         " knots, the vector has " + std::to_string(knots.size()));
    const std::size_t k = static_cast<std::size_t>(order), m = knots.size() - 1;
    if (frames.size() != k)
        return makeError("one plot frame per order: " + std::to_string(k) + " needed, " + std::to_string(frames.size()) + " given");
    for (const PlotFrame& f : frames)
        if (auto ok = checkFrame(f); !ok) return ok.error();
    // pieces[q-1][i]: N_{i,q}'s pieces, span by span, in order.
    std::vector<std::vector<std::vector<BezierSegment>>> pieces(k);
    for (std::size_t q = 1; q <= k; ++q) pieces[q - 1].resize(m - q + 1);
    // Only the spans that meet [from, to] (a window near t of a long vector costs what it shows).
    const std::size_t first = static_cast<std::size_t>(std::upper_bound(knots.begin(), knots.end(), from) - knots.begin());
    for (std::size_t s = first > 0 ? first - 1 : 0; s < m && knots[s] < to; ++s) {
        const double a = std::max(knots[s], from), b = std::min(knots[s + 1], to);
        if (!(knots[s] < knots[s + 1]) || !(a < b)) continue;
        const auto tri = spanTriangle(knots, k, s, a, b);
        for (std::size_t q = 1; q <= k; ++q)
            for (std::size_t e = 0; e < q; ++e)
                if (!tri[q - 1][e].empty()) pieces[q - 1][s + 1 + e - q].push_back(graphPiece(tri[q - 1][e], a, b, frames[q - 1]));
    }
    std::vector<std::vector<Polyline>> graphs(k);
    for (std::size_t q = 0; q < k; ++q) {
        graphs[q].resize(pieces[q].size());
        for (std::size_t i = 0; i < pieces[q].size(); ++i) {
            if (pieces[q][i].empty()) continue;
            auto line = flatten(pieces[q][i], tolerance);
            if (!line) return line.error();
            graphs[q][i] = std::move(line).value();
        }
    }
    return graphs;
}

std::string explainRecurrence(const std::vector<double>& knots, const RecurrenceValue& v, double t) {
    auto num = [](double x) { return formatReadable(x); };
    auto u = [](std::size_t i) { return "u_" + std::to_string(i); };
    auto n = [](std::size_t i, int r) { return "N_{" + std::to_string(i) + "," + std::to_string(r) + "}"; };
    // t as the panel shows it (4 decimals, trailing zeros dropped), not to 4 digits: at t =
    // 5000.37 "5000 - 5000" beside a ramp of 0.37 made no sense.
    char fixed[64];
    std::snprintf(fixed, sizeof fixed, "%.4f", t);
    std::string tt = fixed;
    while (tt.find('.') != std::string::npos && (tt.back() == '0' || tt.back() == '.')) tt.pop_back();
    if (tt == "-0") tt = "0";
    const std::string head = n(v.index, v.order) + "(" + tt + ")";
    if (v.order == 1) {
        const std::size_t i = v.index;
        const std::string box = "the box of the span [" + u(i) + ", " + u(i + 1) + ") = [" + formatNumber(knots[i]) + ", " +
                                formatNumber(knots[i + 1]) + ")";
        if (t >= knots[i + 1])
            return head + " = " + num(v.value) + ": " + box + ", closed at its right end here: t is the end of the " +
                   "domain, which the last span takes so that the curve reaches its end point";
        return head + " = " + num(v.value) + ": " + box + ", which holds t";
    }
    const std::size_t i = v.index, r = static_cast<std::size_t>(v.order);
    std::string s = head + " = (t - " + u(i) + ")/(" + u(i + r - 1) + " - " + u(i) + ") " + n(i, v.order - 1) +
                    " + (" + u(i + r) + " - t)/(" + u(i + r) + " - " + u(i + 1) + ") " + n(i + 1, v.order - 1) + "\n";
    // The knots put in, then the ramps worked out: a student can follow each step.
    // A negative knot in brackets: "(0.5 - (-1))", not "0.5 - -1".
    auto knot = [&](std::size_t j) { return knots[j] < 0.0 ? "(" + formatNumber(knots[j]) + ")" : formatNumber(knots[j]); };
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
