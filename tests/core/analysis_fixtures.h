// Shared helpers of the query and analysis tests (hull, continuity, nearest, bounds, arc length,
// curvature): closed-form curves and dense sampling for brute-force comparisons.
#pragma once
#include "core/curve.h"
#include "curve_fixtures.h"

#include <cmath>
#include <vector>

namespace curvedit::core::testing {

/// The standard 9-point NURBS circle of radius r about c, counter-clockwise from (c.x + r, c.y):
/// square corners with weight sqrt(2)/2, knots 0,0,0,1,1,2,2,3,3,4,4,4 (each span a quarter).
inline CurveSpec nurbsCircleSpec(double r, Vec2 c = Vec2(0.0)) {
    CurveSpec s;
    s.type = CurveType::Nurbs;
    s.degree = 2;
    const Vec2 unit[9] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
    const double h = std::sqrt(0.5);
    for (int i = 0; i < 9; ++i) {
        s.points.push_back(c + r * unit[i]);
        s.weights.push_back(i % 2 == 1 ? h : 1.0);
    }
    s.knotKind = KnotKind::Explicit;
    s.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    return s;
}

inline CurveSpec bezierSpec(std::vector<Vec2> pts, int degree) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = degree;
    s.points = std::move(pts);
    return s;
}

/// `perSegment` + 1 evenly spaced parameters on every segment (joints appear twice).
inline std::vector<double> denseParameters(const Curve& c, int perSegment) {
    std::vector<double> ts;
    for (std::size_t k = 0; k < c.segmentCount(); ++k) {
        const Interval iv = c.segmentInterval(k);
        for (int i = 0; i <= perSegment; ++i) ts.push_back(iv.t0 + iv.length() * i / perSegment);
    }
    return ts;
}

/// Points at denseParameters(c, perSegment), from the exact segments built once (Curve::point
/// rebuilds its segment on every call, which makes brute force slow under sanitizers).
inline std::vector<Vec2> densePoints(const Curve& c, int perSegment) {
    std::vector<Vec2> pts;
    for (const BezierSegment& s : c.bezierSegments()) {
        for (int i = 0; i <= perSegment; ++i) pts.push_back(evaluate(s, static_cast<double>(i) / perSegment));
    }
    return pts;
}

/// Every family with its usual options, open and closed, from seeded random controls.
inline std::vector<Curve> randomCurvesOfEveryFamily(std::mt19937& rng, std::size_t n) {
    std::vector<Curve> out;
    const CurveType types[] = {CurveType::Polyline, CurveType::Hermite, CurveType::Bezier,
                               CurveType::CatmullRom, CurveType::BSpline, CurveType::Nurbs};
    for (CurveType type : types) {
        for (bool closed : {false, true}) out.push_back(mustMake(randomSpec(rng, type, n, 3, closed)));
    }
    out.push_back(mustMake(randomSpec(rng, CurveType::Bezier, 6, 5)));   // one quintic
    out.push_back(mustMake(randomSpec(rng, CurveType::BSpline, 9, 5)));  // quintic B-spline
    out.push_back(mustMake(randomSpec(rng, CurveType::Nurbs, 7, 2)));    // conic pieces
    CurveSpec uniform = randomSpec(rng, CurveType::BSpline, 8, 3);
    uniform.knotKind = KnotKind::Uniform;
    out.push_back(mustMake(uniform));
    return out;
}

}  // namespace curvedit::core::testing
