// curvedit's entry point: the command line (CLI11). No subcommand opens the editor window;
// `render` draws it headless; the document commands come from io's cli_document_commands.
#include "app/cli_document_commands.h"
#include "app/render_command.h"
#include "app/window_glfw.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>
#include <optional>
#include <string>

#ifndef CURVEDIT_VERSION
#define CURVEDIT_VERSION "0.1.0"
#endif

namespace {

// The example a bare `curvedit` opens: from the source tree it was built in, or installed beside
// the executable (share/curvedit/examples). None found: the editor's built-in sample.
std::optional<std::filesystem::path> defaultExample() {
    namespace fs = std::filesystem;
    std::vector<fs::path> folders;
    if (const char* env = std::getenv("CURVEDIT_EXAMPLES")) folders.emplace_back(env);
#ifdef CURVEDIT_EXAMPLES_DIR
    folders.emplace_back(CURVEDIT_EXAMPLES_DIR);
#endif
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) folders.push_back(exe.parent_path().parent_path() / "share/curvedit/examples");
    for (const fs::path& folder : folders) {
        for (const char* name : {"glyph.json", "bspline.json"}) {
            if (fs::is_regular_file(folder / name, ec)) return folder / name;
        }
    }
    return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace curvedit;
    CLI::App cli{"curvedit: a spline curve editor (Polyline, Hermite, Bezier, Catmull-Rom, B-spline, NURBS)",
                 "curvedit"};
    cli.set_version_flag("--version", std::string("curvedit ") + CURVEDIT_VERSION);
    cli.require_subcommand(0, 1);

    std::string file;
    cli.add_option("file", file, "Document to open in the editor (default: an example)");

    app::RenderOptions render;
    std::string size = "1280x800";
    std::string input, output;
    CLI::App* renderCmd = cli.add_subcommand(
        "render", "Draw the editor (menus and panels, or the canvas alone) into a PNG, without a display");
    renderCmd->add_option("file", input, "Document to draw")->required();
    renderCmd->add_option("-o,--output", output, "PNG file to write")->required();
    renderCmd->add_option("--size", size, "Logical size WxH (default 1280x800)");
    renderCmd->add_option("--scale", render.scale, "Pixels per unit, e.g. 2 for HiDPI (default 1)")
        ->check(CLI::Range(0.5f, 4.0f));
    renderCmd->add_flag("--canvas-only", render.canvasOnly, "Only the canvas, without menus and panels");
    renderCmd->add_flag("--print-handles", render.printHandles,
                        "Print the zoom and where each control point is drawn (for scripted clicks)");

    int documentExit = -1;  // set by sample/export/import/check when one of them ran
    app::addDocumentCommands(cli, documentExit);

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 answers --help/--version with 0; every other parse problem is a usage error,
        // said in one line that names the command like every other curvedit message.
        if (e.get_exit_code() == 0) return cli.exit(e);
        std::string command = "curvedit";
        for (const CLI::App* sub : cli.get_subcommands()) command += " " + sub->get_name();
        std::fprintf(stderr, "%s: %s (see %s --help)\n", command.c_str(), e.what(), command.c_str());
        return 2;
    }

    if (documentExit >= 0) return documentExit;
    if (*renderCmd) {
        if (!app::parseSize(size, render.width, render.height)) {
            std::fprintf(stderr, "curvedit render: --size %s: expected WxH, e.g. 1280x800 (16 to 8192)\n",
                         size.c_str());
            return 2;
        }
        render.input = input;
        render.output = output;
        return app::runRender(render);
    }

    app::WindowOptions window;
    if (!file.empty()) window.file = file;
    else window.file = defaultExample();
    return app::runWindow(window);
}
