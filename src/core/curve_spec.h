// What a user specifies for one curve: its family, its controls and the options of the family.
// A CurveSpec may be nonsense; makeCurve() (curve.h) validates it into a Curve.
#pragma once
#include "core/vec.h"

#include <cmath>
#include <string>
#include <vector>

namespace curvedit::core {

/// The curve families of the lecture.
enum class CurveType {
    Polyline,    ///< linear spline through its points, segment k on [k, k+1]
    Hermite,     ///< cubic, one position and one tangent per point, segment k on [k, k+1]
    Bezier,      ///< one Bézier of degree d (d+1 points) or composite: d*m+1 points, segment j on [j, j+1]
    CatmullRom,  ///< interpolating cubic, tangent (p[k+1]-p[k-1])/2, segment k on [k, k+1]
    BSpline,     ///< B-spline of any degree on a knot vector (Cox-de Boor)
    Nurbs,       ///< rational B-spline: a B-spline in homogeneous coordinates with positive weights
};

/// How the two handles at an inner joint of a composite Bézier are tied together while editing.
enum class JointMode {
    Free,      ///< a corner: handles move independently (C0)
    Aligned,   ///< handles collinear with the joint, lengths free (G1)
    Mirrored,  ///< handles collinear and of equal length (C1)
};

/// Catmull-Rom end tangents of an open curve.
enum class EndTangents {
    Zero,         ///< tangent 0 at both ends
    Extrapolate,  ///< phantom points p[-1] = 2p[0]-p[1], p[n] = 2p[n-1]-p[n-2]
};

/// Knot vector of a B-spline or NURBS with n points of degree p.
enum class KnotKind {
    Clamped,   ///< p+1 zeros, 1, 2, ..., n-p-1, p+1 copies of n-p: interpolates the end points
    Uniform,   ///< 0, 1, ..., n+p; domain [p, n]; misses its end points
    Explicit,  ///< CurveSpec::knots: n+p+1 non-decreasing values, multiplicity at most p+1
};

/// The range of a NURBS weight (makeCurve refuses others): weights act only through their
/// ratios, and beyond a ratio of 1e12 double precision cannot follow the curve.
inline constexpr double kMinWeight = 1e-6;
inline constexpr double kMaxWeight = 1e6;
/// The largest |coordinate| of a point or tangent makeCurve takes: squares of coordinates near
/// 1e308 overflow, and up to 1e15 whole units stay exact in double.
inline constexpr double kMaxCoordinate = 1e15;
/// Whether p is inside that range, and the rule as the errors state it.
inline bool withinCoordinateLimit(Vec2 p) { return std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate; }
inline constexpr const char* kCoordinateLimitRule = "coordinates must be within -1e15 to 1e15";

struct CurveSpec {
    CurveType type = CurveType::BSpline;
    std::vector<Vec2> points;    ///< control points, document units
    std::vector<Vec2> tangents;  ///< Hermite only: one tangent vector per point (units per unit t)
    int degree = 3;              ///< Bézier, B-spline, NURBS; ignored by the others
    std::vector<JointMode> joints;  ///< composite Bézier: one per inner joint; empty means all Free
    KnotKind knotKind = KnotKind::Clamped;
    std::vector<double> knots;      ///< only with KnotKind::Explicit
    std::vector<double> weights;    ///< NURBS only: one weight per point, kMinWeight..kMaxWeight
    bool closed = false;            ///< closed loop (see makeCurve for each family)
    EndTangents endTangents = EndTangents::Extrapolate;  ///< Catmull-Rom, open curves only
};

/// Whether a and b have the same basis functions b_i(t), judged from every part of a spec but
/// the control positions (points, Hermite tangents): a curve is sum_i b_i(t) P_i, so moving a
/// control leaves every b_i as it was (what lets a plot of them skip a drag's frames). Parts
/// that do not shape some family's b_i (a Hermite's degree) are compared all the same: a false
/// "different" costs a redraw, a false "same" would show stale functions.
bool sameBasisFunctions(const CurveSpec& a, const CurveSpec& b);

const char* toString(CurveType);
/// The family's name for people (messages, labels): "Bézier", "B-spline", "polyline", ...;
/// toString gives the document's spelling ("bezier", "bspline").
const char* displayName(CurveType);
const char* toString(JointMode);
const char* toString(EndTangents);
const char* toString(KnotKind);

}  // namespace curvedit::core
