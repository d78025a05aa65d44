// Helpers of the shape-preserving operation tests (on top of curve_fixtures.h): the largest
// distance between two curves sampled at matching parameters, relative to the curve's size.
#pragma once
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace curvedit::core::testing {

inline std::vector<double> randomWeights(std::mt19937& rng, std::size_t n) {
    std::uniform_real_distribution<double> d(0.25, 4.0);
    std::vector<double> w(n);
    for (double& x : w) x = d(rng);
    return w;
}

/// The size a tolerance is relative to: the largest extent or coordinate of the controls.
inline double scaleOf(const std::vector<Vec2>& pts) {
    if (pts.empty()) return 1.0;
    double s = 1e-300;
    Vec2 lo = pts[0], hi = pts[0];
    for (Vec2 p : pts) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        s = std::max({s, std::fabs(p.x), std::fabs(p.y)});
    }
    return std::max(s, glm::length(hi - lo));
}

/// makeCurve that must succeed (mustMake throws, which GoogleTest reports as a failure).
inline Curve curveOf(const CurveSpec& spec) { return mustMake(spec); }

/// Largest |a(t) - b(map(t))| over `samples` t evenly spread over a's domain, divided by the
/// size of a's controls.
inline double maxRelativeDeviation(const Curve& a, const Curve& b,
                                   const std::function<double(double)>& map, int samples = 1000) {
    const Interval d = a.domain();
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
        const double t = d.t0 + d.length() * i / (samples - 1);
        worst = std::max(worst, glm::length(a.point(t) - b.point(map(t))));
    }
    return worst / scaleOf(a.points());
}

inline double maxRelativeDeviation(const Curve& a, const Curve& b, int samples = 1000) {
    return maxRelativeDeviation(a, b, [](double t) { return t; }, samples);
}

}  // namespace curvedit::core::testing
