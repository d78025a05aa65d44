// Headless editor frames: EGL context, offscreen target, ImGui with a fixed clock.
#include "ui/headless_runner.h"

#include "ui/imgui_setup.h"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

namespace curvedit::ui {

core::Result<std::unique_ptr<HeadlessRunner>> HeadlessRunner::create(const HeadlessOptions& options) {
    if (options.width < 1 || options.height < 1 || !(options.scale > 0.0f)) {
        return core::makeError("headless frame: size and scale must be positive");
    }
    auto context = render::HeadlessContext::create();
    if (!context) return context.error();
    const int w = static_cast<int>(options.width * options.scale + 0.5f);
    const int h = static_cast<int>(options.height * options.scale + 0.5f);
    auto target = render::OffscreenTarget::create(w, h, options.samples);
    if (!target) return target.error();
    std::unique_ptr<HeadlessRunner> runner(
        new HeadlessRunner(options, std::move(context).value(), std::move(target).value()));

    createImGui(UiScale{options.scale, options.scale});
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
        destroyImGui();
        return core::makeError("headless frame: ImGui's OpenGL3 backend could not load GL");
    }
    runner->m_imguiReady = true;
    runner->m_editor = std::make_unique<Editor>();
    return runner;
}

HeadlessRunner::HeadlessRunner(HeadlessOptions options, render::HeadlessContext context,
                               render::OffscreenTarget target)
    : m_options(options), m_context(std::move(context)), m_target(std::move(target)) {}

HeadlessRunner::~HeadlessRunner() {
    // Reverse order of creation, while the GL context still exists.
    m_editor.reset();
    if (m_imguiReady) {
        ImGui_ImplOpenGL3_Shutdown();
        destroyImGui();
    }
}

void HeadlessRunner::frame(float seconds) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(m_options.width), static_cast<float>(m_options.height));
    io.DisplayFramebufferScale = ImVec2(m_options.scale, m_options.scale);
    io.DeltaTime = seconds;  // a fixed clock: the same frames give the same pixels
    runFrame(*m_editor, {m_target.width(), m_target.height(), m_options.scale, m_target.drawFramebuffer()});
}

}  // namespace curvedit::ui
