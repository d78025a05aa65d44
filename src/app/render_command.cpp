// `curvedit render`: open the document, run a few fixed-clock frames headless, write the PNG.
#include "app/render_command.h"

#include "ui/headless_runner.h"

#include "io/png_writer.h"

#include <imgui.h>

#include <charconv>
#include <cstdio>

namespace curvedit::app {

bool parseSize(const std::string& text, int& width, int& height) {
    const auto x = text.find_first_of("xX");
    if (x == std::string::npos) return false;
    int w = 0, h = 0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    auto r1 = std::from_chars(begin, begin + x, w);
    auto r2 = std::from_chars(begin + x + 1, end, h);
    if (r1.ec != std::errc{} || r1.ptr != begin + x || r2.ec != std::errc{} || r2.ptr != end) return false;
    if (w < 16 || h < 16 || w > 8192 || h > 8192) return false;
    width = w;
    height = h;
    return true;
}

int runRender(const RenderOptions& options) {
    ui::HeadlessOptions headless;
    headless.width = options.width;
    headless.height = options.height;
    headless.scale = options.scale;
    auto runner = ui::HeadlessRunner::create(headless);
    if (!runner) {
        std::fprintf(stderr, "curvedit render: %s\n", runner.error().message.c_str());
        return 1;
    }
    ui::Editor& editor = (*runner)->editor();
    editor.setRecoveryEnabled(false);
    if (auto status = editor.openFile(options.input); !status) {
        std::fprintf(stderr, "curvedit render: %s\n", status.error().message.c_str());
        return 1;
    }
    editor.viewOptions().canvasOnly = options.canvasOnly;
    // The mouse is nowhere: nothing is hovered, as in a screenshot taken with the pointer away.
    ImGui::GetIO().MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    for (int i = 0; i < options.frames; ++i) (*runner)->frame();
    render::Image image = (*runner)->capture();
    if (options.printHandles) {
        const auto& model = editor.model();
        std::printf("zoom %.17g\n", editor.camera().zoom);
        const ui::Rect canvas = editor.canvasRect();
        std::printf("canvas %.0f %.0f %.0f %.0f\n", canvas.min.x, canvas.min.y, canvas.max.x, canvas.max.y);
        for (std::size_t c = 0; c < model.curveCount(); ++c) {
            const auto& points = model.entry(c).spec.points;
            for (std::size_t i = 0; i < points.size(); ++i) {
                const core::Vec2 s = editor.screenOf(c, model::pointRef(i));
                std::printf("curve %zu point %zu screen %.3f %.3f doc %.17g %.17g\n", c, i, s.x, s.y,
                            points[i].x, points[i].y);
            }
        }
    }
    if (auto status = io::writePng(options.output, image.width, image.height, image.rgba); !status) {
        std::fprintf(stderr, "curvedit render: %s\n", status.error().message.c_str());
        return 1;
    }
    return 0;
}

}  // namespace curvedit::app
