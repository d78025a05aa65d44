// Forward differencing and Horner evaluation of a segment's power form (see forward_difference.h).
#include "core/forward_difference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace curvedit::core {
namespace {

constexpr std::size_t kMaxCoeffs = static_cast<std::size_t>(kMaxForwardDifferenceDegree) + 1;
constexpr std::size_t kBlock = 256;

Vec2 finish(const PowerForm& f, Vec3 h) {
    return f.rational ? f.origin + Vec2(h) / h.z : f.origin + Vec2(h);
}

// Binomials C(j, m) and k! S(j, k) (S: Stirling numbers of the second kind, by
// S(j,k) = k S(j-1,k) + S(j-1,k-1)) up to the largest degree, computed once.
struct Tables {
    double binomial[kMaxCoeffs][kMaxCoeffs]{};
    double factorialStirling[kMaxCoeffs][kMaxCoeffs]{};
    Tables() {
        double stirling[kMaxCoeffs][kMaxCoeffs]{};
        stirling[0][0] = 1.0;
        for (std::size_t j = 0; j < kMaxCoeffs; ++j) {
            binomial[j][0] = 1.0;
            for (std::size_t m = 1; m <= j; ++m) binomial[j][m] = binomial[j - 1][m - 1] + (m < j ? binomial[j - 1][m] : 0.0);
            for (std::size_t k = 1; k <= j && j > 0; ++k)
                stirling[j][k] = static_cast<double>(k) * stirling[j - 1][k] + stirling[j - 1][k - 1];
        }
        for (std::size_t j = 0; j < kMaxCoeffs; ++j) {
            double factorial = 1.0;
            for (std::size_t k = 0; k <= j; ++k) {
                if (k > 0) factorial *= static_cast<double>(k);
                factorialStirling[j][k] = factorial * stirling[j][k];
            }
        }
    }
};
const Tables& tables() {
    static const Tables t;
    return t;
}

// D^k p(u0) for step h: shift the power form to u0 (c'_m = sum_j C(j,m) c_j u0^(j-m)), then
// D^k = sum_j c'_j h^j k! S(j, k).
void differencesAt(const PowerForm& f, double u0, double h, Vec3* diff) {
    const Tables& t = tables();
    const std::size_t n = f.count;
    std::array<Vec3, kMaxCoeffs> c{};
    for (std::size_t m = 0; m < n; ++m) {
        Vec3 acc(0.0);
        for (std::size_t j = n; j-- > m;) acc = acc * u0 + f.coeffs[j] * t.binomial[j][m];
        c[m] = acc;
    }
    std::array<double, kMaxCoeffs> hp{};
    hp[0] = 1.0;
    for (std::size_t j = 1; j < n; ++j) hp[j] = hp[j - 1] * h;
    for (std::size_t k = 0; k < n; ++k) {
        Vec3 d(0.0);
        for (std::size_t j = k; j < n; ++j) d += c[j] * (hp[j] * t.factorialStirling[j][k]);
        diff[k] = d;
    }
}

// The same for a polynomial cubic in closed form (its differences with step H at u0 written
// out): an order less work than the general Taylor shift and Stirling sums, which would
// otherwise cost as much as the 256 samples of a block.
void cubicDifferencesAt(const PowerForm& f, double u0, double H, Vec2* diff) {
    const Vec2 c0(f.coeffs[0]), c1(f.coeffs[1]), c2(f.coeffs[2]), c3(f.coeffs[3]);
    const double H2 = H * H, H3 = H2 * H, u2 = u0 * u0;
    diff[0] = ((c3 * u0 + c2) * u0 + c1) * u0 + c0;
    diff[1] = c1 * H + c2 * (2.0 * u0 * H + H2) + c3 * (3.0 * u2 * H + 3.0 * u0 * H2 + H3);
    diff[2] = c2 * (2.0 * H2) + c3 * (6.0 * u0 * H2 + 6.0 * H3);
    diff[3] = c3 * (6.0 * H3);
}

Status checkOut(std::size_t steps, std::span<Vec2> out) {
    if (steps == 0) return makeError("steps must be >= 1");
    if (out.size() != steps + 1)
        return makeError("output holds " + std::to_string(out.size()) + " points, " + std::to_string(steps + 1) +
                         " needed");
    return Ok{};
}

}  // namespace

Result<PowerForm> powerForm(const BezierSegment& segment) {
    const int d = segment.degree();
    if (d < 0) return makeError("segment has no control points");
    if (d > kMaxForwardDifferenceDegree)
        return makeError("degree " + std::to_string(d) + " is above " + std::to_string(kMaxForwardDifferenceDegree) +
                         ": its power form is too ill-conditioned to difference");
    PowerForm f;
    f.rational = segment.rational();
    f.origin = segment.points[0];
    std::array<Vec3, kMaxCoeffs> h{};
    f.count = segment.points.size();
    for (std::size_t i = 0; i < f.count; ++i) {
        const double w = f.rational ? segment.weights[i] : 1.0;
        // Relative to the origin: (w (q - o), w).
        h[i] = Vec3((segment.points[i] - f.origin) * w, w);
        if (!std::isfinite(h[i].x) || !std::isfinite(h[i].y) || !std::isfinite(h[i].z))
            return makeError("control " + std::to_string(i) + " is not finite");
    }
    // Binomials from the table: computing them here, with their divisions, cost more than
    // the 256 samples of a segment that follow.
    const Tables& t = tables();
    for (std::size_t k = 0; k < f.count; ++k) {
        Vec3 c(0.0);
        for (std::size_t i = 0; i <= k; ++i) c += h[i] * ((k - i) % 2 ? -t.binomial[k][i] : t.binomial[k][i]);
        f.coeffs[k] = c * t.binomial[f.count - 1][k];
    }
    return f;
}

Vec2 hornerPoint(const PowerForm& f, double u) {
    Vec3 acc(0.0);
    for (std::size_t k = f.count; k-- > 0;) acc = acc * u + f.coeffs[k];
    return finish(f, acc);
}

Status hornerSamples(const PowerForm& f, std::size_t steps, std::span<Vec2> out) {
    if (Status ok = checkOut(steps, out); !ok) return ok;
    for (std::size_t j = 0; j <= steps; ++j)
        out[j] = hornerPoint(f, static_cast<double>(j) / static_cast<double>(steps));
    return Ok{};
}

Status forwardDifferences(const PowerForm& f, std::size_t steps, std::span<Vec2> out) {
    if (Status ok = checkOut(steps, out); !ok) return ok;
    const std::size_t n = f.count;
    const double h = 1.0 / static_cast<double>(steps);
    std::array<Vec3, kMaxCoeffs> diff{};
    // Restarting from the power form every kBlock steps caps the accumulated rounding at a
    // block's worth (about kBlock ulps of the curve's extent) for O(d^2) per block.
    for (std::size_t j0 = 0, end = 0; j0 <= steps; j0 = end) {
        // The last block takes the end point too, rather than a block of its own.
        end = steps - j0 <= kBlock ? steps + 1 : j0 + kBlock;
        if (!f.rational && n == 4) {
            // The cubic case: the even and the odd samples as two interleaved sequences of
            // step 2h, so that two independent add chains per coordinate fill the pipeline.
            const double u0 = static_cast<double>(j0) / static_cast<double>(steps);
            Vec2 even[4], odd[4];
            cubicDifferencesAt(f, u0, 2.0 * h, even);
            cubicDifferencesAt(f, u0 + h, 2.0 * h, odd);
            double ex = even[0].x, ey = even[0].y, eax = even[1].x, eay = even[1].y, ebx = even[2].x, eby = even[2].y;
            double ox = odd[0].x, oy = odd[0].y, oax = odd[1].x, oay = odd[1].y, obx = odd[2].x, oby = odd[2].y;
            const double cx = even[3].x, cy = even[3].y, dx = odd[3].x, dy = odd[3].y;
            const double gx = f.origin.x, gy = f.origin.y;
            Vec2* o = out.data();
            std::size_t j = j0;
            for (; j + 1 < end; j += 2) {
                o[j] = Vec2(gx + ex, gy + ey);
                o[j + 1] = Vec2(gx + ox, gy + oy);
                ex += eax, ey += eay, eax += ebx, eay += eby, ebx += cx, eby += cy;
                ox += oax, oy += oay, oax += obx, oay += oby, obx += dx, oby += dy;
            }
            if (j < end) o[j] = Vec2(gx + ex, gy + ey);
            continue;
        }
        differencesAt(f, static_cast<double>(j0) / static_cast<double>(steps), h, diff.data());
        for (std::size_t j = j0; j < end; ++j) {
            out[j] = finish(f, diff[0]);
            for (std::size_t k = 0; k + 1 < n; ++k) diff[k] += diff[k + 1];
        }
    }
    return Ok{};
}

Status sampleCurveInto(const Curve& curve, std::size_t stepsPerSegment, std::span<Vec2> out) {
    if (stepsPerSegment == 0) return makeError("stepsPerSegment must be >= 1");
    const std::size_t segs = curve.segmentCount();
    if (static_cast<double>(segs) * static_cast<double>(stepsPerSegment) > 1e9)
        return makeError("sampling would produce more than 1e9 points");
    if (out.size() != segs * stepsPerSegment + 1)
        return makeError("output holds " + std::to_string(out.size()) + " points, " +
                         std::to_string(segs * stepsPerSegment + 1) + " needed");
    for (std::size_t k = 0; k < segs; ++k) {
        const BezierSegment s = curve.bezierSegment(k);
        std::span<Vec2> dst(out.data() + k * stepsPerSegment, stepsPerSegment + 1);
        Result<PowerForm> f = powerForm(s);
        if (f) {
            // Writes this segment's end point, which the next segment overwrites with its own
            // (equal) start: joints appear once.
            if (Status ok = forwardDifferences(*f, stepsPerSegment, dst); !ok) return ok;
        } else {
            for (std::size_t j = 0; j <= stepsPerSegment; ++j)
                dst[j] = evaluate(s, static_cast<double>(j) / static_cast<double>(stepsPerSegment));
        }
    }
    return Ok{};
}

Result<std::vector<Vec2>> sampleCurve(const Curve& curve, std::size_t stepsPerSegment) {
    if (stepsPerSegment == 0) return makeError("stepsPerSegment must be >= 1");
    if (static_cast<double>(curve.segmentCount()) * static_cast<double>(stepsPerSegment) > 1e9)
        return makeError("sampling would produce more than 1e9 points");
    std::vector<Vec2> out(curve.segmentCount() * stepsPerSegment + 1);
    if (Status ok = sampleCurveInto(curve, stepsPerSegment, out); !ok) return ok.error();
    return out;
}

}  // namespace curvedit::core
