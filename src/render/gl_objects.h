// Move-only RAII owners of OpenGL object names (buffers, vertex arrays, textures, renderbuffers,
// framebuffers, programs, shaders). A moved-from owner holds 0; move-assignment frees the old name.
#pragma once
#include <epoxy/gl.h>

#include <utility>

namespace curvedit::render {

/// Owns one GL name; Deleter::destroy(name) frees it. Requires a current context at destruction
/// (as every GL call does), so owners must die before their context.
template <class Deleter>
class GlHandle {
public:
    GlHandle() = default;
    explicit GlHandle(GLuint name) : m_name(name) {}
    ~GlHandle() { reset(); }

    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;
    GlHandle(GlHandle&& other) noexcept : m_name(std::exchange(other.m_name, 0)) {}
    GlHandle& operator=(GlHandle&& other) noexcept {
        if (this != &other) {
            reset();
            m_name = std::exchange(other.m_name, 0);
        }
        return *this;
    }

    GLuint get() const { return m_name; }
    explicit operator bool() const { return m_name != 0; }
    void reset() {
        if (m_name != 0) Deleter::destroy(m_name);
        m_name = 0;
    }

private:
    GLuint m_name = 0;
};

namespace detail {
struct BufferDeleter { static void destroy(GLuint n) { glDeleteBuffers(1, &n); } };
struct VertexArrayDeleter { static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); } };
struct TextureDeleter { static void destroy(GLuint n) { glDeleteTextures(1, &n); } };
struct RenderbufferDeleter { static void destroy(GLuint n) { glDeleteRenderbuffers(1, &n); } };
struct FramebufferDeleter { static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); } };
struct ProgramDeleter { static void destroy(GLuint n) { glDeleteProgram(n); } };
struct ShaderDeleter { static void destroy(GLuint n) { glDeleteShader(n); } };
}  // namespace detail

using Buffer = GlHandle<detail::BufferDeleter>;
using VertexArray = GlHandle<detail::VertexArrayDeleter>;
using Texture = GlHandle<detail::TextureDeleter>;
using Renderbuffer = GlHandle<detail::RenderbufferDeleter>;
using Framebuffer = GlHandle<detail::FramebufferDeleter>;
using Program = GlHandle<detail::ProgramDeleter>;
using Shader = GlHandle<detail::ShaderDeleter>;

// Generators: one name each, owned from the start.
inline Buffer makeBuffer() { GLuint n = 0; glGenBuffers(1, &n); return Buffer(n); }
inline VertexArray makeVertexArray() { GLuint n = 0; glGenVertexArrays(1, &n); return VertexArray(n); }
inline Texture makeTexture() { GLuint n = 0; glGenTextures(1, &n); return Texture(n); }
inline Renderbuffer makeRenderbuffer() { GLuint n = 0; glGenRenderbuffers(1, &n); return Renderbuffer(n); }
inline Framebuffer makeFramebuffer() { GLuint n = 0; glGenFramebuffers(1, &n); return Framebuffer(n); }

}  // namespace curvedit::render
