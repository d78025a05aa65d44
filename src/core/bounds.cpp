// Bounding boxes of segments and curves: control boxes, and tight boxes from derivative roots.
#include "core/bounds.h"

#include "core/bernstein_poly.h"

#include <algorithm>
#include <cmath>

namespace curvedit::core {

void BoundingBox::include(Vec2 p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

void BoundingBox::include(const BoundingBox& b) {
    include(b.min);
    include(b.max);
}

double BoundingBox::distanceTo(Vec2 p) const {
    const Vec2 outside = glm::max(glm::max(min - p, p - max), Vec2(0.0));
    return glm::length(outside);
}

BoundingBox controlBox(std::span<const Vec2> points) {
    BoundingBox box;
    bool first = true;
    for (Vec2 p : points) {
        if (!isFinite(p)) continue;
        if (first) {
            box = BoundingBox::of(p);
            first = false;
        } else {
            box.include(p);
        }
    }
    return box;
}

BoundingBox controlBox(const BezierSegment& s) { return controlBox(std::span<const Vec2>(s.points)); }

BoundingBox boundingBox(const BezierSegment& s) {
    BoundingBox box = BoundingBox::of(evaluate(s, 0.0));
    box.include(evaluate(s, 1.0));
    if (s.degree() < 2) return box;  // a point or a straight line (rational too): its ends
    const HomogeneousPolys h = homogeneousPolys(s);
    for (const std::vector<double>* coord : {&h.x, &h.y}) {
        for (double u : bernsteinRoots(quotientDerivativeNumerator(h, *coord))) {
            box.include(evaluate(s, u));
        }
    }
    return box;
}

BoundingBox boundingBox(const Curve& c) {
    BoundingBox box = BoundingBox::of(c.point(c.domain().t0));
    for (std::size_t k = 0; k < c.segmentCount(); ++k) box.include(boundingBox(c.bezierSegment(k)));
    return box;
}

}  // namespace curvedit::core
