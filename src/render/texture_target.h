// TextureTarget: an offscreen target (colour, depth, MSAA) whose picture is resolved into a GL
// texture, so an ImGui window can show a 3D view with ImGui::Image.
#pragma once
#include "core/result.h"
#include "render/gl_objects.h"
#include "render/offscreen.h"

namespace curvedit::render {

class TextureTarget {
public:
    /// width, height in framebuffer pixels (>= 1); samples as for OffscreenTarget::create.
    static core::Result<TextureTarget> create(int width, int height, int samples = 4);

    /// Binds the drawing framebuffer with a full viewport.
    void bind() const { m_target.bind(); }
    /// Resolves what was drawn into texture(); leaves the texture's framebuffer bound for reading.
    void resolve() const;
    /// RGBA8, GL's bottom-up rows (show it with v flipped), linear filtering.
    GLuint texture() const { return m_texture.get(); }
    /// The picture as top-down rows (for tests).
    Image read() const { return m_target.read(); }

    int width() const { return m_target.width(); }
    int height() const { return m_target.height(); }

private:
    TextureTarget(OffscreenTarget target, Texture texture, Framebuffer framebuffer)
        : m_target(std::move(target)), m_texture(std::move(texture)), m_framebuffer(std::move(framebuffer)) {}

    OffscreenTarget m_target;
    Texture m_texture;
    Framebuffer m_framebuffer;  // m_texture as its colour attachment
};

}  // namespace curvedit::render
