// The renderer's vertex array: layout, the float32 tolerance, and incremental updates that equal
// a full re-flatten vertex for vertex while touching only the moved control's segments.
#include "core/flatten.h"
#include "core/tessellation.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <random>

namespace curvedit::core {
namespace {

using testing::mustMake;

TessellatedCurve mustTessellate(const Curve& c, double eps) {
    Result<TessellatedCurve> t = TessellatedCurve::make(c, eps);
    if (!t) throw std::runtime_error(t.error().message);
    return std::move(t).value();
}

std::vector<TessVertex> segmentVertices(const TessellatedCurve& t, std::size_t k) {
    const VertexRange r = t.segmentRange(k);
    return {t.vertices().begin() + static_cast<std::ptrdiff_t>(r.first),
            t.vertices().begin() + static_cast<std::ptrdiff_t>(r.first + r.count)};
}

void expectLayout(const TessellatedCurve& t) {
    std::size_t expectedFirst = 0, total = 0;
    for (std::size_t k = 0; k < t.segmentCount(); ++k) {
        const VertexRange r = t.segmentRange(k);
        ASSERT_GE(r.count, 2u);
        ASSERT_GE(r.first, expectedFirst);
        const BezierSegment s = t.curve().bezierSegment(k);
        // Padding between blocks repeats the previous block's last vertex: one valid strip. Its
        // last slot is a break where the curve jumps (and only there).
        if (k > 0) {
            ASSERT_GT(r.first, expectedFirst) << "a block keeps a slot for its gap";
            const Vec2 end = t.curve().bezierSegment(k - 1).points.back();
            TessVertex last = t.vertices()[expectedFirst - 1];
            if (glm::length(end - s.points.front()) > 1e-9) last.t = kBreakT;
            for (std::size_t i = expectedFirst; i + 1 < r.first; ++i) ASSERT_EQ(t.vertices()[i], t.vertices()[expectedFirst - 1]);
            ASSERT_EQ(t.vertices()[r.first - 1], last) << "the slot before segment " << k;
        }
        EXPECT_EQ(t.vertices()[r.first].x, static_cast<float>(s.points.front().x));
        EXPECT_EQ(t.vertices()[r.first + r.count - 1].y, static_cast<float>(s.points.back().y));
        EXPECT_EQ(t.vertices()[r.first].t, static_cast<float>(s.t0));
        expectedFirst = r.first + r.count;
        total += r.count;
    }
    EXPECT_EQ(total, t.vertexCount());
    for (std::size_t i = expectedFirst; i < t.vertices().size(); ++i) ASSERT_EQ(t.vertices()[i], t.vertices()[expectedFirst - 1]);
}

// Every segment's float32 polyline, read back as double, keeps the tolerance (both directions).
void expectWithinTolerance(const TessellatedCurve& t, double eps) {
    for (std::size_t k = 0; k < t.segmentCount(); ++k) {
        Polyline p;
        for (const TessVertex& v : segmentVertices(t, k)) {
            p.points.push_back(t.origin() + Vec2(v.x, v.y));  // vertices are relative to it
            p.params.push_back(v.t);
        }
        BezierSegment s = t.curve().bezierSegment(k);
        // The float t of the ends may round; measure against the segment's own float interval.
        s.t0 = p.params.front();
        s.t1 = p.params.back();
        for (double& q : p.params) q = std::clamp(q, s.t0, s.t1);
        EXPECT_LE(measureDeviation(std::span<const BezierSegment>(&s, 1), p, 4000).max(), eps) << "segment " << k;
    }
}

TEST(Tessellation, LayoutOfEveryFamily) {
    std::mt19937 rng(11);
    for (CurveType type : {CurveType::Polyline, CurveType::Hermite, CurveType::Bezier, CurveType::CatmullRom,
                           CurveType::BSpline, CurveType::Nurbs}) {
        for (bool closed : {false, true}) {
            const Curve c = mustMake(testing::randomSpec(rng, type, 8, 3, closed));
            const TessellatedCurve t = mustTessellate(c, 0.05);
            SCOPED_TRACE(::testing::Message() << toString(type) << " closed " << closed);
            EXPECT_EQ(t.segmentCount(), c.segmentCount());
            expectLayout(t);
            expectWithinTolerance(t, 0.05);
            EXPECT_EQ(t.lastChange(), (VertexRange{0, t.vertices().size()}));
        }
    }
}

// Far from the origin float32 rounding is a sizeable part of eps (1e4 * 2^-24 = 6e-4 = 6% of
// 0.01); the budget keeps the uploaded vertices within eps anyway.
TEST(Tessellation, Float32RoundingIsInTheBudget) {
    std::mt19937 rng(12);
    CurveSpec s = testing::randomSpec(rng, CurveType::BSpline, 12, 3);
    for (Vec2& p : s.points) p += Vec2(1e4, -1e4);
    const TessellatedCurve t = mustTessellate(mustMake(s), 0.01);
    expectWithinTolerance(t, 0.01);
    // And where the budget cannot be met the tolerance is refused.
    for (Vec2& p : s.points) p *= 1e4;
    Result<TessellatedCurve> far = TessellatedCurve::make(mustMake(s), 0.01);
    ASSERT_FALSE(far.ok());
    EXPECT_NE(far.error().message.find("float32"), std::string::npos);
    // smallestTolerance names the finest tolerance that is not refused there, and it is fine:
    // the uploaded polyline keeps it.
    const Curve curve = mustMake(s);
    const double floor = TessellatedCurve::smallestTolerance(curve);
    EXPECT_GT(floor, 0.01);
    const TessellatedCurve atFloor = mustTessellate(curve, floor);
    expectWithinTolerance(atFloor, floor);
    EXPECT_FALSE(TessellatedCurve::make(curve, 0.9 * floor).ok());
}

// The floor of every family, far out (float32 rounding then decides it), with its vertices
// about an origin and about (0, 0): make() accepts it, keeps it, and refuses a quarter of it.
// For the families with non-negative bases it comes from the points, not the extracted
// segments: it may be higher than theirs, but never lower.
TEST(Tessellation, EveryFamilyIsAcceptedAtItsFloor) {
    std::mt19937 rng(31);
    std::size_t checked = 0;
    for (const CurveType type : {CurveType::Polyline, CurveType::Hermite, CurveType::Bezier, CurveType::CatmullRom,
                                 CurveType::BSpline, CurveType::Nurbs}) {
        for (const Vec2 offset : {Vec2(3e6, -2e6), Vec2(-7.5e5, 1.25e5)}) {
            CurveSpec s = testing::randomSpec(rng, type, 8, 3);
            for (Vec2& p : s.points) p += offset;
            const Curve curve = mustMake(s);
            for (const Vec2 origin : {Vec2(0.0), s.points[2]}) {
                SCOPED_TRACE(std::string(toString(type)) + " about " + std::to_string(origin.x));
                const double floor = TessellatedCurve::smallestTolerance(curve, origin);
                Result<TessellatedCurve> t = TessellatedCurve::make(curve, floor, origin);
                ASSERT_TRUE(t.ok()) << t.error().message;
                expectWithinTolerance(*t, floor);
                if (origin == Vec2(0.0)) {
                    EXPECT_FALSE(TessellatedCurve::make(curve, 0.25 * floor, origin).ok());
                }
                ++checked;
            }
        }
    }
    EXPECT_EQ(checked, 24u);
}

// About an origin near the curve the float32 budget is that of its distance from the origin:
// a small curve 1e6 out, refused at 0.01 about (0, 0), is accepted, and keeps the tolerance.
TEST(Tessellation, VerticesRelativeToAnOriginNearTheCurveKeepFineTolerances) {
    std::mt19937 rng(12);
    CurveSpec s = testing::randomSpec(rng, CurveType::BSpline, 12, 3);
    for (Vec2& p : s.points) p += Vec2(1e6, -1e6);
    const Curve curve = mustMake(s);
    const Vec2 origin = s.points[3];
    EXPECT_FALSE(TessellatedCurve::make(curve, 0.01).ok());
    // About the origin only double precision at 1e6 bounds it (2e-9 of the coordinates).
    EXPECT_LT(TessellatedCurve::smallestTolerance(curve, origin), 0.02 * TessellatedCurve::smallestTolerance(curve));
    Result<TessellatedCurve> near = TessellatedCurve::make(curve, 0.01, origin);
    ASSERT_TRUE(near.ok()) << near.error().message;
    EXPECT_EQ(near->origin(), origin);
    expectWithinTolerance(*near, 0.01);
    const TessVertex first = near->vertices().front();
    EXPECT_EQ(first.x, static_cast<float>(curve.point(curve.domain().t0).x - origin.x));
    // A drag keeps the origin and the budget.
    ASSERT_TRUE(near->moveControl(5, s.points[5] + Vec2(3.0, -2.0)).ok());
    expectWithinTolerance(*near, 0.01);
    EXPECT_FALSE(TessellatedCurve::make(curve, 0.01, Vec2(std::nan(""), 0.0)).ok());
}

// The contract: after any sequence of moves, the array equals a full re-flatten of the
// moved curve vertex for vertex, and only lastChange() differs from before each move.
TEST(Tessellation, IncrementalUpdateEqualsFullReflatten) {
    std::mt19937 rng(13);
    struct Case {
        CurveType type;
        int degree;
        bool closed;
    };
    for (const Case& k : {Case{CurveType::BSpline, 3, false}, Case{CurveType::BSpline, 5, false},
                          Case{CurveType::BSpline, 3, true}, Case{CurveType::Nurbs, 2, false},
                          Case{CurveType::CatmullRom, 3, false}, Case{CurveType::CatmullRom, 3, true},
                          Case{CurveType::Hermite, 3, false}, Case{CurveType::Bezier, 3, false},
                          Case{CurveType::Polyline, 1, true}}) {
        SCOPED_TRACE(::testing::Message() << toString(k.type) << " degree " << k.degree << " closed " << k.closed);
        const Curve c = mustMake(testing::randomSpec(rng, k.type, 24, k.degree, k.closed));
        TessellatedCurve t = mustTessellate(c, 0.1);
        std::uniform_int_distribution<std::size_t> pick(0, c.controlCount() - 1);
        std::normal_distribution<double> small(0.0, 3.0);
        std::uniform_real_distribution<double> far(-400.0, 400.0);
        bool sawShift = false;
        for (int move = 0; move < 24; ++move) {
            const std::size_t i = pick(rng);
            const CurveSpec& spec = t.curve().spec();
            const Vec2 old = i < spec.points.size() ? spec.points[i] : spec.tangents[i - spec.points.size()];
            // Mostly drag-sized steps, sometimes a jump that makes a segment much longer.
            const Vec2 to = move % 6 == 5 ? Vec2(far(rng), far(rng)) : old + Vec2(small(rng), small(rng));
            const std::vector<TessVertex> before(t.vertices().begin(), t.vertices().end());
            ASSERT_TRUE(t.moveControl(i, to).ok());
            const VertexRange ch = t.lastChange();
            sawShift = sawShift || t.lastChangeShifted();
            if (!t.lastChangeShifted()) {
                ASSERT_EQ(before.size(), t.vertices().size());
                for (std::size_t s = 0; s < before.size(); ++s)
                    if (s < ch.first || s >= ch.first + ch.count) {
                        ASSERT_EQ(before[s], t.vertices()[s]) << "slot " << s;
                    }
            } else {
                for (std::size_t s = 0; s < ch.first; ++s) ASSERT_EQ(before[s], t.vertices()[s]) << "slot " << s;
            }
            // Full re-flatten of the same curve.
            const TessellatedCurve fresh = mustTessellate(mustMake(t.curve().spec()), 0.1);
            ASSERT_EQ(fresh.segmentCount(), t.segmentCount());
            for (std::size_t s = 0; s < t.segmentCount(); ++s)
                ASSERT_EQ(segmentVertices(t, s), segmentVertices(fresh, s)) << "segment " << s << " after move " << move;
            EXPECT_EQ(fresh.vertexCount(), t.vertexCount());
            expectLayout(t);
        }
        // The long jumps grow some block beyond its slack at least once per curve family here.
        if (k.type != CurveType::Polyline) {
            EXPECT_TRUE(sawShift);
        }
    }
}

// A curve that jumps (a knot of multiplicity degree+1; any knot of a degree 0 B-spline) is drawn
// with a break at each gap, where the strip would otherwise join the pieces; a drag keeps the
// breaks where a full re-flatten puts them.
TEST(Tessellation, GapsAreBreaksInTheStrip) {
    auto breaks = [](const TessellatedCurve& t) {
        std::size_t n = 0;
        for (const TessVertex& v : t.vertices()) n += isBreak(v) ? 1 : 0;
        return n;
    };
    CurveSpec gap;
    gap.type = CurveType::BSpline;
    gap.degree = 2;
    gap.knotKind = KnotKind::Explicit;
    gap.knots = {0, 0, 0, 1, 1, 1, 2, 2, 2};
    gap.points = {{0, 0}, {100, 200}, {200, 0}, {400, 50}, {500, 250}, {600, 50}};
    TessellatedCurve t = mustTessellate(mustMake(gap), 0.1);
    ASSERT_EQ(t.segmentCount(), 2u);
    EXPECT_EQ(breaks(t), 1u);
    EXPECT_TRUE(isBreak(t.vertices()[t.segmentRange(1).first - 1]));
    expectLayout(t);
    // Moving the second piece's first point onto the first's end closes the gap, and back.
    ASSERT_TRUE(t.moveControl(3, Vec2(200, 0)).ok());
    EXPECT_EQ(breaks(t), 0u);
    expectLayout(t);
    ASSERT_TRUE(t.moveControl(3, Vec2(400, 50)).ok());
    EXPECT_EQ(breaks(t), 1u);
    expectLayout(t);

    CurveSpec steps = gap;
    steps.degree = 0;
    steps.knots = {0, 1, 2, 3, 4, 5, 6};
    const TessellatedCurve dots = mustTessellate(mustMake(steps), 0.1);
    EXPECT_EQ(dots.segmentCount(), 6u);
    EXPECT_EQ(breaks(dots), 5u) << "order 1: six constant pieces, each apart";
    expectLayout(dots);

    // A continuous curve has none.
    std::mt19937 rng(21);
    EXPECT_EQ(breaks(mustTessellate(mustMake(testing::randomSpec(rng, CurveType::BSpline, 40, 3)), 0.1)), 0u);
}

TEST(Tessellation, OnlyTheSupportIsRewritten) {
    std::mt19937 rng(14);
    const Curve c = mustMake(testing::randomSpec(rng, CurveType::BSpline, 200, 3));
    TessellatedCurve t = mustTessellate(c, 0.1);
    const std::size_t i = 100;
    ASSERT_TRUE(t.moveControl(i, c.points()[i] + Vec2(0.5, -0.5)).ok());
    const std::vector<std::size_t> segs = c.supportSegments(i);
    ASSERT_FALSE(t.lastChangeShifted());
    // From the gap slot before the first rewritten block to the end of the last.
    const VertexRange expected{t.segmentRange(segs.front()).first - 1,
                               t.segmentRange(segs.back() + 1).first - t.segmentRange(segs.front()).first + 1};
    EXPECT_EQ(t.lastChange(), expected);
    EXPECT_LT(t.lastChange().count, t.vertices().size() / 20);
}

TEST(Tessellation, ErrorsChangeNothing) {
    std::mt19937 rng(15);
    const Curve c = mustMake(testing::randomSpec(rng, CurveType::BSpline, 10, 3));
    EXPECT_FALSE(TessellatedCurve::make(c, 0.0).ok());
    EXPECT_FALSE(TessellatedCurve::make(c, std::nan("")).ok());
    TessellatedCurve t = mustTessellate(c, 0.1);
    const std::vector<TessVertex> before(t.vertices().begin(), t.vertices().end());
    EXPECT_FALSE(t.moveControl(10, Vec2(0, 0)).ok());
    EXPECT_FALSE(t.moveControl(3, Vec2(std::nan(""), 0)).ok());
    // Too far for float32 at this tolerance: refused, and the control stays where it was.
    Status far = t.moveControl(3, Vec2(1e9, 0));
    EXPECT_FALSE(far.ok());
    EXPECT_EQ(t.curve().points()[3], c.points()[3]);
    EXPECT_EQ(before, std::vector<TessVertex>(t.vertices().begin(), t.vertices().end()));
}

}  // namespace
}  // namespace curvedit::core
