// Affine maps of curve controls: points get the whole map, Hermite tangents its linear part.
#include "core/transform.h"

#include "core/number_format.h"

#include <cmath>
#include <string>

namespace curvedit::core {

Affine2 Affine2::translation(Vec2 by) { return {glm::dmat2(1.0), by}; }

Affine2 Affine2::rotation(double radians, Vec2 centre) {
    const double c = std::cos(radians), s = std::sin(radians);
    const glm::dmat2 r(c, s, -s, c);  // columns: images of (1,0) and (0,1)
    return {r, centre - r * centre};
}

Affine2 Affine2::scaling(Vec2 factors, Vec2 centre) {
    const glm::dmat2 m(factors.x, 0.0, 0.0, factors.y);
    return {m, centre - m * centre};
}

Affine2 compose(const Affine2& outer, const Affine2& inner) {
    return {outer.linear * inner.linear, outer.linear * inner.offset + outer.offset};
}

Result<Affine2> affineFromMatrix(const glm::dmat3& m) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!std::isfinite(m[c][r]))
                return makeError("matrix entry (row " + std::to_string(r) + ", column " +
                                 std::to_string(c) + ") = " + formatNumber(m[c][r]) +
                                 ": entries must be finite numbers");
    if (m[0][2] != 0.0 || m[1][2] != 0.0 || m[2][2] != 1.0)
        return makeError("the last row is (" + formatNumber(m[0][2]) + ", " + formatNumber(m[1][2]) +
                         ", " + formatNumber(m[2][2]) +
                         "), not (0, 0, 1): a perspective map is not affine (see projective.h)");
    return Affine2{glm::dmat2(m[0][0], m[0][1], m[1][0], m[1][1]), Vec2(m[2][0], m[2][1])};
}

namespace {

Status mapAll(std::vector<Vec2>& values, const char* name, bool vectors, const Affine2& map) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        const Vec2 image = vectors ? map.applyToVector(values[i]) : map.apply(values[i]);
        if (!isFinite(image))
            return makeError(std::string(name) + "[" + std::to_string(i) + "] = " +
                             formatPoint(values[i]) + " maps to " + formatPoint(image) +
                             ": the image must be finite");
        values[i] = image;
    }
    return Ok{};
}

}  // namespace

Result<CurveSpec> transformSpec(const CurveSpec& spec, const Affine2& map) {
    const double entries[6] = {map.linear[0][0], map.linear[0][1], map.linear[1][0],
                               map.linear[1][1], map.offset.x,     map.offset.y};
    for (double e : entries)
        if (!std::isfinite(e)) return makeError("the affine map has a non-finite entry " + formatNumber(e));
    CurveSpec out = spec;
    if (Status s = mapAll(out.points, "points", false, map); !s) return s.error();
    if (Status s = mapAll(out.tangents, "tangents", true, map); !s) return s.error();
    return out;
}

Result<Curve> transformCurve(const Curve& curve, const Affine2& map) {
    Result<CurveSpec> spec = transformSpec(curve.spec(), map);
    if (!spec) return spec.error();
    return makeCurve(std::move(spec).value());
}

}  // namespace curvedit::core
