// What the passes share: the view uniforms of shaders/common.glsl and the colour upload.
#pragma once
#include "render/gl_objects.h"
#include "render/palette.h"
#include "render/view.h"

namespace curvedit::render {

/// Locations of common.glsl's uniforms in one program, looked up once at creation.
struct ViewUniforms {
    GLint center = -1, origin = -1, zoom = -1, viewport = -1, vertices = -1;

    static ViewUniforms locate(GLuint program) {
        return {glGetUniformLocation(program, "u_center"), glGetUniformLocation(program, "u_origin"),
                glGetUniformLocation(program, "u_zoom"), glGetUniformLocation(program, "u_viewport"),
                glGetUniformLocation(program, "u_vertices")};
    }

    /// Sets the transform for `view` (program must be in use). Vertex data comes from texture
    /// unit 0 where a pass uses it. Vertices are relative to view.vertexOrigin, so the centre
    /// is too (the difference taken in double: the shader's float never sees the far origin).
    void set(const View& view) const {
        const core::Vec2 origin = view.centerOnFramebuffer();
        const auto rect = view.viewportRect();
        const core::Vec2 c = view.camera.center - view.vertexOrigin;
        glUniform2f(center, static_cast<float>(c.x), static_cast<float>(c.y));
        glUniform2f(this->origin, static_cast<float>(origin.x), static_cast<float>(origin.y));
        glUniform1f(zoom, static_cast<float>(view.framebufferZoom()));
        glUniform4f(viewport, static_cast<float>(rect[0]), static_cast<float>(rect[1]),
                    static_cast<float>(rect[2]), static_cast<float>(rect[3]));
        glUniform1i(vertices, 0);
    }
};

inline void setColour(GLint location, Rgba c) { glUniform4f(location, c.r, c.g, c.b, c.a); }

/// Binds a texture buffer view to a texture unit.
inline void bindTextureBuffer(int unit, GLuint texture) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_BUFFER, texture);
}

}  // namespace curvedit::render
