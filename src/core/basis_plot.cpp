// Graphs of basis functions as Bézier segments in plot units, flattened (see basis_plot.h).
#include "core/basis_plot.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvedit::core {
namespace {

// The graph of one basis function on segment `s` (s holds the basis coefficients in y, and the
// curve's weights if rational) as a segment in plot units.
BezierSegment graphSegment(const BezierSegment& s, PlotFrame f) {
    BezierSegment g;
    g.t0 = s.t0;
    g.t1 = s.t1;
    const int d = s.degree();
    auto px = [&](double t) { return f.origin.x + f.scale.x * t; };
    auto py = [&](double b) { return f.origin.y + f.scale.y * b; };
    if (d == 0) {  // a constant piece: the horizontal line at its value
        g.points = {{px(s.t0), py(s.points[0].y)}, {px(s.t1), py(s.points[0].y)}};
        return g;
    }
    if (!s.rational()) {
        for (int j = 0; j <= d; ++j)
            g.points.push_back({px(s.t0 + (s.t1 - s.t0) * j / d), py(s.points[static_cast<std::size_t>(j)].y)});
        return g;
    }
    // Rational: homogeneous (t W, w b, W) of degree d+1 (see the header).
    const double e = d + 1.0;
    for (int k = 0; k <= d + 1; ++k) {
        const double left = k / e, right = 1.0 - k / e;  // weights of index k-1 and k
        const std::size_t km = static_cast<std::size_t>(std::max(k - 1, 0)), kk = static_cast<std::size_t>(std::min(k, d));
        const double wl = k > 0 ? s.weights[km] : 0.0, wr = k <= d ? s.weights[kk] : 0.0;
        const double w = left * wl + right * wr;
        const double tw = left * s.t1 * wl + right * s.t0 * wr;
        const double bw = left * wl * (k > 0 ? s.points[km].y : 0.0) + right * wr * (k <= d ? s.points[kk].y : 0.0);
        g.points.push_back({px(tw / w), py(bw / w)});
        g.weights.push_back(w);
    }
    return g;
}

Status checkFrame(PlotFrame f) {
    if (!isFinite(f.origin) || !isFinite(f.scale) || f.scale.x == 0.0 || f.scale.y == 0.0)
        return makeError("plot frame needs a finite origin and finite, non-zero scales");
    return Ok{};
}

// The spec whose curve is 0 everywhere: every control 0 (Curve::moveControl then sets one
// control to 1, so that the curve is that control's basis function in y).
CurveSpec zeroSpec(const CurveSpec& spec) {
    CurveSpec s = spec;
    std::fill(s.points.begin(), s.points.end(), Vec2(0.0));
    std::fill(s.tangents.begin(), s.tangents.end(), Vec2(0.0));
    return s;
}

// The graph of the basis function that `indicator` traces in y, in plot units: the segments of
// its support (ascending, as Curve::supportSegments gives them) as graphs, and each stretch
// outside it, where the function is 0, as one straight segment (the stretches before and after
// the support only for PlotExtent::Domain). O(support), not O(segments): plotting every
// function of a long curve stays linear in its length.
std::vector<BezierSegment> graphOf(const Curve& indicator, const std::vector<std::size_t>& support, PlotFrame frame,
                                   PlotExtent extent) {
    std::vector<BezierSegment> graph;
    graph.reserve(2 * support.size() + 1);
    auto zero = [&](std::size_t first, std::size_t last) {  // segments [first, last], inclusive
        BezierSegment z;
        z.t0 = indicator.segmentInterval(first).t0;
        z.t1 = indicator.segmentInterval(last).t1;
        z.points = {{frame.origin.x + frame.scale.x * z.t0, frame.origin.y},
                    {frame.origin.x + frame.scale.x * z.t1, frame.origin.y}};
        graph.push_back(z);
    };
    std::size_t next = 0;  // the first segment not yet in the graph
    const bool ends = extent == PlotExtent::Domain;
    for (std::size_t k : support) {
        if (k > next && (ends || !graph.empty())) zero(next, k - 1);
        graph.push_back(graphSegment(indicator.bezierSegment(k), frame));
        next = k + 1;
    }
    if (next < indicator.segmentCount() && (ends || graph.empty())) zero(next, indicator.segmentCount() - 1);
    return graph;
}

Result<Polyline> plotWith(Curve& indicator, std::size_t control, PlotFrame frame, double tolerance, PlotExtent extent) {
    if (Status ok = indicator.moveControl(control, Vec2(0.0, 1.0)); !ok) return ok.error();
    const std::vector<BezierSegment> graph = graphOf(indicator, indicator.supportSegments(control), frame, extent);
    if (Status ok = indicator.moveControl(control, Vec2(0.0)); !ok) return ok.error();
    return flatten(std::span<const BezierSegment>(graph), tolerance);
}

}  // namespace

Result<Polyline> plotBasisFunction(const Curve& curve, std::size_t control, PlotFrame frame, double tolerance,
                                   PlotExtent extent) {
    if (control >= curve.controlCount())
        return makeError("control " + std::to_string(control) + " does not exist: the curve has " +
                         std::to_string(curve.controlCount()) + " controls");
    if (Status ok = checkFrame(frame); !ok) return ok.error();
    Result<Curve> indicator = makeCurve(zeroSpec(curve.spec()));
    if (!indicator) return indicator.error();
    Curve zero = std::move(indicator).value();
    return plotWith(zero, control, frame, tolerance, extent);
}

Result<std::vector<Polyline>> plotBasisFunctions(const Curve& curve, PlotFrame frame, double tolerance,
                                                 PlotExtent extent) {
    if (Status ok = checkFrame(frame); !ok) return ok.error();
    Result<Curve> indicator = makeCurve(zeroSpec(curve.spec()));
    if (!indicator) return indicator.error();
    Curve zero = std::move(indicator).value();
    std::vector<Polyline> out;
    out.reserve(curve.controlCount());
    for (std::size_t i = 0; i < curve.controlCount(); ++i) {
        Result<Polyline> p = plotWith(zero, i, frame, tolerance, extent);
        if (!p) return p.error();
        out.push_back(std::move(p).value());
    }
    return out;
}

}  // namespace curvedit::core
