// The "B-spline patch" window: a bicubic B-spline or Bézier patch over a 4x4 .. 16x16 control
// grid in a 3D view (orbit, zoom, pan) whose control points can be dragged, the surface following.
// Its edits have their own undo history (the patch is not part of the document): one step per
// drag, field edit, type or size change and shape reset.
#pragma once
#include "core/patch.h"
#include "core/result.h"
#include "render/offscreen.h"
#include "render/orbit_camera.h"
#include "render/patch_scene.h"
#include "render/surface_pass.h"

#include <glm/vec2.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace curvedit::ui {

/// One frame of mouse input to the 3D view: logical pixels relative to the view's top-left
/// corner, buttons as they are now (presses and releases are found by comparing with the frame
/// before, as ImGui 1.86 reports them).
struct PatchPointer {
    glm::dvec2 position{0.0};
    bool left = false;    ///< drags a control point, or orbits when pressed on empty space
    bool pan = false;     ///< the middle or right button: moves the target
    double wheel = 0.0;   ///< notches this frame, positive zooms in
    bool hovered = false; ///< over the view and not behind another window
};

class PatchView {
public:
    static constexpr int kMinSize = 4;
    static constexpr int kMaxSize = 16;
    static constexpr int kMinResolution = 2;
    static constexpr int kMaxResolution = 32;
    /// How near (logical pixels) the mouse must be to a marker to hover or grab it.
    static constexpr double kPickRadius = 9.0;
    /// Controls stay within this of the origin in each coordinate (the wave is a few units
    /// across): typed or dragged further, they are clamped. At 1e30 the camera's fit and the
    /// depth range gave out, and Reset view showed nothing at all.
    static constexpr double kMaxCoordinate = 1000.0;
    /// The wheel zooms between these multiples of the controls' radius (eye to target; the radius
    /// of OrbitCamera::boxSphere): out of them the patch shrank to a few pixels, or the eye went
    /// into the surface.
    static constexpr double kNearestZoom = 0.25, kFarthestZoom = 25.0;

    /// The default: a 6x6 B-spline grid over a wave, framed for a 560 x 420 view. No GL needed
    /// until draw() or render().
    PatchView();
    ~PatchView();
    PatchView(const PatchView&) = delete;
    PatchView& operator=(const PatchView&) = delete;

    /// The ImGui window (between NewFrame and Render; needs GL). `open` is its close box (may be
    /// null). Draws the 3D view into its own texture and shows it with the widgets above it.
    void draw(bool* open);

    /// Where draw() put a widget last frame, screen corners (for tests through ImGui): "Type",
    /// "Type/B-spline" and "Type/Bezier" (while the combo is open), "Size" (the two-part slider,
    /// rows then columns, or patches per side for Bézier grids). Null when not drawn.
    std::optional<std::pair<glm::dvec2, glm::dvec2>> widgetRect(const std::string& name) const;

    /// Handles one frame of input, as draw() does with ImGui's mouse. True when something changed.
    bool handleInput(const PatchPointer& pointer);
    /// The view's size in logical pixels (draw() sets it from the window every frame).
    void setViewportSize(glm::dvec2 size);

    // ---- the patch ---------------------------------------------------------------------------
    /// Switching type or size starts again from the wave at that size; Bézier sizes are rounded
    /// to the nearest 3k+1 (4, 7, 10, 13, 16).
    void setType(core::PatchType type);
    void setSize(int rows, int cols);
    void setResolution(int resolution);
    /// Moves one control (as a drag does) and re-tessellates.
    void setControl(int index, const core::Vec3d& position);
    /// Frames the controls with the default angles.
    void resetCamera();

    // ---- undo ----------------------------------------------------------------------------------
    /// False (and nothing happens) with nothing to undo or redo, or while a drag or a field edit
    /// is going on.
    bool undo();
    bool redo();
    bool canUndo() const { return !busy() && !m_undo.empty(); }
    bool canRedo() const { return !busy() && !m_redo.empty(); }
    std::size_t undoCount() const { return m_undo.size(); }
    std::size_t redoCount() const { return m_redo.size(); }
    /// "Move P[1][2]", "" with nothing to undo.
    std::string undoLabel() const { return m_undo.empty() ? std::string() : m_undo.back().label; }
    std::string redoLabel() const { return m_redo.empty() ? std::string() : m_redo.back().label; }
    /// The window was the last place the user worked in (focused; the menu bar and popups it
    /// opens do not count as leaving it), so Edit > Undo and Ctrl+Z are meant for it. Updated by
    /// draw(); the editor asks only while the window is open.
    bool ownsUndo() const { return m_ownsUndo; }

    const core::PatchGrid& grid() const { return m_grid; }
    const render::PatchScene& scene() const { return m_scene; }
    int resolution() const { return m_resolution; }
    render::OrbitCamera& camera() { return m_camera; }
    const render::OrbitCamera& camera() const { return m_camera; }
    render::SurfaceStyle& style() { return m_style; }
    int hovered() const { return m_hovered; }
    int selected() const { return m_selected; }
    bool dragging() const { return m_gesture == Gesture::DragPoint; }
    /// Top-left corner of the 3D view in the last draw(), ImGui units (for tests and tooltips).
    glm::dvec2 viewOrigin() const { return m_viewOrigin; }

    /// Renders the view at `pixelScale` device pixels per logical pixel into its texture (what
    /// draw() shows); returns the GL texture name. Needs a current GL context.
    core::Result<unsigned> render(float pixelScale);
    /// The last render's pixels, top row first (for tests).
    render::Image readback() const;
    /// Bytes of mesh vertices the last render uploaded (0 when the mesh had not changed).
    std::size_t lastMeshUploadBytes() const { return m_lastUpload; }
    /// How many times render() actually drew (an unchanged view is not drawn again).
    std::size_t renderCount() const { return m_renders; }

private:
    enum class Gesture { None, Orbit, Pan, DragPoint };
    struct Gpu;
    struct Step {
        std::string label;
        core::PatchGrid before, after;
        int selected = -1;  // the control selected after the step
    };
    /// A widget being edited over several frames (a field or slider drag): the grid before it.
    struct WidgetEdit {
        std::string label;
        core::PatchGrid before;
    };

    bool busy() const { return m_gesture == Gesture::DragPoint || m_widgetEdit.has_value(); }
    /// Records the change from `before` to the grid as it is now (nothing if equal).
    void record(std::string label, const core::PatchGrid& before);
    /// After a widget: starts or ends its WidgetEdit. `before`: the grid before this frame's widgets.
    void trackWidget(const std::string& label, const core::PatchGrid& before);
    /// Puts a recorded grid back (undo, redo).
    void restore(const core::PatchGrid& grid, int selected);
    /// Moves the newest step of `from` onto `to`, putting its grid before (undo) or after (redo) back.
    bool travel(std::vector<Step>& from, std::vector<Step>& to, bool forward);

    void rebuild();  // the scene from the grid, and mark the GPU copy stale
    void refreshFloor();
    void drawControls();
    void drawSelectedControl(const core::PatchGrid& before);

    core::PatchGrid m_grid;
    int m_resolution = 12;
    render::PatchScene m_scene;
    render::OrbitCamera m_camera;
    render::SurfaceStyle m_style;
    int m_hovered = -1;
    int m_selected = -1;
    Gesture m_gesture = Gesture::None;
    bool m_wasLeft = false, m_wasPan = false;
    glm::dvec2 m_last{0.0};
    glm::dvec2 m_pressAt{0.0};
    glm::dvec2 m_grabOffset{0.0};  // marker minus mouse at the press, so the point does not jump
    core::Vec3d m_dragAnchor{0.0};
    glm::dvec2 m_viewOrigin{0.0};
    // What the GPU copy lacks: everything, or some mesh rows, the net, the floor.
    bool m_sceneStale = true;
    render::VertexRange m_dirtyVertices;
    bool m_netStale = true;
    bool m_floorStale = true;
    std::size_t m_lastUpload = 0;
    std::size_t m_renders = 0;
    core::PatchGrid m_dragStart;  // the grid when the current drag began
    std::vector<Step> m_undo, m_redo;
    std::optional<WidgetEdit> m_widgetEdit;
    bool m_ownsUndo = false;
    std::unique_ptr<Gpu> m_gpu;
    std::string m_gpuError;
    std::map<std::string, std::pair<glm::dvec2, glm::dvec2>> m_widgets;  // widgetRect's, last frame
};

}  // namespace curvedit::ui
