// The editor without a window: an EGL surfaceless context, an offscreen framebuffer and an ImGui
// context whose IO the caller sets. `curvedit render` and the UI test driver are built on it.
#pragma once
#include "core/result.h"
#include "render/headless_context.h"
#include "render/offscreen.h"
#include "ui/editor.h"
#include "ui/frame.h"

#include <memory>
#include <optional>
#include <string>

namespace curvedit::ui {

struct HeadlessOptions {
    int width = 1280;    ///< logical size, ImGui units
    int height = 800;
    float scale = 1.0f;  ///< device pixels per unit: the picture is width*scale x height*scale
    int samples = 4;     ///< MSAA request of the offscreen target
};

class HeadlessRunner {
public:
    /// Creates the GL context, the target, ImGui (with its OpenGL3 backend) and the editor.
    /// Errors: no headless GL (the message says what is missing), no framebuffer.
    static core::Result<std::unique_ptr<HeadlessRunner>> create(const HeadlessOptions& options);
    ~HeadlessRunner();
    HeadlessRunner(const HeadlessRunner&) = delete;
    HeadlessRunner& operator=(const HeadlessRunner&) = delete;

    Editor& editor() { return *m_editor; }
    const HeadlessOptions& options() const { return m_options; }
    /// GL_RENDERER of the context (tests insist on llvmpipe for reproducible pixels).
    std::string glRenderer() const { return m_context.renderer(); }

    /// One frame with a fixed DeltaTime of 1/60 s (or `seconds`: a frame after a pause); the
    /// caller sets ImGui's IO before (mouse, keys). io.MouseWheel is consumed by the frame.
    void frame(float seconds = 1.0f / 60.0f);
    /// The last frame's pixels, top row first.
    render::Image capture() const { return m_target.read(); }

private:
    HeadlessRunner(HeadlessOptions options, render::HeadlessContext context, render::OffscreenTarget target);

    HeadlessOptions m_options;
    render::HeadlessContext m_context;  // destroyed last: every GL object needs it
    render::OffscreenTarget m_target;
    bool m_imguiReady = false;
    std::unique_ptr<Editor> m_editor;
};

}  // namespace curvedit::ui
