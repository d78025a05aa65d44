// TextureTarget: the texture, its framebuffer, and the resolving blit.
#include "render/texture_target.h"

#include <string>

namespace curvedit::render {

core::Result<TextureTarget> TextureTarget::create(int width, int height, int samples) {
    auto target = OffscreenTarget::create(width, height, samples);
    if (!target) return target.error();
    Texture texture = makeTexture();
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    Framebuffer framebuffer = makeFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture.get(), 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return core::makeError("texture target framebuffer incomplete: status " + std::to_string(status));
    TextureTarget result(std::move(target).value(), std::move(texture), std::move(framebuffer));
    result.bind();
    return result;
}

void TextureTarget::resolve() const {
    // A blit from the multisampled buffer resolves it; from a single-sampled one it copies.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_target.drawFramebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_framebuffer.get());
    glDisable(GL_SCISSOR_TEST);  // the blit is clipped by the scissor box otherwise
    glBlitFramebuffer(0, 0, width(), height(), 0, 0, width(), height(), GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.get());
}

}  // namespace curvedit::render
