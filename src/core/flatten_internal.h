// Building blocks shared by the flatteners (adaptive, baselines, basis plots, tessellation):
// segments in homogeneous form, de Casteljau cuts, the sqrt-curvature density and the chord proof.
// Not part of the public core API.
#pragma once
#include "core/bezier_segment.h"
#include "core/flatten.h"
#include "core/result.h"
#include "core/vec.h"

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace curvedit::core::flat {

/// How deep a chord proof halves a sub-arc before calling it a failure (2^-30 of the sub-arc).
inline constexpr int kMaxProofDepth = 30;
/// Proofs use eps times this, so that rounding (here or in a later evaluation, about 1e-16 of
/// the coordinates) cannot tip a proven 1.0 over.
inline constexpr double kCertifyFraction = 1.0 - 1e-7;
/// Highest polynomial degree evaluated through its power form (error ~1e-12 of the coordinates).
inline constexpr std::size_t kMaxPowerDegree = 10;

/// A segment in homogeneous powers of u, H(u) = h[0] + h[1] u + h[2] u^2 + h[3] u^3, point
/// (H.x, H.y) / H.z, kept for polynomial segments of degree <= 3 and rational ones of degree
/// <= 2 (conics). For these, nearly every curve an editor draws, the derivative of the distance
/// to a line, N'W - NW', is at most quadratic: chord deviations have closed forms.
struct ClosedForm {
    Vec3 h[4]{Vec3(0.0), Vec3(0.0), Vec3(0.0), Vec3(0.0)};
    Vec2 at(double u) const {
        const Vec3 v = ((h[3] * u + h[2]) * u + h[1]) * u + h[0];
        return Vec2(v) / v.z;
    }
};

/// Validated segments, their homogeneous controls (w x, w y, w) back to back.
struct Prepared {
    std::vector<Vec3> ctrl;
    std::vector<ClosedForm> closed;   ///< power form of each segment (valid where hasClosed)
    /// Polynomial segments of any degree: power coefficients laid out like ctrl (segment s at
    /// first[s]), for O(degree) Horner evaluation instead of O(degree^2) de Casteljau. Unused
    /// (zero) for rational segments and above kMaxPowerDegree, where the power form is too
    /// ill-conditioned.
    std::vector<Vec2> power;
    std::vector<char> hasPower;
    std::vector<char> hasClosed;      ///< polynomial of degree 1..3 (unless left out) or rational of degree 1..2
    std::vector<std::size_t> first;  ///< segment s owns ctrl[first[s] .. first[s+1])
    std::vector<double> t0, t1;      ///< parameter interval of each segment
    /// Per segment: how far a point computed through its power form (closed or power above,
    /// Taylor-shifted) can be from the exact curve point, document units (powerFormError).
    /// Filled by computeFormErrors (only the adaptive method needs it).
    std::vector<double> formError;
    double scale = 0.0;              ///< largest |coordinate| of any control
    std::size_t maxControls = 0;     ///< most controls of one segment (degree + 1)
};

/// Checks finiteness, weights > 0 and intervals; returns the homogeneous form.
Result<Prepared> prepare(std::span<const BezierSegment> segments);
/// The same into an existing Prepared, reusing its memory. polynomialClosedForms: false leaves
/// out the closed forms of polynomial segments (hasClosed 0 there), which only pointOf reads
/// and which the adaptive method, evaluating polynomials on their power form, never needs.
Status prepareInto(std::span<const BezierSegment> segments, Prepared& p, bool polynomialClosedForms = true);
/// Fills p.formError.
void computeFormErrors(Prepared& p);
/// The smallest tolerance the proofs accept at coordinates up to `scale`: double precision
/// leaves them no room below 1e-9 of it.
inline constexpr double kProvableFraction = 1e-9;
/// eps finite, > 0 and >= kProvableFraction * scale.
Status checkTolerance(double tolerance, double scale);

/// (x, y) / w. Polynomial segments have w = 1 exactly, where the division changes nothing and
/// is the slowest instruction of the per-joint and per-segment set-up: skipped there.
inline Vec2 project(Vec3 h) { return h.z == 1.0 ? Vec2(h.x, h.y) : Vec2(h.x, h.y) / h.z; }

/// Homogeneous point at u in [0,1] (end controls returned exactly at 0 and 1). scratch: n values.
Vec3 pointAt(const Vec3* h, std::size_t n, double u, Vec3* scratch);

/// Homogeneous point and first two u-derivatives at u.
struct Jet {
    Vec3 h{0.0}, d1{0.0}, d2{0.0};
};
Jet jetAt(const Vec3* h, std::size_t n, double u, Vec3* scratch);

/// sqrt(|kappa|) ds/du at a jet (units sqrt(document units) per unit u); 0 at a cusp.
double sqrtCurvatureDensity(const Jet& j);

/// Adaptive Simpson of the density over u in [0,1], to absolute accuracy ~tol (N_opt's
/// integral). richardson: extrapolate for accuracy. Returns the integral.
double integrateDensity(const Vec3* h, std::size_t n, double tol, Vec3* scratch, bool richardson);

Vec2 segmentStartTangent(const Vec3* h, std::size_t n);
Vec2 segmentEndTangent(const Vec3* h, std::size_t n);
double distanceToSegment(Vec2 q, Vec2 a, Vec2 b);

/// In-place de Casteljau cuts: keep the part over [0, u] (keepLeft) or [u, 1] (keepRight).
void keepLeft(Vec3* h, std::size_t n, double u);
void keepRight(Vec3* h, std::size_t n, double u);

/// Proves (true) or refutes/cannot prove (false) that the sub-arc over u in [ua, ub] lies within
/// eps of the segment ab (see flatten.h, step 4). work: reused scratch.
bool subArcWithin(const Vec3* h, std::size_t n, double ua, double ub, Vec2 a, Vec2 b, double eps,
                  std::vector<Vec3>& work);

/// The point at u of prepared segment s: its end controls exactly at u = 0 and 1, else by
/// Horner on the closed or power form where there is one, else by de Casteljau (scratch: as
/// pointAt). Shared by the adaptive method and the baselines, so that they are timed alike.
/// On a Prepared made without the closed forms of polynomials (polynomialClosedForms false)
/// their power form answers, which can differ from the closed form in the last bits: callers
/// that want the baselines' points prepare for them.
Vec2 pointOf(const Prepared& p, std::size_t s, double u, Vec3* scratch);

/// A maximal G1 stretch of segments [begin, end); jumpAfter: the curve jumps at its end.
struct Run {
    std::size_t begin = 0, end = 0;
    bool jumpAfter = false;
};
/// The runs of p, into runs (cleared first).
void splitRuns(const Prepared& p, std::vector<Run>& runs);

class RunFlattener;

/// The adaptive method with its working memory kept between calls, for callers that flatten
/// many small pieces (the incremental tessellation re-flattens a few segments per drag).
class Flattener {
public:
    Flattener();
    ~Flattener();
    Flattener(Flattener&&) noexcept;
    Flattener& operator=(Flattener&&) noexcept;

    /// As core::flatten(segments, tolerance, options), into out (cleared first).
    Status flatten(std::span<const BezierSegment> segments, double tolerance, FlattenOptions options, Polyline& out);

private:
    Prepared m_prep;
    std::vector<Run> m_runList;
    std::unique_ptr<RunFlattener> m_runs;
};

}  // namespace curvedit::core::flat
