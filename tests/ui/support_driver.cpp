// The UI test driver: input into ImGui's IO one change per frame, frames at a fixed clock.
#include "ui/support_driver.h"

#include "ui/keys.h"

#include <imgui.h>
#include <imgui_internal.h>  // the tooltip's window

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace curvedit::testing {

UiDriver::UiDriver(ui::HeadlessOptions options) {
    // Before the first context: goldens are only meaningful on Mesa's software rasteriser.
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    // Autosaves of untitled test documents go to the build tree, not to the user's home.
    setenv("XDG_STATE_HOME", (std::string(CURVEDIT_BINARY_DIR) + "/ui_test_state").c_str(), 1);
    auto runner = ui::HeadlessRunner::create(options);
    if (!runner) {
        m_error = runner.error().message;
        return;
    }
    const std::string renderer = (*runner)->glRenderer();
    if (renderer.find("llvmpipe") == std::string::npos) {
        m_error = "GL_RENDERER is \"" + renderer + "\", not llvmpipe: goldens would not be comparable";
        return;
    }
    m_runner = std::move(runner).value();
    frames(2);
}

void UiDriver::load(model::Document doc) {
    auto status = model().setDocument(std::move(doc));
    EXPECT_TRUE(status.ok()) << (status.ok() ? "" : status.error().message);
    if (model().curveCount() > 0) model().selectCurve(0);
    editor().zoomToFit();
    frames(3);
    // Fitting uses the canvas size of the frame before; once more now that the layout is final.
    editor().zoomToFit();
    frames(2);
}

void UiDriver::applyInput() {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(static_cast<float>(m_mouse.x), static_cast<float>(m_mouse.y));
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = m_buttons[b];
    for (int k = 0; k < 512; ++k) io.KeysDown[k] = m_keys[k];
    // As the GLFW backend of 1.86 does: modifiers follow the modifier keys.
    io.KeyCtrl = m_keys[ui::key::LeftControl] || m_keys[ui::key::RightControl];
    io.KeyShift = m_keys[ui::key::LeftShift] || m_keys[ui::key::RightShift];
    io.KeyAlt = m_keys[ui::key::LeftAlt] || m_keys[ui::key::RightAlt];
    io.KeySuper = m_keys[ui::key::LeftSuper] || m_keys[ui::key::RightSuper];
    io.MouseWheel = m_wheel;
    m_wheel = 0.0f;
}

void UiDriver::frames(int n) {
    for (int i = 0; i < n; ++i) {
        applyInput();
        m_runner->frame();
    }
}

void UiDriver::wait(float seconds) {
    applyInput();
    m_runner->frame(seconds);
}

void UiDriver::moveTo(core::Vec2 p) {
    m_mouse = p;
    frames(1);
}

void UiDriver::press(int button) {
    m_buttons[button] = true;
    frames(1);
}

void UiDriver::release(int button) {
    m_buttons[button] = false;
    frames(1);
}

void UiDriver::click(core::Vec2 p, int button) {
    moveTo(p);
    press(button);
    release(button);
}

void UiDriver::doubleClick(core::Vec2 p) {
    moveTo(p);
    press();
    release();
    press();
    release();
}

void UiDriver::drag(core::Vec2 from, core::Vec2 to, int steps, int button) {
    moveTo(from);
    press(button);
    for (int i = 1; i <= steps; ++i) moveTo(from + (to - from) * (static_cast<double>(i) / steps));
    release(button);
}

void UiDriver::wheel(core::Vec2 p, float notches) {
    moveTo(p);
    m_wheel = notches;
    frames(1);
}

void UiDriver::keyDown(int key) {
    m_keys[key] = true;
    frames(1);
}

void UiDriver::keyUp(int key) {
    m_keys[key] = false;
    frames(1);
}

void UiDriver::tap(int key, bool ctrl, bool shift) {
    if (ctrl) keyDown(ui::key::LeftControl);
    if (shift) keyDown(ui::key::LeftShift);
    keyDown(key);
    keyUp(key);
    if (shift) keyUp(ui::key::LeftShift);
    if (ctrl) keyUp(ui::key::LeftControl);
}

::testing::AssertionResult UiDriver::clickItem(const std::string& path) {
    auto rect = editor().locator().find(path);
    if (!rect) return ::testing::AssertionFailure() << "no widget \"" << path << "\" in the last frame";
    const ImVec2 c = rect->center();
    click({c.x, c.y});
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult UiDriver::clickStepButton(const std::string& path, bool up) {
    auto rect = editor().locator().find(path);
    if (!rect) return ::testing::AssertionFailure() << "no widget \"" << path << "\" in the last frame";
    // InputInt's buttons sit at its right end, "-" then "+", each a frame high and square.
    const float button = ImGui::GetFrameHeight(), gap = ImGui::GetStyle().ItemInnerSpacing.x;
    const float plus = rect->max.x - 0.5f * button;
    click({std::round(up ? plus : plus - button - gap), std::round(rect->center().y)});
    return ::testing::AssertionSuccess();
}

void UiDriver::type(const std::string& text) {
    for (char c : text) {
        ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
        frames(1);
    }
}

::testing::AssertionResult UiDriver::clickItemAt(const std::string& path, float fraction) {
    auto rect = editor().locator().find(path);
    if (!rect) return ::testing::AssertionFailure() << "no widget \"" << path << "\" in the last frame";
    const ImVec2 c = rect->center();
    click({std::round(rect->min.x + fraction * (rect->max.x - rect->min.x)), c.y});
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult UiDriver::chooseMenu(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream in(path);
    for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
    if (parts.size() < 2) return ::testing::AssertionFailure() << "\"" << path << "\" names no menu item";
    std::string prefix;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        prefix += (i ? "/" : "") + parts[i];
        auto rect = editor().locator().find(prefix);
        if (!rect) {
            return ::testing::AssertionFailure() << "menu item \"" << prefix << "\" was not drawn (choosing " << path << ")";
        }
        const ImVec2 c = rect->center();
        if (i == 0 || i + 1 == parts.size()) {
            click({c.x, c.y});  // the bar opens its menu on a click; an item acts on release
        } else {
            moveTo({c.x, c.y});  // a submenu opens on hover
            frames(2);
        }
    }
    frames(2);
    return ::testing::AssertionSuccess();
}

model::Document cubicBezierDocument(const std::string& name, std::vector<core::Vec2> points) {
    model::Document doc;
    model::CurveEntry e;
    e.name = name;
    e.spec.type = core::CurveType::Bezier;
    e.spec.degree = 3;
    e.spec.points = std::move(points);
    doc.curves.push_back(e);
    return doc;
}

model::Document documentOf(const std::string& name, core::CurveSpec spec) {
    model::Document doc;
    model::CurveEntry e;
    e.name = name;
    e.spec = std::move(spec);
    doc.curves.push_back(std::move(e));
    return doc;
}

model::Document sampleDocument() {
    model::Document doc;
    model::CurveEntry arch;
    arch.name = "arch";
    arch.spec.type = core::CurveType::BSpline;
    arch.spec.degree = 3;
    arch.spec.knotKind = core::KnotKind::Clamped;
    arch.spec.points = {{0, 0}, {100, 200}, {300, 200}, {400, 0}, {520, 120}};
    doc.curves.push_back(arch);
    model::CurveEntry wave;
    wave.name = "wave";
    wave.spec.type = core::CurveType::CatmullRom;
    wave.spec.points = {{0, -100}, {100, -50}, {200, -150}, {300, -60}, {400, -120}};
    doc.curves.push_back(wave);
    return doc;
}

int distanceTo(const render::Image& image, core::Vec2 p, std::uint32_t rgb) {
    const std::uint8_t* px = image.pixel(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    const int want[3] = {static_cast<int>(rgb >> 16) & 0xff, static_cast<int>(rgb >> 8) & 0xff, static_cast<int>(rgb) & 0xff};
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(px[c] - want[c]));
    return worst;
}

int distanceTo(const render::Image& image, core::Vec2 p, render::Rgba c) {
    auto channel = [](float v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return distanceTo(image, p, channel(c.r) << 16 | channel(c.g) << 8 | channel(c.b));
}

std::optional<ui::ItemRect> UiDriver::shownTooltip() const {
    for (ImGuiWindow* w : GImGui->Windows)
        if (w->Active && (w->Flags & ImGuiWindowFlags_Tooltip)) return ui::ItemRect{w->Pos, ImVec2(w->Pos.x + w->Size.x, w->Pos.y + w->Size.y)};
    return std::nullopt;
}

}  // namespace curvedit::testing
