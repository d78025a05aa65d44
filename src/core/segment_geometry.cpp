// One segment in the lecture's matrix form (see segment_geometry.h).
#include "core/segment_geometry.h"

#include "core/bezier_segment.h"
#include "core/bspline_basis.h"
#include "core/convert.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {
namespace {

std::string pointName(std::size_t i) { return "P" + std::to_string(i); }

// An open Catmull-Rom's phantom point by what it is: P-1 = 2P0 - P1 (extrapolated) or P1 (a
// zero end tangent), and likewise past the last point.
std::string phantomName(const CurveSpec& s, long i) {
    const long n = static_cast<long>(s.points.size());
    const bool before = i < 0;
    const long end = before ? 0 : n - 1, next = before ? 1 : n - 2;
    const std::string value = s.endTangents == EndTangents::Zero
                                  ? "P" + std::to_string(next)
                                  : "2P" + std::to_string(end) + "-P" + std::to_string(next);
    return "P" + std::to_string(i) + " = " + value;
}

// The B-spline segment on span j, if the knots u_{j-2} .. u_{j+3} are equally spaced.
Result<SegmentGeometry> bsplineGeometry(const Curve& curve, std::size_t k) {
    if (curve.degree() != 3)
        return makeError("a B-spline of degree " + std::to_string(curve.degree()) +
                         " is no cubic: the lecture's 4x4 matrices are for cubic segments");
    const std::vector<double>& u = curve.knots();
    const Interval iv = curve.segmentInterval(k);
    const std::size_t n = curve.effectivePoints().size();
    const std::size_t j = findSpan(u, 3, n, 0.5 * (iv.t0 + iv.t1));  // j >= 3, j + 4 <= u.size()
    if (curve.type() == CurveType::Nurbs) {
        // Equal weights on the segment's own four controls cancel: it is a B-spline segment then.
        const std::vector<double> w = curve.effectiveWeights();
        if (!equalWeights(std::vector<double>(w.begin() + static_cast<long>(j - 3), w.begin() + static_cast<long>(j + 1))))
            return makeError("segment " + std::to_string(k) + "'s weights differ: it is rational, p(u) = T M (w P) / T M w, "
                             "a ratio of two such products, not one");
    }
    // Equally spaced to rounding, relative to the knots' size (knots near 1e5 apart by 0.1 are
    // not exactly 0.1 apart in double).
    const double h = u[j + 1] - u[j];
    const double slack = 1e-12 * std::max({h, std::abs(u[j - 2]), std::abs(u[j + 3])});
    bool even = true;
    for (std::size_t i = j - 2; i < j + 3; ++i) even = even && std::abs((u[i + 1] - u[i]) - h) <= slack;
    if (!even) {
        std::string gaps;
        for (std::size_t i = j - 2; i < j + 3; ++i) gaps += (gaps.empty() ? "" : ", ") + formatReadable(u[i + 1] - u[i]);
        std::string knots;
        for (std::size_t i = j - 2; i <= j + 3; ++i) knots += (knots.empty() ? "" : ", ") + formatNumber(u[i]);
        return makeError("segment " + std::to_string(k) + "'s six knots u_" + std::to_string(j - 2) + " .. u_" +
                         std::to_string(j + 3) + " = " + knots + " are not equally spaced (steps " + gaps +
                         "): its blending functions are not the uniform ones of M_S");
    }
    SegmentGeometry g;
    g.basis = CubicBasis::UniformBSpline;
    g.interval = iv;
    const std::vector<Vec2> e = curve.effectivePoints();
    const std::size_t points = curve.points().size();
    for (std::size_t r = 0; r < 4; ++r) {
        g.controls[r] = e[j - 3 + r];
        g.names[r] = pointName((j - 3 + r) % points);  // a closed curve's wrapped copies are its first points
    }
    return g;
}

}  // namespace

Result<SegmentGeometry> segmentGeometry(const Curve& curve, std::size_t k) {
    if (k >= curve.segmentCount())
        return makeError("segment " + std::to_string(k) + " does not exist: the curve has " +
                         counted(curve.segmentCount(), "segment"));
    const CurveSpec& s = curve.spec();
    const std::size_t n = s.points.size();
    SegmentGeometry g;
    g.interval = curve.segmentInterval(k);
    switch (s.type) {
        case CurveType::Bezier: {
            if (s.degree != 3)
                return makeError("a Bézier of degree " + std::to_string(s.degree) +
                                 " has a " + std::to_string(s.degree + 1) + "x" + std::to_string(s.degree + 1) +
                                 " Bernstein matrix; the lecture's 4x4 ones are for cubics");
            g.basis = CubicBasis::Bezier;
            for (std::size_t r = 0; r < 4; ++r) {
                const std::size_t i = (3 * k + r) % n;  // a closed curve's last segment ends at P0
                g.controls[r] = s.points[i];
                g.names[r] = pointName(i);
            }
            return g;
        }
        case CurveType::Hermite:
        case CurveType::CatmullRom: {
            auto controls = segmentControls(curve, k);
            if (!controls) return controls.error();
            g.controls = *controls;
            if (s.type == CurveType::Hermite) {
                g.basis = CubicBasis::Hermite;
                const std::size_t k1 = (k + 1) % n;
                g.names = {pointName(k), pointName(k1), "m" + std::to_string(k), "m" + std::to_string(k1)};
                return g;
            }
            g.basis = CubicBasis::CatmullRom;
            const long nn = static_cast<long>(n);
            for (long r = 0; r < 4; ++r) {
                const long i = static_cast<long>(k) - 1 + r;
                if (s.closed) g.names[static_cast<std::size_t>(r)] = pointName(static_cast<std::size_t>(((i % nn) + nn) % nn));
                else if (i < 0 || i >= nn) g.names[static_cast<std::size_t>(r)] = phantomName(s, i);
                else g.names[static_cast<std::size_t>(r)] = pointName(static_cast<std::size_t>(i));
            }
            return g;
        }
        case CurveType::BSpline:
        case CurveType::Nurbs:
            return bsplineGeometry(curve, k);
        case CurveType::Polyline:
            return makeError("a polyline segment is linear: p(u) = [u 1] [[-1 1] [1 0]] [p0 p1], a 2x2 form");
    }
    return makeError("unknown curve family");
}

std::array<std::string, 4> controlRowNames(CubicBasis basis) {
    switch (basis) {
        case CubicBasis::Bezier: return {"b0", "b1", "b2", "b3"};
        case CubicBasis::Hermite: return {"p0", "p1", "m0", "m1"};
        case CubicBasis::CatmullRom: return {"c0", "c1", "c2", "c3"};
        case CubicBasis::UniformBSpline: return {"d0", "d1", "d2", "d3"};
    }
    return {};
}

const char* matrixName(CubicBasis basis) {
    switch (basis) {
        case CubicBasis::Bezier: return "M_B";
        case CubicBasis::Hermite: return "M_H";
        case CubicBasis::CatmullRom: return "M_CR";
        case CubicBasis::UniformBSpline: return "M_S";
    }
    return "M";
}

}  // namespace curvedit::core
