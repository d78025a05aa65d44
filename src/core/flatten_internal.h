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
/// Proofs use eps times this, so that rounding in a later evaluation cannot tip a proven 1.0 over.
inline constexpr double kCertifyFraction = 1.0 - 1e-9;

/// Validated segments, their homogeneous controls (w x, w y, w) back to back.
struct Prepared {
    std::vector<Vec3> ctrl;
    std::vector<std::size_t> first;  ///< segment s owns ctrl[first[s] .. first[s+1])
    std::vector<double> t0, t1;      ///< parameter interval of each segment
    double scale = 0.0;              ///< largest |coordinate| of any control
    std::size_t maxControls = 0;     ///< most controls of one segment (degree + 1)
};

/// Checks finiteness, weights > 0 and intervals; returns the homogeneous form.
Result<Prepared> prepare(std::span<const BezierSegment> segments);
/// The same into an existing Prepared, reusing its memory.
Status prepareInto(std::span<const BezierSegment> segments, Prepared& p);
/// eps finite, > 0 and >= 1e-9 * scale.
Status checkTolerance(double tolerance, double scale);

inline Vec2 project(Vec3 h) { return Vec2(h.x, h.y) / h.z; }

/// Homogeneous point at u in [0,1] (end controls returned exactly at 0 and 1). scratch: n values.
Vec3 pointAt(const Vec3* h, std::size_t n, double u, Vec3* scratch);

/// Homogeneous point and first two u-derivatives at u.
struct Jet {
    Vec3 h{0.0}, d1{0.0}, d2{0.0};
};
Jet jetAt(const Vec3* h, std::size_t n, double u, Vec3* scratch);

/// sqrt(|kappa|) ds/du at a jet (units sqrt(document units) per unit u); 0 at a cusp.
double sqrtCurvatureDensity(const Jet& j);

/// Adaptive Simpson of the density over u in [0,1], to absolute accuracy ~tol. When us/is are
/// given, appends table entries (u, start + integral up to u) in increasing u (u = 0 excluded).
/// richardson: extrapolate for accuracy (no table then). Returns the integral.
double integrateDensity(const Vec3* h, std::size_t n, double tol, Vec3* scratch, std::vector<double>* us,
                        std::vector<double>* is, double start, bool richardson);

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

/// A maximal G1 stretch of segments [begin, end); jumpAfter: the curve jumps at its end.
struct Run {
    std::size_t begin = 0, end = 0;
    bool jumpAfter = false;
};
std::vector<Run> splitRuns(const Prepared& p);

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
    Polyline m_run;
    std::unique_ptr<RunFlattener> m_runs;
};

}  // namespace curvedit::core::flat
