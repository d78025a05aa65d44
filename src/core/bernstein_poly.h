// Scalar polynomials in Bernstein form on u in [0, 1], and the polynomials that the queries
// (bounds, nearest point, hull containment) solve on one Bézier segment.
//
// A scalar Bernstein polynomial of degree n is given by its n+1 coefficients c_0..c_n:
//     f(u) = sum_i c_i B_i,n(u),   B_i,n(u) = C(n, i) u^i (1-u)^(n-i).
// Why Bernstein form and not powers of u: its coefficients bound the polynomial (f lies between
// min c_i and max c_i on [0, 1]) and their sign changes bound its roots there (variation
// diminishing), which makes root isolation by subdivision certain rather than heuristic. Every
// query below reduces to "all roots in [0, 1]" of such a polynomial, so none of them can miss
// an extremum or a crossing the way sampling can.
#pragma once
#include "core/bezier_segment.h"
#include "core/vec.h"

#include <span>
#include <vector>

namespace curvedit::core {

/// f(u) by de Casteljau (stable at high degree). u is not clamped; an empty polynomial is 0.
double bernsteinValue(std::span<const double> c, double u);

/// The coefficients of df/du (degree n-1): n (c_{i+1} - c_i). Degree 0 gives an empty list.
std::vector<double> bernsteinDerivative(std::span<const double> c);

/// The coefficients of f*g (degree m+n). Either factor empty gives an empty list.
std::vector<double> bernsteinProduct(std::span<const double> f, std::span<const double> g);

/// All roots of f in [0, 1], ascending. A simple root is found to about 1e-15 in u (roots closer
/// than 1e-10 are reported once). A coefficient counts as zero below 1e-14 times the largest one,
/// so roots at u = 0 or u = 1 and roots of even multiplicity are reported when f touches zero
/// there; a root of multiplicity m is only determined to about (1e-14)^(1/m) (2e-5 for a triple
/// root) and may come as a small cluster of nearby values, all within that distance. A
/// polynomial that vanishes on a whole sub-interval (or everywhere) has no isolated roots: that
/// sub-interval yields its midpoint only, and an identically zero f yields nothing. Callers
/// therefore always also test the interval's ends. Non-finite coefficients yield nothing.
std::vector<double> bernsteinRoots(std::span<const double> c);

/// One Bézier segment written as homogeneous coordinate polynomials over u in [0, 1]:
/// x_i = w_i q_i.x, y_i = w_i q_i.y, w_i = w_i (all 1 for a polynomial segment), so that
/// s(u) = (X(u), Y(u)) / W(u).
struct HomogeneousPolys {
    std::vector<double> x, y, w;
    bool rational = false;
};
HomogeneousPolys homogeneousPolys(const BezierSegment& s);

/// For a scalar N(u) in the segment's homogeneous form (same degree as s, N/W is the value):
/// a polynomial with the sign and roots of d/du (N/W): N'W - NW' for a rational segment, N' for
/// a polynomial one. Its roots are the extrema of N/W.
std::vector<double> quotientDerivativeNumerator(const HomogeneousPolys& h, std::span<const double> n);

/// The polynomial whose roots in [0, 1] are the parameters u where s(u) - p is perpendicular to
/// s'(u) (or s'(u) = 0): the critical points of |s(u) - p|, hence every local nearest and
/// farthest point of the segment to p. Its sign is the sign of dot(s(u) - p, s'(u)) (it is that
/// dot product times W^3 > 0). Degree 2d-1 (polynomial) or 3d-1 (rational); empty for d = 0.
std::vector<double> projectionPolynomial(const HomogeneousPolys& h, Vec2 p);

}  // namespace curvedit::core
