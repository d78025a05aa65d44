// The frame sequence shared by every way of running the editor.
#include "ui/frame.h"

#include "render/palette.h"
#include "ui/editor.h"

#include <epoxy/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

namespace curvedit::ui {

void runFrame(Editor& editor, const FrameTarget& target) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    editor.buildUi();
    ImGui::Render();

    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    // The whole frame first (panels are translucent at their edges), then the canvas.
    const render::Rgba bg = render::kDarkPalette.background;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    editor.renderCanvas(target);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace curvedit::ui
