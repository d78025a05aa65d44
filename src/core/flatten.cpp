// Adaptive flattening (see flatten.h for the method and its guarantee) and the dense-sample
// measurement of a polyline's two-sided deviation.
#include "core/flatten.h"

#include "core/flatten_certificate.h"
#include "core/flatten_chord.h"
#include "core/flatten_blocks.h"
#include "core/flatten_internal.h"
#include "core/number_format.h"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace curvedit::core {
namespace flat {

Result<Prepared> prepare(std::span<const BezierSegment> segments) {
    Prepared p;
    if (Status ok = prepareInto(segments, p); !ok) return ok.error();
    return p;
}

Status prepareInto(std::span<const BezierSegment> segments, Prepared& p, bool polynomialClosedForms) {
    p.ctrl.clear();
    p.closed.clear();
    p.hasClosed.clear();
    p.power.clear();
    p.hasPower.clear();
    p.first.clear();
    p.t0.clear();
    p.t1.clear();
    p.scale = 0.0;
    std::size_t controls = 0;
    for (const BezierSegment& seg : segments) controls += seg.points.size();
    p.ctrl.reserve(controls);
    p.power.reserve(controls);
    p.closed.reserve(segments.size());
    p.hasClosed.reserve(segments.size());
    p.hasPower.reserve(segments.size());
    p.first.reserve(segments.size() + 1);
    p.t0.reserve(segments.size());
    p.t1.reserve(segments.size());
    p.first.push_back(0);
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const BezierSegment& seg = segments[s];
        if (seg.points.empty())
            return makeError("segment " + std::to_string(s) + " has no control points");
        if (seg.rational() && seg.weights.size() != seg.points.size())
            return makeError("segment " + std::to_string(s) + " has " + std::to_string(seg.weights.size()) +
                             " weights for " + std::to_string(seg.points.size()) + " points");
        if (!std::isfinite(seg.t0) || !std::isfinite(seg.t1) || seg.t1 < seg.t0)
            return makeError("segment " + std::to_string(s) + " has a bad parameter interval");
        for (std::size_t i = 0; i < seg.points.size(); ++i) {
            const double w = seg.rational() ? seg.weights[i] : 1.0;
            if (!isFinite(seg.points[i]))
                return makeError("segment " + std::to_string(s) + " point " + std::to_string(i) +
                                 " is not finite");
            if (!(w > 0.0) || !std::isfinite(w))
                return makeError("segment " + std::to_string(s) + " weight " + std::to_string(i) +
                                 " must be a finite number > 0");
            p.scale = std::max({p.scale, std::abs(seg.points[i].x), std::abs(seg.points[i].y)});
            p.ctrl.push_back(Vec3(seg.points[i] * w, w));
        }
        p.first.push_back(p.ctrl.size());
        // Homogeneous power form of the low degrees: from the controls P_i = (w q, w),
        // h_k = C(d,k) sum_i (-1)^(k-i) C(k,i) P_i.
        const std::size_t n = seg.points.size();
        const bool closed = n >= 2 && (seg.rational() ? n <= 3 : n <= 4 && polynomialClosedForms);
        ClosedForm c;
        if (closed) {
            const Vec3* q = p.ctrl.data() + p.first[s];
            if (n == 2) {
                c.h[0] = q[0], c.h[1] = q[1] - q[0];
            } else if (n == 3) {
                c.h[0] = q[0], c.h[1] = 2.0 * (q[1] - q[0]), c.h[2] = q[2] - 2.0 * q[1] + q[0];
            } else {
                c.h[0] = q[0];
                c.h[1] = 3.0 * (q[1] - q[0]);
                c.h[2] = 3.0 * (q[2] - 2.0 * q[1] + q[0]);
                c.h[3] = q[3] - 3.0 * q[2] + 3.0 * q[1] - q[0];
            }
        }
        p.closed.push_back(c);
        p.hasClosed.push_back(closed ? 1 : 0);
        // Power coefficients of polynomial segments: c_k = C(d,k) sum_i (-1)^(k-i) C(k,i) q_i.
        const bool power = !seg.rational() && n >= 2 && n <= kMaxPowerDegree + 1;
        p.hasPower.push_back(power ? 1 : 0);
        const std::size_t d = n - 1;
        if (power && n == 4) {
            // The cubic's: the loop below unrolled, its operations in its order from its zero
            // start (the same bits, signed zeros too), without its binomials' divisions.
            const Vec2* q = seg.points.data();
            const Vec2 zero(0.0);
            p.power.push_back(zero + q[0]);
            p.power.push_back(((zero + -q[0]) + q[1]) * 3.0);
            p.power.push_back((((zero + q[0]) + -2.0 * q[1]) + q[2]) * 3.0);
            p.power.push_back((((zero + -q[0]) + 3.0 * q[1]) + -3.0 * q[2]) + q[3]);
        } else {
            for (std::size_t k = 0; k < n; ++k) {
                Vec2 ck(0.0);
                if (power) {
                    double binomK = 1.0;  // C(k, i), from i = 0 upwards
                    for (std::size_t i = 0; i <= k; ++i) {
                        ck += ((k - i) % 2 ? -binomK : binomK) * seg.points[i];
                        binomK = binomK * static_cast<double>(k - i) / static_cast<double>(i + 1);
                    }
                    double binomD = 1.0;  // C(d, k)
                    for (std::size_t i = 0; i < k; ++i) binomD = binomD * static_cast<double>(d - i) / static_cast<double>(i + 1);
                    ck *= binomD;
                }
                p.power.push_back(ck);
            }
        }
        p.t0.push_back(seg.t0);
        p.t1.push_back(seg.t1);
    }
    std::size_t maxN = 0;
    for (std::size_t s = 0; s + 1 < p.first.size(); ++s) maxN = std::max(maxN, p.first[s + 1] - p.first[s]);
    p.maxControls = maxN;
    return Ok{};
}

void computeFormErrors(Prepared& p) {
    p.formError.clear();
    for (std::size_t s = 0; s + 1 < p.first.size(); ++s) {
        // Homogeneous magnitude; for rational segments the error of w, times up to |point|, adds.
        double magnitude = 0.0, wMin = std::numeric_limits<double>::infinity(), reach = 0.0;
        bool rational = false;
        for (std::size_t i = p.first[s]; i < p.first[s + 1]; ++i) {
            const Vec3 h = p.ctrl[i];
            magnitude = std::max({magnitude, std::abs(h.x), std::abs(h.y), std::abs(h.z)});
            wMin = std::min(wMin, h.z);
            rational = rational || h.z != 1.0;
        }
        if (rational)
            for (std::size_t i = p.first[s]; i < p.first[s + 1]; ++i) reach = std::max(reach, glm::length(project(p.ctrl[i])));
        const std::size_t degree = p.first[s + 1] - p.first[s] - 1;
        p.formError.push_back(std::sqrt(2.0) *
                              powerFormError(degree, rational ? magnitude * (1.0 + reach) : magnitude, rational ? wMin : 1.0));
    }
}

Vec3 pointAt(const Vec3* h, std::size_t n, double u, Vec3* scratch) {
    if (u <= 0.0) return h[0];
    if (u >= 1.0) return h[n - 1];
    std::copy(h, h + n, scratch);
    const double v = 1.0 - u;
    for (std::size_t level = n - 1; level > 0; --level)
        for (std::size_t i = 0; i < level; ++i) scratch[i] = v * scratch[i] + u * scratch[i + 1];
    return scratch[0];
}

Jet jetAt(const Vec3* h, std::size_t n, double u, Vec3* scratch) {
    Jet j;
    const double d = static_cast<double>(n - 1);
    if (n == 1) {
        j.h = h[0];
        return j;
    }
    std::copy(h, h + n, scratch);
    const double v = 1.0 - u;
    // Collapse to the last three de Casteljau points (two for a line), whose differences are
    // the first and second derivatives.
    for (std::size_t level = n - 1; level > 2; --level)
        for (std::size_t i = 0; i < level; ++i) scratch[i] = v * scratch[i] + u * scratch[i + 1];
    if (n == 2) {
        j.h = v * scratch[0] + u * scratch[1];
        j.d1 = d * (scratch[1] - scratch[0]);
        return j;
    }
    const Vec3 l = v * scratch[0] + u * scratch[1];
    const Vec3 r = v * scratch[1] + u * scratch[2];
    j.h = v * l + u * r;
    j.d1 = d * (r - l);
    j.d2 = d * (d - 1.0) * (scratch[0] - 2.0 * scratch[1] + scratch[2]);
    return j;
}

double sqrtCurvatureDensity(const Jet& j) {
    // For a rational curve p = (X, Y)/W: p' x p'' = det(H, H', H'') / W^3 (the polynomial case
    // is W = 1), and sqrt(|kappa|) ds/du = sqrt(|p' x p''| / |p'|).
    const double w = j.h.z;
    const Vec2 d1 = (Vec2(j.d1) * w - Vec2(j.h) * j.d1.z) / (w * w);
    const double speed = glm::length(d1);
    if (!(speed > 0.0)) return 0.0;  // a cusp: the density tends to 0 there
    const double det = glm::dot(j.h, glm::cross(j.d1, j.d2)) / (w * w * w);
    const double f = std::sqrt(std::abs(det) / speed);
    return std::isfinite(f) ? f : 0.0;
}

namespace {

struct SimpsonCtx {
    const Vec3* h;
    std::size_t n;
    Vec3* scratch;
    double tol;
    int maxDepth;
    bool richardson;
    double acc;
};

double density(SimpsonCtx& c, double u) { return sqrtCurvatureDensity(jetAt(c.h, c.n, u, c.scratch)); }

void simpson(SimpsonCtx& c, double a, double b, double fa, double fm, double fb, double whole, double tol,
             int depth, int minDepth) {
    const double m = 0.5 * (a + b);
    const double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    const double flm = density(c, lm), frm = density(c, rm);
    const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    const double diff = left + right - whole;
    if (depth >= minDepth && (std::abs(diff) <= 15.0 * tol || depth >= c.maxDepth)) {
        c.acc += c.richardson ? left + right + diff / 15.0 : left + right;
        return;
    }
    simpson(c, a, m, fa, flm, fm, left, 0.5 * tol, depth + 1, minDepth);
    simpson(c, m, b, fm, frm, fb, right, 0.5 * tol, depth + 1, minDepth);
}

}  // namespace

double integrateDensity(const Vec3* h, std::size_t n, double tol, Vec3* scratch, bool richardson) {
    if (n <= 2) return 0.0;  // lines have no curvature
    SimpsonCtx c{h, n, scratch, tol, richardson ? 40 : 18, richardson, 0.0};
    const double f0 = density(c, 0.0), fm = density(c, 0.5), f1 = density(c, 1.0);
    const int minDepth = n <= 4 ? 1 : 3;  // higher degrees wiggle more between samples
    simpson(c, 0.0, 1.0, f0, fm, f1, (f0 + 4.0 * fm + f1) / 6.0, tol, 0, richardson ? 4 : minDepth);
    return c.acc;
}

Vec2 segmentStartTangent(const Vec3* h, std::size_t n) {
    const Vec2 q0 = project(h[0]);
    for (std::size_t i = 1; i < n; ++i) {
        const Vec2 d = project(h[i]) - q0;
        if (d.x != 0.0 || d.y != 0.0) return d;
    }
    return Vec2(0.0);
}

Vec2 segmentEndTangent(const Vec3* h, std::size_t n) {
    const Vec2 qn = project(h[n - 1]);
    for (std::size_t i = n - 1; i-- > 0;) {
        const Vec2 d = qn - project(h[i]);
        if (d.x != 0.0 || d.y != 0.0) return d;
    }
    return Vec2(0.0);
}

double distanceToSegment(Vec2 q, Vec2 a, Vec2 b) {
    const Vec2 v = b - a;
    const double l2 = glm::dot(v, v);
    double s = l2 > 0.0 ? glm::dot(q - a, v) / l2 : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    return glm::length(q - (a + s * v));
}

void keepLeft(Vec3* h, std::size_t n, double u) {
    const double v = 1.0 - u;
    for (std::size_t r = 1; r < n; ++r)
        for (std::size_t i = n - 1; i >= r; --i) h[i] = v * h[i - 1] + u * h[i];
}

void keepRight(Vec3* h, std::size_t n, double u) {
    const double v = 1.0 - u;
    for (std::size_t r = 1; r < n; ++r)
        for (std::size_t i = 0; i + r < n; ++i) h[i] = v * h[i] + u * h[i + 1];
}

namespace {

// Is every point of the Bézier piece at slots[depth*n .. +n) within eps of the segment ab?
// Proven by the convex hull of the piece's controls, halving the piece where that bound is too
// loose. Level d+1 works in slots[(d+1)*n ..); the right half waits in a per-level save area.
bool pieceWithin(Vec3* slots, std::size_t n, int depth, Vec2 a, Vec2 b, double eps) {
    const Vec3* h = slots + static_cast<std::size_t>(depth) * n;
    double bound = 0.0;
    for (std::size_t i = 0; i < n; ++i) bound = std::max(bound, distanceToSegment(project(h[i]), a, b));
    if (bound <= eps) return true;
    // Its end points are curve points: beyond eps there means the chord fails for certain.
    if (distanceToSegment(project(h[0]), a, b) > eps || distanceToSegment(project(h[n - 1]), a, b) > eps)
        return false;
    if (depth >= kMaxProofDepth) return false;  // too close to call: treat as a failure
    Vec3* child = slots + static_cast<std::size_t>(depth + 1) * n;
    Vec3* saved = slots + static_cast<std::size_t>(kMaxProofDepth + 2 + depth) * n;
    std::copy(h, h + n, child);
    std::copy(h, h + n, saved);
    keepLeft(child, n, 0.5);
    keepRight(saved, n, 0.5);
    if (distanceToSegment(project(child[n - 1]), a, b) > eps) return false;
    if (!pieceWithin(slots, n, depth + 1, a, b, eps)) return false;
    std::copy(saved, saved + n, child);
    return pieceWithin(slots, n, depth + 1, a, b, eps);
}

}  // namespace

Vec2 pointOf(const Prepared& p, std::size_t s, double u, Vec3* scratch) {
    const std::size_t n = p.first[s + 1] - p.first[s];
    if (u > 0.0 && u < 1.0) {
        if (p.hasClosed[s]) return p.closed[s].at(u);
        if (p.hasPower[s]) {
            const Vec2* c = p.power.data() + p.first[s];
            Vec2 acc(0.0);
            for (std::size_t k = n; k-- > 0;) acc = acc * u + c[k];
            return acc;
        }
    }
    return project(pointAt(p.ctrl.data() + p.first[s], n, u, scratch));
}

bool subArcWithin(const Vec3* h, std::size_t n, double ua, double ub, Vec2 a, Vec2 b, double eps,
                  std::vector<Vec3>& work) {
    const std::size_t need = (2 * static_cast<std::size_t>(kMaxProofDepth) + 3) * n;
    if (work.size() < need) work.resize(need);
    Vec3* piece = work.data();
    std::copy(h, h + n, piece);
    if (ub < 1.0) keepLeft(piece, n, ub);
    if (ua > 0.0) keepRight(piece, n, ub > 0.0 ? ua / ub : 0.0);
    return pieceWithin(piece, n, 0, a, b, eps);
}

Status checkTolerance(double tolerance, double scale) {
    if (!std::isfinite(tolerance) || !(tolerance > 0.0))
        return makeError("tolerance " + formatNumber(tolerance) + " must be a finite number > 0");
    if (tolerance < kProvableFraction * scale)
        return makeError("tolerance " + formatNumber(tolerance) + " is below what double precision can prove "
                         "at coordinates up to " + formatNumber(scale) + " (needs >= 1e-9 of them)");
    return Ok{};
}

// ---------------------------------------------------------------------------------------------
// The adaptive method over a Prepared span.

struct Vertex {
    std::size_t seg = 0;
    double u = 0.0;
    Vec2 p{0.0};
    Vec2 d1{0.0}, d2{0.0};  // p' and p'' in u (polynomial segments only): the certificate's inputs
};

namespace {

// 1 / x to about 12 bits (relative error below 1.5 * 2^-12).
inline float approxRcp(float x) {
#if defined(__SSE__)
    return _mm_cvtss_f32(_mm_rcp_ss(_mm_set_ps1(x)));
#else
    return 1.0f / x;
#endif
}

// 1 / sqrt(x) to about 12 bits (relative error below 1.5 * 2^-12): inf at 0, 0 at inf.
inline float approxRsqrt(float x) {
#if defined(__SSE__)
    // Broadcast rather than _mm_set_ss: no detour through a general register to zero the rest.
    return _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ps1(x)));
#else
    return 1.0f / std::sqrt(x);
#endif
}

/// The deviation of a whole chord: the largest over its pieces.
struct ChordDeviation {
    double estimate = 0.0;  ///< what placement goes by (exact where the pieces are closed forms)
    double bound = 0.0;     ///< an upper bound of the distance to the chord segment, if proven
    bool proven = true;     ///< false when some piece has no bound here (subdivision proof then)
};

// Samples per piece in the placement of sampled (degree >= 4) pieces, and in their second try.
constexpr int kSearchIntervals = 8;
constexpr int kProofIntervals = 32;
// A placement trial whose deviation lands in [kAccept, 1] * target ends the search.
constexpr double kAccept = 0.95;
constexpr double kMaxChords = 1e8;
// Chords are placed for this fraction of the target by the parabola estimate, so that few miss
// it where the estimate is optimistic.
constexpr double kStepFraction = 0.97;
// A placed chord whose bound is below this fraction of the target is stretched (rescaled).
constexpr double kStretch = 0.7;
// Certificate rescales aim at this fraction of the target, and give up after kRescales tries.
constexpr double kAim = 0.97;
constexpr int kRescales = 4;
// Blocks of chords (flatten_blocks.h) placed from one estimate, where it changes by at most
// kBlockChange of itself per chord.
constexpr int kBlocks = 3;
constexpr double kBlockChange = 0.125;
// A block's chords are taken only down to this fraction of the target (the one-by-one loops
// then aim the next chord better).
constexpr double kBlockStretch = 0.8;

}  // namespace

class RunFlattener {
public:
    void reset(const Prepared& prep, double eps, FlattenOptions options) {
        m_prep = &prep;
        m_eps = eps;
        m_certify = eps * kCertifyFraction;
        m_options = options;
        m_chords = 0;
        if (m_scratch.size() < prep.maxControls + 1) m_scratch.resize(prep.maxControls + 1);
    }

    // Flattens segments [sb, se) (G1 inside) and appends its vertices, the first one only if
    // withFirst (a run that continues the previous one shares its vertex).
    Status run(std::size_t sb, std::size_t se, bool withFirst, Polyline& out) {
        m_begin = sb, m_end = se;
        m_taylorSeg = kNone;
        m_blockReady = true;
        const double target = m_eps * m_options.placementFraction;
        m_aim8 = 8.0 * target * kStepFraction;
        m_sqrtAim8 = std::sqrt(static_cast<float>(m_aim8));
        // Kept between runs and overwritten (each field: fillEnds), not cleared and re-made.
        if (m_ends.size() < se - sb) m_ends.resize(se - sb);
        for (std::size_t s = sb; s < se; ++s) fillEnds(s, m_ends[s - sb]);
        Vertex cur = make(sb, 0.0);
        const Vertex last = make(se - 1, 1.0);
        if (withFirst) append(cur, out);
        // The reach (see reachOf) at the last chord's start, and that chord's segment.
        double before = HUGE_VAL;
        std::size_t beforeSeg = kNone;
        while (cur.seg != last.seg || cur.u < last.u) {
            // The tight loops hand back the reach at the vertex where they stopped (else -1).
            double known = -1.0;
            if (kind(cur.seg) == Kind::Cubic && count(cur.seg) == 4) {
                if (Status ok = cubicStretch(cur, before, beforeSeg, target, known, out); !ok) return ok;
            } else if (kind(cur.seg) == Kind::Conic && count(cur.seg) == 3) {
                if (Status ok = conicStretch(cur, before, beforeSeg, target, known, out); !ok) return ok;
            } else if (kind(cur.seg) == Kind::Polynomial) {
                if (Status ok = polynomialBlocks(cur, before, beforeSeg, target, known, out); !ok) return ok;
            }
            // The next end from the parabola estimate here, extrapolated by how it changed over
            // the last chord, then certified. The estimate only places: the proofs decide.
            const double here = known >= 0.0 ? known : reachAt(cur);
            const Vertex end = nextEnd(cur, here, beforeSeg == cur.seg ? before : HUGE_VAL, last);
            before = here, beforeSeg = cur.seg;
            const bool lastChord = end.seg == last.seg && end.u >= last.u;
            const Certificate cert = certify(cur, end);
            if (cert.verdict == Verdict::Proven && (lastChord || !cert.below(kStretch * target))) {
                m_blockReady = true;  // the estimate placed this one well: blocks may work again
                if (Status ok = take(end, cur, out); !ok) return ok;
                continue;
            }
            const double len = distance(cur, end);
            if (cert.verdict != Verdict::Unknown) {
                // Placed too long or far too short: rescaled by the bound, which grows like
                // length^2, and certified again (a few times at most).
                Vertex v;
                const bool moved = rescale(cur, end, last, cert, v);
                if (moved || cert.verdict == Verdict::Proven) {
                    if (Status ok = take(moved ? v : end, cur, out); !ok) return ok;
                    continue;
                }
                beforeSeg = kNone;
                if (Status ok = repair(cur, last, len * 0.75, out); !ok) return ok;
                continue;
            }
            // Where the certificate does not apply: the measurements (the fast bound first;
            // the exact and subdivision proofs only when it fails).
            const ChordDeviation dev = deviation(cur, end, kSearchIntervals);
            if (!(dev.proven && dev.bound <= m_certify) && !chordOk(cur, end, dev)) {
                beforeSeg = kNone;
                if (Status ok = repair(cur, last, len * 0.75, out); !ok) return ok;
                continue;
            }
            if (dev.bound < kStretch * target && !lastChord) {
                // Far inside the target (the estimate is pessimistic here, as near a cusp):
                // the search reaches farther, from a length scaled by the room left.
                const double stretch = std::sqrt(target / std::max(dev.bound, 1e-3 * target));
                beforeSeg = kNone;
                if (Status ok = repair(cur, last, len * stretch, out); !ok) return ok;
                continue;
            }
            if (Status ok = take(end, cur, out); !ok) return ok;
        }
        return Ok{};
    }

    // The acceptance window of the tight loops below, as Certificate::below compares it (in
    // squares): a chord with |d| times its distance bound f is proven when f^2 < hi |d|^2 and
    // far too short when f^2 < lo |d|^2. Not usable when formError alone fills the tolerance.
    struct Window {
        double hi = 0.0, lo = 0.0;
        bool usable = false;
    };
    Window windowOf(std::size_t s, double target, double lowest = kStretch) const {
        const double formError = m_prep->formError[s];
        Window w;
        w.usable = m_certify > formError;
        w.hi = (m_certify - formError) * (m_certify - formError);
        const double stretch = lowest * target;
        w.lo = stretch > formError ? (stretch - formError) * (stretch - formError) : 0.0;
        return w;
    }

    // The common case in a tight loop: chords inside one polynomial cubic segment, with the
    // segment's constants in registers. The same estimate, certificate and rescaling as the
    // general loop (certify's one-cubic case, rescale); it returns, changing nothing, at the
    // first chord that needs more (one that reaches the segment's end, is not certified here
    // or no rescaled trial proves), and the general loop takes that one. Where the estimate
    // changes slowly, chords go four at a time (flatten_blocks.h) with the same certificate.
    // known: the reach at cur when it returns (reachAt's value), or left as it is.
    Status cubicStretch(Vertex& cur, double& before, std::size_t& beforeSeg, double target, double& known,
                        Polyline& out) {
        const std::size_t s = cur.seg;
        const Vec2* c = m_prep->power.data() + m_prep->first[s];
        const Vec2 c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];
        const double third = m_ends[s - m_begin].bounds.third;
        const double formError = m_prep->formError[s];
        const double t0 = m_prep->t0[s], dt = m_prep->t1[s] - m_prep->t0[s];
        const Window window = windowOf(s, target);
        if (!window.usable) return Ok{};
        const double hi = window.hi, lo = window.lo;
        // The reaches at the last two chord starts (HUGE_VAL: none yet in this segment).
        double older = HUGE_VAL, old = beforeSeg == s ? before : HUGE_VAL;
        CubicBlockSegment block;
        for (int i = 0; i < 4; ++i) block.c[i] = c[i];
        block.third = third, block.window = BlockWindow{hi, windowOf(s, target, kBlockStretch).lo};
        // Blocks are tried until a try takes fewer than four chords, then again after a chord
        // that the estimate placed inside the window at once (where they fail, they are waste).
        bool blockReady = true;
        for (;;) {
            const double here = reachOf(cur.d1, cur.d2);
            known = here;
            if (blockReady && blocksFit(here, old, cur.u)) {
                // Blocks of chords where the estimate changes slowly (flatten_blocks.h), up to
                // kBlocks of them from one estimate.
                CubicBlockVertex ends[kBlockChords * kBlocks];
                auto one = [&](const CubicBlockVertex& from, double r, double delta, CubicBlockVertex* to) {
                    return cubicBlock(block, from, r, delta, to);
                };
                const int taken = blocks(ends, CubicBlockVertex{cur.u, cur.p, cur.d1, cur.d2}, here, here - old, one);
                blockReady = taken >= kBlockChords;
                if (taken > 0) {
                    if (Status ok = emit(ends, taken, t0, dt, out); !ok) return ok;
                    shiftReaches(ends, taken, here, old, older,
                                 [&](const CubicBlockVertex& v) { return reachOf(v.d1, v.d2); });
                    before = old, beforeSeg = s;
                    const CubicBlockVertex& e = ends[taken - 1];
                    cur.u = e.u, cur.p = e.p, cur.d1 = e.d1, cur.d2 = e.d2;
                    continue;
                }
            }
            const double r = older < HUGE_VAL && old < HUGE_VAL ? ahead(old, older) : extrapolated(here, old);
            double u = cur.u + r;
            if (!(u < 1.0)) return Ok{};
            // The trial end at u with certify's one-cubic certificate; outside the window, its
            // rescalings by the bound as rescale() does, while they stay inside the segment. A
            // chord placed far too short is kept when its longer trial fails; one whose trial
            // would cross the segment's end, or that no trial proves, goes back to the general
            // loop (changing nothing).
            Vec2 p, d1, d2, shortP{0.0}, shortD1{0.0}, shortD2{0.0};
            double len = r, shortU = 0.0;
            bool growing = false;
            for (int attempt = 0;; ++attempt) {
                p = ((c3 * u + c2) * u + c1) * u + c0;
                d1 = (3.0 * c3 * u + 2.0 * c2) * u + c1;
                d2 = 6.0 * c3 * u + 2.0 * c2;
                const Vec2 d = p - cur.p;
                const double dd = glm::dot(d, d);
                const double du = u - cur.u, du2 = du * du;
                const double q = std::min(glm::dot(d, cur.d1), glm::dot(d, d1));
                const double rise = du2 * 0.125 * third;
                const bool certified = dd > 0.0 && q > 0.0 && q * q > rise * rise * dd;
                const double f = certified ? arcBoundFromEnds(du2 * cross(d, cur.d2), du2 * cross(d, d2)) : 0.0;
                const bool proven = certified && f * f < hi * dd;
                if (attempt == 0) {
                    if (!certified) return Ok{};
                    if (proven && !(f * f < lo * dd)) {  // in the window: nearly every chord
                        blockReady = true;
                        break;
                    }
                    growing = proven;
                    shortU = u, shortP = p, shortD1 = d1, shortD2 = d2;
                } else if (proven) {
                    break;
                } else if (growing) {
                    u = shortU, p = shortP, d1 = shortD1, d2 = shortD2;
                    break;
                } else if (!certified) {
                    return Ok{};
                }
                if (attempt == kRescales) return Ok{};
                const double bound = f / std::sqrt(dd) + formError;
                len = rescaled(len, bound, target, growing);
                u = cur.u + len;
                if (!(u < 1.0)) return Ok{};
            }
            if (++m_chords > kMaxChords) return makeError("flattening would need more than 1e8 chords at this tolerance");
            out.points.push_back(p);
            out.params.push_back(t0 + u * dt);
            before = here, beforeSeg = s;
            older = old, old = here;
            cur.u = u, cur.p = p, cur.d1 = d1, cur.d2 = d2;
        }
    }

    // Above cubics: blocks of chords (flatten_blocks.h) while the estimate changes slowly and
    // every chord of a block is taken; the general loop takes the chord after the last one.
    // Only after a chord in the same segment (its reach and the one before give the change).
    Status polynomialBlocks(Vertex& cur, double& before, std::size_t& beforeSeg, double target, double& known,
                            Polyline& out) {
        const std::size_t s = cur.seg;
        if (!m_blockReady || beforeSeg != s || !(before < HUGE_VAL)) return Ok{};
        const double first = reachOf(cur.d1, cur.d2);
        known = first;
        if (!blocksFit(first, before, cur.u)) return Ok{};
        const Window window = windowOf(s, target);
        if (!window.usable) return Ok{};
        const SegmentEnds& e = m_ends[s - m_begin];
        PolynomialBlockSegment seg;
        seg.c = m_prep->power.data() + m_prep->first[s];
        seg.n = static_cast<int>(count(s));
        seg.fifth = e.higher.fifth, seg.sixth = e.higher.sixth;
        seg.window = BlockWindow{window.hi, windowOf(s, target, kBlockStretch).lo};
        const double t0 = m_prep->t0[s], dt = m_prep->t1[s] - m_prep->t0[s];
        PolynomialBlockVertex start{cur.u, cur.p, cur.d1, cur.d2, thirdAt(s, cur.u)};
        double old = before;
        auto one = [&](const PolynomialBlockVertex& from, double r, double delta, PolynomialBlockVertex* to) {
            return polynomialBlock(seg, from, r, delta, to);
        };
        for (;;) {
            const double here = reachOf(start.d1, start.d2);
            known = here;
            if (!(std::abs(here - old) <= kBlockChange * here)) return Ok{};
            PolynomialBlockVertex ends[kBlockChords * kBlocks];
            const int taken = blocks(ends, start, here, here - old, one);
            m_blockReady = taken >= kBlockChords;
            if (taken == 0) return Ok{};
            if (Status ok = emit(ends, taken, t0, dt, out); !ok) return ok;
            old = taken >= 2 ? reachOf(ends[taken - 2].d1, ends[taken - 2].d2) : here;
            before = old, beforeSeg = s;
            start = ends[taken - 1];
            cur.u = start.u, cur.p = start.p, cur.d1 = start.d1, cur.d2 = start.d2;
            if (!m_blockReady) {
                known = reachOf(cur.d1, cur.d2);
                return Ok{};
            }
        }
    }

    // Whether blocks may start at u, the reach being `here` there and `old` at the chord start
    // before (HUGE_VAL: none in this segment): it changes by at most kBlockChange of itself per
    // chord, and four chords of it still fit in the segment.
    static bool blocksFit(double here, double old, double u) {
        return old < HUGE_VAL && std::abs(here - old) <= kBlockChange * here && u + kBlockChords * here < 1.0;
    }

    // Up to kBlocks blocks of chords from `from` (reach r there, changing by delta per chord)
    // through block(from, r, delta, out), each from the last end of the one before, while every
    // chord of a block is taken. Returns the number of ends in ends[].
    template <class V, class Block>
    static int blocks(V* ends, const V& start, double r, double delta, Block block) {
        int total = 0;
        const double shortest = 0.5 * r;
        for (int g = 0; g < kBlocks; ++g) {
            const int taken = block(total == 0 ? start : ends[total - 1], r, delta, ends + total);
            total += taken;
            if (taken < kBlockChords) break;
            r += kBlockChords * delta;
            // No block of chords far shorter than the estimate made them (a shrinking reach
            // extrapolated too far): the next estimate is due.
            if (!(std::min(r, r + (kBlockChords - 0.5) * delta) >= shortest)) break;
        }
        return total;
    }

    // After a block took `taken` chords from a start with reach `here` (`old`: the reach at the
    // chord start before it): old and older become the reaches at the last two chord starts,
    // reachOfEnd(v) giving the reach at a block's end v.
    template <class V, class Reach>
    static void shiftReaches(const V* ends, int taken, double here, double& old, double& older, Reach reachOfEnd) {
        auto at = [&](int i) { return i < 0 ? old : i == 0 ? here : reachOfEnd(ends[i - 1]); };
        const double newOld = at(taken - 1), newOlder = at(taken - 2);
        old = newOld, older = newOlder;
    }

    template <class V>
    Status emit(const V* ends, int count, double t0, double dt, Polyline& out) {
        m_chords += count;
        if (m_chords > kMaxChords) return makeError("flattening would need more than 1e8 chords at this tolerance");
        for (int i = 0; i < count; ++i) {
            out.points.push_back(ends[i].p);
            out.params.push_back(t0 + ends[i].u * dt);
        }
        return Ok{};
    }

    // The reach at the middle of the next chord from the reaches at the last two chord starts,
    // `last` and `older`, not at this one: extrapolated linearly 1.5 chords on. Then the next
    // chord's end does not wait for this vertex's evaluation and estimate, only the one before
    // (the chain between chords is two chords long), and the processor overlaps them.
    static double ahead(double last, double older) {
        return std::clamp(2.5 * last - 1.5 * older, 0.5 * last, 2.0 * last);
    }

    // The same for one conic segment (rational quadratic, homogeneous power form h[0..3)):
    // the reach from the homogeneous jet and the one-conic certificate, compared in squares.
    Status conicStretch(Vertex& cur, double& before, std::size_t& beforeSeg, double target, double& known,
                        Polyline& out) {
        const std::size_t s = cur.seg;
        const Vec3* h = m_prep->closed[s].h;
        const Vec3 h0 = h[0], h1 = h[1], h2 = h[2];
        const double t0 = m_prep->t0[s], dt = m_prep->t1[s] - m_prep->t0[s];
        const Window window = windowOf(s, target);
        if (!window.usable) return Ok{};
        const double hi = window.hi, lo = window.lo;
        const double convex = std::max(0.0, h2.z) * 0.25;  // w's dip below its chord: convex du^2
        // r^2 = 8 aim W |H' W - H W'| / |det(H, H', H'')| (see reachAt), where for a quadratic H
        // the determinant is the constant 2 det(h0, h1, h2) (the terms with h2 twice vanish).
        const double det = std::abs(2.0 * glm::dot(h0, glm::cross(h1, h2)));
        auto reach = [&](const Vec3& H, const Vec3& D1) {
            const Vec2 q = Vec2(D1) * H.z - Vec2(H) * D1.z;
            return reachFrom(glm::dot(q, q), det, H.z);
        };
        Vec3 H = (h2 * cur.u + h1) * cur.u + h0, D1 = 2.0 * h2 * cur.u + h1;
        double older = HUGE_VAL, old = beforeSeg == s ? before : HUGE_VAL;  // as in cubicStretch
        ConicBlockSegment block;
        block.h[0] = h0, block.h[1] = h1, block.h[2] = h2;
        block.window = BlockWindow{hi, windowOf(s, target, kBlockStretch).lo};
        bool blockReady = true;  // as in cubicStretch (every chord taken here is a first try)
        for (;;) {
            const double here = reach(H, D1);
            known = here;
            if (blockReady && blocksFit(here, old, cur.u)) {
                ConicBlockVertex ends[kBlockChords * kBlocks];
                auto one = [&](const ConicBlockVertex& from, double r, double delta, ConicBlockVertex* to) {
                    return conicBlock(block, from, r, delta, to);
                };
                const int taken = blocks(ends, ConicBlockVertex{cur.u, cur.p, H}, here, here - old, one);
                blockReady = taken >= kBlockChords;
                if (taken > 0) {
                    if (Status ok = emit(ends, taken, t0, dt, out); !ok) return ok;
                    shiftReaches(ends, taken, here, old, older,
                                 [&](const ConicBlockVertex& v) { return reach(v.H, 2.0 * h2 * v.u + h1); });
                    before = old, beforeSeg = s;
                    const ConicBlockVertex& e = ends[taken - 1];
                    cur.u = e.u, cur.p = e.p;
                    H = e.H, D1 = 2.0 * h2 * e.u + h1;
                    continue;
                }
            }
            const double r = older < HUGE_VAL && old < HUGE_VAL ? ahead(old, older) : extrapolated(here, old);
            const double u0 = cur.u, u1 = cur.u + r;
            if (!(u1 < 1.0)) return Ok{};
            const Vec3 H1 = (h2 * u1 + h1) * u1 + h0;
            const Vec2 p = Vec2(H1) / H1.z;
            const Vec2 a = cur.p, d = p - a;
            const double dd = glm::dot(d, d), du = u1 - u0;
            // conicCertificate with both ends on the chord (fa = fb = 0).
            const double wMin = std::min(H.z, H1.z) - convex * du * du;
            const double m0 = glm::dot(d, Vec2(h0) - a * h0.z), m1 = glm::dot(d, Vec2(h1) - a * h1.z),
                         m2 = glm::dot(d, Vec2(h2) - a * h2.z);
            const double q0c = m1 * h0.z - m0 * h1.z, q1c = 2.0 * (m2 * h0.z - m0 * h2.z), q2c = m2 * h1.z - m1 * h2.z;
            const double qa = (q2c * u0 + q1c) * u0 + q0c, qb = (q2c * u1 + q1c) * u1 + q0c;
            const double slope = 2.0 * q2c * u0 + q1c;
            if (!(dd > 0.0) || !(wMin > 0.0) || !(qa > 0.0 && qb > 0.0 && qa + 0.5 * du * slope > 0.0)) return Ok{};
            const double k = std::abs(cross(d, Vec2(h2) - a * h2.z)) * du * du * 0.25;  // f = k / wMin
            const double k2 = k * k, w2dd = wMin * wMin * dd;
            if (!(k2 < hi * w2dd) || k2 < lo * w2dd) return Ok{};
            if (++m_chords > kMaxChords) return makeError("flattening would need more than 1e8 chords at this tolerance");
            out.points.push_back(p);
            out.params.push_back(t0 + u1 * dt);
            before = here, beforeSeg = s;
            older = old, old = here;
            cur.u = u1, cur.p = p;
            H = H1, D1 = 2.0 * h2 * u1 + h1;
            blockReady = true;
        }
    }

    // The reach of the parabola estimate from p' and p'' in u: the parameter length du over
    // which a chord deviates by the aim, G du^2 = aim with G = |p' x p''| / (8 |p'|), so
    // du = sqrt(8 aim |p'| / |p' x p''|). HUGE_VAL where the curve is straight (or stops).
    double reachOf(Vec2 d1, Vec2 d2) const { return reachFrom(glm::dot(d1, d1), std::abs(cross(d1, d2))); }

    // sqrt(8 aim k sqrt(a) / b): the reach from a = |p'|^2 and b = |p' x p''| (k = 1), or their
    // homogeneous forms (see reachAt). This is on the path from one chord's end to the next
    // one's, and a placement needs few digits (the certificate decides), so it is written as
    // sqrt(8 aim) / sqrt(b / (k sqrt(a))) with the processor's approximate reciprocal square
    // roots and reciprocal (about 12 bits): a quarter of the latency of two square roots and a
    // division. Double only where float's range or the approximation gives out.
    double reachFrom(double a, double b) const {
        return reachFromRatio(approxRsqrt(static_cast<float>(a)) * static_cast<float>(b), a, b, 1.0);
    }
    double reachFrom(double a, double b, double k) const {
        const float ratio = approxRsqrt(static_cast<float>(a)) * static_cast<float>(b) * approxRcp(static_cast<float>(k));
        return reachFromRatio(ratio, a, b, k);
    }
    double reachFromRatio(float x, double a, double b, double k) const {
        const float r = m_sqrtAim8 * approxRsqrt(x);
        if (r < HUGE_VALF && r > 0.0f) return static_cast<double>(r);
        const double wide = m_aim8 * k * std::sqrt(a) / b;
        return wide < HUGE_VAL ? std::sqrt(wide) : HUGE_VAL;
    }

    // The reach at vertex v; rational segments through their homogeneous jet: for p = H / W,
    // p' = (H' W - H W') / W^2 and p' x p'' = det(H, H', H'') / W^3.
    double reachAt(const Vertex& v) {
        const std::size_t s = v.seg;
        if (m_prep->hasPower[s]) return reachOf(v.d1, v.d2);
        Jet j;
        if (m_prep->hasClosed[s]) {
            const Vec3* h = m_prep->closed[s].h;
            const double u = v.u;
            j.h = ((h[3] * u + h[2]) * u + h[1]) * u + h[0];
            j.d1 = (3.0 * h[3] * u + 2.0 * h[2]) * u + h[1];
            j.d2 = 6.0 * h[3] * u + 2.0 * h[2];
        } else {
            j = jetAt(ctrl(s), count(s), v.u, m_scratch.data());
        }
        // r^2 = 8 aim |p'| / |p' x p''| = 8 aim W |H' W - H W'| / |det(H, H', H'')| (W > 0).
        const Vec2 q = Vec2(j.d1) * j.h.z - Vec2(j.h) * j.d1.z;
        return reachFrom(glm::dot(q, q), std::abs(glm::dot(j.h, glm::cross(j.d1, j.d2))), j.h.z);
    }

    // The reach at a chord's start, `here`, carried to the chord's middle: linearly from the reach
    // at the last chord's start, `before` (HUGE_VAL: unknown, or in another segment), within a
    // factor 2 of here.
    static double extrapolated(double here, double before) {
        if (!(here < HUGE_VAL && before < HUGE_VAL)) return here;
        return std::clamp(1.5 * here - 0.5 * before, 0.5 * here, 2.0 * here);
    }

    // The trial end of the chord from a: `here` is the reach at a and `before` the reach at the
    // last chord's start in the same segment (else HUGE_VAL); the reach is extrapolated to the
    // chord's middle. A chord that runs past its segment's end spends the rest of its budget
    // (1 = one chord = the integral of du / reach) in the next segments, by their end reaches.
    Vertex nextEnd(const Vertex& a, double here, double before, const Vertex& last) {
        const double r = extrapolated(here, before);
        std::size_t s = a.seg;
        if (a.u + r < 1.0) return make(s, a.u + r);
        // The share of the chord spent up to the segment's end (trapezoid rule).
        double used = (1.0 - a.u) * 0.5 * (1.0 / r + 1.0 / m_ends[s - m_begin].reachEnd);
        if (used >= 1.0) return make(s, a.u + (1.0 - a.u) / used);
        while (s + 1 < m_end) {
            ++s;
            const SegmentEnds& e = m_ends[s - m_begin];
            const double du = (1.0 - used) * e.reachStart;
            if (du < 1.0) return make(s, du);
            used += 0.5 * (1.0 / e.reachStart + 1.0 / e.reachEnd);
            if (used >= 1.0) return make(s, 1.0);
        }
        return last;
    }

private:
    // Where the estimate was wrong (curvature changing fast within a chord, an inflection, a
    // joint): the greedy search for the farthest end within the target, proven, split if need be.
    // guess: the first length to try.
    Status repair(Vertex& cur, const Vertex& last, double guess, Polyline& out) {
        const double target = m_eps * m_options.placementFraction;
        double len = guess;
        ChordDeviation dev;
        Vertex next = reach(cur, last, target, len, dev);
        m_pending.clear();
        m_pending.push_back(next);
        bool known = true;  // dev belongs to the chord cur -> m_pending.back()
        while (!m_pending.empty()) {
            const Vertex end = m_pending.back();
            if (known ? chordOk(cur, end, dev) : chordOk(cur, end)) {
                if (Status ok = take(end, cur, out); !ok) return ok;
                m_pending.pop_back();
            } else {
                m_pending.push_back(middle(cur, end));
            }
            known = false;
        }
        return Ok{};
    }

    Status take(const Vertex& v, Vertex& cur, Polyline& out) {
        if (++m_chords > kMaxChords) return makeError("flattening would need more than 1e8 chords at this tolerance");
        append(v, out);
        cur = v;
        return Ok{};
    }

    // What the certificate needs of a polynomial segment beyond its chord ends' vertices: the
    // end points and derivatives (for chords across a joint) and the derivative bounds of
    // polynomialPieceCertificate (up to cubics) or hermitePieceCertificate (above).
    struct SegmentEnds {
        Vec2 pStart{0.0}, pEnd{0.0};                                // the end points, exactly
        Vec2 d1Start{0.0}, d2Start{0.0}, d1End{0.0}, d2End{0.0};  // p', p'' in u at u = 0 and 1
        Vec2 d3Start{0.0}, d3End{0.0};                              // p''' (above cubics)
        double reachStart = HUGE_VAL, reachEnd = HUGE_VAL;          // reachAt u = 0 and 1
        DerivativeBounds bounds{};                                  // up to cubics
        HigherDerivativeBounds higher{};                            // above cubics
    };
    void fillEnds(std::size_t s, SegmentEnds& e) {
        e.pStart = project(ctrl(s)[0]);
        e.pEnd = project(ctrl(s)[count(s) - 1]);
        if (!m_prep->hasPower[s]) {
            e.d1Start = e.d2Start = e.d1End = e.d2End = e.d3Start = e.d3End = Vec2(0.0);
            e.bounds = DerivativeBounds{};
            e.higher = HigherDerivativeBounds{};
            e.reachStart = reachAt(make(s, 0.0));
            e.reachEnd = reachAt(make(s, 1.0));
            return;
        }
        const Vec2* c = m_prep->power.data() + m_prep->first[s];
        const std::size_t n = count(s);
        if (n == 4) {
            // The cubic's own: p''' = 6 c3 is constant, so its bound is exact and there is no p''''.
            e.d1Start = c[1], e.d2Start = 2.0 * c[2];
            e.d1End = c[1] + 2.0 * c[2] + 3.0 * c[3], e.d2End = 2.0 * c[2] + 6.0 * c[3];
            e.reachStart = reachOf(e.d1Start, e.d2Start);
            e.reachEnd = reachOf(e.d1End, e.d2End);
            e.bounds = DerivativeBounds{6.0 * glm::length(c[3]), 0.0};
            return;
        }
        // p^(m)(0) = m! c_m and p^(m)(1) = sum over k of k!/(k - m)! c_k.
        e.d1Start = c[1];
        e.d2Start = n > 2 ? 2.0 * c[2] : Vec2(0.0);
        e.d1End = e.d2End = Vec2(0.0);
        for (std::size_t k = 1; k < n; ++k) {
            const double kk = static_cast<double>(k);
            e.d1End += kk * c[k];
            e.d2End += kk * (kk - 1.0) * c[k];
        }
        e.reachStart = reachOf(e.d1Start, e.d2Start);
        e.reachEnd = reachOf(e.d1End, e.d2End);
        if (n <= 4) {
            e.bounds = derivativeBounds(ctrl(s), n);
            return;
        }
        e.higher = higherDerivativeBounds(ctrl(s), n);
        // p''' = sum over k >= 3 of k (k - 1)(k - 2) c_k u^(k - 3), for thirdAt.
        if (m_third.size() < m_prep->power.size()) m_third.resize(m_prep->power.size());
        for (std::size_t k = 3; k < n; ++k) {
            const double kk = static_cast<double>(k);
            m_third[m_prep->first[s] + k] = kk * (kk - 1.0) * (kk - 2.0) * c[k];
        }
        e.d3Start = thirdAt(s, 0.0);
        e.d3End = thirdAt(s, 1.0);
    }

    // The cheap certificate (flatten_certificate.h) of the chord a -> b: Proven or Failed with
    // an upper bound of its deviation (document units, formError included), or Unknown where it
    // does not apply (rational pieces other than one conic piece, a non-monotone projection, a
    // chord of no length); then the exact measurements decide.
    enum class Verdict { Proven, Failed, Unknown };
    struct Certificate {
        Verdict verdict = Verdict::Unknown;
        double f = 0.0, dd = 1.0, formError = 0.0;  // the bound is f / sqrt(dd) + formError
        double bound() const { return f / std::sqrt(dd) + formError; }
        // bound() < x, without the square root.
        bool below(double x) const { return x > formError && f * f < (x - formError) * (x - formError) * dd; }
    };
    Certificate certify(const Vertex& a, const Vertex& b) {
        Certificate out;
        if (a.p == b.p) return out;
        const Vec2 d = b.p - a.p;
        const double dd = glm::dot(d, d);
        if (a.seg == b.seg && count(a.seg) == 4 && m_prep->hasPower[a.seg]) {
            // The common case, one piece of one polynomial cubic, without a square root: the
            // projection test and the bound compared in squares (see polynomialPieceCertificate).
            const double du = b.u - a.u, du2 = du * du;
            const double q = std::min(glm::dot(d, a.d1), glm::dot(d, b.d1));
            const double rise = du2 * 0.125 * m_ends[a.seg - m_begin].bounds.third;
            if (!(du > 0.0) || !(q > 0.0) || !(q * q > rise * rise * dd)) return out;
            out.f = arcBoundFromEnds(du2 * cross(d, a.d2), du2 * cross(d, b.d2));
            out.dd = dd;
            out.formError = m_prep->formError[a.seg];
            out.verdict = out.below(m_certify) ? Verdict::Proven : Verdict::Failed;
            return out;
        }
        if (a.seg == b.seg && count(a.seg) == 3 && m_prep->hasClosed[a.seg] && !m_prep->hasPower[a.seg]) {
            // One piece of one conic: its certificate, compared in squares too.
            const double f = conicCertificate(m_prep->closed[a.seg].h, a.p, d, a.u, b.u, 0.0, 0.0);
            if (!(f >= 0.0)) return out;
            out.f = f;
            out.dd = dd;
            out.formError = m_prep->formError[a.seg];
            out.verdict = out.below(m_certify) ? Verdict::Proven : Verdict::Failed;
            return out;
        }
        if (a.seg == b.seg && count(a.seg) > 4 && m_prep->hasPower[a.seg]) {
            // One piece of a polynomial above cubic (its halves, in certifyPieces, if this is
            // not enough to show the projection rising).
            const std::size_t s = a.seg;
            const double len = std::sqrt(dd);
            const double enough = (m_certify - m_prep->formError[s]) * len;
            const double f = hermitePieceCertificate(d, len, b.u - a.u, 0.0, 0.0, a.d1, a.d2, thirdAt(s, a.u), b.d1,
                                                     b.d2, thirdAt(s, b.u), m_ends[s - m_begin].higher, enough);
            if (!(f >= 0.0)) return certifyPieces(a, b, d, dd);
            out.f = f;
            out.dd = dd;
            out.formError = m_prep->formError[s];
            out.verdict = out.below(m_certify) ? Verdict::Proven : Verdict::Failed;
            return out;
        }
        if (b.seg == a.seg + 1 && a.u < 1.0 && b.u > 0.0 && isCubic(a.seg) && isCubic(b.seg))
            return certifyJoint(a, b, d, dd);
        return certifyPieces(a, b, d, dd);
    }

    bool isCubic(std::size_t s) const { return count(s) == 4 && m_prep->hasPower[s]; }

    // certifyPieces for the common chord across one joint of two cubics, in squares where it can
    // be: polynomialPieceCertificate on each side, whose projection test q > du^2 / 8 |d| |p'''|
    // is q^2 > (du^2 / 8 |p'''|)^2 |d|^2 here (cubics have no fourth derivative).
    Certificate certifyJoint(const Vertex& a, const Vertex& b, Vec2 d, double dd) {
        Certificate out;
        const SegmentEnds& ea = m_ends[a.seg - m_begin];
        const SegmentEnds& eb = m_ends[b.seg - m_begin];
        auto piece = [&](double du, double fa, double fb, Vec2 d1a, Vec2 d2a, Vec2 d1b, Vec2 d2b, double third,
                         double enough2) {
            const double du2 = du * du;
            const double q = std::min(glm::dot(d, d1a), glm::dot(d, d1b)), rise = du2 * 0.125 * third;
            if (!(q > 0.0) || !(q * q > rise * rise * dd)) return -1.0;
            const double arcA = du2 * cross(d, d2a), arcB = du2 * cross(d, d2b);
            const double P = std::abs(fa), Q = std::abs(fb);
            const double quick = std::max(P, Q) + arcBoundFromEnds(arcA, arcB);
            if (quick * quick <= enough2) return quick;
            return std::min(quick, concaveArcMax(P, Q, std::abs(arcA), std::abs(arcB)));
        };
        const double formError = std::max(m_prep->formError[a.seg], m_prep->formError[b.seg]);
        const double room = m_certify - formError;
        const double enough2 = room > 0.0 ? room * room * dd : -1.0;
        const double fJoint = cross(d, ea.pEnd - a.p), fStart = cross(d, eb.pStart - a.p);
        const double f1 = piece(1.0 - a.u, 0.0, fJoint, a.d1, a.d2, ea.d1End, ea.d2End, ea.bounds.third, enough2);
        if (f1 < 0.0) return out;
        const double f2 = piece(b.u, fStart, 0.0, eb.d1Start, eb.d2Start, b.d1, b.d2, eb.bounds.third, enough2);
        if (f2 < 0.0) return out;
        out.f = std::max(f1, f2), out.dd = dd, out.formError = formError;
        out.verdict = out.below(m_certify) ? Verdict::Proven : Verdict::Failed;
        return out;
    }

    // The certificate piece by piece (any chord certify's common case does not cover).
    Certificate certifyPieces(const Vertex& a, const Vertex& b, Vec2 d, double dd) {
        Certificate out;
        const double len = std::sqrt(dd);
        // The pieces: the first and last may be partial, whole segments in between.
        std::size_t first = a.seg, last = b.seg;
        if (a.u >= 1.0 && first < last) ++first;
        if (b.u <= 0.0 && last > first) --last;
        double worst = 0.0, formError = 0.0;  // worst: |d| times the distance
        for (std::size_t s = first; s <= last; ++s) {
            const double ua = s == a.seg ? a.u : 0.0, ub = s == b.seg ? b.u : 1.0;
            if (!(ub > ua)) return out;
            // |d| times the distance from the chord's line at the piece's ends: 0 at the
            // chord's own ends, from the segment's end controls at joints.
            const SegmentEnds& ends = m_ends[s - m_begin];
            const double fa = s == a.seg ? 0.0 : cross(d, ends.pStart - a.p);
            const double fb = s == b.seg ? 0.0 : cross(d, ends.pEnd - a.p);
            double f;
            if (m_prep->hasPower[s]) {
                const Vec2 d1a = s == a.seg ? a.d1 : ends.d1Start, d2a = s == a.seg ? a.d2 : ends.d2Start;
                const Vec2 d1b = s == b.seg ? b.d1 : ends.d1End, d2b = s == b.seg ? b.d2 : ends.d2End;
                const double enough = (m_certify - m_prep->formError[s]) * len;
                if (count(s) <= 4) {
                    f = polynomialPieceCertificate(d, len, ub - ua, fa, fb, d1a, d2a, d1b, d2b, ends.bounds, enough);
                } else {
                    const Vec2 d3a = s == a.seg ? thirdAt(s, a.u) : ends.d3Start;
                    const Vec2 d3b = s == b.seg ? thirdAt(s, b.u) : ends.d3End;
                    f = hermitePieceCertificate(d, len, ub - ua, fa, fb, d1a, d2a, d3a, d1b, d2b, d3b, ends.higher,
                                                enough);
                    if (f < 0.0) {
                        // Long pieces (where the curve is nearly straight) can leave the
                        // projection unproven: the two halves, about the vertex at the middle,
                        // have remainders 16 and 64 times smaller.
                        const Vertex m = make(s, 0.5 * (ua + ub));
                        const double fm = cross(d, m.p - a.p), half = 0.5 * (ub - ua);
                        const Vec2 d3m = thirdAt(s, 0.5 * (ua + ub));
                        const double f1 = hermitePieceCertificate(d, len, half, fa, fm, d1a, d2a, d3a, m.d1, m.d2, d3m,
                                                                  ends.higher, enough);
                        const double f2 = hermitePieceCertificate(d, len, half, fm, fb, m.d1, m.d2, d3m, d1b, d2b, d3b,
                                                                  ends.higher, enough);
                        if (f1 >= 0.0 && f2 >= 0.0) f = f >= 0.0 ? std::min(f, std::max(f1, f2)) : std::max(f1, f2);
                    }
                }
            } else if (m_prep->hasClosed[s] && count(s) == 3) {
                f = conicCertificate(m_prep->closed[s].h, a.p, d, ua, ub, fa, fb);
            } else {
                return out;
            }
            if (f < 0.0) return out;
            worst = std::max(worst, f);
            formError = std::max(formError, m_prep->formError[s]);
        }
        out.f = worst, out.dd = dd, out.formError = formError;
        out.verdict = out.bound() <= m_certify ? Verdict::Proven : Verdict::Failed;
        return out;
    }

    // A chord's length rescaled by its certified bound for the next try: the bound grows like
    // length^2, aimed at kAim of the target; growing at most 2x, shrinking 0.25x to 0.97x.
    static double rescaled(double len, double bound, double target, bool growing) {
        const double ratio = bound > 0.0 ? std::sqrt(kAim * target / bound) : 2.0;
        return len * (growing ? std::min(ratio, 2.0) : std::clamp(ratio, 0.25, 0.97));
    }

    // The chord a -> b was placed too long (cert Failed) or far inside the target (Proven, bound
    // below kStretch): the end that the certificate's bound suggests, certified, into v. At most
    // kRescales tries; false when none is proven (or nothing better than b is).
    bool rescale(const Vertex& a, const Vertex& b, const Vertex& last, Certificate cert, Vertex& v) {
        const double target = m_eps * m_options.placementFraction;
        const double room = distance(a, last);
        const bool growing = cert.verdict == Verdict::Proven;
        double len = distance(a, b);
        for (int it = 0; it < kRescales; ++it) {
            len = rescaled(len, cert.bound(), target, growing);
            if (len >= room) {
                if (!growing) return false;
                len = room;
            }
            const Vertex trial = len >= room ? last : advance(a, len);
            cert = certify(a, trial);
            if (cert.verdict == Verdict::Proven) {
                v = trial;
                return true;
            }
            if (cert.verdict == Verdict::Unknown || growing) return false;
        }
        return false;
    }

    static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

    enum class Kind { Cubic, Conic, Polynomial, Other };
    Kind kind(std::size_t s) const {
        const std::size_t n = count(s);
        if (m_prep->hasPower[s]) return n <= 4 ? Kind::Cubic : Kind::Polynomial;
        if (m_prep->hasClosed[s]) return Kind::Conic;
        return Kind::Other;
    }

    const Vec3* ctrl(std::size_t s) const { return m_prep->ctrl.data() + m_prep->first[s]; }
    std::size_t count(std::size_t s) const { return m_prep->first[s + 1] - m_prep->first[s]; }

    // Length of the parameter stretch a -> b, counting a whole segment as 1.
    static double distance(const Vertex& a, const Vertex& b) {
        return static_cast<double>(b.seg - a.seg) + (b.u - a.u);
    }

    Vertex make(std::size_t s, double u) {
        Vertex v;
        v.seg = s;
        v.u = u;
        // Polynomials by Horner on their power form (no division: the next trial waits for it),
        // with the two derivatives the certificate needs.
        if (m_prep->hasPower[s]) {
            const Vec2* c = m_prep->power.data() + m_prep->first[s];
            if (count(s) == 4) {
                v.p = ((c[3] * u + c[2]) * u + c[1]) * u + c[0];
                v.d1 = (3.0 * c[3] * u + 2.0 * c[2]) * u + c[1];
                v.d2 = 6.0 * c[3] * u + 2.0 * c[2];
            } else {
                Vec2 p(0.0), d1(0.0), d2(0.0);
                for (std::size_t k = count(s); k-- > 0;) d2 = d2 * u + 2.0 * d1, d1 = d1 * u + p, p = p * u + c[k];
                v.p = p, v.d1 = d1, v.d2 = d2;
            }
            // The segment's ends exactly, so that consecutive segments meet.
            if (u == 0.0) v.p = project(ctrl(s)[0]);
            if (u == 1.0) v.p = project(ctrl(s)[count(s) - 1]);
        } else {
            v.p = pointOf(*m_prep, s, u, m_scratch.data());
        }
        return v;
    }

    // p''' at u of polynomial segment s above cubic, by Horner on its power form (only the
    // certificate above cubics needs it, so vertices do not carry it).
    Vec2 thirdAt(std::size_t s, double u) const {
        const Vec2* t = m_third.data() + m_prep->first[s];
        Vec2 d3(0.0);
        for (std::size_t k = count(s); k-- > 3;) d3 = d3 * u + t[k];
        return d3;
    }

    // The vertex `len` on from `from` (in the units of distance()), at most the run's end.
    Vertex advance(const Vertex& from, double len) {
        std::size_t s = from.seg;
        double u = from.u + len;
        while (u > 1.0 && s + 1 < m_end) u -= 1.0, ++s;
        return make(s, std::min(u, 1.0));
    }

    Vertex middle(const Vertex& a, const Vertex& b) { return advance(a, 0.5 * distance(a, b)); }

    // The local power coefficients of segment s from u0 over delta (see flatten_chord.h): from
    // the Taylor shift at the chord's start (kept while the start stays), or the segment's own
    // power form when u0 = 0.
    template <class T>
    const T* taylorAt(std::size_t s, double u0, const T* power, std::size_t n, T* cache) {
        if (u0 == 0.0) return power;
        if (m_taylorSeg != s || m_taylorU != u0) {
            std::copy(power, power + n, cache);
            taylorShift(cache, n, u0);
            m_taylorSeg = s, m_taylorU = u0;
        }
        return cache;
    }

    template <class T>
    static void scaled(const T* t, std::size_t n, double delta, T* e) {
        double f = 1.0;
        for (std::size_t k = 0; k < n; ++k, f *= delta) e[k] = t[k] * f;
    }

    // The deviation of the piece [ua, ub] of segment s from the chord, with the proof's bound
    // (formError included) where the piece has a closed form or a power form.
    // exact: cubics by their exact form rather than sampled (the proof's second try).
    void piece(std::size_t s, double ua, double ub, const Chord& c, int intervals, ChordDeviation& out,
               bool exact = false) {
        const std::size_t n = count(s);
        const double delta = ub - ua;
        PieceDeviation pd;
        switch (kind(s)) {
        case Kind::Cubic: {
            Vec2 e[4]{Vec2(0.0), Vec2(0.0), Vec2(0.0), Vec2(0.0)};
            scaled(taylorAt(s, ua, m_prep->power.data() + m_prep->first[s], n, m_taylor2), n, delta, e);
            pd = exact ? cubicPieceDeviation(e, c) : cubicPieceSampled(e, c);
            break;
        }
        case Kind::Conic: {
            Vec3 e[3]{Vec3(0.0), Vec3(0.0), Vec3(0.0)};
            scaled(taylorAt(s, ua, m_prep->closed[s].h, 3, m_taylor3), 3, delta, e);
            pd = conicPieceDeviation(e, c);
            break;
        }
        case Kind::Polynomial: {
            Vec2 e[kMaxPowerDegree + 1];
            scaled(taylorAt(s, ua, m_prep->power.data() + m_prep->first[s], n, m_taylor2), n, delta, e);
            pd = polynomialPieceDeviation(e, n, c, intervals);
            break;
        }
        case Kind::Other: {
            // Rational of degree >= 3: a few samples to go by; the subdivision proof decides.
            constexpr int kSamples = 7;
            double worst = 0.0;
            for (int j = 1; j <= kSamples; ++j) {
                const Vec2 q = pointOf(*m_prep, s, ua + delta * j / (kSamples + 1.0), m_scratch.data());
                worst = std::max(worst, distanceToSegment(q, c.a, c.a + c.d));
            }
            out.estimate = std::max(out.estimate, worst);
            out.proven = false;
            return;
        }
        }
        out.estimate = std::max(out.estimate, pd.line + pd.overshoot);
        out.bound = std::max(out.bound, pd.lineBound + pd.overshoot + m_prep->formError[s]);
    }

    // Calls fn(s, ua, ub) for each segment piece [ua, ub] of the chord a -> b.
    template <class Fn>
    static bool forEachPiece(const Vertex& a, const Vertex& b, Fn fn) {
        for (std::size_t s = a.seg; s <= b.seg; ++s) {
            const double ua = s == a.seg ? a.u : 0.0;
            const double ub = s == b.seg ? b.u : 1.0;
            if (ub > ua && !fn(s, ua, ub)) return false;
        }
        return true;
    }

    bool cubicsOnly(std::size_t from, std::size_t to) const {
        for (std::size_t s = from; s <= to; ++s)
            if (count(s) != 4 || !m_prep->hasPower[s]) return false;
        return true;
    }

    ChordDeviation deviation(const Vertex& a, const Vertex& b, int intervals) {
        ChordDeviation out;
        if (a.p == b.p) {
            // A chord of no length (a closed loop, a constant piece): only the subdivision proof
            // measures the distance to a point. Place it by the largest control distance.
            forEachPiece(a, b, [&](std::size_t s, double, double) {
                for (std::size_t i = 0; i < count(s); ++i)
                    out.estimate = std::max(out.estimate, glm::length(project(ctrl(s)[i]) - a.p));
                return true;
            });
            out.proven = false;
            return out;
        }
        const Chord c(a.p, b.p);
        if (cubicsOnly(a.seg, b.seg)) {
            // The common case inline: pieces of cubics (of a B-spline, say).
            forEachPiece(a, b, [&](std::size_t s, double ua, double ub) {
                const Vec2* t = taylorAt(s, ua, m_prep->power.data() + m_prep->first[s], 4, m_taylor2);
                const double delta = ub - ua;
                const Vec2 e[4] = {t[0], t[1] * delta, t[2] * (delta * delta), t[3] * (delta * delta * delta)};
                const PieceDeviation pd = cubicPieceSampled(e, c);
                out.estimate = std::max(out.estimate, pd.line + pd.overshoot);
                out.bound = std::max(out.bound, pd.lineBound + pd.overshoot + m_prep->formError[s]);
                return true;
            });
            return out;
        }
        forEachPiece(a, b, [&](std::size_t s, double ua, double ub) {
            piece(s, ua, ub, c, intervals, out);
            return true;
        });
        return out;
    }

    // The greedy step: from `from`, the farthest vertex whose chord's deviation stays within
    // target. `len` comes in as the first guess (the last chord's length, rescaled by how much of
    // the target it used) and goes out as the guess for the next chord. Each further guess
    // rescales the length by the deviation found, as deviation grows like length^2 on arcs
    // (length^3 across inflections), kept inside the bracket of lengths known to pass and fail.
    Vertex reach(const Vertex& from, const Vertex& last, double target, double& len, ChordDeviation& dev) {
        const double room = distance(from, last);
        const double aim = 0.975 * target;
        double pass = 0.0, fail = std::numeric_limits<double>::infinity();
        Vertex best = from;
        bool found = false;
        double l = std::min(len, room);
        double prevLen = 0.0, prevE = 0.0;
        for (int it = 0; it < 8; ++it) {
            const bool toEnd = l >= room;
            if (toEnd) l = room;
            const Vertex v = toEnd ? last : advance(from, l);
            const ChordDeviation d = deviation(from, v, kSearchIntervals);
            const double e = d.estimate;
            if (e <= target) {
                pass = l, best = v, dev = d, found = true;
                if (toEnd || e >= kAccept * target) break;
            } else {
                fail = l;
            }
            // The growth exponent is fitted to the last two trials once there are two, else
            // assumed: 2 when shrinking, 3 (cautious) when growing.
            double next = 4.0 * l;
            if (e > 0.0) {
                double power = e > target ? 2.0 : 3.0;
                if (prevLen > 0.0 && prevE > 0.0 && prevLen != l) {
                    const double fitted = std::log(e / prevE) / std::log(l / prevLen);
                    if (std::isfinite(fitted)) power = std::clamp(fitted, 1.5, 4.0);
                }
                next = power == 2.0 ? l * std::sqrt(aim / e) : l * std::pow(aim / e, 1.0 / power);
            }
            prevLen = l, prevE = e;
            next = std::min(next, 4.0 * l);
            if (!(next > pass && next < fail)) next = std::isfinite(fail) ? 0.5 * (pass + fail) : 2.0 * l;
            l = next;
        }
        if (found) {
            // A chord that landed in the window keeps its length for the next one: then the next
            // chord does not wait for this one's deviation, and the processor overlaps the two.
            if (dev.estimate < kAccept * target)
                len = dev.estimate > 0.0 ? pass * std::clamp(std::sqrt(aim / dev.estimate), 0.5, 2.0) : 2.0 * pass;
            else
                len = pass;
            return best;
        }
        // Nothing passed: shrink until something does (the proof and split below still decide).
        for (int it = 0; it < 60 && l > 0.0; ++it) {
            l *= 0.5;
            const Vertex v = advance(from, l);
            dev = deviation(from, v, kSearchIntervals);
            if (dev.estimate <= target || it == 59) {
                len = l;
                return v;
            }
        }
        dev = deviation(from, last, kSearchIntervals);
        return last;
    }

    // Proves the chord a -> b within eps (certify) with its deviation measured at placement:
    // the closed forms' bound, else the sampled pieces' bound at more samples, else the
    // subdivision proof, piece by piece.
    bool chordOk(const Vertex& a, const Vertex& b, const ChordDeviation& dev) {
        if (dev.proven && dev.bound <= m_certify) return true;
        // Below ~1e-13 of a segment's parameter there is nothing left to split.
        if (distance(a, b) < 1e-13 * (1.0 + static_cast<double>(b.seg))) return true;
        const bool point = a.p == b.p;
        const Chord c(a.p, point ? a.p + Vec2(1.0, 0.0) : b.p);  // (unused for a point)
        return forEachPiece(a, b, [&](std::size_t s, double ua, double ub) {
            if (!point && kind(s) != Kind::Other) {
                ChordDeviation one;
                piece(s, ua, ub, c, kind(s) == Kind::Polynomial ? kProofIntervals : kSearchIntervals, one, true);
                if (one.bound <= m_certify) return true;
            }
            return subArcWithin(ctrl(s), count(s), ua, ub, a.p, b.p, m_certify, m_work);
        });
    }

    bool chordOk(const Vertex& a, const Vertex& b) { return chordOk(a, b, deviation(a, b, kSearchIntervals)); }

    void append(const Vertex& v, Polyline& out) {
        out.points.push_back(v.p);
        out.params.push_back(m_prep->t0[v.seg] + v.u * (m_prep->t1[v.seg] - m_prep->t0[v.seg]));
    }

    const Prepared* m_prep = nullptr;
    double m_eps = 1.0;
    double m_certify = 1.0;
    double m_aim8 = 8.0;  // 8 times the deviation a chord is placed for (reachOf)
    float m_sqrtAim8 = 2.828427f;
    FlattenOptions m_options;
    std::size_t m_begin = 0, m_end = 0;  // the run's segments
    std::vector<SegmentEnds> m_ends;  // per segment of the run
    std::vector<Vec2> m_third;         // p''' power coefficients above cubics, laid out as power
    double m_chords = 0.0;
    // polynomialBlocks is tried: false after a try took fewer than four chords, until the
    // general loop's estimate places a chord inside the window at its first try.
    bool m_blockReady = true;
    // The Taylor shift of segment m_taylorSeg at m_taylorU (the current chord's start).
    std::size_t m_taylorSeg = kNone;
    double m_taylorU = 0.0;
    Vec2 m_taylor2[kMaxPowerDegree + 1];
    Vec3 m_taylor3[3];
    std::vector<Vec3> m_scratch;
    std::vector<Vec3> m_work;
    std::vector<Vertex> m_pending;
};

void splitRuns(const Prepared& p, std::vector<Run>& runs) {
    runs.clear();
    const std::size_t count = p.t0.size();
    std::size_t begin = 0;
    for (std::size_t s = 1; s <= count; ++s) {
        if (s < count) {
            const Vec3* prev = p.ctrl.data() + p.first[s - 1];
            const std::size_t np = p.first[s] - p.first[s - 1];
            const Vec3* next = p.ctrl.data() + p.first[s];
            const std::size_t nn = p.first[s + 1] - p.first[s];
            const Vec2 end = project(prev[np - 1]), start = project(next[0]);
            const Vec2 gap = end - start;
            const double reach = 1e-12 * (1.0 + p.scale);
            const bool jump = glm::dot(gap, gap) > reach * reach;
            const Vec2 ta = segmentEndTangent(prev, np), tb = segmentStartTangent(next, nn);
            const double la2 = glm::dot(ta, ta), lb2 = glm::dot(tb, tb), turn = cross(ta, tb);
            // A G1 joint: same direction up to rounding (|ta x tb| <= 1e-10 |ta| |tb|, in
            // squares). Anything else is a corner and gets a vertex.
            const bool smooth = la2 > 0.0 && lb2 > 0.0 && glm::dot(ta, tb) > 0.0 && turn * turn <= 1e-20 * la2 * lb2;
            if (smooth && !jump) continue;
            runs.push_back({begin, s, false});
            runs.back().jumpAfter = jump;
            begin = s;
            continue;
        }
        runs.push_back({begin, s, false});
    }
}

Flattener::Flattener() : m_runs(std::make_unique<RunFlattener>()) {}
Flattener::~Flattener() = default;
Flattener::Flattener(Flattener&&) noexcept = default;
Flattener& Flattener::operator=(Flattener&&) noexcept = default;

Status Flattener::flatten(std::span<const BezierSegment> segments, double tolerance, FlattenOptions options,
                          Polyline& out) {
    out.points.clear();
    out.params.clear();
    out.jumps.clear();
    if (Status ok = prepareInto(segments, m_prep, false); !ok) return ok;
    if (m_prep.t0.empty()) return Ok{};
    if (Status ok = checkTolerance(tolerance, m_prep.scale); !ok) return ok;
    computeFormErrors(m_prep);
    m_runs->reset(m_prep, tolerance, options);
    splitRuns(m_prep, m_runList);
    bool jumpBefore = false;
    for (const Run& r : m_runList) {
        // Consecutive runs share their joint vertex unless the curve jumps there.
        const bool withFirst = out.points.empty() || jumpBefore;
        if (!out.points.empty() && jumpBefore) out.jumps.push_back(out.points.size() - 1);
        if (Status ok = m_runs->run(r.begin, r.end, withFirst, out); !ok) return ok;
        jumpBefore = r.jumpAfter;
    }
    return Ok{};
}

}  // namespace flat

Result<Polyline> flatten(std::span<const BezierSegment> segments, double tolerance, FlattenOptions options) {
    // Working memory kept per thread: a renderer flattens many small curves, and a dozen
    // allocations per call would cost it more than flattening them. Released after big curves.
    // The polyline grows in a buffer kept there too; the result gets one exact allocation.
    thread_local flat::Flattener flattener;
    thread_local Polyline buffer;
    const Status ok = flattener.flatten(segments, tolerance, options, buffer);
    Polyline out;
    if (ok) {
        out.points.assign(buffer.points.begin(), buffer.points.end());
        out.params.assign(buffer.params.begin(), buffer.params.end());
        out.jumps.assign(buffer.jumps.begin(), buffer.jumps.end());
    }
    if (segments.size() > 4096 || buffer.points.capacity() > (1u << 16)) flattener = flat::Flattener(), buffer = Polyline();
    if (!ok) return ok.error();
    return out;
}

Result<Polyline> flatten(const Curve& curve, double tolerance, FlattenOptions options) {
    const std::vector<BezierSegment> segments = curve.bezierSegments();
    return flatten(std::span<const BezierSegment>(segments), tolerance, options);
}

double sqrtCurvatureIntegral(const BezierSegment& segment) {
    Result<flat::Prepared> prep = flat::prepare(std::span<const BezierSegment>(&segment, 1));
    if (!prep) return 0.0;
    std::vector<Vec3> scratch(prep->maxControls + 1);
    const Vec3* h = prep->ctrl.data();
    const std::size_t n = prep->ctrl.size();
    // A coarse pass sets the scale for the accurate one.
    const double rough = flat::integrateDensity(h, n, 1e-3, scratch.data(), false);
    if (!(rough > 0.0)) return 0.0;
    return flat::integrateDensity(h, n, 1e-10 * rough, scratch.data(), true);
}

double optimalSegmentCount(std::span<const BezierSegment> segments, double tolerance) {
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return 0.0;
    double total = 0.0;
    for (const BezierSegment& s : segments) total += sqrtCurvatureIntegral(s);
    return total / std::sqrt(8.0 * tolerance);
}

// ---------------------------------------------------------------------------------------------
// Measurement against dense samples.

namespace {

struct Sample {
    double t;
    std::size_t seg;
    double u;
    Vec2 p;
};

// The distance from x to the segment's arc over u in [lo, hi], by Newton's method on
// (s(u) - x) . s'(u) = 0 from the middle, clamped to the interval; every iterate is a curve
// point, so the smallest distance seen bounds the true one from above.
double nearestOn(const BezierSegment& s, double lo, double hi, Vec2 x) {
    const double dt = s.t1 - s.t0;
    double best = std::min(glm::length(evaluate(s, lo) - x), glm::length(evaluate(s, hi) - x));
    double u = 0.5 * (lo + hi);
    for (int it = 0; it < 6; ++it) {
        const Vec2 r = evaluate(s, u) - x;
        best = std::min(best, glm::length(r));
        // Derivatives in u: d/du = dt d/dt.
        const Vec2 d1 = derivative(s, u, 1) * dt, d2 = derivative(s, u, 2) * (dt * dt);
        const double g = glm::dot(r, d1), dg = glm::dot(d1, d1) + glm::dot(r, d2);
        if (!(dg > 0.0)) break;
        const double next = std::clamp(u - g / dg, lo, hi);
        if (next == u) break;
        u = next;
    }
    return std::min(best, glm::length(evaluate(s, u) - x));
}

}  // namespace

Deviation measureDeviation(std::span<const BezierSegment> segments, const Polyline& poly, std::size_t samples) {
    Deviation dev;
    if (segments.empty() || poly.points.size() < 2) return dev;
    double totalT = 0.0;
    for (const BezierSegment& s : segments) totalT += s.t1 - s.t0;
    std::vector<Sample> dense;
    dense.reserve(samples + 9 * segments.size());
    for (std::size_t k = 0; k < segments.size(); ++k) {
        const BezierSegment& s = segments[k];
        const double share = totalT > 0.0 ? (s.t1 - s.t0) / totalT : 1.0 / static_cast<double>(segments.size());
        const std::size_t m = std::max<std::size_t>(8, static_cast<std::size_t>(std::ceil(share * static_cast<double>(samples))));
        for (std::size_t j = 0; j <= m; ++j) {
            const double u = static_cast<double>(j) / static_cast<double>(m);
            dense.push_back({s.t0 + u * (s.t1 - s.t0), k, u, evaluate(s, u)});
        }
    }
    std::vector<bool> isJump(poly.points.size(), false);
    for (std::size_t j : poly.jumps)
        if (j < isJump.size()) isJump[j] = true;
    const std::size_t chords = poly.points.size() - 1;

    // Curve to polyline: each sample against the chords whose parameter range holds it.
    for (const Sample& s : dense) {
        auto lo = std::lower_bound(poly.params.begin(), poly.params.end(), s.t);
        auto hi = std::upper_bound(poly.params.begin(), poly.params.end(), s.t);
        std::size_t first = lo == poly.params.begin() ? 0 : static_cast<std::size_t>(lo - poly.params.begin()) - 1;
        std::size_t last = std::min(static_cast<std::size_t>(hi - poly.params.begin()), chords - 1);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t c = first; c <= last && c < chords; ++c) {
            if (isJump[c]) continue;
            if (poly.params[c] > s.t || poly.params[c + 1] < s.t) continue;
            best = std::min(best, flat::distanceToSegment(s.p, poly.points[c], poly.points[c + 1]));
        }
        if (std::isfinite(best)) dev.curveToPolyline = std::max(dev.curveToPolyline, best);
        else dev.curveToPolyline = std::numeric_limits<double>::infinity();  // not covered at all
    }

    // Polyline to curve: points along each chord against that chord's sub-arc.
    struct Candidate {
        double coarse;  // distance to the nearest dense sample
        Vec2 x;
        std::size_t sample, chord;
    };
    std::vector<Candidate> candidates;
    std::vector<std::pair<double, std::size_t>> byProjection;
    for (std::size_t c = 0; c < chords; ++c) {
        if (isJump[c]) continue;
        const Vec2 a = poly.points[c], b = poly.points[c + 1];
        const double ta = poly.params[c], tb = poly.params[c + 1];
        auto first = std::lower_bound(dense.begin(), dense.end(), ta, [](const Sample& s, double t) { return s.t < t; });
        auto last = std::upper_bound(dense.begin(), dense.end(), tb, [](double t, const Sample& s) { return t < s.t; });
        const std::size_t fi = static_cast<std::size_t>(first - dense.begin());
        const std::size_t li = static_cast<std::size_t>(last - dense.begin());
        if (fi >= li) {
            // A chord shorter than the sample spacing: search its sub-arc directly.
            const std::size_t k = static_cast<std::size_t>(
                std::upper_bound(dense.begin(), dense.end(), ta, [](double t, const Sample& s) { return t < s.t; }) -
                dense.begin());
            const std::size_t segIdx = dense[std::min(k, dense.size() - 1)].seg;
            const BezierSegment& seg = segments[segIdx];
            const double ua = std::clamp(seg.localU(ta), 0.0, 1.0), ub = std::clamp(seg.localU(tb), 0.0, 1.0);
            for (int j = 0; j <= 8 && ub > ua; ++j)
                dev.polylineToCurve = std::max(dev.polylineToCurve, nearestOn(seg, ua, ub, a + (j / 8.0) * (b - a)));
            continue;
        }
        const Vec2 v = b - a;
        const double len = glm::length(v);
        byProjection.clear();
        for (std::size_t i = fi; i < li; ++i)
            byProjection.push_back({len > 0.0 ? glm::dot(dense[i].p - a, v) / len : 0.0, i});
        std::sort(byProjection.begin(), byProjection.end());
        const double share = totalT > 0.0 ? (tb - ta) / totalT : 0.0;
        const std::size_t m = std::max<std::size_t>(8, static_cast<std::size_t>(std::ceil(share * static_cast<double>(samples))));
        for (std::size_t j = 0; j <= m; ++j) {
            const double lambda = static_cast<double>(j) / static_cast<double>(m);
            const Vec2 x = a + lambda * v;
            // Nearest sample: scan outwards in projection order while the projection gap alone
            // is below the best distance so far.
            const double px = lambda * len;
            auto it = std::lower_bound(byProjection.begin(), byProjection.end(), std::make_pair(px, std::size_t{0}));
            double best = std::numeric_limits<double>::infinity();
            std::size_t bestIdx = fi;
            for (auto r = it; r != byProjection.end() && r->first - px < best; ++r) {
                const double d = glm::length(dense[r->second].p - x);
                if (d < best) best = d, bestIdx = r->second;
            }
            for (auto l = it; l != byProjection.begin();) {
                --l;
                if (px - l->first >= best) break;
                const double d = glm::length(dense[l->second].p - x);
                if (d < best) best = d, bestIdx = l->second;
            }
            candidates.push_back({best, x, bestIdx, c});
        }
    }
    // The sampled distance bounds the true one from above, so refining can only lower it: refine
    // the largest first and stop once no coarse distance could raise the maximum any more.
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& l, const Candidate& r) { return l.coarse > r.coarse; });
    for (const Candidate& cand : candidates) {
        if (cand.coarse <= dev.polylineToCurve) break;
        double best = cand.coarse;
        const double ta = poly.params[cand.chord], tb = poly.params[cand.chord + 1];
        // Refine on the sample intervals either side (within one segment each), clipped to the
        // chord's own parameter range.
        const Sample& s = dense[cand.sample];
        const BezierSegment& seg = segments[s.seg];
        const double ua = seg.localU(std::max(ta, seg.t0)), ub = seg.localU(std::min(tb, seg.t1));
        if (cand.sample > 0 && dense[cand.sample - 1].seg == s.seg) {
            const double lo = std::max(dense[cand.sample - 1].u, ua);
            if (lo < s.u) best = std::min(best, nearestOn(seg, lo, s.u, cand.x));
        }
        if (cand.sample + 1 < dense.size() && dense[cand.sample + 1].seg == s.seg) {
            const double hi = std::min(dense[cand.sample + 1].u, ub);
            if (hi > s.u) best = std::min(best, nearestOn(seg, s.u, hi, cand.x));
        }
        dev.polylineToCurve = std::max(dev.polylineToCurve, best);
    }
    return dev;
}

}  // namespace curvedit::core
