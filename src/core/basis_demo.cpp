// Lays a curve's controls on a constant-speed line and lifts one (see basis_demo.h).
#include "core/basis_demo.h"

#include <cmath>
#include <string>

namespace curvedit::core {

Result<CurveSpec> basisDemoSpec(const Curve& curve, std::size_t lifted, const BasisDemoLayout& layout) {
    if (lifted >= curve.controlCount())
        return makeError("control " + std::to_string(lifted) + " does not exist: the curve has " +
                         std::to_string(curve.controlCount()) + " controls");
    if (curve.closed()) return makeError("a closed curve cannot be laid out on a straight line; open it first");
    if (!(layout.width > 0.0) || !std::isfinite(layout.width) || !std::isfinite(layout.x0) ||
        !std::isfinite(layout.y0) || !std::isfinite(layout.lift))
        return makeError("the basis demo needs a finite layout with a width greater than 0");

    CurveSpec spec = curve.spec();
    const Interval d = curve.domain();
    const double speed = layout.width / d.length();  // document units per unit t
    const auto x = [&](double t) { return layout.x0 + (t - d.t0) * speed; };
    const std::size_t n = spec.points.size();
    switch (spec.type) {
        case CurveType::Polyline:
        case CurveType::CatmullRom:
            for (std::size_t i = 0; i < n; ++i) spec.points[i] = Vec2(x(double(i)), layout.y0);
            break;
        case CurveType::Hermite:
            for (std::size_t i = 0; i < n; ++i) {
                spec.points[i] = Vec2(x(double(i)), layout.y0);
                spec.tangents[i] = Vec2(speed, 0.0);
            }
            break;
        case CurveType::Bezier: {
            const double deg = spec.degree;
            for (std::size_t i = 0; i < n; ++i) spec.points[i] = Vec2(x(double(i) / deg), layout.y0);
            break;
        }
        case CurveType::BSpline:
        case CurveType::Nurbs: {
            const int p = spec.degree;
            const auto& knots = curve.knots();
            for (std::size_t i = 0; i < n; ++i) {
                double g = knots[i];  // degree 0: any point of the span; its start is fine
                if (p > 0) {
                    g = 0.0;
                    for (int k = 1; k <= p; ++k) g += knots[i + static_cast<std::size_t>(k)];
                    g /= p;
                }
                spec.points[i] = Vec2(x(g), layout.y0);
            }
            if (spec.type == CurveType::Nurbs) spec.weights.assign(n, 1.0);
            break;
        }
    }
    if (lifted < n) spec.points[lifted].y += layout.lift;
    else spec.tangents[lifted - n].y += layout.lift;
    return spec;
}

}  // namespace curvedit::core
