// The Cox-de Boor recurrence level by level: how B-splines of order k are built from those of
// order k-1, down to boxes (the lecture's equations 1.1 and 1.2).
//
// On a knot vector u_0 <= u_1 <= ... <= u_m, the functions of order 1 (degree 0) are boxes,
//     N_{i,1}(t) = 1 for u_i <= t < u_{i+1}, else 0,
// and each order is a blend of two neighbours of the order below, by two ramps:
//     N_{i,r}(t) = (t - u_i) / (u_{i+r-1} - u_i) * N_{i,r-1}(t)
//                + (u_{i+r} - t) / (u_{i+r} - u_{i+1}) * N_{i+1,r-1}(t).
// The left ramp climbs from 0 to 1 across the support of N_{i,r-1}, the right one falls from 1
// to 0 across that of N_{i+1,r-1}: every order smooths the one below ("ramp up/down"), and its
// support [u_i, u_{i+r}] is one span wider. A denominator is zero exactly when the knots under it
// coincide; then the function it divides has an empty support and is zero everywhere, so the
// term is 0/0, taken as 0. That is what makes repeated knots work: at a clamped end the lower
// orders of the end functions vanish, and the end function of order k is left with a single ramp.
//
// At a t inside the span [u_j, u_{j+1}) the functions of order r that are not zero are
// N_{j-r+1,r} .. N_{j,r}: the triangle below, r values in row r. They sum to 1 (partition of
// unity) where r knots lie on each side of t, for t in [u_{r-1}, u_{m-r+1}]; a curve of order k
// lives on [u_{k-1}, u_{m-k+1}], inside that for every r <= k, so each of its rows sums to 1.
// Which span holds t where it is a knot: the one starting there, except at the end of the domain
// of a curve of the top order, [u_{k-1}, u_{m-k+1}], where that curve's last span takes it (so
// that a clamped curve reaches its end point, and a uniform one's end is not read off a span
// past its domain).
#pragma once
#include "core/basis_plot.h"
#include "core/curve.h"
#include "core/result.h"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace curvedit::core {

/// The knot vector and order whose B-splines N_{i,order} are the curve's basis functions, one
/// per control in control order (i = control): a B-spline's own knots (a NURBS's too: its R_i
/// are these N_i weighted), a Bézier's with each joint repeated `degree` times (Bernstein
/// polynomials are B-splines on 0^(d+1) 1^(d+1)), a polyline's with the ends doubled (hats).
/// Closed curves use their wrapped knots, whose functions past points().size() belong to the
/// first points again. Hermite and Catmull-Rom controls have no such basis.
struct RecurrenceKnots {
    std::vector<double> knots;
    int order = 1;
};
Result<RecurrenceKnots> recurrenceKnots(const Curve& curve);

/// One term of the recurrence: ramp(t) times the value of the order below it multiplies.
struct RecurrenceTerm {
    double ramp = 0.0;          ///< (t - u_i) / (u_{i+r-1} - u_i) or (u_{i+r} - t) / (u_{i+r} - u_{i+1}); 0 for 0/0
    double below = 0.0;         ///< N_{i,r-1}(t) or N_{i+1,r-1}(t)
    bool zeroOverZero = false;  ///< the denominator's knots coincide: the term is 0/0, taken as 0
    double value() const { return ramp * below; }
};

/// N_{index,order}(t) and, above order 1, the two terms it is the sum of.
struct RecurrenceValue {
    std::size_t index = 0;
    int order = 1;
    double value = 0.0;
    RecurrenceTerm left, right;
};

/// The triangle at t: row r-1 (r = 1..order) holds the order-r functions that are not zero at t,
/// N_{j-r+1,r}(t) .. N_{j,r}(t) for the span j holding t (those with an index below 0 left out,
/// and those whose knots lie past the end of the vector); j as above, so that at t in a curve's
/// domain the last row is that curve's basis (Curve::basis). t is clamped into [u_0, u_m]. Empty
/// for order < 1 or knots.size() <= order.
std::vector<std::vector<RecurrenceValue>> recurrenceTriangle(const std::vector<double>& knots, int order, double t);

/// The graph of N_{index,order} over its support clipped to [from, to], in plot units, within
/// `tolerance` plot units in both directions (as plotBasisFunction). Each knot span is one
/// Bézier graph, its Bernstein coefficients built by the same recurrence with the ramps as
/// linear polynomials; a jump (a box's edges, a knot repeated `order` times) is a Polyline::jumps
/// entry, not a riser. Empty where the support is empty (u_index = u_{index+order}: the function
/// 0/0 keeps out) or misses [from, to]. Requires index + order < knots.size().
Result<Polyline> plotRecurrenceFunction(const std::vector<double>& knots, std::size_t index, int order, double from,
                                        double to, PlotFrame frame, double tolerance);

/// Every function of every order, N_{i,r} for r = 1..order and i = 0..knots.size()-1-r, over
/// [from, to] in one pass over the spans: graphs[r-1][i] in frames[r-1]'s plot units (one frame
/// per order, e.g. a strip each), within `tolerance` as plotRecurrenceFunction, empty where
/// N_{i,r} is zero on all of [from, to]. Each span's Bernstein triangle is built once for all its
/// functions: O(spans * order^3) before flattening, where a function at a time costs order^4.
/// Only the spans meeting [from, to] are visited. Errors: order < 1, too few knots, frames.size()
/// != order, a bad frame.
Result<std::vector<std::vector<Polyline>>> plotRecurrenceLevels(const std::vector<double>& knots, int order,
                                                                double from, double to,
                                                                std::span<const PlotFrame> frames, double tolerance);

/// The recurrence of one value for a person, with its numbers:
///   "N_{2,3}(0.5) = (t - u_2)/(u_4 - u_2) N_{2,2} + (u_5 - t)/(u_5 - u_3) N_{3,2}
///      = (0.5 - 0)/(2 - 0) * 0.5 + (2 - 0.5)/(2 - 0) * 0.5
///      = 0.25 * 0.5 + 0.75 * 0.5 = 0.5"
/// and a 0/0 term named as such ("u_3 = u_2: 0/0, taken as 0"). Order 1 names its box.
std::string explainRecurrence(const std::vector<double>& knots, const RecurrenceValue& v, double t);

}  // namespace curvedit::core
