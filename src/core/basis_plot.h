// Basis functions as polylines for the renderer's basis panel: the graph of each b_i(t) over the
// whole domain, flattened by the adaptive method (flatten.h) to a tolerance in plot units.
//
// The graph of b_i on one segment is itself a Bézier curve: with t = t0 + u (t1 - t0) linear in
// u and b_i's Bernstein coefficients c_j on the segment (the segment's controls when control i
// is 1 and every other control 0), the graph is the curve with controls (t0 + j/d (t1-t0), c_j).
// A NURBS basis R_i = N_i w_i / sum_j N_j w_j is rational: its graph is (t W, N_i w_i) / W, the
// product t W raising the degree by one (the W and N_i w_i coefficients are degree-elevated to
// match). So every family's basis plot carries the same two-sided tolerance as its curve.
#pragma once
#include "core/curve.h"
#include "core/flatten.h"
#include "core/result.h"

#include <cstddef>
#include <vector>

namespace curvedit::core {

/// Maps the graph to plot units: x = origin.x + scale.x * t, y = origin.y + scale.y * b.
/// A negative scale flips an axis (screen coordinates grow downwards).
struct PlotFrame {
    Vec2 origin{0.0, 0.0};
    Vec2 scale{1.0, 1.0};
};

/// How much of the domain a graph covers. A basis function is 0 outside the segments of its
/// support: Domain draws that as one chord on each side, Support leaves it out (the graph runs
/// from the first segment of its support to the last; a plot of thousands of functions draws
/// the b = 0 line once rather than once per function).
enum class PlotExtent { Domain, Support };

/// The graph of basis function `control` (< curve.controlCount(); Hermite: points, then
/// tangents) over the whole domain (or its support), in plot units, within `tolerance` plot
/// units of the true graph in both directions. params hold t. Cost: O(controls) to set the
/// function up, then as flatten() on its support (outside it the graph is one chord per stretch
/// at 0). Errors: control out of range, a scale that is zero or not finite, a bad tolerance.
Result<Polyline> plotBasisFunction(const Curve& curve, std::size_t control, PlotFrame frame, double tolerance,
                                   PlotExtent extent = PlotExtent::Domain);

/// All basis functions, in control order. Cost: O(controls) once, then each function as
/// flatten() on its support plus one chord per stretch outside it (O(controls * degree) for
/// B-splines), so a curve of 10,000 points is plotted as fast as its own flattening.
Result<std::vector<Polyline>> plotBasisFunctions(const Curve& curve, PlotFrame frame, double tolerance,
                                                 PlotExtent extent = PlotExtent::Domain);

}  // namespace curvedit::core
