// One segment in the lecture's matrix form (see segment_geometry.h).
#include "core/segment_geometry.h"

#include "core/bezier_segment.h"
#include "core/bspline_basis.h"
#include "core/convert.h"
#include "core/number_format.h"

#include <cmath>

namespace curvedit::core {
namespace {

std::string pointName(std::size_t i) { return "P" + std::to_string(i); }

// The B-spline segment on span j, if the knots u_{j-2} .. u_{j+3} are equally spaced (to
// rounding: 1e-12 of the span).
Result<SegmentGeometry> bsplineGeometry(const Curve& curve, std::size_t k) {
    if (curve.degree() != 3)
        return makeError("a B-spline of degree " + std::to_string(curve.degree()) +
                         " is no cubic: the lecture's 4x4 matrices are for cubic segments");
    if (curve.type() == CurveType::Nurbs && !equalWeights(curve.spec().weights))
        return makeError("a NURBS with unequal weights is rational: p(u) = T M (w P) / T M w, a ratio of two "
                         "such products, not one");
    const std::vector<double>& u = curve.knots();
    const Interval iv = curve.segmentInterval(k);
    const std::size_t n = curve.effectivePoints().size();
    const std::size_t j = findSpan(u, 3, n, 0.5 * (iv.t0 + iv.t1));
    const double h = u[j + 1] - u[j];  // j >= 3 and j + 4 <= u.size(): six knots around it
    for (std::size_t i = j - 2; i < j + 3; ++i) {
        if (std::abs((u[i + 1] - u[i]) - h) > 1e-12 * h) {
            return makeError("segment " + std::to_string(k) + "'s knots u_" + std::to_string(j - 2) + " .. u_" +
                             std::to_string(j + 3) + " are not equally spaced (u_" + std::to_string(i) + " = " +
                             formatNumber(u[i]) + ", u_" + std::to_string(i + 1) + " = " + formatNumber(u[i + 1]) +
                             "): its blending functions are not the uniform ones of M_S");
        }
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
                else if (i < 0 || i >= nn) g.names[static_cast<std::size_t>(r)] = "P" + std::to_string(i) + " (phantom)";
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
        case CubicBasis::Hermite: return {"p0", "p1", "v0", "v1"};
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
