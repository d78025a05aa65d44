// The "B-spline patch" window: widgets, pointer gestures (pick, drag in the view plane, orbit,
// pan, zoom) and the offscreen render shown as an image.
#include "ui/patch_view.h"

#include "render/texture_target.h"
#include "ui/tooltip.h"

#include <imgui.h>
#include <imgui_internal.h>  // ImGuiContext::NavWindow: which window has the keyboard

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace curvedit::ui {
namespace {

constexpr int kBezierSizes[] = {4, 7, 10, 13, 16};
constexpr const char* kTypeLabels[] = {"B-spline", "B\xC3\xA9zier"};  // UTF-8, in the built-in font
constexpr glm::dvec2 kDefaultViewport{560.0, 420.0};
// A click that moves less than this is a click, not an orbit (it clears the selection).
constexpr double kClickSlop = 3.0;

int nearestBezierSize(int n) {
    int best = kBezierSizes[0];
    for (int s : kBezierSizes)
        if (std::abs(s - n) < std::abs(best - n)) best = s;
    return best;
}

core::PatchGrid makeWave(core::PatchType type, int rows, int cols) {
    // The sizes are checked by the callers, so the wave cannot fail; a 4x4 B-spline is the last
    // resort should that ever change.
    auto grid = render::wavePatchGrid(type, rows, cols);
    if (grid) return std::move(grid).value();
    return render::wavePatchGrid(core::PatchType::BSpline, 4, 4).value();
}

// Saves and restores what the 3D render changes that the rest of the frame relies on.
class GlStateGuard {
public:
    GlStateGuard() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_drawFbo);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_readFbo);
        glGetIntegerv(GL_VIEWPORT, m_viewport);
        glGetIntegerv(GL_CURRENT_PROGRAM, &m_program);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &m_vao);
        m_blend = glIsEnabled(GL_BLEND);
        m_scissor = glIsEnabled(GL_SCISSOR_TEST);
        m_depth = glIsEnabled(GL_DEPTH_TEST);
        m_cull = glIsEnabled(GL_CULL_FACE);
    }
    ~GlStateGuard() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(m_drawFbo));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(m_readFbo));
        glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
        glUseProgram(static_cast<GLuint>(m_program));
        glBindVertexArray(static_cast<GLuint>(m_vao));
        enable(GL_BLEND, m_blend);
        enable(GL_SCISSOR_TEST, m_scissor);
        enable(GL_DEPTH_TEST, m_depth);
        enable(GL_CULL_FACE, m_cull);
    }
    GlStateGuard(const GlStateGuard&) = delete;
    GlStateGuard& operator=(const GlStateGuard&) = delete;

private:
    static void enable(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }
    GLint m_drawFbo = 0, m_readFbo = 0, m_viewport[4] = {0, 0, 0, 0}, m_program = 0, m_vao = 0;
    GLboolean m_blend = GL_FALSE, m_scissor = GL_FALSE, m_depth = GL_FALSE, m_cull = GL_FALSE;
};

bool sameGrid(const core::PatchGrid& a, const core::PatchGrid& b) {
    return a.type() == b.type() && a.rows() == b.rows() && a.cols() == b.cols() && a.controls() == b.controls();
}

std::string controlLabel(const core::PatchGrid& grid, int index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "P[%d][%d]", index / grid.cols(), index % grid.cols());
    return buf;
}

// Whether the window that drew this (between Begin and End) is where the user works: focused,
// or it was and since then only the main menu bar or a popup took the keyboard.
bool stillOwnsUndo(bool owned) {
    if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) return true;
    const ImGuiWindow* nav = ImGui::GetCurrentContext()->NavWindow;
    constexpr ImGuiWindowFlags kPassing = ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_Popup |
                                          ImGuiWindowFlags_ChildMenu | ImGuiWindowFlags_Tooltip;
    return nav && (nav->Flags & kPassing) ? owned : false;
}

}  // namespace

/// GL objects, made on the first render (the rest of the view works without a context).
struct PatchView::Gpu {
    render::SurfacePass pass;
    std::optional<render::TextureTarget> target;
    // What the texture shows, so that an unchanged view is not drawn again.
    struct Shown {
        render::OrbitCamera camera;
        render::SurfaceStyle style;
        render::NetMarks marks;
        float pixelScale = 0.0f;
        bool operator==(const Shown&) const = default;
    };
    std::optional<Shown> shown;
};

PatchView::PatchView() : m_grid(makeWave(core::PatchType::BSpline, 6, 6)) {
    m_camera.viewportSize = kDefaultViewport;
    rebuild();
    resetCamera();
}

PatchView::~PatchView() = default;

void PatchView::rebuild() {
    m_scene = render::buildPatchScene(m_grid, m_resolution);
    m_sceneStale = true;
}

void PatchView::resetCamera() {
    const render::OrbitCamera defaults;
    m_camera.yaw = defaults.yaw;
    m_camera.pitch = defaults.pitch;
    m_camera.fit(m_grid.controls(), 0.88);
}

void PatchView::record(std::string label, const core::PatchGrid& before) {
    if (sameGrid(before, m_grid)) return;
    m_undo.push_back(Step{std::move(label), before, m_grid, m_selected});
    m_redo.clear();
}

void PatchView::trackWidget(const std::string& label, const core::PatchGrid& before) {
    // Ended by drawControls once no widget is active.
    if (ImGui::IsItemActive() && !m_widgetEdit) m_widgetEdit = WidgetEdit{label, before};
}

void PatchView::restore(const core::PatchGrid& grid, int selected) {
    m_grid = grid;
    m_hovered = -1;
    m_selected = selected < m_grid.rows() * m_grid.cols() ? selected : -1;
    m_gesture = Gesture::None;
    rebuild();
}

bool PatchView::travel(std::vector<Step>& from, std::vector<Step>& to, bool forward) {
    if (busy() || from.empty()) return false;
    Step step = std::move(from.back());
    from.pop_back();
    restore(forward ? step.after : step.before, step.selected);
    to.push_back(std::move(step));
    return true;
}

bool PatchView::undo() { return travel(m_undo, m_redo, false); }
bool PatchView::redo() { return travel(m_redo, m_undo, true); }

void PatchView::setViewportSize(glm::dvec2 size) { m_camera.viewportSize = glm::max(size, glm::dvec2(1.0)); }

void PatchView::setType(core::PatchType type) {
    int rows = m_grid.rows(), cols = m_grid.cols();
    if (type == core::PatchType::Bezier) {
        rows = nearestBezierSize(rows);
        cols = nearestBezierSize(cols);
    }
    m_grid = makeWave(type, rows, cols);
    m_hovered = m_selected = -1;
    m_gesture = Gesture::None;
    rebuild();
}

void PatchView::setSize(int rows, int cols) {
    rows = std::clamp(rows, kMinSize, kMaxSize);
    cols = std::clamp(cols, kMinSize, kMaxSize);
    if (m_grid.type() == core::PatchType::Bezier) {
        rows = nearestBezierSize(rows);
        cols = nearestBezierSize(cols);
    }
    if (rows == m_grid.rows() && cols == m_grid.cols()) return;
    m_grid = makeWave(m_grid.type(), rows, cols);
    m_hovered = m_selected = -1;
    m_gesture = Gesture::None;
    rebuild();
}

void PatchView::setResolution(int resolution) {
    resolution = std::clamp(resolution, kMinResolution, kMaxResolution);
    if (resolution == m_resolution) return;
    m_resolution = resolution;
    rebuild();
}

void PatchView::setControl(int index, const core::Vec3d& position) {
    if (index < 0 || index >= m_grid.rows() * m_grid.cols()) return;
    if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z)) return;
    const int row = index / m_grid.cols(), col = index % m_grid.cols();
    m_grid.setControl(row, col, glm::clamp(position, core::Vec3d(-kMaxCoordinate), core::Vec3d(kMaxCoordinate)));
    // Local control: only the patches this control weighs on are evaluated again and uploaded.
    const render::VertexRange range = render::updatePatchScene(m_scene, m_grid, row, col);
    if (range.count > 0) {
        if (m_dirtyVertices.count == 0) {
            m_dirtyVertices = range;
        } else {
            const std::size_t first = std::min(m_dirtyVertices.first, range.first);
            const std::size_t end = std::max(m_dirtyVertices.first + m_dirtyVertices.count, range.first + range.count);
            m_dirtyVertices = {first, end - first};
        }
    }
    m_netStale = true;
    // The ground stays put under a drag in the view and catches up when it ends.
    if (m_gesture != Gesture::DragPoint) refreshFloor();
}

void PatchView::refreshFloor() {
    render::refreshPatchFloor(m_scene, m_grid);
    m_floorStale = true;
}

bool PatchView::handleInput(const PatchPointer& pointer) {
    const bool pressed = pointer.left && !m_wasLeft;
    const bool released = !pointer.left && m_wasLeft;
    const bool panPressed = pointer.pan && !m_wasPan;
    m_wasLeft = pointer.left;
    m_wasPan = pointer.pan;
    const glm::dvec2 delta = pointer.position - m_last;
    m_last = pointer.position;
    bool changed = false;
    const auto& controls = m_grid.controls();

    switch (m_gesture) {
    case Gesture::None:
        if (pressed && pointer.hovered) {
            m_pressAt = pointer.position;
            if (auto hit = m_camera.pick(controls, pointer.position, kPickRadius)) {
                m_gesture = Gesture::DragPoint;
                m_selected = static_cast<int>(*hit);
                m_dragAnchor = controls[*hit];
                m_dragStart = m_grid;
                m_grabOffset = m_camera.project(m_dragAnchor)->pixel - pointer.position;
            } else {
                m_gesture = Gesture::Orbit;
            }
            changed = true;
        } else if (panPressed && pointer.hovered) {
            m_gesture = Gesture::Pan;
        }
        break;
    case Gesture::DragPoint:
        if (delta != glm::dvec2(0.0)) {
            // The plane through the grabbed point facing the camera: it keeps its depth and stays
            // exactly under the mouse.
            setControl(m_selected, m_camera.onViewPlane(pointer.position + m_grabOffset, m_dragAnchor));
            changed = true;
        }
        if (released) {
            m_gesture = Gesture::None;
            refreshFloor();
            record("Move " + controlLabel(m_grid, m_selected), m_dragStart);
        }
        break;
    case Gesture::Orbit:
        if (delta != glm::dvec2(0.0)) {
            m_camera.orbitByPixels(delta);
            changed = true;
        }
        if (released) {
            if (glm::length(pointer.position - m_pressAt) < kClickSlop) m_selected = -1;
            m_gesture = Gesture::None;
        }
        break;
    case Gesture::Pan:
        if (delta != glm::dvec2(0.0)) {
            m_camera.panByPixels(delta);
            changed = true;
        }
        if (!pointer.pan) m_gesture = Gesture::None;
        break;
    }

    if (pointer.hovered && pointer.wheel != 0.0 && m_gesture != Gesture::DragPoint) {
        const double before = m_camera.distance;
        m_camera.zoomBySteps(pointer.wheel);
        const double radius = render::OrbitCamera::boxSphere(m_grid.controls()).radius;
        m_camera.distance = std::clamp(m_camera.distance, std::min(before, kNearestZoom * radius),
                                       std::max(before, kFarthestZoom * radius));
        changed = true;
    }
    // The hovered marker: the dragged one during a drag, else whatever is under the mouse.
    int hovered = -1;
    if (m_gesture == Gesture::DragPoint) hovered = m_selected;
    else if (m_gesture == Gesture::None && pointer.hovered)
        if (auto hit = m_camera.pick(controls, pointer.position, kPickRadius)) hovered = static_cast<int>(*hit);
    changed = changed || hovered != m_hovered;
    m_hovered = hovered;
    return changed;
}

core::Result<unsigned> PatchView::render(float pixelScale) {
    if (!m_gpu) {
        if (!m_gpuError.empty()) return core::makeError(m_gpuError);
        auto pass = render::SurfacePass::create();
        if (!pass) {
            m_gpuError = pass.error().message;
            return pass.error();
        }
        m_gpu = std::make_unique<Gpu>(Gpu{std::move(pass).value(), std::nullopt, std::nullopt});
        m_sceneStale = true;
    }
    const GlStateGuard guard;
    pixelScale = pixelScale > 0.0f ? pixelScale : 1.0f;
    const int width = std::max(1, static_cast<int>(std::lround(m_camera.viewportSize.x * pixelScale)));
    const int height = std::max(1, static_cast<int>(std::lround(m_camera.viewportSize.y * pixelScale)));
    if (!m_gpu->target || m_gpu->target->width() != width || m_gpu->target->height() != height) {
        m_gpu->target.reset();  // free the old one before asking for the new
        m_gpu->shown.reset();
        auto target = render::TextureTarget::create(width, height, 4);
        if (!target) return target.error();
        m_gpu->target.emplace(std::move(target).value());
    }
    const bool meshSent = m_sceneStale || m_dirtyVertices.count > 0;
    const bool anythingSent = meshSent || m_netStale || m_floorStale;
    if (m_sceneStale) {
        m_gpu->pass.setScene(m_scene);
        m_netStale = true;
    } else {
        if (m_dirtyVertices.count > 0) m_gpu->pass.updateScene(m_scene, m_dirtyVertices);
        if (m_floorStale) m_gpu->pass.setLines(render::SurfaceLines::Floor, m_scene.floor);
    }
    if (m_netStale) m_gpu->pass.setNet(m_grid.controls(), m_grid.rows(), m_grid.cols());
    m_sceneStale = m_netStale = m_floorStale = false;
    m_dirtyVertices = {};
    m_lastUpload = meshSent ? m_gpu->pass.lastSurfaceUploadBytes() : 0;
    const Gpu::Shown now{m_camera, m_style, {m_hovered, m_selected}, pixelScale};
    if (anythingSent || m_gpu->shown != now) {
        m_gpu->target->bind();
        m_gpu->pass.draw(m_camera, {width, height, pixelScale, true}, m_style, now.marks);
        m_gpu->target->resolve();
        m_gpu->shown = now;
        ++m_renders;
    }
    return static_cast<unsigned>(m_gpu->target->texture());
}

render::Image PatchView::readback() const {
    if (!m_gpu || !m_gpu->target) return {};
    const GlStateGuard guard;
    return m_gpu->target->read();
}

std::optional<std::pair<glm::dvec2, glm::dvec2>> PatchView::widgetRect(const std::string& name) const {
    const auto it = m_widgets.find(name);
    if (it == m_widgets.end()) return std::nullopt;
    return it->second;
}

void PatchView::drawControls() {
    // What every widget's undo step starts from: at most one widget changes the grid a frame.
    const core::PatchGrid before = m_grid;
    m_widgets.clear();
    const auto remember = [&](const std::string& name) {
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        m_widgets[name] = {glm::dvec2(a.x, a.y), glm::dvec2(b.x, b.y)};
    };
    const int type = m_grid.type() == core::PatchType::BSpline ? 0 : 1;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
    const bool typeOpen = ImGui::BeginCombo("Type", kTypeLabels[type]);
    remember("Type");
    if (typeOpen) {
        for (int i = 0; i < 2; ++i) {
            const bool chosen = ImGui::Selectable(kTypeLabels[i], i == type);
            remember(i == 0 ? "Type/B-spline" : "Type/Bezier");
            if (chosen && i != type) {
                setType(i == 0 ? core::PatchType::BSpline : core::PatchType::Bezier);
                record("Change patch type", before);
            }
        }
        ImGui::EndCombo();
    }

    ImGui::SameLine();
    int size[2] = {m_grid.rows(), m_grid.cols()};
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.0f);
    {
        // The slider's two parts, without its label (ImGui's item rect would include it).
        const ImVec2 at = ImGui::GetCursorScreenPos();
        m_widgets["Size"] = {glm::dvec2(at.x, at.y),
                             glm::dvec2(at.x + ImGui::GetFontSize() * 9.0f, at.y + ImGui::GetFrameHeight())};
    }
    if (m_grid.type() == core::PatchType::BSpline) {
        if (ImGui::SliderInt2("Rows x cols", size, kMinSize, kMaxSize)) setSize(size[0], size[1]);
        trackWidget("Resize the grid", before);
    } else {
        // Bézier grids come in 3k+1 sizes: the slider moves k.
        int k[2] = {(size[0] - 1) / 3, (size[1] - 1) / 3};
        char label[32];
        std::snprintf(label, sizeof label, "%d x %d", size[0], size[1]);
        if (ImGui::SliderInt2("Patches", k, 1, (kMaxSize - 1) / 3, "%d")) setSize(3 * k[0] + 1, 3 * k[1] + 1);
        trackWidget("Resize the grid", before);
        ImGui::SameLine();
        ImGui::TextDisabled("(%s controls)", label);
    }

    ImGui::SameLine();
    int resolution = m_resolution;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    if (ImGui::SliderInt("Resolution", &resolution, kMinResolution, kMaxResolution)) setResolution(resolution);

    ImGui::Checkbox("Surface", &m_style.showSurface);
    ImGui::SameLine();
    ImGui::BeginDisabled(!m_style.showSurface);  // isolines are drawn on the surface
    ImGui::Checkbox("Isolines", &m_style.showIsolines);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox("Control net", &m_style.showNet);
    ImGui::SameLine();
    ImGui::Checkbox("Floor", &m_style.showFloor);
    ImGui::SameLine();
    if (ImGui::Button("Reset view")) resetCamera();
    ImGui::SameLine();
    if (ImGui::Button("Reset shape")) {
        m_grid = makeWave(m_grid.type(), m_grid.rows(), m_grid.cols());
        rebuild();
        record("Reset the patch shape", before);
    }
    drawSelectedControl(before);
    // A field or slider drag is one step, recorded when it is let go.
    if (m_widgetEdit && !ImGui::IsAnyItemActive()) {
        WidgetEdit edit = std::move(*m_widgetEdit);
        m_widgetEdit.reset();
        record(std::move(edit.label), edit.before);
    }
}

void PatchView::drawSelectedControl(const core::PatchGrid& before) {
    if (m_selected < 0 || m_selected >= m_grid.rows() * m_grid.cols()) {
        // As tall as the fields that replace it, so that selecting a control leaves the view's
        // size, and everything on it, where it was.
        ImGui::AlignTextToFramePadding();
        // Rows by columns, as the size slider gives the grid.
        ImGui::TextDisabled("%d x %d patches, %zu triangles. Drag a control point to move it.",
                            m_grid.patchesV(), m_grid.patchesU(), m_scene.mesh.indices.size() / 3);
        return;
    }
    const int row = m_selected / m_grid.cols(), col = m_selected % m_grid.cols();
    const core::Vec3d p = m_grid.control(row, col);
    double xyz[3] = {p.x, p.y, p.z};
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 18.0f);
    char label[48];
    std::snprintf(label, sizeof label, "P[%d][%d]", row, col);
    const double lo = -kMaxCoordinate, hi = kMaxCoordinate;
    if (ImGui::DragScalarN(label, ImGuiDataType_Double, xyz, 3, 0.01f, &lo, &hi, "%.3f", ImGuiSliderFlags_AlwaysClamp))
        setControl(m_selected, {xyz[0], xyz[1], xyz[2]});
    trackWidget("Edit " + controlLabel(m_grid, m_selected), before);
}

void PatchView::draw(bool* open) {
    // Never larger than the main window below its menu bar, nor partly outside it (at 800x500
    // its help line and lower part were off the screen): the size is bounded every frame, and
    // the window moved back inside below.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float top = ImGui::GetFrameHeight();  // the main menu bar
    const ImVec2 most(std::max(1.0f, display.x), std::max(1.0f, display.y - top));
    ImGui::SetNextWindowSize(ImVec2(std::min(620.0f, most.x), std::min(560.0f, most.y)), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(240.0f, most.x), std::min(180.0f, most.y)), most);
    // No scrolling: the wheel zooms the view, and the view takes whatever room is left.
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
    // The title names the patch's type; "###patch" keeps the window the same one when it changes.
    const char* title = m_grid.type() == core::PatchType::BSpline ? "B-spline patch###patch" : "Bézier patch###patch";
    if (!ImGui::Begin(title, open, flags)) {
        m_ownsUndo = false;  // collapsed: undoing what cannot be seen would surprise
        ImGui::End();
        return;
    }
    m_ownsUndo = stillOwnsUndo(m_ownsUndo);
    const ImVec2 pos = ImGui::GetWindowPos(), extent = ImGui::GetWindowSize();
    const ImVec2 inside(std::clamp(pos.x, 0.0f, std::max(0.0f, display.x - extent.x)),
                        std::clamp(pos.y, top, std::max(top, display.y - extent.y)));
    if (inside.x != pos.x || inside.y != pos.y) ImGui::SetWindowPos(inside);
    drawControls();

    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 size(std::max(avail.x, 64.0f), std::max(avail.y, 64.0f));
    // An invisible button takes the clicks so that a drag in the view never moves the window.
    ImGui::InvisibleButton("##patch-view", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle |
                               ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered();
    const ImVec2 min = ImGui::GetItemRectMin();
    const ImVec2 max = ImGui::GetItemRectMax();
    const ImGuiIO& io = ImGui::GetIO();
    setViewportSize({size.x, size.y});
    m_viewOrigin = {min.x, min.y};
    handleInput({{io.MousePos.x - min.x, io.MousePos.y - min.y},
                 io.MouseDown[0],
                 io.MouseDown[1] || io.MouseDown[2],
                 hovered ? io.MouseWheel : 0.0f,
                 hovered});

    ImDrawList* list = ImGui::GetWindowDrawList();
    auto texture = render(io.DisplayFramebufferScale.x);
    if (texture) {
        // GL textures start at the bottom row: flip v.
        list->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(*texture)), min, max,
                       ImVec2(0.0f, 1.0f), ImVec2(1.0f, 0.0f));
    } else {
        list->AddRectFilled(min, max, IM_COL32(27, 30, 36, 255));
        list->AddText(ImVec2(min.x + 8.0f, min.y + 8.0f), IM_COL32(224, 108, 117, 255),
                      texture.error().message.c_str());
    }
    const char* hint = "drag a point: move it   drag: orbit   wheel: zoom   right drag: pan";
    const float h = ImGui::GetTextLineHeight();
    list->AddText(ImVec2(min.x + 8.0f, max.y - h - 6.0f), IM_COL32(141, 150, 168, 200), hint);
    // Which control is under the mouse, and where it is: the net alone does not say.
    if (m_hovered >= 0 && (hovered || dragging())) {
        const core::Vec3d p = m_grid.controls()[static_cast<std::size_t>(m_hovered)];
        tooltip("P[%d][%d]  (%.3f, %.3f, %.3f)", m_hovered / m_grid.cols(), m_hovered % m_grid.cols(),
                          p.x, p.y, p.z);
    }
    ImGui::End();
}

}  // namespace curvedit::ui
