// Affine maps of curves: transforming the controls is transforming the curve (the lecture's
// affine invariance), because the bases that weight points sum to 1, so an offset added to
// every point comes through once. Tangents (Hermite's) are vectors and take no offset: their
// bases need not sum to anything (Hermite's two sum to t (1 - t)(1 - 2t), not 0).
//
// An affine map sends a point p to A p + b (A a 2x2 matrix, b an offset) and a vector v (a
// difference of points: a Hermite tangent, a derivative) to A v only. So
//     points    -> A p + b,     Hermite tangents -> A v,
// and weights, knots, degree, joint modes and end conditions are unchanged: a mirrored joint's
// equal handles map to equal handles, an aligned joint's parallel ones to parallel ones. The
// parameter t is unchanged too: image(t) = A p(t) + b and image'(t) = A p'(t).
// Perspective maps are not affine (they change weights): see projective.h.
#pragma once
#include "core/curve.h"
#include "core/result.h"

#include <glm/mat2x2.hpp>
#include <glm/mat3x3.hpp>

namespace curvedit::core {

/// p -> linear * p + offset (document units). glm matrices are column-major: linear[c][r].
struct Affine2 {
    glm::dmat2 linear{1.0};
    Vec2 offset{0.0};

    Vec2 apply(Vec2 p) const { return linear * p + offset; }
    Vec2 applyToVector(Vec2 v) const { return linear * v; }

    static Affine2 translation(Vec2 by);
    /// Counter-clockwise by `radians` about `centre` (y grows upwards).
    static Affine2 rotation(double radians, Vec2 centre = Vec2(0.0));
    /// Scale by factors.x, factors.y about `centre` (negative factors mirror).
    static Affine2 scaling(Vec2 factors, Vec2 centre = Vec2(0.0));
};

/// `outer` after `inner`: p -> outer(inner(p)).
Affine2 compose(const Affine2& outer, const Affine2& inner);

/// The affine part of a homogeneous 3x3 matrix acting on column vectors (x, y, 1):
/// (x', y', 1) = m (x, y, 1). Its last row, m[0][2], m[1][2], m[2][2] in glm's column-major
/// indexing, must be exactly (0, 0, 1).
/// Errors: a non-finite entry; a last row other than (0, 0, 1) (a perspective map).
Result<Affine2> affineFromMatrix(const glm::dmat3& m);

/// The spec with its controls mapped (see the header comment). Works on any spec, valid or
/// not (validate the result with makeCurve).
/// Errors: a non-finite entry of the map; a control whose image is not finite (overflow),
/// naming it: "points[3] = (1e308, 0) maps to (inf, 0)".
Result<CurveSpec> transformSpec(const CurveSpec& spec, const Affine2& map);

/// The image of a curve: the same family, p_image(t) = map.apply(curve.point(t)) for every t
/// of the same domain. Errors: those of transformSpec.
Result<Curve> transformCurve(const Curve& curve, const Affine2& map);

}  // namespace curvedit::core
