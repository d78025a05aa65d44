// GPU array storage: geometric growth, sub-range uploads, and the texture-buffer view.
#include "render/vertex_buffer.h"

#include <algorithm>
#include <cassert>
#include <type_traits>

namespace curvedit::render {
namespace detail {

RawGpuArray::RawGpuArray(std::size_t elementBytes, GLenum textureFormat)
    : m_elementBytes(elementBytes), m_buffer(makeBuffer()), m_texture(makeTexture()) {
    // A texture buffer must not be sampled before it has storage, so start with a little.
    m_capacity = 64;
    glBindBuffer(GL_TEXTURE_BUFFER, m_buffer.get());
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(m_capacity * m_elementBytes), nullptr,
                 GL_DYNAMIC_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, m_texture.get());
    glTexBuffer(GL_TEXTURE_BUFFER, textureFormat, m_buffer.get());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    m_stats.reallocations = 1;
}

void RawGpuArray::upload(const std::byte* all, std::size_t size, std::size_t first,
                         std::size_t count) {
    glBindBuffer(GL_TEXTURE_BUFFER, m_buffer.get());
    if (size > m_capacity) {
        // Doubling keeps a long run of appends at amortised O(1) reallocations. The texture view
        // follows the buffer object, which keeps its name, so it need not be re-attached.
        m_capacity = std::max(size, 2 * m_capacity);
        glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(m_capacity * m_elementBytes),
                     nullptr, GL_DYNAMIC_DRAW);
        ++m_stats.reallocations;
        first = 0;
        count = size;
    }
    if (count > 0) {
        glBufferSubData(GL_TEXTURE_BUFFER, static_cast<GLintptr>(first * m_elementBytes),
                        static_cast<GLsizeiptr>(count * m_elementBytes),
                        all + first * m_elementBytes);
    }
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    m_stats.bytesUploaded += count * m_elementBytes;
    m_stats.lastFirst = first;
    m_stats.lastCount = count;
}

}  // namespace detail

template <class T>
GpuArray<T>::GpuArray()
    : m_raw(sizeof(T), std::is_same_v<T, Vertex> ? GL_R32F : GL_RGBA8) {}

template <class T>
void GpuArray<T>::replace(std::size_t first, std::size_t count, std::span<const T> items) {
    assert(first <= m_items.size() && count <= m_items.size() - first);
    if (items.size() == count) {
        std::copy(items.begin(), items.end(), m_items.begin() + static_cast<std::ptrdiff_t>(first));
    } else {
        const auto at = m_items.begin() + static_cast<std::ptrdiff_t>(first);
        m_items.erase(at, at + static_cast<std::ptrdiff_t>(count));
        m_items.insert(m_items.begin() + static_cast<std::ptrdiff_t>(first), items.begin(),
                       items.end());
    }
    // Same length: only the edited elements changed. Otherwise everything after `first` moved.
    const std::size_t changed = items.size() == count ? count : m_items.size() - first;
    m_raw.upload(reinterpret_cast<const std::byte*>(m_items.data()), m_items.size(), first,
                 changed);
}

template class GpuArray<Vertex>;
template class GpuArray<Rgba8>;

}  // namespace curvedit::render
