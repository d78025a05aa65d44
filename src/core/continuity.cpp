// Continuity at joints: one-sided derivatives for Cn, directions of travel from the Bézier
// controls next to the joint for G1 (see continuity.h for the tolerances).
#include "core/continuity.h"

#include "core/bounds.h"
#include "core/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace curvedit::core {

namespace {

// Direction of travel leaving a segment's start: towards the first control that differs from
// q_0 (the direction of the first non-vanishing derivative). False if all coincide.
bool leavingDirection(const BezierSegment& s, double posTol, Vec2& dir) {
    for (std::size_t j = 1; j < s.points.size(); ++j) {
        const Vec2 d = s.points[j] - s.points.front();
        if (glm::length(d) > posTol) {
            dir = glm::normalize(d);
            return true;
        }
    }
    return false;
}

// Direction of travel arriving at a segment's end: from the last control that differs from q_d.
bool arrivingDirection(const BezierSegment& s, double posTol, Vec2& dir) {
    for (std::size_t j = s.points.size() - 1; j-- > 0;) {
        const Vec2 d = s.points.back() - s.points[j];
        if (glm::length(d) > posTol) {
            dir = glm::normalize(d);
            return true;
        }
    }
    return false;
}

struct Sides {
    Vec2 d1Left, d1Right, d2Left, d2Right;
};

JointContinuity measure(const Curve& c, std::size_t left, std::size_t right, double t, bool seam,
                        const Sides& sides, double size, ContinuityTolerances tol) {
    const BezierSegment a = c.bezierSegment(left);
    const BezierSegment b = c.bezierSegment(right);
    JointContinuity j;
    j.t = t;
    j.seam = seam;
    j.leftSegment = left;
    j.rightSegment = right;

    const double h = 0.5 * (a.interval().length() + b.interval().length());
    const double posTol = tol.relative * size;
    const double haltSpeed = posTol / h;
    // Derivative jumps are also judged against the derivatives themselves, so that rounding in
    // a very large p' (a Hermite tangent far longer than the drawing) does not break C1.
    const double d1Tol = tol.relative * std::max({size / h, glm::length(sides.d1Left), glm::length(sides.d1Right)});
    const double d2Tol =
        tol.relative * std::max({size / (h * h), glm::length(sides.d2Left), glm::length(sides.d2Right)});

    const Vec2 pLeft = evaluate(a, 1.0);
    j.point = evaluate(b, 0.0);
    j.positionJump = glm::length(j.point - pLeft);
    j.firstDerivativeJump = glm::length(sides.d1Right - sides.d1Left);
    j.secondDerivativeJump = glm::length(sides.d2Right - sides.d2Left);
    j.leftSpeed = glm::length(sides.d1Left);
    j.rightSpeed = glm::length(sides.d1Right);
    const bool leftHalts = j.leftSpeed <= haltSpeed;
    const bool rightHalts = j.rightSpeed <= haltSpeed;
    j.halts = leftHalts || rightHalts;
    if (leftHalts && rightHalts) {
        j.tangentLengthRatio = 1.0;
    } else if (leftHalts) {
        j.tangentLengthRatio = std::numeric_limits<double>::infinity();
    } else {
        j.tangentLengthRatio = j.rightSpeed / j.leftSpeed;
    }

    Vec2 in{0.0};
    Vec2 out{0.0};
    j.tangentDefined = arrivingDirection(a, posTol, in) && leavingDirection(b, posTol, out);
    j.tangentAngle = j.tangentDefined ? std::atan2(std::abs(cross(in, out)), glm::dot(in, out))
                                      : std::numbers::pi;

    j.c0 = j.positionJump <= posTol;
    j.c1 = j.c0 && j.firstDerivativeJump <= d1Tol;
    j.c2 = j.c1 && j.secondDerivativeJump <= d2Tol;
    j.g1 = j.c0 && j.tangentDefined && j.tangentAngle <= tol.angle;
    if (!j.halts) {
        auto curvature = [](Vec2 d1, Vec2 d2) { return cross(d1, d2) / std::pow(glm::length(d1), 3.0); };
        const double kLeft = curvature(sides.d1Left, sides.d2Left), kRight = curvature(sides.d1Right, sides.d2Right);
        j.curvatureJump = std::abs(kRight - kLeft);
        j.g2 = j.g1 && j.curvatureJump <= tol.relative * std::max({std::abs(kLeft), std::abs(kRight), 1.0 / size});
    }
    return j;
}

}  // namespace

std::vector<JointContinuity> analyzeContinuity(const Curve& curve, ContinuityTolerances tol) {
    const ContinuityTolerances defaults;
    if (!(tol.relative >= 0.0) || !std::isfinite(tol.relative)) tol.relative = defaults.relative;
    if (!(tol.angle >= 0.0) || !std::isfinite(tol.angle)) tol.angle = defaults.angle;
    std::vector<JointContinuity> out;
    const std::size_t n = curve.segmentCount();
    if (n == 0) return out;
    double size = controlBox(std::span<const Vec2>(curve.points())).diagonal();
    if (!(size > 0.0)) size = 1.0;

    const std::vector<double> joints = curve.joints();
    for (double t : joints) {
        const std::size_t right = curve.segmentAt(t);  // a joint belongs to the segment after it
        if (right == 0) continue;                      // cannot happen for an inner joint
        Sides s{curve.derivativeSided(t, 1, -1), curve.derivativeSided(t, 1, +1),
                curve.derivativeSided(t, 2, -1), curve.derivativeSided(t, 2, +1)};
        out.push_back(measure(curve, right - 1, right, t, false, s, size, tol));
    }
    if (curve.closed()) {
        const Interval d = curve.domain();
        Sides s{curve.derivativeSided(d.t1, 1, -1), curve.derivativeSided(d.t0, 1, +1),
                curve.derivativeSided(d.t1, 2, -1), curve.derivativeSided(d.t0, 2, +1)};
        out.push_back(measure(curve, n - 1, 0, d.t1, true, s, size, tol));
    }
    return out;
}

std::string continuityLabel(const JointContinuity& j) {
    if (!j.c0) return "gap";
    std::string label = j.c2 ? "C2" : j.c1 ? "C1" : j.g2 ? "G2" : j.g1 ? "G1" : "C0";
    if (j.c1 && !j.c2 && j.g2) label += " G2";
    if (j.c1 && !j.g1) label += " !G1";
    if (j.g1 && j.halts) label += " halt";
    return label;
}

std::string explainContinuity(const JointContinuity& j) {
    const std::string where = (j.seam ? "The seam at t = " : "The joint at t = ") + formatNumber(j.t) + " (segments " +
                              std::to_string(j.leftSegment) + " and " + std::to_string(j.rightSegment) + ").\n";
    auto num = [](double v) { return formatReadable(v); };
    std::string text = where;
    if (!j.c0) return text + "Gap: the two segments do not meet; p jumps by " + num(j.positionJump) + ".";
    if (j.c2) text += j.g1 ? "C2: p, p' and p'' all agree: the curve is as smooth here as inside a segment."
                           : "C2: p, p' and p'' all agree.";
    else if (j.c1) text += "C1: p and p' agree; p'' jumps by " + num(j.secondDerivativeJump) + ", so not C2.";
    else if (j.g1) text += "G1: the direction of travel agrees, but p' jumps by " + num(j.firstDerivativeJump) +
                           (j.halts ? "" : " (the speed changes by a factor " + num(j.tangentLengthRatio) + ")") +
                           ", so not C1.";
    else if (!j.tangentDefined) text += "C0: the segments meet, but one side has no direction of travel (a piece of "
                                        "no length): p' jumps by " + num(j.firstDerivativeJump) + ".";
    else text += "C0: the segments meet at a corner; the direction turns by " +
                 num(j.tangentAngle * 180.0 / std::numbers::pi) + " degrees.";
    if (j.g2 && !j.c2)
        text += "\nG2: the curvature agrees on both sides: only the speed along the curve changes, the shape is "
                "curvature-continuous.";
    else if (j.g1 && !j.c2 && !j.halts)
        text += "\nNot G2: the curvature jumps by " + num(j.curvatureJump) + " (1/units).";
    if (j.c1 && !j.g1)
        text += "\n!G1: p' vanishes here, so the curve halts and its direction of travel is not defined: "
                "C1 though not G1 (a cusp can hide at such a point).";
    else if (j.g1 && j.halts)
        text += "\nHalt: p' vanishes on one side; the curve stops and goes on in the same direction.";
    return text;
}

std::string describeContinuity(const JointContinuity& j) {
    // t names the joint (a knot value), so it is exact; the measures are magnitudes.
    // Without a direction on a side (p' = 0 there) there is no angle to speak of, and the ratio
    // only says that one side halts: "angle=none" rather than a made-up pi.
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s %s: dp=%.3g dp'=%.3g dp''=%.3g dk=%.3g", j.seam ? " (seam)" : "",
                  continuityLabel(j).c_str(), j.positionJump, j.firstDerivativeJump, j.secondDerivativeJump,
                  j.curvatureJump);
    std::string out = "t=" + formatNumber(j.t) + buf;
    if (j.halts) {
        out += " angle=none (halts)";
    } else {
        std::snprintf(buf, sizeof buf, " angle=%.6g ratio=%.6g", j.tangentAngle, j.tangentLengthRatio);
        out += buf;
    }
    return out;
}

}  // namespace curvedit::core
