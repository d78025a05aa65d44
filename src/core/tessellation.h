// What the renderer uploads for one curve: float32 vertices (x, y, t) in one contiguous array,
// with a vertex range per segment, kept up to date incrementally while a control is dragged.
//
// Layout. Segment k owns a block of slots [first_k, first_k + capacity_k). Its polyline (the
// adaptive flattening of that segment alone, flatten.h, both end points included) fills the
// first count_k >= 2 slots; the rest of the block (at least one slot) repeats the last vertex.
// So the whole array is one valid line strip (repeated vertices draw nothing), and
// segmentRange(k) names the exact vertices of segment k for multi-draw or highlighting. Blocks
// are consecutive and in order.
//
// Gaps. Where the curve jumps from the end of segment k to a different start of segment k+1 (a
// knot of multiplicity degree+1, every knot of a degree 0 B-spline), the last slot of block k is
// a break vertex (kBreakT): the strip is not joined across the gap, as the curve is not.
//
// Incremental update. moveControl(i) moves the control (Curve::moveControl, O(1)), re-extracts
// and re-flattens only Curve::supportSegments(i) (at most degree+1 segments for B-splines) and
// rewrites only their blocks. A block whose new count fits its capacity changes in place; one
// that outgrows it gets a larger capacity (its new count plus a quarter, at least 4 slots of
// slack) and the tail of the array is shifted: the only O(n) step, and rare, because a block's
// slack absorbs the count changes of a drag. lastChange() tells the renderer which slots to
// re-upload.
//
// Origin. Vertices are stored relative to a document point chosen at make() (the renderer adds
// it back in double): float32 resolves coordinates near the origin finely, so a small curve far
// from (0, 0) keeps every digit its size needs when the origin is put near it.
//
// Tolerance. Vertices are computed in double and proven within eps there; rounding to float32
// moves a vertex by up to |coordinate - origin| 2^-24 per axis. That rounding is taken out of
// the budget: each segment is flattened to eps - sqrt(2) 2^-24 max|control - origin|, so the
// uploaded polyline keeps eps too. If that leaves less than half of eps (controls beyond ~2.9e6
// eps of the origin), the tolerance is refused.
//
// The t of a vertex is the float32 of the curve parameter (exact to 2^-24 relative).
#pragma once
#include "core/curve.h"
#include "core/flatten.h"
#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace curvedit::core {

/// One vertex as uploaded: position in document units (relative to an origin the uploader
/// names; TessellatedCurve::origin) and the curve parameter.
struct TessVertex {
    float x = 0.0f;
    float y = 0.0f;
    float t = 0.0f;
    bool operator==(const TessVertex&) const = default;
};
static_assert(sizeof(TessVertex) == 12, "three packed floats, the renderer's vertex layout");

/// The t of a break vertex: it ends one polyline of the strip and the next starts after it (its
/// position repeats the vertex before it, so that bounds stay finite).
inline constexpr float kBreakT = std::numeric_limits<float>::infinity();
inline bool isBreak(const TessVertex& v) { return v.t == kBreakT; }

/// A range of vertex slots [first, first + count).
struct VertexRange {
    std::size_t first = 0;
    std::size_t count = 0;
    bool operator==(const VertexRange&) const = default;
};

class TessellatedCurve {
public:
    /// Flattens every segment of `curve` to `tolerance` (document units, > 0; see the header
    /// comment for the float32 budget), vertices relative to `origin`. Errors: a bad tolerance,
    /// as flatten() reports it, or an origin that is not finite.
    static Result<TessellatedCurve> make(Curve curve, double tolerance, Vec2 origin = Vec2(0.0),
                                         FlattenOptions options = {});
    /// The smallest tolerance make() accepts for `curve` about `origin`, or a little more: twice
    /// the float32 rounding of its Bézier control farthest from it (above, the rounding takes at
    /// most half the budget), and twice what double precision can prove at its largest
    /// coordinate (flatten's floor, 1e-9 of it; this one does not move with the origin). The
    /// farthest control is bounded by the farthest point, without extracting a segment, except
    /// for Hermite and Catmull-Rom curves, whose handles reach past their points. A zoomed-in
    /// view asks for less; it must settle for this, or draw nothing.
    static double smallestTolerance(const Curve& curve, Vec2 origin = Vec2(0.0));
    /// The same for controls whose coordinates are at most `fromOrigin` from the origin and at
    /// most `absolute` from 0 (a zoom limit can be set from it before anything is flattened).
    static double toleranceFloor(double fromOrigin, double absolute);

    TessellatedCurve(TessellatedCurve&&) noexcept;
    TessellatedCurve& operator=(TessellatedCurve&&) noexcept;
    ~TessellatedCurve();

    const Curve& curve() const { return m_curve; }
    double tolerance() const { return m_tolerance; }
    /// The document point the vertices are relative to.
    Vec2 origin() const { return m_origin; }
    std::size_t segmentCount() const { return m_blocks.size(); }

    /// Every slot, padding and break vertices included: one line strip, broken at gaps.
    std::span<const TessVertex> vertices() const { return m_vertices; }
    /// The vertices of segment k (k < segmentCount()): count >= 2, from its start to its end.
    VertexRange segmentRange(std::size_t k) const;
    /// Total number of real vertices (the sum of the segment ranges' counts).
    std::size_t vertexCount() const { return m_vertexCount; }

    /// Moves control i to `value` and re-flattens the segments it shapes. Errors (nothing is
    /// changed then): as Curve::moveControl (bad index, non-finite value), or coordinates too
    /// large for the float32 budget.
    Status moveControl(std::size_t control, Vec2 value);
    /// Slots written by the last successful moveControl() (the whole array after make()): the
    /// smallest range holding every rewritten block (and the gap slot just before the first), to
    /// the end of the array if the tail was shifted. A closed curve's support wrapping around the seam makes it span nearly all.
    VertexRange lastChange() const { return m_lastChange; }
    /// Whether the last moveControl() shifted the tail (some block outgrew its capacity).
    bool lastChangeShifted() const { return m_lastShifted; }

private:
    struct Block {
        std::size_t first = 0;
        std::uint32_t count = 0;
        std::uint32_t capacity = 0;  // > count: the last slot may be a break
        Vec2 head{0.0}, tail{0.0};   // the segment's end points, in double
    };

    TessellatedCurve(Curve curve, double tolerance, Vec2 origin, FlattenOptions options);
    Status flattenSegment(std::size_t k, Polyline& out);
    void writeBlock(std::size_t k, const Polyline& poly);  // poly must fit block k's capacity
    // Block k's last slot: a break where the curve jumps from segment k to k+1, else padding.
    void markGapAfter(std::size_t k);

    Curve m_curve;
    double m_tolerance;
    Vec2 m_origin;
    FlattenOptions m_options;
    std::vector<TessVertex> m_vertices;
    std::vector<Block> m_blocks;
    std::size_t m_vertexCount = 0;
    VertexRange m_lastChange;
    bool m_lastShifted = false;
    // Working memory reused by every update.
    struct Scratch;
    std::unique_ptr<Scratch> m_scratch;
};

}  // namespace curvedit::core
