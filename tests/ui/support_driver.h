// Test support: drives the editor headless through ImGui's IO the way a person would, one change
// per frame (ImGui 1.86 has no input queue), with a fixed clock, no imgui.ini and the built-in
// font, on Mesa's llvmpipe. Menu items and fields are found by label through ui::ItemLocator.
#pragma once
#include "render/palette.h"
#include "ui/headless_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace curvedit::testing {

class UiDriver {
public:
    /// Forces llvmpipe (LIBGL_ALWAYS_SOFTWARE, GALLIUM_DRIVER) and creates the headless editor.
    /// ok() is false (with the reason in error()) when no context could be made or GL_RENDERER is
    /// not llvmpipe: tests assert on it, so they fail loudly instead of comparing other pixels.
    explicit UiDriver(ui::HeadlessOptions options = defaultOptions());
    static ui::HeadlessOptions defaultOptions() { return {960, 600, 1.0f, 4}; }

    bool ok() const { return m_runner != nullptr; }
    const std::string& error() const { return m_error; }
    ui::Editor& editor() { return m_runner->editor(); }
    model::Editor& model() { return m_runner->editor().model(); }

    /// Replaces the document (selecting its first curve) and lets the layout and zoom-to-fit settle.
    void load(model::Document doc);
    /// Runs n frames with the input as it stands.
    void frames(int n = 1);
    /// One frame that comes `seconds` after the last (the user waited), input as it stands.
    void wait(float seconds);

    // ---- mouse (ImGui units) -------------------------------------------------------------
    void moveTo(core::Vec2 p);                       ///< one frame
    void press(int button = 0);                      ///< one frame
    void release(int button = 0);                    ///< one frame
    void click(core::Vec2 p, int button = 0);        ///< move, press, release
    void doubleClick(core::Vec2 p);                  ///< move, press, release, press, release
    /// move to from, press, `steps` moves along the straight line, release.
    void drag(core::Vec2 from, core::Vec2 to, int steps = 8, int button = 0);
    /// Wheel notches (positive zooms in) with the mouse at p, for one frame.
    void wheel(core::Vec2 p, float notches);

    // ---- keys (ui::key codes) ----------------------------------------------------------------
    void keyDown(int key);   ///< one frame
    void keyUp(int key);     ///< one frame
    /// Presses and releases key with the given modifiers held (Ctrl+Shift+Z: tap(Z, true, true)).
    void tap(int key, bool ctrl = false, bool shift = false);
    /// Types text into the widget that has the keyboard, a character a frame.
    void type(const std::string& text);

    // ---- widgets by label ------------------------------------------------------------------
    /// Opens each menu of "Spline/Degree/3" in turn with the mouse and clicks the last item.
    ::testing::AssertionResult chooseMenu(const std::string& path);
    /// Clicks the widget recorded under this path (e.g. "Inspector/Curves/arch").
    ::testing::AssertionResult clickItem(const std::string& path);
    /// A click at this fraction of the widget's width (0 its left edge), on its middle line.
    ::testing::AssertionResult clickItemAt(const std::string& path, float fraction);
    /// Clicks the "+" (up) or "-" step button of the ImGui::InputInt recorded under this path.
    ::testing::AssertionResult clickStepButton(const std::string& path, bool up);

    /// The tooltip shown in the last frame (ImGui gives it a window of its own), if any.
    std::optional<ui::ItemRect> shownTooltip() const;

    /// The last frame's pixels.
    render::Image capture() const { return m_runner->capture(); }
    /// Screen position of a control of a curve, ImGui units.
    core::Vec2 screenOf(std::size_t curve, model::ControlRef control) { return editor().screenOf(curve, control); }

private:
    void applyInput();

    std::unique_ptr<ui::HeadlessRunner> m_runner;
    std::string m_error;
    core::Vec2 m_mouse{-1e6, -1e6};
    bool m_buttons[3] = {false, false, false};
    bool m_keys[512] = {};
    float m_wheel = 0.0f;
};

/// A small document for tests: an open cubic B-spline "arch" of 5 points and a Catmull-Rom "wave".
model::Document sampleDocument();
/// A document of one curve.
model::Document documentOf(const std::string& name, core::CurveSpec spec);
/// A document of one composite cubic Bézier curve (3k + 1 points).
model::Document cubicBezierDocument(const std::string& name, std::vector<core::Vec2> points);

/// Where the mouse goes to hover nothing (outside the window).
inline const core::Vec2 kAway{-500, -500};
/// A screen position on whole ImGui units (a pixel's corner), as a mouse gives.
inline core::Vec2 rounded(core::Vec2 p) { return {std::round(p.x), std::round(p.y)}; }
/// The largest channel difference between the pixel at screen position p and the colour
/// 0xRRGGBB (or c, alpha ignored).
int distanceTo(const render::Image& image, core::Vec2 p, std::uint32_t rgb);
int distanceTo(const render::Image& image, core::Vec2 p, render::Rgba c);

}  // namespace curvedit::testing
