// GPU arrays the passes draw from: tessellated vertices (x, y, t) and optional per-vertex tints.
// Edits upload only the changed sub-range (glBufferSubData); capacity grows geometrically.
#pragma once
#include "core/tessellation.h"
#include "render/gl_objects.h"
#include "render/palette.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace curvedit::render {

/// One tessellation vertex exactly as core uploads it (core/tessellation.h): float32 position
/// in document units and the curve parameter t, 12 bytes, tightly packed.
using Vertex = core::TessVertex;

/// The vertex of document point p stored relative to `origin` (View::vertexOrigin), t = 0: the
/// difference is taken in double, so only the small offset is rounded to float.
inline Vertex vertexAbout(core::Vec2 p, core::Vec2 origin) {
    return {static_cast<float>(p.x - origin.x), static_cast<float>(p.y - origin.y), 0.0f};
}

/// A vertex that ends one polyline of a line draw and starts the next (LinePass): t = +inf, its
/// position that of `last` (the vertex before it) so that bounds stay finite.
/// The same convention as core's tessellation (core::kBreakT), whose vertices are uploaded as they are.
inline Vertex breakAfter(const Vertex& last) { return {last.x, last.y, core::kBreakT}; }
inline bool isBreak(const Vertex& v) { return v.t == core::kBreakT; }

/// A per-vertex colour tint, multiplied into a line's colour.
struct Rgba8 {
    std::uint8_t r = 255, g = 255, b = 255, a = 255;
    bool operator==(const Rgba8&) const = default;
};
static_assert(sizeof(Rgba8) == 4);

/// The nearest 8-bit colour (channels clamped to [0, 1]).
inline Rgba8 toRgba8(const Rgba& c) {
    auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return {byte(c.r), byte(c.g), byte(c.b), byte(c.a)};
}

/// A run of elements [first, first + count) in a buffer: one polyline, one polygon, a point set
/// (core's VertexRange, so TessellatedCurve::segmentRange and lastChange pass straight in).
using Range = core::VertexRange;

/// Calls draw(Range) for each maximal run of elements [0, count) that can share one draw call:
/// element k joins the run starting at `first` while same(first, k). In order, so the picture is
/// that of one draw per element.
template <class Same, class Draw>
void forEachRun(std::size_t count, Same same, Draw draw) {
    for (std::size_t first = 0, k = 1; k <= count; ++k) {
        if (k < count && same(first, k)) continue;
        draw(Range{first, k - first});
        first = k;
    }
}

/// Byte counts for checking that edits stay incremental (cumulative since creation).
struct UploadStats {
    std::size_t bytesUploaded = 0;  ///< through glBufferData and glBufferSubData
    std::size_t reallocations = 0;  ///< times the GL storage was (re)created
    std::size_t lastFirst = 0;      ///< element range of the most recent upload
    std::size_t lastCount = 0;
};

namespace detail {
/// The untyped part: one GL buffer with a texture-buffer view so shaders can fetch any element
/// by index (GL 3.3 has no SSBOs), and a CPU copy so a splice can shift the tail.
class RawGpuArray {
public:
    RawGpuArray(std::size_t elementBytes, GLenum textureFormat);
    void upload(const std::byte* all, std::size_t size, std::size_t first, std::size_t count);
    GLuint buffer() const { return m_buffer.get(); }
    GLuint texture() const { return m_texture.get(); }
    std::size_t capacity() const { return m_capacity; }
    const UploadStats& stats() const { return m_stats; }

private:
    std::size_t m_elementBytes;
    std::size_t m_capacity = 0;
    Buffer m_buffer;
    Texture m_texture;
    UploadStats m_stats;
};
}  // namespace detail

/// Elements of type T mirrored on the GPU. Needs a current GL context for its whole life.
template <class T>
class GpuArray {
public:
    GpuArray();

    /// Replaces everything (reuses the storage when it is large enough).
    void assign(std::span<const T> items) { replace(0, m_items.size(), items); }
    /// Splices: elements [first, first + count) become `items`. Same length: uploads just that
    /// range; different length: uploads from `first` to the new end (the shifted tail).
    void replace(std::size_t first, std::size_t count, std::span<const T> items);
    /// Overwrites elements starting at `first` (first + items.size() <= size()).
    void update(std::size_t first, std::span<const T> items) { replace(first, items.size(), items); }

    std::size_t size() const { return m_items.size(); }
    std::span<const T> items() const { return m_items; }
    std::size_t capacity() const { return m_raw.capacity(); }
    const UploadStats& stats() const { return m_raw.stats(); }
    GLuint buffer() const { return m_raw.buffer(); }
    GLuint texture() const { return m_raw.texture(); }

private:
    std::vector<T> m_items;
    detail::RawGpuArray m_raw;
};

/// Vertices fetched as three R32F texels each; colours as one RGBA8 texel (normalised).
using VertexBuffer = GpuArray<Vertex>;
using ColourBuffer = GpuArray<Rgba8>;

}  // namespace curvedit::render
