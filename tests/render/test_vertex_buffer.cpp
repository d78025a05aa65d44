// Vertex buffers: sub-range updates draw exactly what a fresh full upload draws, upload only the
// changed bytes, and grow geometrically.
#include "support_gl.h"
#include "support_scene.h"

#include "core/curve.h"
#include "core/tessellation.h"
#include "render/renderer.h"

namespace curvedit {
namespace {

using namespace testing;
namespace r = render;

class VertexBufferTest : public RendererTest {
protected:
    // Draws each range of `buffer` as its own polyline, with markers on its vertices.
    r::Image draw(const r::VertexBuffer& buffer, std::initializer_list<r::Range> ranges) {
        const r::View view = r::fullView({0, 0}, 12.0, 200, 150);
        r::OffscreenTarget& t = target(200, 150);
        renderer().beginFrame(view);
        for (const r::Range& range : ranges) {
            renderer().drawLine(buffer, range, {r::kDarkPalette.curve, 3.0f, false});
            renderer().drawPoints(buffer, range, {.diameterPx = 4.0f, .outlineWidthPx = 0.0f});
        }
        renderer().endFrame();
        return t.read();
    }
};

const std::array<core::Vec2, 4> kBefore{{{-6, -4}, {-3, 4.5}, {2, -4.5}, {6, 3}}};
const std::array<core::Vec2, 4> kAfter{{{-6, -4}, {-1, 5.5}, {3, -2}, {6, 3}}};

std::size_t countDifferentPixels(const r::Image& a, const r::Image& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4)
        if (!std::equal(a.rgba.begin() + i, a.rgba.begin() + i + 4, b.rgba.begin() + i)) ++n;
    return n;
}

TEST_F(VertexBufferTest, SameLengthUpdateUploadsOnlyTheRangeAndDrawsLikeAFreshUpload) {
    auto vertices = bezierVertices(kBefore, 64);
    r::VertexBuffer edited;
    edited.assign(vertices);
    const r::Image before = draw(edited, {{0, vertices.size()}});
    const r::UploadStats start = edited.stats();

    // A drag changed the middle of the tessellation: vertices 20..39 take the new shape.
    const auto moved = bezierVertices(kAfter, 64);
    std::copy(moved.begin() + 20, moved.begin() + 40, vertices.begin() + 20);
    edited.update(20, std::span(moved).subspan(20, 20));
    EXPECT_EQ(edited.stats().bytesUploaded - start.bytesUploaded, 20 * sizeof(r::Vertex));
    EXPECT_EQ(edited.stats().lastFirst, 20u);
    EXPECT_EQ(edited.stats().lastCount, 20u);
    EXPECT_EQ(edited.stats().reallocations, start.reallocations);
    ASSERT_TRUE(std::ranges::equal(edited.items(), vertices));

    r::VertexBuffer fresh;
    fresh.assign(vertices);
    const r::Image afterUpdate = draw(edited, {{0, vertices.size()}});
    const r::Image afterFresh = draw(fresh, {{0, vertices.size()}});
    EXPECT_EQ(countDifferentPixels(afterUpdate, afterFresh), 0u);
    // And the edit is visible at all (the test would pass vacuously otherwise).
    EXPECT_GT(countDifferentPixels(before, afterUpdate), 100u);
}

TEST_F(VertexBufferTest, DraggingACoreTessellationUploadsItsLastChangeOnly) {
    core::CurveSpec spec;
    spec.type = core::CurveType::BSpline;
    spec.degree = 3;
    spec.points = {{-7, -3}, {-5, 4}, {-2, -4}, {0, 5}, {2, -5}, {4, 4}, {6, -2}, {7, 3}};
    auto curve = core::makeCurve(spec);
    ASSERT_TRUE(curve) << curve.error().message;
    const r::View view = r::fullView({0, 0}, 12.0, 200, 150);
    auto tess = core::TessellatedCurve::make(curve.value(), view.tessellationTolerance());
    ASSERT_TRUE(tess) << tess.error().message;

    r::VertexBuffer buffer;
    buffer.assign(tess->vertices());
    std::size_t partialUploads = 0;
    for (int step = 1; step <= 12; ++step) {
        // Control 3 is dragged a little further each frame, as a mouse drag does.
        ASSERT_TRUE(tess->moveControl(3, {0.3 * step, 5.0 - 0.6 * step}).ok());
        const auto all = tess->vertices();
        const r::Range change = tess->lastChange();
        const std::size_t before = buffer.stats().bytesUploaded;
        if (all.size() == buffer.size()) {
            buffer.update(change.first, all.subspan(change.first, change.count));
        } else {
            buffer.replace(change.first, buffer.size() - change.first, all.subspan(change.first));
        }
        ASSERT_TRUE(std::ranges::equal(buffer.items(), all)) << "step " << step;
        if (buffer.stats().bytesUploaded - before < all.size() * sizeof(r::Vertex)) ++partialUploads;
    }
    // A B-spline control shapes 4 of the 5 spans here; the others were never re-sent.
    EXPECT_GT(partialUploads, 6u);

    r::VertexBuffer fresh;
    fresh.assign(tess->vertices());
    EXPECT_EQ(countDifferentPixels(draw(buffer, {{0, buffer.size()}}), draw(fresh, {{0, fresh.size()}})),
              0u);
}

TEST_F(VertexBufferTest, SpliceOfADifferentLengthShiftsTheTailAndDrawsLikeAFreshUpload) {
    auto vertices = bezierVertices(kBefore, 64);
    r::VertexBuffer edited;
    edited.assign(vertices);
    const r::UploadStats start = edited.stats();

    // Adaptive tessellation: the edited span [10, 30) now needs 35 vertices.
    const auto finer = bezierVertices(kAfter, 128);
    std::vector<r::Vertex> replacement(finer.begin() + 20, finer.begin() + 55);
    vertices.erase(vertices.begin() + 10, vertices.begin() + 30);
    vertices.insert(vertices.begin() + 10, replacement.begin(), replacement.end());
    edited.replace(10, 20, replacement);
    ASSERT_TRUE(std::ranges::equal(edited.items(), vertices));
    // Everything from the splice to the new end moved; nothing before it was sent.
    EXPECT_EQ(edited.stats().lastFirst, 10u);
    EXPECT_EQ(edited.stats().lastCount, vertices.size() - 10);
    EXPECT_EQ(edited.stats().bytesUploaded - start.bytesUploaded,
              (vertices.size() - 10) * sizeof(r::Vertex));

    r::VertexBuffer fresh;
    fresh.assign(vertices);
    EXPECT_EQ(countDifferentPixels(draw(edited, {{0, vertices.size()}}),
                                   draw(fresh, {{0, vertices.size()}})),
              0u);
}

TEST_F(VertexBufferTest, AssignOfTheSameSizeReusesTheStorage) {
    r::VertexBuffer buffer;
    buffer.assign(bezierVertices(kBefore, 100));
    const std::size_t reallocations = buffer.stats().reallocations;
    for (int i = 0; i < 10; ++i) buffer.assign(bezierVertices(i % 2 ? kBefore : kAfter, 100));
    EXPECT_EQ(buffer.stats().reallocations, reallocations);
}

TEST_F(VertexBufferTest, CapacityGrowsGeometrically) {
    r::VertexBuffer buffer;
    std::vector<r::Vertex> expected;
    for (int i = 0; i < 3000; ++i) {
        const r::Vertex v{static_cast<float>(i), static_cast<float>(-i), static_cast<float>(i)};
        expected.push_back(v);
        buffer.replace(buffer.size(), 0, std::span(&v, 1));
    }
    ASSERT_TRUE(std::ranges::equal(buffer.items(), expected));
    EXPECT_GE(buffer.capacity(), 3000u);
    // 64 -> 128 -> ... -> 4096: seven allocations in all, not one per append.
    EXPECT_LE(buffer.stats().reallocations, 7u);
}

TEST_F(VertexBufferTest, SeveralPolylinesInOneBufferDrawLikeSeparateBuffers) {
    const auto a = bezierVertices(kBefore, 40);
    const auto b = bezierVertices(kAfter, 30);
    std::vector<r::Vertex> both(a);
    both.insert(both.end(), b.begin(), b.end());
    r::VertexBuffer shared, onlyA, onlyB;
    shared.assign(both);
    onlyA.assign(a);
    onlyB.assign(b);

    const r::Image together = draw(shared, {{0, a.size()}, {a.size(), b.size()}});
    // Drawing the two separately into one frame needs one frame with two buffers.
    const r::View view = r::fullView({0, 0}, 12.0, 200, 150);
    r::OffscreenTarget& t = target(200, 150);
    renderer().beginFrame(view);
    for (const r::VertexBuffer* buf : {&onlyA, &onlyB}) {
        renderer().drawLine(*buf, {0, buf->size()}, {r::kDarkPalette.curve, 3.0f, false});
        renderer().drawPoints(*buf, {0, buf->size()}, {.diameterPx = 4.0f, .outlineWidthPx = 0.0f});
    }
    renderer().endFrame();
    EXPECT_EQ(countDifferentPixels(together, t.read()), 0u);
}

}  // namespace
}  // namespace curvedit
