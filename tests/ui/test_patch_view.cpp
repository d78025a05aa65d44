// The "B-spline patch" window: control-point drags, orbit and zoom through its input function,
// then the same gestures through ImGui's IO on a headless llvmpipe frame, with a golden; and its
// own undo history inside the editor (Ctrl+Z, Ctrl+Y, Edit menu while the window is focused).
#include "render/support_golden.h"

#include "render/headless_context.h"
#include "ui/imgui_setup.h"
#include "ui/editor.h"
#include "ui/keys.h"
#include "ui/patch_view.h"
#include "ui/support_driver.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

namespace curvedit {
namespace {

using ui::PatchPointer;
using ui::PatchView;

constexpr glm::dvec2 kViewport{480.0, 360.0};

glm::dvec2 screenOf(const PatchView& view, int index) {
    const auto s = view.camera().project(view.grid().controls()[static_cast<std::size_t>(index)]);
    EXPECT_TRUE(s);
    return s ? s->pixel : glm::dvec2(-1e9);
}

// Feeds what a person does, one change a frame: move there, press, move in steps, release.
void dragThrough(PatchView& view, glm::dvec2 from, glm::dvec2 to, int steps = 6) {
    view.handleInput({from, false, false, 0.0, true});
    view.handleInput({from, true, false, 0.0, true});
    for (int i = 1; i <= steps; ++i) view.handleInput({from + (to - from) * (double(i) / steps), true, false, 0.0, true});
    view.handleInput({to, false, false, 0.0, true});
}

TEST(PatchView, DefaultIsASixBySixBSplineWave) {
    PatchView view;
    EXPECT_EQ(view.grid().type(), core::PatchType::BSpline);
    EXPECT_EQ(view.grid().rows(), 6);
    EXPECT_EQ(view.grid().cols(), 6);
    double lo = 1e9, hi = -1e9;
    for (const auto& p : view.grid().controls()) {
        lo = std::min(lo, p.z);
        hi = std::max(hi, p.z);
    }
    EXPECT_GT(hi - lo, 1.0);  // a wave, not a flat sheet
    EXPECT_FALSE(view.scene().mesh.positions.empty());
}

TEST(PatchView, DraggingAControlMovesItUnderTheMouseAndReshapesOnlyNearbyPatches) {
    PatchView view;
    view.setViewportSize(kViewport);
    view.resetCamera();
    const int index = 1 * 6 + 1;  // P[1][1]: B-spline support is patches (0..1, 0..1) of 3x3
    const core::Vec3d before = view.grid().controls()[index];
    const auto meshBefore = view.scene().mesh.positions;
    const glm::dvec2 from = screenOf(view, index) + glm::dvec2(2.0, -1.0);  // grabbed a little off-centre
    const glm::dvec2 to = from + glm::dvec2(40.0, -30.0);

    view.handleInput({from, false, false, 0.0, true});
    EXPECT_EQ(view.hovered(), index);
    dragThrough(view, from, to);
    EXPECT_FALSE(view.dragging());
    EXPECT_EQ(view.selected(), index);

    const core::Vec3d after = view.grid().controls()[index];
    EXPECT_GT(glm::length(after - before), 0.2);
    // It followed the mouse exactly (keeping the grab offset) and stayed at its depth.
    const glm::dvec2 landed = screenOf(view, index);
    EXPECT_NEAR(landed.x, to.x - 2.0, 1e-6);
    EXPECT_NEAR(landed.y, to.y + 1.0, 1e-6);
    EXPECT_NEAR(glm::dot(after - before, view.camera().forward()), 0.0, 1e-9);

    // The surface changed where the control reaches and nowhere else (local control): vertices of
    // patch (2, 2), u and v in [2, 3], stay bit for bit.
    const auto& meshAfter = view.scene().mesh.positions;
    ASSERT_EQ(meshAfter.size(), meshBefore.size());
    const int res = view.resolution();
    const int stride = 3 * res + 1;
    std::size_t moved = 0, movedFar = 0;
    for (std::size_t i = 0; i < meshAfter.size(); ++i) {
        if (meshAfter[i] == meshBefore[i]) continue;
        ++moved;
        const int iu = static_cast<int>(i) % stride, iv = static_cast<int>(i) / stride;
        if (iu > 2 * res && iv > 2 * res) ++movedFar;
    }
    EXPECT_GT(moved, 100u);
    EXPECT_EQ(movedFar, 0u);
}

TEST(PatchView, DragOnEmptySpaceOrbitsAndAClickThereClearsTheSelection) {
    PatchView view;
    view.setViewportSize(kViewport);
    view.resetCamera();
    const auto controls = view.grid().controls();
    const double yaw = view.camera().yaw, pitch = view.camera().pitch;
    dragThrough(view, {10.0, 10.0}, {70.0, 30.0});  // the top-left corner is empty
    EXPECT_NEAR(view.camera().yaw, yaw - 60.0 * 3.0 / kViewport.y, 1e-12);
    EXPECT_NEAR(view.camera().pitch, pitch + 20.0 * 3.0 / kViewport.y, 1e-12);
    EXPECT_EQ(view.grid().controls(), controls);

    dragThrough(view, screenOf(view, 0), screenOf(view, 0) + glm::dvec2(5.0, 5.0));
    EXPECT_EQ(view.selected(), 0);
    dragThrough(view, {10.0, 10.0}, {10.0, 10.0});
    EXPECT_EQ(view.selected(), -1);
}

TEST(PatchView, WheelZoomsOnlyOverTheView) {
    PatchView view;
    view.setViewportSize(kViewport);
    const double distance = view.camera().distance;
    view.handleInput({{200.0, 200.0}, false, false, 2.0, false});
    EXPECT_EQ(view.camera().distance, distance);
    view.handleInput({{200.0, 200.0}, false, false, 2.0, true});
    EXPECT_NEAR(view.camera().distance, distance * 0.85 * 0.85, 1e-12);
}

// The wheel stops where the patch would be a few pixels or the eye inside the surface (60
// notches in or 25 out had both), and takes the view back from beyond either limit.
TEST(PatchView, WheelZoomStaysWithinTheControlsReach) {
    PatchView view;
    view.setViewportSize(kViewport);
    const std::vector<core::Vec3d>& controls = view.grid().controls();
    core::Vec3d lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const core::Vec3d& c : controls) lo = glm::min(lo, c), hi = glm::max(hi, c);
    const double radius = 0.5 * glm::length(hi - lo);
    for (int i = 0; i < 60; ++i) view.handleInput({{200.0, 200.0}, false, false, 1.0, true});
    EXPECT_NEAR(view.camera().distance, PatchView::kNearestZoom * radius, 1e-9 * radius);
    for (int i = 0; i < 60; ++i) view.handleInput({{200.0, 200.0}, false, false, -1.0, true});
    EXPECT_NEAR(view.camera().distance, PatchView::kFarthestZoom * radius, 1e-9 * radius);
    view.camera().distance = 100.0 * radius;  // e.g. after the controls shrank
    view.handleInput({{200.0, 200.0}, false, false, 1.0, true});
    EXPECT_NEAR(view.camera().distance, 85.0 * radius, 1e-9 * radius) << "zooms back in from beyond";
}

// Controls stay within kMaxCoordinate: at 1e30 (typed into the field) Reset view showed nothing.
TEST(PatchView, AControlIsKeptWithinReach) {
    PatchView view;
    view.setControl(7, {1e30, -1e30, 5.0});
    const core::Vec3d c = view.grid().controls()[7];
    EXPECT_EQ(c, core::Vec3d(PatchView::kMaxCoordinate, -PatchView::kMaxCoordinate, 5.0));
}

TEST(PatchView, PressOutsideThenMovingInDoesNotGrab) {
    PatchView view;
    view.setViewportSize(kViewport);
    view.resetCamera();
    const glm::dvec2 p = screenOf(view, 14);
    view.handleInput({p, true, false, 0.0, false});  // pressed elsewhere (over a slider, say)
    view.handleInput({p, true, false, 0.0, true});
    view.handleInput({p + glm::dvec2(30.0, 0.0), true, false, 0.0, true});
    EXPECT_FALSE(view.dragging());
    EXPECT_EQ(view.selected(), -1);
}

TEST(PatchView, TypeAndSizeFollowTheFamilyRules) {
    PatchView view;
    view.setType(core::PatchType::Bezier);
    EXPECT_EQ(view.grid().type(), core::PatchType::Bezier);
    EXPECT_EQ(view.grid().rows(), 7);  // 6 is not 3k+1: the nearest is 7
    EXPECT_EQ(view.grid().patchesU(), 2);
    view.setSize(11, 16);
    EXPECT_EQ(view.grid().rows(), 10);
    EXPECT_EQ(view.grid().cols(), 16);
    view.setType(core::PatchType::BSpline);
    view.setSize(2, 40);
    EXPECT_EQ(view.grid().rows(), 4);
    EXPECT_EQ(view.grid().cols(), 16);
    EXPECT_EQ(view.grid().patchesU(), 13);
    view.setResolution(100);
    EXPECT_EQ(view.resolution(), PatchView::kMaxResolution);
    EXPECT_EQ(view.scene().mesh.positions.size(),
              static_cast<std::size_t>((13 * 32 + 1) * (1 * 32 + 1)));
}

// ---- through ImGui ---------------------------------------------------------------------------

// One headless ImGui frame loop around the window alone, on llvmpipe.
class ImGuiPatchHarness {
public:
    static constexpr int kWidth = 720;
    static constexpr int kHeight = 600;

    ImGuiPatchHarness() {
        setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
        setenv("GALLIUM_DRIVER", "llvmpipe", 1);
        auto context = render::HeadlessContext::create();
        if (!context) {
            m_error = context.error().message;
            return;
        }
        m_context.emplace(std::move(context).value());
        if (m_context->renderer().find("llvmpipe") == std::string::npos) {
            m_error = "GL_RENDERER is " + m_context->renderer() + ", not llvmpipe";
            return;
        }
        auto target = render::OffscreenTarget::create(kWidth, kHeight, 4);
        if (!target) {
            m_error = target.error().message;
            return;
        }
        m_target.emplace(std::move(target).value());
        ui::createImGui(ui::UiScale{1.0f, 1.0f});
        m_imgui = ImGui_ImplOpenGL3_Init("#version 330 core");
        if (!m_imgui) m_error = "ImGui's OpenGL3 backend did not start";
        m_view = std::make_unique<PatchView>();
    }
    ~ImGuiPatchHarness() {
        m_view.reset();  // its GL objects go while the context lives
        if (m_imgui) ImGui_ImplOpenGL3_Shutdown();
        if (m_target) ui::destroyImGui();
    }

    bool ok() const { return m_error.empty(); }
    const std::string& error() const { return m_error; }
    PatchView& view() { return *m_view; }

    void frame() {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.DeltaTime = 1.0f / 60.0f;
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(20.0f, 20.0f), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(680.0f, 560.0f), ImGuiCond_Always);
        bool open = true;
        m_view->draw(&open);
        ImGui::Render();
        m_target->bind();
        glClearColor(0.08f, 0.09f, 0.11f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    void moveTo(glm::dvec2 p) {
        ImGui::GetIO().MousePos = ImVec2(float(p.x), float(p.y));
        frame();
    }
    void button(bool down) {
        ImGui::GetIO().MouseDown[0] = down;
        frame();
    }
    render::Image capture() const { return m_target->read(); }

private:
    std::string m_error;
    std::optional<render::HeadlessContext> m_context;
    std::optional<render::OffscreenTarget> m_target;
    bool m_imgui = false;
    std::unique_ptr<PatchView> m_view;
};

TEST(PatchViewWindow, DragsAControlThroughImGuiAndShowsIt) {
    ImGuiPatchHarness h;
    ASSERT_TRUE(h.ok()) << h.error();
    for (int i = 0; i < 3; ++i) h.frame();  // layout settles: the view knows its size and place
    EXPECT_TRUE(testing::matchesGolden("patch", "window_default", h.capture()));

    const int index = 2 * 6 + 3;
    const core::Vec3d before = h.view().grid().controls()[index];
    const auto meshBefore = h.view().scene().mesh.positions;
    // ImGui reports float positions: grab at the marker's centre rounded to a pixel.
    const glm::dvec2 at = glm::round(h.view().viewOrigin() + screenOf(h.view(), index));
    const glm::dvec2 delta{40.0, -30.0};
    h.moveTo(at);
    EXPECT_EQ(h.view().hovered(), index);
    h.button(true);
    for (int i = 1; i <= 5; ++i) h.moveTo(at + delta * (i / 5.0));
    h.button(false);
    h.frame();

    EXPECT_EQ(h.view().selected(), index);
    const core::Vec3d after = h.view().grid().controls()[index];
    EXPECT_GT(glm::length(after - before), 0.2);
    const glm::dvec2 landed = h.view().viewOrigin() + screenOf(h.view(), index);
    EXPECT_NEAR(landed.x, at.x + delta.x, 0.51);  // the marker's centre sat within half a pixel
    EXPECT_NEAR(landed.y, at.y + delta.y, 0.51);
    EXPECT_NE(h.view().scene().mesh.positions, meshBefore);
    EXPECT_TRUE(testing::matchesGolden("patch", "window_dragged", h.capture()));

    // A drag on empty space (the view's top-left) turns the camera and moves no control.
    const auto controls = h.view().grid().controls();
    const double yaw = h.view().camera().yaw;
    const glm::dvec2 corner = h.view().viewOrigin() + glm::dvec2(12.0, 12.0);
    h.moveTo(corner);
    h.button(true);
    h.moveTo(corner + glm::dvec2(60.0, 0.0));
    h.button(false);
    EXPECT_LT(h.view().camera().yaw, yaw - 0.1);
    EXPECT_EQ(h.view().grid().controls(), controls);
}

// The row under the toolbar shows a hint, or the selected control's fields: both take one frame
// height, so selecting a control (or losing the selection) leaves the view's size, and with it
// every other control's place on screen, where it was.
TEST(PatchViewWindow, SelectingAControlDoesNotMoveTheView) {
    ImGuiPatchHarness h;
    ASSERT_TRUE(h.ok()) << h.error();
    for (int i = 0; i < 3; ++i) h.frame();
    const glm::dvec2 viewport = h.view().camera().viewportSize, origin = h.view().viewOrigin();
    const int other = 4 * 6 + 1;
    const glm::dvec2 otherAt = h.view().viewOrigin() + screenOf(h.view(), other);
    const int index = 2 * 6 + 3;
    const glm::dvec2 at = glm::round(h.view().viewOrigin() + screenOf(h.view(), index));
    h.moveTo(at);
    h.button(true);
    h.button(false);
    for (int i = 0; i < 2; ++i) h.frame();
    ASSERT_EQ(h.view().selected(), index);
    EXPECT_EQ(h.view().camera().viewportSize, viewport);
    EXPECT_EQ(h.view().viewOrigin(), origin);
    const glm::dvec2 otherNow = h.view().viewOrigin() + screenOf(h.view(), other);
    EXPECT_NEAR(otherNow.x, otherAt.x, 1e-9);
    EXPECT_NEAR(otherNow.y, otherAt.y, 1e-9);

    // A click on empty space clears the selection: the hint comes back in the same room.
    const glm::dvec2 corner = h.view().viewOrigin() + glm::dvec2(12.0, 12.0);
    h.moveTo(corner);
    h.button(true);
    h.button(false);
    for (int i = 0; i < 2; ++i) h.frame();
    ASSERT_EQ(h.view().selected(), -1);
    EXPECT_EQ(h.view().camera().viewportSize, viewport);
}

TEST(PatchViewWindow, TheTypeComboAndTheSizeSliderWorkThroughImGui) {
    ImGuiPatchHarness h;
    ASSERT_TRUE(h.ok()) << h.error();
    for (int i = 0; i < 3; ++i) h.frame();
    const auto centre = [&](const char* name) {
        const auto r = h.view().widgetRect(name);
        EXPECT_TRUE(r) << name;
        return r ? glm::round(0.5 * (r->first + r->second)) : glm::dvec2(-100.0);
    };
    const auto click = [&](glm::dvec2 at) {
        h.moveTo(at);
        h.button(true);
        h.button(false);
        h.frame();
    };
    // Type > Bézier: a Bézier grid of 3k+1 controls per side, the surface redrawn.
    click(centre("Type"));
    click(centre("Type/Bezier"));
    ASSERT_EQ(h.view().grid().type(), core::PatchType::Bezier);
    EXPECT_EQ((h.view().grid().rows() - 1) % 3, 0);
    EXPECT_EQ((h.view().grid().cols() - 1) % 3, 0);
    h.moveTo({-100.0, -100.0});
    h.frame();
    EXPECT_TRUE(testing::matchesGolden("patch", "window_bezier", h.capture()));

    // Back to B-spline, then the slider's ends: rows at the far right of its first part (16),
    // columns at the far left of its second (4): the grid sizes of the issue, 4 to 16.
    click(centre("Type"));
    click(centre("Type/B-spline"));
    ASSERT_EQ(h.view().grid().type(), core::PatchType::BSpline);
    const auto size = h.view().widgetRect("Size");
    ASSERT_TRUE(size);
    const double y = std::round(0.5 * (size->first.y + size->second.y));
    const double half = 0.5 * (size->second.x - size->first.x);
    click({std::round(size->first.x + half - 4.0), y});
    EXPECT_EQ(h.view().grid().rows(), PatchView::kMaxSize);
    click({std::round(size->first.x + half + 5.0), y});
    EXPECT_EQ(h.view().grid().cols(), PatchView::kMinSize);
    EXPECT_EQ(h.view().grid().controls().size(), static_cast<std::size_t>(PatchView::kMaxSize * PatchView::kMinSize));
    h.moveTo({-100.0, -100.0});
    h.frame();
    EXPECT_TRUE(testing::matchesGolden("patch", "window_16x4", h.capture()));
}

TEST(PatchViewWindow, ADragUploadsOnlyTheMeshRowsTheControlReaches) {
    ImGuiPatchHarness h;
    ASSERT_TRUE(h.ok()) << h.error();
    PatchView& view = h.view();
    view.setSize(16, 16);
    view.setViewportSize(kViewport);
    view.resetCamera();
    ASSERT_TRUE(view.render(1.0f));
    const std::size_t vertices = view.scene().mesh.positions.size();
    EXPECT_EQ(view.lastMeshUploadBytes(), vertices * 6 * sizeof(float));
    const render::Image before = view.readback();
    const std::size_t renders = view.renderCount();
    ASSERT_TRUE(view.render(1.0f));
    EXPECT_EQ(view.lastMeshUploadBytes(), 0u);  // nothing changed: nothing sent, nothing drawn
    EXPECT_EQ(view.renderCount(), renders);
    const render::OrbitCamera saved = view.camera();
    view.camera().zoomBySteps(0.5);
    ASSERT_TRUE(view.render(1.0f));
    EXPECT_EQ(view.renderCount(), renders + 1);
    view.camera() = saved;
    ASSERT_TRUE(view.render(1.0f));
    EXPECT_EQ(view.readback().rgba, before.rgba);

    const glm::dvec2 p = screenOf(view, 0);
    dragThrough(view, p, p + glm::dvec2(0.0, -40.0));
    ASSERT_EQ(view.selected(), 0);
    ASSERT_TRUE(view.render(1.0f));
    // P[0][0] reaches patch (0, 0) only: rows 0..12 of the 13 * 12 + 1 = 157-vertex-wide mesh.
    EXPECT_EQ(view.lastMeshUploadBytes(), 13u * 157u * 6u * sizeof(float));
    const render::Image after = view.readback();
    ASSERT_EQ(after.rgba.size(), before.rgba.size());
    EXPECT_NE(after.rgba, before.rgba);
}

// ---- undo, inside the editor -------------------------------------------------------------------

TEST(PatchViewUndo, EachDragIsOneStepUndoneAndRedoneWhileTheWindowHasFocus) {
    testing::UiDriver d;
    ASSERT_TRUE(d.ok()) << d.error();
    d.load(testing::sampleDocument());
    // A document edit first, so that it is clear which history each Ctrl+Z goes to.
    const core::Vec2 p1 = d.model().entry(0).spec.points[1];
    const core::Vec2 at1 = glm::round(d.screenOf(0, model::pointRef(1)));
    d.drag(at1, at1 + core::Vec2(0, -30));
    ASSERT_EQ(d.model().history().undoCount(), 1u);
    const core::Vec2 moved1 = d.model().entry(0).spec.points[1];
    ASSERT_NE(moved1, p1);

    ASSERT_TRUE(d.chooseMenu("View/B-spline Patch (3D)"));
    d.frames(3);
    PatchView& view = d.editor().patchView();
    const auto original = view.grid().controls();
    const auto meshBefore = view.scene().mesh.positions;
    auto dragControl = [&](int index, glm::dvec2 delta) {
        const glm::dvec2 at = glm::round(view.viewOrigin() + screenOf(view, index));
        d.moveTo({at.x, at.y});
        EXPECT_EQ(view.hovered(), index);
        d.drag({at.x, at.y}, {at.x + delta.x, at.y + delta.y}, 6);
        d.frames(1);
    };
    const int a = 2 * 6 + 3, b = 3 * 6 + 2;
    dragControl(a, {40.0, -30.0});
    const auto afterFirst = view.grid().controls();
    ASSERT_NE(afterFirst, original);
    EXPECT_EQ(view.undoCount(), 1u) << "one drag, one step (however many frames it took)";
    EXPECT_TRUE(view.ownsUndo());
    dragControl(b, {-30.0, 20.0});
    const auto afterSecond = view.grid().controls();
    ASSERT_NE(afterSecond, afterFirst);
    EXPECT_EQ(view.undoCount(), 2u);
    EXPECT_EQ(d.model().history().undoCount(), 1u) << "patch edits stay out of the document's history";

    d.tap(ui::key::Z, true);
    EXPECT_EQ(view.grid().controls(), afterFirst);
    EXPECT_EQ(d.model().entry(0).spec.points[1], moved1) << "the document is left alone";
    // The Edit menu takes the keyboard from the window for a moment; undo still means the patch.
    ASSERT_TRUE(d.chooseMenu("Edit/Undo"));
    EXPECT_EQ(view.grid().controls(), original);
    EXPECT_EQ(view.redoCount(), 2u);
    EXPECT_EQ(view.scene().mesh.positions, meshBefore) << "undone: the very surface from before the drags";
    EXPECT_EQ(view.selected(), a) << "the control the undone step moved is selected, to show it";
    d.moveTo({-500, -500});
    d.frames(2);
    EXPECT_TRUE(testing::matchesGolden("patch", "editor_undone", view.readback()));
    d.tap(ui::key::Y, true);
    EXPECT_EQ(view.grid().controls(), afterFirst);
    d.tap(ui::key::Z, true, true);  // Ctrl+Shift+Z redoes too
    EXPECT_EQ(view.grid().controls(), afterSecond);
    EXPECT_EQ(view.undoCount(), 2u);
    EXPECT_EQ(view.redoCount(), 0u);

    // A click in the inspector moves the work back to the document: Ctrl+Z undoes its drag.
    ASSERT_TRUE(d.editor().locator().find("Inspector/Curves/arch"));
    ASSERT_TRUE(d.clickItem("Inspector/Curves/arch"));
    d.frames(1);
    EXPECT_FALSE(view.ownsUndo());
    d.tap(ui::key::Z, true);
    EXPECT_EQ(d.model().entry(0).spec.points[1], p1);
    EXPECT_EQ(view.grid().controls(), afterSecond);
}

}  // namespace
}  // namespace curvedit
