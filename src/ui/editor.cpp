// The editor's frame: menus and shortcuts become actions, the canvas's gestures become model
// commands, and the panels show and edit the selection.
//
// [SECTION] construction and documents
// [SECTION] actions (menus, shortcuts)
// [SECTION] canvas gestures (CanvasTarget)
// [SECTION] frame: layout, panels, dialogs
// [SECTION] canvas drawing
#include "ui/editor.h"

#include "core/bounds.h"
#include "core/convert.h"
#include "core/number_format.h"
#include "core/transform.h"
#include "io/autosave.h"
#include "io/json_format.h"
#include "io/png_writer.h"
#include "io/recent_files.h"
#include "io/svg_export.h"
#include "io/svg_import.h"
#include "model/curve_edits.h"
#include "model/joints.h"
#include "render/offscreen.h"
#include "render/grid_spacing.h"
#include "render/renderer.h"
#include "render/view.h"
#include "ui/canvas_painter.h"
#include "ui/grid_labels.h"
#include "ui/handle_window.h"
#include "ui/inspector.h"
#include "ui/keys.h"
#include "ui/lecture_tools.h"
#include "ui/number_field.h"
#include "ui/status_bar.h"
#include "ui/tooltip.h"

#include <imgui.h>
#include <imgui_internal.h>  // ClosePopupsExceptModals: Escape closes menus (no keyboard nav)

#include <algorithm>
#include <cctype>
#include <cmath>

namespace curvedit::ui {

namespace {

// An undo label ("Move point") as the status line says it, inside a sentence: "undid move
// point", "set degree 4", the way every message reads.
std::string asInSentence(std::string label) {
    if (!label.empty()) label[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(label[0])));
    return label;
}

}  // namespace

namespace fs = std::filesystem;

namespace {

constexpr double kFitMarginPixels = 48.0;

// How far the view may zoom in: until the tessellation's floor for the handles' coordinates
// (TessellatedCurve::toleranceFloor: float32 about the vertex origin, double proofs at the
// absolute coordinates) is 2^-2.5 of a device pixel. For the float32 part that is where a float
// step at the handle coordinate C farthest from the origin (2^-23 C) is 1/8 of a device pixel,
// 2^20 / C device pixels per unit. Beyond it the tessellation's tolerance could not shrink with
// the zoom (up to here TessellatedCurve::smallestTolerance is at most 1.5 times the zoom's, so
// the painter draws within half a pixel at worst).
double zoomLimit(const std::vector<Handle>& handles, core::Vec2 origin, double pixelScale) {
    double fromOrigin = 0.0, absolute = 0.0;
    for (const Handle& h : handles) {
        fromOrigin = std::max({fromOrigin, std::abs(h.world.x - origin.x), std::abs(h.world.y - origin.y)});
        absolute = std::max({absolute, std::abs(h.world.x), std::abs(h.world.y)});
    }
    const double floor = core::TessellatedCurve::toleranceFloor(fromOrigin, absolute);
    if (!(floor > 0.0)) return render::Camera2D::kMaxZoom;
    return std::min(render::Camera2D::kMaxZoom, std::exp2(-2.5) / (floor * std::max(pixelScale, 1e-3)));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// [SECTION] construction and documents
// ---------------------------------------------------------------------------------------------

Editor::Editor() {
    auto renderer = render::Renderer::create();
    if (renderer) {
        m_renderer = std::make_unique<render::Renderer>(std::move(renderer).value());
    } else {
        // The UI still works (menus, files); the canvas stays empty and says why.
        message("canvas unavailable: " + renderer.error().message, true);
    }
    m_painter = std::make_unique<CanvasPainter>(m_model);
    m_lecture = std::make_unique<LectureTools>(m_model);
    m_camera.zoom = 1.0;
}

Editor::~Editor() = default;

void Editor::setDocument(model::Document doc, std::optional<fs::path> path) {
    if (auto status = m_model.setDocument(std::move(doc)); !status) {
        message(status.error().message, true);
        return;
    }
    m_path = std::move(path);
    if (m_path) m_lastFolder = m_path->parent_path();
    m_fitPending = true;
    m_pastedText.clear();  // a paste into the new document starts 16 px on again
    if (m_model.curveCount() > 0) m_model.selectCurve(0);
}

core::Status Editor::openFile(const fs::path& path) {
    auto doc = io::loadDocument(path);
    if (!doc) {
        message(doc.error().message, true);
        return doc.error();
    }
    dropRecovery();
    setDocument(std::move(doc).value(), path);
    addRecent(path);
    // Kept as written, but said: a joint whose handles do not obey their mode would otherwise
    // jump at the first drag of one of them.
    const std::string joints = model::jointModeWarning(m_model.document());
    message("opened " + path.filename().string() + (joints.empty() ? "" : "; " + joints), false);
    // A recovery file beside it means the editor did not close normally with unsaved changes.
    if (auto recovery = m_recoveryEnabled ? io::findRecovery(path) : std::nullopt) {
        m_recoveryOffer = *recovery;
        m_recoveryRequested = true;
    }
    return core::Ok{};
}

core::Status Editor::openFileAtStart(const fs::path& path) {
    core::Status status = openFile(path);
    if (!status) {
        m_dialog = Dialog::Open;
        m_fileDialog.open(FileDialog::Mode::Open, "Open", ".json", path);
        reopenDialogWithError();
    }
    return status;
}

void Editor::offerUntitledRecovery() {
    if (!m_recoveryEnabled) return;
    auto found = io::findUntitledRecoveries();
    if (found.empty()) return;
    m_recoveryOffer = found.front();
    m_recoveryRequested = true;
}

void Editor::dropRecovery() {
    if (m_recoveryPath) io::removeRecovery(*m_recoveryPath);
    m_recoveryPath.reset();
}

double Editor::secondsUntilDue() const {
    double due = HUGE_VAL;
    if (m_recoveryEnabled && m_model.needsAutosave()) due = std::max(0.0, kAutosaveInterval - m_sinceAutosave);
    // A notice on show: its fade is drawn frame by frame, and the frame after it ends takes it away.
    if (messageShown() && !m_messageIsError) due = std::min(due, std::max(0.0, kNoticeSeconds - 1.0 - m_messageAge));
    // A held arrow key repeats on ImGui's clock, which only runs in frames.
    if (m_canvas.nudging()) due = 0.0;
    return due;
}

void Editor::autosave() {
    if (!m_recoveryEnabled) return;
    m_sinceAutosave += ImGui::GetIO().DeltaTime;
    // At most once a second: a drag's end and the edits after it come in quick runs.
    if (!m_model.needsAutosave() || m_sinceAutosave < kAutosaveInterval) return;
    m_sinceAutosave = 0.0;
    if (!m_recoveryPath) m_recoveryPath = m_path ? io::recoveryPathFor(*m_path) : io::untitledRecoveryPath();
    auto status = io::writeRecovery(m_model.document(), m_path, *m_recoveryPath);
    if (status) {
        m_model.markAutosaved();
    } else {
        message("autosave failed: " + status.error().message, true);
        m_model.markAutosaved();  // do not retry every second; the next edit tries again
    }
}

void Editor::openBuiltInSample() {
    model::Document doc;
    model::CurveEntry entry;
    entry.name = "s-curve";
    entry.spec.type = core::CurveType::BSpline;
    entry.spec.degree = 3;
    entry.spec.knotKind = core::KnotKind::Clamped;
    entry.spec.points = {{0, 0}, {120, 220}, {300, 240}, {380, 40}, {520, -60}, {640, 160}};
    doc.curves.push_back(entry);
    setDocument(std::move(doc), std::nullopt);
}

core::Status Editor::saveFile(const fs::path& path) {
    auto status = io::saveDocument(m_model.document(), path);
    if (!status) {
        message(status.error().message, true);
        return status;
    }
    m_model.markSaved();
    dropRecovery();  // the file itself is newer now
    m_path = path;
    m_lastFolder = path.parent_path();
    addRecent(path);
    message("saved " + path.filename().string(), false);
    return status;
}

void Editor::newDocument() {
    dropRecovery();
    setDocument(model::Document{}, std::nullopt);
    // The page every example and an SVG export of an empty document use, 1000 x 700 from the
    // origin: the first points land at the coordinates documents have, not about (0, 0).
    const io::SvgExportOptions page;
    m_camera.fit({0.0, 0.0}, {page.canvasWidth, page.canvasHeight}, kFitMarginPixels);
    m_fitted = m_camera;
    m_fitPending = false;
    message("new document: Ctrl+click on the canvas to add points", false);
}

void Editor::addRecent(const fs::path& path) {
    std::error_code ec;
    fs::path absolute = fs::absolute(path, ec);
    const std::string p = (ec ? path : absolute).string();
    m_recent.erase(std::remove(m_recent.begin(), m_recent.end(), p), m_recent.end());
    m_recent.insert(m_recent.begin(), p);
    if (m_recent.size() > io::kMaxRecentFiles) m_recent.resize(io::kMaxRecentFiles);
    storeRecent();
}

core::Status Editor::keepRecentFilesIn(const fs::path& file) {
    m_recentStore = file;
    auto list = io::readRecentFiles(file);
    if (!list) {
        message("recent files: " + list.error().message, true);
        return list.error();
    }
    // Files opened before this call (none in the app) stay newest.
    for (const std::string& p : *list)
        if (std::find(m_recent.begin(), m_recent.end(), p) == m_recent.end() && m_recent.size() < io::kMaxRecentFiles)
            m_recent.push_back(p);
    return core::Ok{};
}

void Editor::storeRecent() {
    if (!m_recentStore) return;
    if (auto status = io::writeRecentFiles(*m_recentStore, m_recent); !status) message(status.error().message, true);
}

namespace {

// The stored form of the view: every switch, so that a file says all of it.
io::ViewPreferences preferencesOf(const ViewOptions& v) {
    io::ViewPreferences p;
    p.controlPolygon = v.controlPolygon, p.hull = v.hull, p.basisPanel = v.basisPanel, p.inspector = v.inspector;
    p.grid = v.grid, p.tessellation = v.tessellation;
    p.inspectorWidth = v.inspectorWidth;
    return p;
}

}  // namespace

core::Status Editor::keepViewPreferencesIn(const fs::path& file) {
    m_viewStore = file;
    auto prefs = io::readViewPreferences(file);
    if (!prefs) {
        message("view preferences: " + prefs.error().message, true);
        m_viewStored = preferencesOf(m_view);  // left as it is until the view changes
        return prefs.error();
    }
    for (auto [stored, field] : {std::pair{prefs->controlPolygon, &ViewOptions::controlPolygon}, {prefs->hull, &ViewOptions::hull},
                                 {prefs->basisPanel, &ViewOptions::basisPanel}, {prefs->inspector, &ViewOptions::inspector},
                                 {prefs->grid, &ViewOptions::grid}, {prefs->tessellation, &ViewOptions::tessellation}})
        if (stored) m_view.*field = *stored;
    if (prefs->inspectorWidth) m_view.inspectorWidth = static_cast<float>(*prefs->inspectorWidth);
    m_viewStored = preferencesOf(m_view);
    return core::Ok{};
}

void Editor::storeView() {
    if (!m_viewStore || ImGui::IsAnyMouseDown()) return;
    const io::ViewPreferences now = preferencesOf(m_view);
    if (now == m_viewStored) return;
    m_viewStored = now;  // tried once: a folder that cannot be written is said once, not each frame
    if (auto status = io::writeViewPreferences(*m_viewStore, now); !status) message(status.error().message, true);
}

std::string Editor::windowTitle() const {
    std::string name = m_path ? m_path->filename().string() : std::string("untitled");
    return name + (m_model.isDirty() ? " *" : "") + " - curvedit";
}

bool Editor::messageShown() const {
    return !m_message.empty() && !m_messageDismissed && (m_messageIsError || m_messageAge < kNoticeSeconds);
}

void Editor::message(std::string text, bool error) {
    m_message = std::move(text);
    m_messageIsError = error;
    m_messageAge = 0.0;
    m_messageDismissed = false;
    m_messageIsRefusal = false;
    m_messageExplainsClick = false;
}

void Editor::report(const core::Status& status, const std::string& success) {
    if (!status) {
        message(status.error().message, true);
        m_messageIsRefusal = true;
    } else if (!success.empty()) {
        message(success, false);
    } else if (m_messageIsRefusal) {
        // An edit that went through answers the refusal of an earlier one ("a NURBS of degree 5
        // needs at least 6 points" is stale once the knots changed). Other errors (a failed
        // autosave or load) stay until clicked or replaced.
        m_messageDismissed = true;
    }
}

core::Status Editor::setDegree(std::size_t curve, int degree) {
    // A Bézier's degree fixes its point count (d m + 1, or d m closed): a step up that the
    // points do not fit is refused, and the refusal names the lecture's way up.
    const core::CurveSpec& spec = m_model.entry(curve).spec;
    const bool raisingBezier = spec.type == core::CurveType::Bezier && degree > spec.degree &&
                               !model::degreeFits(spec, degree);
    core::Status status = m_model.setDegree(curve, degree);
    if (!status && raisingBezier)
        return core::makeError(status.error().message + "; " + kElevateDegreeHint);
    return status;
}

void Editor::reportEdit(const core::Status& status, std::uint64_t revisionBefore, const char* aside) {
    // The edit's own undo label, so that it says what it did as its undo will ("set degree 4");
    // an edit that changed nothing says nothing.
    // Nor does it take the place of an error that is not an edit's (a failed open or autosave),
    // which stays until clicked or replaced by another error.
    const bool standingError = m_messageIsError && !m_messageIsRefusal && !m_messageDismissed;
    std::string done;
    if (status && m_model.revision() != revisionBefore && !standingError) {
        done = asInSentence(m_model.undoLabel());
        if (!done.empty() && aside) done += std::string(" (") + aside + ")";
    }
    report(status, done);
}

void Editor::zoomToFit() {
    if (m_model.curveCount() == 0) return;
    core::BoundingBox box = core::boundingBox(m_model.curve(0));
    for (std::size_t i = 0; i < m_model.curveCount(); ++i) box.include(core::boundingBox(m_model.curve(i)));
    // Every handle too (control points, Hermite tangent handles): they must be reachable.
    const std::vector<Handle> handles = m_painter->handles();
    for (const Handle& h : handles) box.include(h.world);
    m_camera.maxZoom = zoomLimit(handles, m_painter->origin(), m_pixelScale);
    m_camera.fit(box.min, box.max, kFitMarginPixels);
    m_fitted = m_camera;
}

core::Vec2 Editor::screenOf(std::size_t curve, model::ControlRef control) const {
    const core::CurveSpec& spec = m_model.entry(curve).spec;
    core::Vec2 world = spec.points[control.index];
    if (control.kind == model::ControlKind::Tangent) world += kTangentHandleScale * spec.tangents[control.index];
    return m_camera.worldToScreen(world);
}

// ---------------------------------------------------------------------------------------------
// [SECTION] actions (menus, shortcuts)
// ---------------------------------------------------------------------------------------------

MenuState Editor::menuState() const {
    MenuState s;
    s.canUndo = patchOwnsUndo() ? m_patchView.canUndo() : m_model.canUndo();
    s.canRedo = patchOwnsUndo() ? m_patchView.canRedo() : m_model.canRedo();
    if (s.canUndo) s.undoLabel = asInSentence(patchOwnsUndo() ? m_patchView.undoLabel() : m_model.undoLabel());
    if (s.canRedo) s.redoLabel = asInSentence(patchOwnsUndo() ? m_patchView.redoLabel() : m_model.redoLabel());
    s.hasSelection = !m_model.selection().empty();
    const auto& curve = m_model.selection().curve;
    s.hasCurve = curve && *curve < m_model.curveCount();
    if (s.hasCurve) s.curve = m_model.entry(*curve).spec;
    s.controlPolygon = m_view.controlPolygon;
    s.hull = m_view.hull;
    s.basisPanel = m_view.showsBasisPanel();
    s.inspector = m_view.showsInspector();
    s.panelsHidden = m_view.panelsHidden;
    s.tessellation = m_view.tessellation;
    s.grid = m_view.grid;
    s.patchView = m_showPatchView;
    s.recentFiles = m_recent;
    return s;
}

void Editor::perform(const MenuChoice& choice) {
    const auto selected = m_model.selection().curve;
    auto onCurve = [&](auto&& command) {
        if (!selected) {
            message("select a curve first", true);
            return;
        }
        const std::uint64_t before = m_model.revision();
        reportEdit(command(*selected), before);
    };
    switch (choice.action) {
        case Action::New: guardUnsaved(Pending::New); break;
        case Action::Open: guardUnsaved(Pending::Open); break;
        case Action::OpenRecent: guardUnsaved(Pending::OpenRecent, choice.argument); break;
        case Action::Save:
            if (m_path) saveFile(*m_path); else openDialog(Dialog::SaveAs);
            break;
        case Action::SaveAs: openDialog(Dialog::SaveAs); break;
        case Action::ImportSvg: openDialog(Dialog::ImportSvg); break;
        case Action::ExportSvg: openDialog(Dialog::ExportSvg); break;
        case Action::ExportPng: openDialog(Dialog::ExportPng); break;
        case Action::Quit: requestQuit(); break;
        // At an end of the history the key still answers, or the last "undid ..." would seem to
        // have happened again.
        case Action::Undo:
            if (patchOwnsUndo()) {
                if (std::string label = m_patchView.undoLabel(); m_patchView.undo()) message("undid " + asInSentence(label) + " (patch)", false);
                else message("nothing to undo (patch)", false);
            } else if (std::string label = m_model.undoLabel(); m_lecture->keepingTOnItsPoint([&] { return m_model.undo(); })) {
                message("undid " + asInSentence(label), false);
            } else {
                message("nothing to undo", false);
            }
            break;
        case Action::Redo:
            if (patchOwnsUndo()) {
                if (std::string label = m_patchView.redoLabel(); m_patchView.redo()) message("redid " + asInSentence(label) + " (patch)", false);
                else message("nothing to redo (patch)", false);
            } else if (std::string label = m_model.redoLabel(); m_lecture->keepingTOnItsPoint([&] { return m_model.redo(); })) {
                message("redid " + asInSentence(label), false);
            } else {
                message("nothing to redo", false);
            }
            break;
        case Action::Cut: copySelectedCurve(true); break;
        case Action::Copy: copySelectedCurve(false); break;
        case Action::Paste: pasteCurves(); break;
        case Action::Duplicate: duplicateSelectedCurve(); break;
        case Action::Delete: deleteSelection(); break;
        case Action::SelectAll:
            if (!selected && m_model.curveCount() > 0) m_model.selectCurve(0);
            m_model.selectAll();
            break;
        case Action::SetType:
            if (!selected) {
                message("select a curve first", true);
            } else {
                // The points stay; the status line says so when the curve's shape did not.
                const std::uint64_t before = m_model.revision();
                const core::Curve old = m_model.curve(*selected);
                const core::Status done = m_model.changeType(*selected, static_cast<core::CurveType>(choice.argument),
                                                             model::TypeChange::KeepPoints);
                const bool reshaped = done && !model::tracesAlike(old, m_model.curve(*selected));
                reportEdit(done, before, reshaped ? kTypeKeepsPointsAside : nullptr);
            }
            break;
        case Action::SetDegree:
            if (!selected) {
                message("select a curve first", true);
            } else {
                // The same points read at another degree: a new curve, which the status line
                // says, with the way up that keeps the shape.
                const std::uint64_t before = m_model.revision();
                const core::Curve old = m_model.curve(*selected);
                const core::Status done = setDegree(*selected, choice.argument);
                const bool reshaped = done && !model::tracesAlike(old, m_model.curve(*selected));
                const std::string aside = std::string(kDegreeKeepsPointsAside) +
                                          (choice.argument > old.degree() ? std::string("; ") + kElevateDegreeHint : "");
                reportEdit(done, before, reshaped ? aside.c_str() : nullptr);
            }
            break;
        case Action::SetKnots:
            onCurve([&](std::size_t c) { return m_model.setKnots(c, static_cast<core::KnotKind>(choice.argument)); });
            break;
        case Action::ToggleClosed:
            onCurve([&](std::size_t c) { return m_model.setClosed(c, !m_model.entry(c).spec.closed); });
            break;
        case Action::SetEndTangents:
            onCurve([&](std::size_t c) {
                return m_model.setEndTangents(c, static_cast<core::EndTangents>(choice.argument));
            });
            break;
        case Action::ToggleControlPolygon: m_view.controlPolygon = !m_view.controlPolygon; break;
        case Action::ToggleHull: m_view.hull = !m_view.hull; break;
        // A panel asked for while Tab has them put away comes back with the other as it was.
        case Action::ToggleBasisPanel:
            m_view.basisPanel = m_view.panelsHidden || !m_view.basisPanel;
            m_view.panelsHidden = false;
            break;
        case Action::ToggleInspector:
            m_view.inspector = m_view.panelsHidden || !m_view.inspector;
            m_view.panelsHidden = false;
            break;
        case Action::TogglePanels: m_view.panelsHidden = !m_view.panelsHidden; break;
        case Action::ToggleTessellation: m_view.tessellation = !m_view.tessellation; break;
        case Action::ToggleGrid: m_view.grid = !m_view.grid; break;
        case Action::TogglePatchView: m_showPatchView = !m_showPatchView; break;
        case Action::ZoomToFit: zoomToFit(); break;
    }
}

void Editor::handleShortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (m_saveAfterField) {
        perform({*m_saveAfterField});
        m_saveAfterField.reset();
        return;
    }
    // Text fields keep their own Ctrl+Z and Ctrl+A; a modal dialog owns the keyboard.
    if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
    auto pressed = [](int k) { return ImGui::IsKeyPressed(k, false); };
    if (io.KeyCtrl) {
        if (pressed(key::Z)) perform({io.KeyShift ? Action::Redo : Action::Undo});
        if (pressed(key::Y)) perform({Action::Redo});
        if (pressed(key::S)) perform({io.KeyShift ? Action::SaveAs : Action::Save});
        if (pressed(key::O)) perform({Action::Open});
        if (pressed(key::N)) perform({Action::New});
        if (pressed(key::A)) perform({Action::SelectAll});
        if (pressed(key::X)) perform({Action::Cut});
        if (pressed(key::C)) perform({Action::Copy});
        if (pressed(key::V)) perform({Action::Paste});
        if (pressed(key::D)) perform({Action::Duplicate});
        if (pressed('Q')) perform({Action::Quit});
    } else if (!io.KeyAlt) {
        if (pressed(key::F)) perform({Action::ZoomToFit});
        if (pressed(key::B)) perform({Action::ToggleBasisPanel});
        if (pressed(key::I)) perform({Action::ToggleInspector});
        if (pressed(key::Tab)) perform({Action::TogglePanels});
        // Escape that closed no menu and cancelled no gesture steps the selection back: the
        // points first (the curve stays, and with it the inspector and the Lecture items), then
        // the curve.
        // Not while a gesture is in hand (a slider, the knot ruler, t or the gizmo dragged, a
        // pan, a button still held after a cancel): the gesture would lose what it works on.
        const bool gesture = ImGui::IsAnyItemActive() || !m_canvas.idle() || m_canvas.cancelled() || m_lecture->tookEscape();
        if (pressed(key::Escape) && !m_escapeClosedPopup && !gesture && !m_model.selection().empty() &&
            !m_model.dragging()) {
            model::Selection fewer;
            if (!m_model.selection().controls.empty()) fewer.curve = m_model.selection().curve;
            m_model.setSelection(fewer);
        }
    }
}

void Editor::requestQuit() { guardUnsaved(Pending::Quit); }

std::string Editor::stopForSignal(const std::string& signalName, int exitCode) {
    m_quitConfirmed = true;
    m_exitCode = exitCode;
    const std::string stopped = "stopped by " + signalName;
    // A weight being dragged is only a preview until the release (a point's drag is already in
    // the document): it is kept as if released now.
    if (const auto curve = m_model.selection().curve)
        if (const auto weight = m_lecture->weightPreview(m_view.showsBasisPanel()))
            m_model.setWeight(*curve, weight->first, weight->second);
    if (!m_model.isDirty()) return stopped + "; nothing was unsaved";
    if (!m_recoveryEnabled) return stopped + "; unsaved changes were not kept (recovery is off)";
    if (!m_recoveryPath) m_recoveryPath = m_path ? io::recoveryPathFor(*m_path) : io::untitledRecoveryPath();
    if (auto status = io::writeRecovery(m_model.document(), m_path, *m_recoveryPath, signalName); !status)
        return stopped + "; could not keep the unsaved changes: " + status.error().message;
    m_model.markAutosaved();
    return stopped + "; unsaved changes kept in " + m_recoveryPath->string() + " (the next start offers them)";
}

void Editor::guardUnsaved(Pending pending, int argument) {
    if (m_model.isDirty()) {
        m_pending = pending;
        m_pendingArgument = argument;
        m_confirmRequested = true;
        return;
    }
    runPending(pending, argument);
}

void Editor::runPending(Pending pending, int argument) {
    switch (pending) {
        case Pending::None: break;
        case Pending::Quit:
            dropRecovery();  // saved, or the user chose to discard the changes
            m_quitConfirmed = true;
            break;
        case Pending::New: newDocument(); break;
        case Pending::Open: openDialog(Dialog::Open); break;
        case Pending::OpenRecent:
            if (argument >= 0 && static_cast<std::size_t>(argument) < m_recent.size()) {
                const fs::path path = m_recent[static_cast<std::size_t>(argument)];
                std::error_code ec;
                if (!openFile(path) && !fs::exists(path, ec)) {
                    // Gone (moved, deleted): the message says so, and the entry goes.
                    m_recent.erase(m_recent.begin() + argument);
                    storeRecent();
                }
            }
            break;
    }
}

void Editor::openDialog(Dialog dialog) {
    // An untitled document is a file "untitled.json" of the last folder used (else the current
    // one): its dialogs list
    // that folder (not its parent) and suggest untitled.svg there (not "<folder>.svg" beside it).
    const fs::path start = m_path ? *m_path : (m_lastFolder ? *m_lastFolder : fs::current_path()) / "untitled.json";
    m_dialog = dialog;
    switch (dialog) {
        case Dialog::None: break;
        case Dialog::Open: m_fileDialog.open(FileDialog::Mode::Open, "Open", ".json", start.parent_path()); break;
        case Dialog::SaveAs: m_fileDialog.open(FileDialog::Mode::Save, "Save As", ".json", start); break;
        case Dialog::ImportSvg: m_fileDialog.open(FileDialog::Mode::Open, "Import SVG", ".svg", start.parent_path()); break;
        case Dialog::ExportSvg: {
            fs::path svg = start;
            svg.replace_extension(".svg");
            m_fileDialog.open(FileDialog::Mode::Save, "Export SVG", ".svg", svg);
            break;
        }
        case Dialog::ExportPng: {
            fs::path png = start;
            png.replace_extension(".png");
            m_fileDialog.open(FileDialog::Mode::Save, "Export PNG", ".png", png);
            // The canvas as on screen, or two or four times as many pixels each way (lines,
            // points and labels scaled with it, as on a HiDPI screen), for print or slides.
            m_fileDialog.setChoices("Size", pngExportSizes(m_canvasRect.size(), m_pixelScale,
                                                           m_renderer ? render::OffscreenTarget::largestSize() : 0));
            break;
        }
    }
}

void Editor::fileChosen(Dialog dialog, const fs::path& path) {
    switch (dialog) {
        case Dialog::None: break;
        case Dialog::Open:
            if (!openFile(path)) reopenDialogWithError();
            break;
        case Dialog::SaveAs:
            if (!saveFile(path)) {
                reopenDialogWithError();
            } else if (m_afterSaveAs) {
                // The unsaved-changes question's Save on an untitled document: now what was asked.
                const auto [pending, argument] = *m_afterSaveAs;
                m_afterSaveAs.reset();
                runPending(pending, argument);
            }
            break;
        case Dialog::ImportSvg: {
            auto doc = io::importSvgFile(path);
            if (!doc) {
                message(doc.error().message, true);
                reopenDialogWithError();
                break;
            }
            // Imported curves join the open document, all of them one undo step.
            const std::size_t n = doc->curves.size();
            if (n == 0) {
                message(path.filename().string() + " holds no shapes curvedit reads", true);
                break;
            }
            report(m_model.addCurves(std::move(doc->curves), "Import SVG"),
                   "imported " + core::counted(n, "curve") + " from " + path.filename().string());
            if (!m_messageIsError) m_lastFolder = path.parent_path();
            break;
        }
        case Dialog::ExportSvg: {
            // The page `curvedit export` gives it: a document is one picture whatever the zoom or
            // the window size (the view's extent made the page, 1228 x 663 at one zoom, 1625 x 877
            // at the next).
            report(io::exportSvgFile(m_model.document(), path, io::SvgExportOptions{}), "exported " + path.filename().string());
            if (m_messageIsError) reopenDialogWithError();
            else m_lastFolder = path.parent_path();
            break;
        }
        case Dialog::ExportPng: {
            auto image = renderCanvasImage(kPngFactors[static_cast<std::size_t>(m_fileDialog.choice())]);
            core::Status status = image ? io::writePng(path, image->width, image->height, image->rgba)
                                        : core::Status(image.error());
            report(status, "exported " + path.filename().string());
            if (m_messageIsError) reopenDialogWithError();
            else m_lastFolder = path.parent_path();
            break;
        }
    }
}

std::vector<std::string> Editor::pngExportSizes(core::Vec2 canvas, double pixelScale, int largest) {
    std::vector<std::string> sizes;
    for (double factor : kPngFactors) {
        const core::Vec2 px = canvas * (pixelScale * factor);
        const long w = std::max(1L, std::lround(px.x)), h = std::max(1L, std::lround(px.y));
        const bool fits = w <= largest && h <= largest && static_cast<double>(w) * static_cast<double>(h) <= kMostPngPixels;
        if (!sizes.empty() && !fits) break;  // the first is always offered
        sizes.push_back(std::to_string(w) + " x " + std::to_string(h));
    }
    return sizes;
}

core::Result<render::Image> Editor::renderCanvasImage(double factor) {
    if (!m_renderer) return core::makeError("the canvas cannot be drawn: " + m_message);
    const double scale = m_pixelScale * factor;
    const int w = std::max(1, static_cast<int>(std::lround(m_canvasRect.size().x * scale)));
    const int h = std::max(1, static_cast<int>(std::lround(m_canvasRect.size().y * scale)));
    auto target = render::OffscreenTarget::create(w, h, 4);
    if (!target) return target.error();
    // The GL state ImGui's backend relies on is restored by Renderer::endFrame; the window's
    // framebuffer is bound again by the next frame.
    target->bind();
    const render::Camera2D saved = m_camera;
    const double savedScale = m_pixelScale;
    m_camera.viewportOrigin = {0.0, 0.0};
    renderCanvas({w, h, static_cast<float>(scale), target->drawFramebuffer()});
    // renderCanvas keeps its target's scale and tessellates for it: the screen's again, so
    // that a 4x export leaves the status bar's tolerance and chords as they were.
    m_camera = saved;
    m_pixelScale = savedScale;
    if (factor != 1.0) m_painter->update(m_camera.zoom * m_pixelScale);
    render::Image image = target->read();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

// ---------------------------------------------------------------------------------------------
// [SECTION] canvas gestures (CanvasTarget)
// ---------------------------------------------------------------------------------------------

void Editor::select(const model::Selection& selection) {
    // Why a click did not select ("a tangent handle is selected alone") is answered once the
    // user selects as it says; it should not stay there for its seconds beside the new state.
    if (m_messageExplainsClick && !(selection == m_model.selection())) m_messageDismissed = true;
    m_model.setSelection(selection);
}

void Editor::explain(const std::string& notice) {
    message(notice, false);
    m_messageExplainsClick = true;
}

void Editor::beginDrag(std::size_t curve, const std::vector<model::ControlRef>& controls) {
    m_dragTangent = controls.size() == 1 && controls.front().kind == model::ControlKind::Tangent;
    report(m_model.beginDrag(curve, controls));
}

void Editor::updateDrag(core::Vec2 offset) {
    if (!m_model.dragging()) return;
    // A tangent handle is drawn at p + m/3, so moving it by d changes the tangent by 3d.
    report(m_model.updateDrag(m_dragTangent ? offset / kTangentHandleScale : offset));
}

void Editor::endDrag() {
    if (!m_model.dragging()) return;
    report(m_model.endDrag());
}

void Editor::cancelDrag() {
    if (m_model.dragging()) m_model.cancelDrag();
}

// Weights are a lecture idea (the ring sizes, the preview): the lecture tools own the gesture.
bool Editor::beginWeightDrag(std::size_t curve, std::size_t point) { return m_lecture->beginWeightDrag(curve, point); }
void Editor::updateWeightDrag(double factor) { m_lecture->updateWeightDrag(factor); }
void Editor::endWeightDrag() {
    m_lecture->endWeightDrag();
    showLectureReport();
}

void Editor::showLectureReport() {
    if (auto r = m_lecture->takeReport()) message(std::move(r->text), r->error);
}
void Editor::cancelWeightDrag() { m_lecture->cancelWeightDrag(); }

void Editor::insertPoint(std::size_t curve, double t) {
    std::optional<model::ShapeChange> change;
    auto status = m_model.insertPointAt(curve, t, &change);
    if (!change) {
        report(status, "inserted a point (the curve is unchanged)");
        return;
    }
    // Where the shape changes, and why, in the family's terms.
    const auto P = [](std::size_t i) { return "P" + std::to_string(i); };
    std::string where;
    switch (m_model.entry(curve).spec.type) {
        case core::CurveType::CatmullRom:
            where = (change->whole ? std::string("the whole curve changes")
                                   : "the curve changes from " + P(change->from) + " to " + P(change->to)) +
                    ": a Catmull-Rom's tangents come from the neighbours";
            break;
        case core::CurveType::Hermite:
            where = "the two segments beside it change a little (" + P(change->from) + " and " + P(change->to) +
                    " keep their tangents)";
            break;
        default: {
            // The spans the new control shapes, degree + 1 of them about it: the arc of a closed
            // curve from `from` forward through the new point, the middle of the range, to `to`.
            const std::size_t m = m_model.entry(curve).spec.points.size();
            const std::size_t c = m > 0 ? (change->from + (change->to + m - change->from) % m / 2) % m : 0;
            where = (change->whole ? std::string("the whole curve changes")
                                   : "the curve changes from " + P(change->from) + " through the new " + P(c) + " to " +
                                         P(change->to)) +
                    ": a closed B-spline keeps its uniform knots, so this is no knot insertion";
            break;
        }
    }
    report(status, "inserted a point on the curve; " + where);
}

void Editor::appendPoint(std::size_t curve, core::Vec2 world) {
    if (curve != kNoCurve && curve < m_model.curveCount()) {
        m_firstPoint.reset();
        report(m_model.appendPoint(curve, world), "appended a point");
        return;
    }
    // A curve needs two points: the first Ctrl+click is remembered, the second makes a polyline
    // that later Ctrl+clicks extend (Spline menu: make it any other family).
    if (!m_firstPoint) {
        m_firstPoint = world;
        message("Ctrl+click once more to start a new curve", false);
        return;
    }
    model::CurveEntry entry;
    entry.name = "curve";
    entry.spec.type = core::CurveType::Polyline;
    entry.spec.points = {*m_firstPoint, world};
    m_firstPoint.reset();
    report(m_model.addCurve(std::move(entry)), "new curve: Ctrl+click to append points");
}

namespace {

// A copy of "arch 2" is named on from "arch" ("arch 3"), not "arch 2 2": the number that
// uniqueCurveName adds is taken off first.
void nameCopiesOnFromTheirBase(std::vector<model::CurveEntry>& curves) {
    for (model::CurveEntry& entry : curves) {
        const std::size_t space = entry.name.find_last_of(' ');
        if (space == std::string::npos || space == 0 || space + 1 == entry.name.size()) continue;
        const std::string tail = entry.name.substr(space + 1);
        if (std::all_of(tail.begin(), tail.end(), [](unsigned char ch) { return std::isdigit(ch); }))
            entry.name.erase(space);
    }
}

// Curves moved by `steps` times 16 screen pixels down and to the right, in document units.
core::Status offsetCurves(std::vector<model::CurveEntry>& curves, const render::Camera2D& camera, int steps) {
    const core::Vec2 from = camera.screenToWorld({0.0, 0.0});
    const core::Vec2 offset = camera.screenToWorld({16.0 * steps, 16.0 * steps}) - from;
    for (model::CurveEntry& entry : curves) {
        auto moved = core::transformSpec(entry.spec, core::Affine2::translation(offset));
        if (!moved) return moved.error();
        entry.spec = std::move(moved.value());
    }
    return core::Ok{};
}

}  // namespace

void Editor::copySelectedCurve(bool cut) {
    const auto c = m_model.selection().curve;
    if (!c) {
        message(std::string("select a curve to ") + (cut ? "cut" : "copy"), true);
        return;
    }
    const model::CurveEntry entry = m_model.entry(*c);
    auto text = io::serializeDocument(model::Document{{entry}, ""});
    if (!text) {
        message(text.error().message, true);
        return;
    }
    ImGui::SetClipboardText(text->c_str());
    m_pastedText.clear();  // the next paste is the first of this text
    const std::string what = "the curve \"" + entry.name + "\"";
    if (cut) report(m_model.deleteCurve(*c), "cut " + what);
    else message("copied " + what, false);
}

void Editor::pasteCurves() {
    const char* clip = ImGui::GetClipboardText();
    const std::string text = clip ? clip : "";
    auto doc = io::parseDocument(text, "clipboard");
    if (!doc || doc->curves.empty()) {
        // Anything else on the clipboard (text from elsewhere) is not ours to guess at.
        message(text.empty() ? "the clipboard is empty" : "the clipboard holds no curvedit curves (Edit > Copy puts one there)",
                true);
        return;
    }
    m_pasteCount = text == m_pastedText ? m_pasteCount + 1 : 1;
    m_pastedText = text;
    if (core::Status moved = offsetCurves(doc->curves, m_camera, m_pasteCount); !moved) {
        message(moved.error().message, true);
        return;
    }
    nameCopiesOnFromTheirBase(doc->curves);
    const std::size_t n = doc->curves.size();
    const std::string label = n == 1 ? "Paste curve" : "Paste " + core::counted(n, "curve");
    const std::size_t first = m_model.curveCount();
    const core::Status added = m_model.addCurves(std::move(doc->curves), label);
    report(added, n == 1 && added ? "pasted the curve \"" + m_model.entry(first).name + "\""
                                  : "pasted " + core::counted(n, "curve"));
}

void Editor::duplicateSelectedCurve() {
    const auto c = m_model.selection().curve;
    if (!c) {
        message("select a curve to duplicate", true);
        return;
    }
    std::vector<model::CurveEntry> copy{m_model.entry(*c)};
    nameCopiesOnFromTheirBase(copy);
    if (core::Status moved = offsetCurves(copy, m_camera, 1); !moved) {
        message(moved.error().message, true);
        return;
    }
    const std::size_t first = m_model.curveCount();
    const core::Status added = m_model.addCurves(std::move(copy), "Duplicate curve");
    report(added, added ? "duplicated as \"" + m_model.entry(first).name + "\"" : "");
}

void Editor::deleteSelection() {
    const model::Selection& sel = m_model.selection();
    if (sel.empty()) return;
    const std::size_t points = static_cast<std::size_t>(std::count_if(
        sel.controls.begin(), sel.controls.end(), [](const model::ControlRef& r) { return r.kind == model::ControlKind::Point; }));
    // A curve selected as a whole, or with every one of its points: no curve is left without its
    // points, so the curve goes (one undo step, like any other).
    if (sel.controls.empty() || points == m_model.entry(*sel.curve).spec.points.size()) {
        const std::string name = m_model.entry(*sel.curve).name;
        report(m_model.deleteCurve(*sel.curve), "deleted the curve \"" + name + "\"");
    } else {
        // A Bézier anchor goes with its handles: the message counts what went, as the canvas
        // shows it.
        model::Editor::Deleted gone;
        const core::Status status = m_model.deleteSelection(&gone);
        std::string done = "deleted " + core::counted(gone.points, "point");
        if (gone.anchors > 0 && gone.handles > 0)
            done = "deleted " + core::counted(gone.anchors, "anchor") + (gone.anchors == 1 ? " and its " : " and their ") +
                   core::counted(gone.handles, "handle");
        report(status, done);
    }
}

// ---------------------------------------------------------------------------------------------
// [SECTION] frame: layout, panels, dialogs
// ---------------------------------------------------------------------------------------------

void Editor::buildUi() {
    m_locator.beginFrame();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    if (m_view.canvasOnly) {
        m_canvasRect = {{vp->Pos.x, vp->Pos.y}, {vp->Pos.x + vp->Size.x, vp->Pos.y + vp->Size.y}};
    } else {
        // Ctrl+S in a field (the inspector's numbers, a curve's name) saves what it holds: the
        // field is left here, before it is drawn, so that it commits this frame.
        const ImGuiIO& io = ImGui::GetIO();
        if (io.WantTextInput && io.KeyCtrl && ImGui::IsKeyPressed(key::S, false) &&
            !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
            ImGui::ClearActiveID();
            m_saveAfterField = io.KeyShift ? Action::SaveAs : Action::Save;
        }
        // Keyboard navigation is off (Space pans), so ImGui would not close a menu on Escape.
        m_escapeClosedPopup = false;
        if (ImGui::IsKeyPressed(key::Escape, false)) {
            m_escapeClosedPopup = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
            ImGui::ClosePopupsExceptModals();
        }
        MenuBarResult bar = drawMenuBar(menuState(), m_locator);
        layoutAndPanels(bar.height);
        m_lecture->drawUi(m_canvasRect.min, m_canvasRect.max, m_camera, m_view.showsBasisPanel(), m_basisPanelHeight,
                          m_locator);
        showLectureReport();
        if (m_showPatchView) m_patchView.draw(&m_showPatchView);
        if (bar.choice) perform(*bar.choice);
    }
    m_camera.viewportOrigin = m_canvasRect.min;
    m_camera.viewportSize = glm::max(m_canvasRect.size(), core::Vec2(1.0));
    // A view the user has not zoomed or panned since it was fitted stays fitted when the canvas
    // changes size (the window resized, a panel shown or put away); one they chose stays put.
    if (m_fitted && m_fitted->viewportSize != m_camera.viewportSize && m_fitted->center == m_camera.center &&
        m_fitted->zoom == m_camera.zoom)
        m_fitPending = true;
    if (m_fitPending) {
        zoomToFit();
        m_fitPending = false;
    }
    canvasInput();
    // After the input: labels of the grid as the renderer draws it this frame (zoom and pan
    // included). Not on a canvas-only picture (curvedit render), a figure of its own.
    if (m_view.grid && !m_view.canvasOnly) drawGridLabels(m_camera, m_canvasRect.min, m_canvasRect.max);
    if (!m_view.canvasOnly) {
        handleShortcuts();
        drawDialogs();
        drawConfirmUnsaved();
        drawRecoveryOffer();
    }
    autosave();
    storeView();
}

void Editor::drawRecoveryOffer() {
    const char* id = "Recover unsaved changes";
    if (m_recoveryRequested) {
        ImGui::OpenPopup(id);
        m_recoveryRequested = false;
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        return;
    }
    if (!m_recoveryOffer) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    const io::RecoveryFile offer = *m_recoveryOffer;
    const std::string name = offer.document ? offer.document->filename().string() : std::string("an untitled document");
    if (offer.stoppedBy)
        ImGui::Text("curvedit was stopped (%s) while %s had unsaved changes.", offer.stoppedBy->c_str(), name.c_str());
    else
        ImGui::Text("curvedit did not close normally while %s had unsaved changes.", name.c_str());
    ImGui::Text("Recover unsaved changes from %s?", io::savedAtText(offer.savedAt).c_str());
    ImGui::TextDisabled("They are kept in %s until you choose.", offer.path.filename().string().c_str());
    ImGui::Spacing();
    bool close = false;
    // Enter takes the default, as in most dialogs: recovering loses nothing, discarding would.
    if (ImGui::Button("Recover", ImVec2(110, 0)) || ImGui::IsKeyPressed(key::Enter, false) ||
        ImGui::IsKeyPressed(key::KeypadEnter, false)) {
        close = true;
        auto doc = io::readRecovery(offer.path);
        if (!doc) {
            message(doc.error().message, true);
        } else if (auto status = m_model.setDocument(std::move(doc).value(), /*unsaved=*/true); !status) {
            message(status.error().message, true);
        } else {
            m_path = offer.document;
            m_recoveryPath = offer.path;  // keep autosaving there until the user saves
            m_fitPending = true;
            if (m_model.curveCount() > 0) m_model.selectCurve(0);
            message("recovered unsaved changes", false);
        }
    }
    m_locator.recordLastItem("Recover/Recover");
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(110, 0))) {
        close = true;
        io::removeRecovery(offer.path);
    }
    m_locator.recordLastItem("Recover/Discard");
    if (close) {
        m_recoveryOffer.reset();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

Editor::WidthRange Editor::inspectorWidthRange(float windowWidth, float unit) {
    // Never so narrow that its fields are cut, nor so wide that the canvas goes.
    const float least = std::min(220.0f * unit, windowWidth * 0.5f);  // combos and fields read whole
    return {least, std::max(least, windowWidth * 0.5f)};
}

float Editor::inspectorWidth(float windowWidth, float unit) const {
    const WidthRange range = inspectorWidthRange(windowWidth, unit);
    // The default takes a third of the window, from 220 to 320 units: at 800 px the canvas
    // keeps 533 px (it had 480 with 0.4 of the width, and the inspector was mostly empty).
    const float chosen = m_view.inspectorWidth > 0.0f
                             ? m_view.inspectorWidth * unit
                             : std::clamp(windowWidth / 3.0f, 220.0f * unit, 320.0f * unit);
    return std::clamp(chosen, range.least, range.most);
}

void Editor::layoutAndPanels(float menuHeight) {
    m_inspectorPointed.reset();  // set again below if the inspector is drawn and points at one
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float unit = ImGui::GetFontSize() / 13.0f;  // 1 at the default scale
    // Whole units, as ImGui keeps window sizes.
    const float panelWidth = m_view.showsInspector() ? std::round(inspectorWidth(vp->Size.x, unit)) : 0.0f;

    StatusInfo info;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (m_canvasRect.contains({mouse.x, mouse.y})) info.cursor = m_camera.screenToWorld({mouse.x, mouse.y});
    if (auto c = m_model.selection().curve; c && *c < m_model.curveCount()) {
        info.curveType = typeLabel(m_model.entry(*c).spec.type);
        info.segments = m_model.curve(*c).segmentCount();
        info.chords = m_painter->chordCount(*c);
        info.tolerance = m_painter->curveTolerance(*c);
    } else {
        info.tolerance = CanvasPainter::toleranceForZoom(m_camera.zoom * m_pixelScale);
    }
    info.zoom = m_camera.zoom;
    for (const core::Vec2 corner : {m_canvasRect.min, m_canvasRect.max}) {
        const core::Vec2 w = m_camera.screenToWorld(corner);
        info.reach = std::max({info.reach, std::abs(w.x), std::abs(w.y)});
    }
    if (const LectureOptions& lecture = m_lecture->options(); lecture.tessellation && info.segments > 0) {
        info.tessellation = StatusInfo::Tessellation{lecture.tolerancePx, m_lecture->flatteningToleranceUnits(),
                                                     m_lecture->adaptiveChords(), m_lecture->uniformChords(), lecture.uniform};
    }
    m_messageAge += ImGui::GetIO().DeltaTime;  // the time since the last frame, as the user saw it
    if (messageShown()) {
        info.message = m_message;
        info.messageIsError = m_messageIsError;
        if (!m_messageIsError) info.messageAlpha = static_cast<float>(std::min(1.0, kNoticeSeconds - m_messageAge));
    }
    const StatusBarResult bar = drawStatusBar(info, m_locator);
    const float statusHeight = bar.height;
    if (bar.messageDismissed) m_messageDismissed = true;
    m_status = std::move(info);

    const float top = vp->Pos.y + menuHeight;
    const float bottom = vp->Pos.y + vp->Size.y - statusHeight;
    const float right = vp->Pos.x + vp->Size.x;
    m_canvasRect = {{vp->Pos.x, top}, {right - panelWidth, bottom}};
    m_basisPanelHeight = m_view.showsBasisPanel() ? LectureTools::panelHeight(bottom - top, m_lecture->options().recurrence) : 0.0f;
    m_canvasRect.max.y -= m_basisPanelHeight;  // the panel lies below
    if (!m_view.showsInspector()) return;

    // Docked at the right, fixed: only its left edge drags, on a strip of its own (ImGui's edge
    // resize would take every edge and corner, and the right one ran away as it re-docked).
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::SetNextWindowPos(ImVec2(right - panelWidth, top));
    ImGui::SetNextWindowSize(ImVec2(panelWidth, bottom - top));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    if (ImGui::Begin("Inspector", nullptr, fixed)) {
        InspectorInput input;
        input.doc = &m_model.document();
        input.curves = m_painter->curves();
        input.selection = &m_model.selection();
        input.weightPreview = m_lecture->weightPreview(m_view.showsBasisPanel());
        InspectorResult result = drawInspector(input, m_locator);
        // A field left with text that is no number keeps its value; the bar says why (1e400
        // had gone back to the old value without a word, where 1e16 was refused with a reason).
        if (std::optional<std::string> why = takeUnreadableNumber()) message(*why, true);
        if (result.pointed && m_model.selection().curve)
            m_inspectorPointed = Handle{*m_model.selection().curve, *result.pointed,
                                        m_model.entry(*m_model.selection().curve).spec.points.at(result.pointed->index)};
        if (auto& edit = result.edit) {
            const std::size_t c = edit->curve;
            const std::uint64_t before = m_model.revision();
            auto report = [&](const core::Status& status) { reportEdit(status, before); };
            switch (edit->kind) {
                using K = InspectorEdit::Kind;
                case K::SelectCurve: m_model.selectCurve(c); break;
                case K::Rename: report(m_model.rename(c, edit->text)); break;
                case K::SetType: perform({Action::SetType, edit->integer}); break;
                case K::SetDegree: perform({Action::SetDegree, edit->integer}); break;
                case K::SetKnotKind:
                    report(m_model.setKnots(c, static_cast<core::KnotKind>(edit->integer)));
                    break;
                case K::SetKnots: report(m_model.setKnots(c, core::KnotKind::Explicit, edit->values)); break;
                case K::SetClosed: report(m_model.setClosed(c, edit->integer != 0)); break;
                case K::SetEndTangents:
                    report(m_model.setEndTangents(c, static_cast<core::EndTangents>(edit->integer)));
                    break;
                case K::SetJointMode:
                    report(m_model.setJointMode(c, edit->index, static_cast<core::JointMode>(edit->integer)));
                    break;
                case K::SetControl: report(m_model.setControl(c, edit->control, edit->value)); break;
                case K::SetWeight: report(m_model.setWeight(c, edit->index, edit->values.at(0))); break;
                case K::MoveSelection: {
                    // The points only: a translation leaves a Hermite tangent as it is.
                    std::vector<model::ControlRef> points;
                    for (const model::ControlRef& ref : m_model.selection().controls)
                        if (ref.kind == model::ControlKind::Point) points.push_back(ref);
                    report(m_model.moveControls(c, std::move(points), edit->value));
                    break;
                }
            }
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();
    inspectorEdge(right - panelWidth, top, bottom, vp->Size.x, unit);
}

void Editor::inspectorEdge(float x, float top, float bottom, float windowWidth, float unit) {
    // A handle window (handle_window.h) 6 px over the border, made after the inspector and so
    // above it: the mouse takes it from the canvas and the inspector alike.
    constexpr float kHalf = 3.0f;
    if (beginHandle("##inspector edge", ImVec2(x - kHalf, top), ImVec2(2.0f * kHalf, bottom - top))) {
        m_locator.recordLastItem("Inspector/edge");
        if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
        if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
            m_view.inspectorWidth = 0.0f;  // back to the default for the window
        } else if (ImGui::IsItemActive()) {
            // The edge follows the mouse, within the range; the canvas takes the rest from the
            // next frame on.
            const WidthRange range = inspectorWidthRange(windowWidth, unit);
            const float right = ImGui::GetMainViewport()->Pos.x + windowWidth;
            const float wanted = std::clamp(right - ImGui::GetIO().MousePos.x, range.least, range.most);
            m_view.inspectorWidth = wanted / unit;
        }
    }
    endHandle();
}

void Editor::canvasInput() {
    const ImGuiIO& io = ImGui::GetIO();
    CanvasInput in;
    in.mouse = {io.MousePos.x, io.MousePos.y};
    const bool overUi = io.WantCaptureMouse || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    in.mouseInside = m_canvasRect.contains(in.mouse) && !overUi;
    for (int b = 0; b < 3; ++b) {
        in.down[b] = io.MouseDown[b];
        in.pressed[b] = ImGui::IsMouseClicked(b);
        in.released[b] = ImGui::IsMouseReleased(b);
    }
    in.doubleClicked = ImGui::IsMouseDoubleClicked(0);
    in.wheel = io.MouseWheel;
    in.ctrl = io.KeyCtrl;
    in.shift = io.KeyShift;
    in.alt = io.KeyAlt;
    const bool keyboardFree = !io.WantTextInput && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    in.space = keyboardFree && ImGui::IsKeyDown(key::Space);
    in.deletePressed = keyboardFree && (ImGui::IsKeyPressed(key::Delete, false) || ImGui::IsKeyPressed(key::Backspace, false));
    in.escapePressed = keyboardFree && ImGui::IsKeyPressed(key::Escape, false);
    if (keyboardFree && !ImGui::IsAnyItemActive() && !io.KeyCtrl && !io.KeyAlt && !io.KeySuper) {
        const double step = io.KeyShift ? 10.0 : 1.0;
        auto presses = [](int k) { return ImGui::IsKeyPressed(k, true) ? 1.0 : 0.0; };
        in.nudge = step * core::Vec2(presses(key::Right) - presses(key::Left), presses(key::Down) - presses(key::Up));
        in.nudgeHeld = ImGui::IsKeyDown(key::Left) || ImGui::IsKeyDown(key::Right) || ImGui::IsKeyDown(key::Up) ||
                       ImGui::IsKeyDown(key::Down);
    }

    m_canvas.settings().gridSpacing = render::gridSpacing(m_camera.zoom).minor;
    CanvasScene scene;
    scene.handles = m_painter->handles();
    m_camera.maxZoom = zoomLimit(scene.handles, m_painter->origin(), m_pixelScale);
    scene.curves = m_painter->curves();
    m_canvas.update(in, scene, m_model.selection(), m_camera, *this);
    if (const char* what = m_canvas.cancelled())
        message(std::string("Escape cancelled ") + what + ": nothing changed", false);
    else if (m_canvas.deleteWaited())
        message("Delete does nothing while a mouse button or an arrow key is held: release it first (Escape cancels a move)",
                false);
    if (const auto box = m_canvas.selectionBox()) {
        // The rubber band, over the canvas only (ImGui draws after the renderer's canvas).
        ImDrawList* draw = ImGui::GetForegroundDrawList();
        draw->PushClipRect(ImVec2(static_cast<float>(m_canvasRect.min.x), static_cast<float>(m_canvasRect.min.y)),
                           ImVec2(static_cast<float>(m_canvasRect.max.x), static_cast<float>(m_canvasRect.max.y)));
        const ImVec2 a(static_cast<float>(box->first.x), static_cast<float>(box->first.y));
        const ImVec2 b(static_cast<float>(box->second.x), static_cast<float>(box->second.y));
        draw->AddRectFilled(a, b, IM_COL32(97, 175, 239, 40));
        draw->AddRect(a, b, IM_COL32(97, 175, 239, 220));
        draw->PopClipRect();
    }
    explainPhantomUnderMouse(in);
    if (m_canvas.panning()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
    else if (m_canvas.weighting()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeNS);
    else if (m_canvas.hovered() || m_canvas.dragging()) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
}

void Editor::explainPhantomUnderMouse(const CanvasInput& in) {
    // The faint rings past an open Catmull-Rom's ends are no controls (nothing grabs them):
    // hovered, they say what they are, where a student would otherwise try to drag them.
    if (!in.mouseInside || !m_canvas.idle() || m_canvas.hovered() || !m_view.controlPolygon) return;
    for (std::size_t c = 0; c < m_model.curveCount(); ++c) {
        const core::CurveSpec& spec = m_model.entry(c).spec;
        const auto phantom = core::catmullRomPhantoms(spec);
        if (!phantom || spec.endTangents != core::EndTangents::Extrapolate) continue;
        const std::size_t n = spec.points.size();
        for (int end = 0; end < 2; ++end) {
            const core::Vec2 at = m_camera.worldToScreen(end == 0 ? phantom->first : phantom->second);
            if (glm::length(at - in.mouse) > kPhantomHoverPixels) continue;
            if (end == 0)
                tooltip("Phantom point P-1 = 2 P0 - P1, not a control point: the end tangent at P0 is\n"
                        "(P1 - P-1) / 2 = P1 - P0, as at every other point. Move P0 or P1 to move it; the\n"
                        "inspector's Ends chooses zero end tangents instead.");
            else
                tooltip("Phantom point P%zu = 2 P%zu - P%zu, not a control point: the end tangent at P%zu is\n"
                        "(P%zu - P%zu) / 2 = P%zu - P%zu, as at every other point. Move P%zu or P%zu to move it; the\n"
                        "inspector's Ends chooses zero end tangents instead.",
                        n, n - 1, n - 2, n - 1, n, n - 2, n - 1, n - 2, n - 2, n - 1);
            return;
        }
    }
}

void Editor::reopenDialogWithError() {
    m_fileDialog.reopenWithError(m_message);
    m_dialogError = m_message;
}

void Editor::drawDialogs() {
    if (auto chosen = m_fileDialog.draw(m_locator)) {
        const Dialog dialog = m_dialog;
        fileChosen(dialog, *chosen);
    }
    // The status bar repeats the error the dialog came back with, until the dialog says something
    // else (the user tried another path) or closes: then it is not the news any more.
    if (!m_dialogError.empty() && (!m_fileDialog.isOpen() || m_fileDialog.error() != m_dialogError)) {
        if (m_messageIsError && m_message == m_dialogError && m_fileDialog.isOpen()) m_messageDismissed = true;
        m_dialogError.clear();
    }
    // A Save As cancelled: what was waiting for the save (Quit, New, Open) is called off too.
    if (!m_fileDialog.isOpen()) m_afterSaveAs.reset();
}

void Editor::drawConfirmUnsaved() {
    const char* id = "Unsaved changes";
    if (m_confirmRequested) {
        ImGui::OpenPopup(id);
        m_confirmRequested = false;
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        return;
    }
    std::string name = m_path ? m_path->filename().string() : std::string("untitled");
    ImGui::Text("%s has unsaved changes.", name.c_str());
    ImGui::Spacing();
    const Pending pending = m_pending;
    const int argument = m_pendingArgument;
    bool close = false;
    if (ImGui::Button("Save", ImVec2(110, 0))) {
        close = true;
        if (m_path && saveFile(*m_path)) {
            runPending(pending, argument);
        } else if (!m_path) {
            openDialog(Dialog::SaveAs);
            m_afterSaveAs = std::pair{pending, argument};
        }
    }
    m_locator.recordLastItem("Unsaved changes/Save");
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(110, 0))) {
        close = true;
        runPending(pending, argument);
    }
    m_locator.recordLastItem("Unsaved changes/Discard");
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(110, 0)) || ImGui::IsKeyPressed(key::Escape, false)) close = true;
    m_locator.recordLastItem("Unsaved changes/Cancel");
    if (close) {
        m_pending = Pending::None;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

// ---------------------------------------------------------------------------------------------
// [SECTION] canvas drawing
// ---------------------------------------------------------------------------------------------

void Editor::renderCanvas(const FrameTarget& target) {
    if (!m_renderer) return;
    render::View view;
    view.camera = m_camera;
    view.pixelScale = target.pixelScale;
    view.framebufferWidth = target.width;
    view.framebufferHeight = target.height;
    view.vertexOrigin = m_painter->origin();
    m_pixelScale = target.pixelScale;
    m_painter->update(m_camera.zoom * target.pixelScale);  // 0.25 device pixels
    m_renderer->beginFrame(view);
    PaintOptions options;
    options.controlPolygon = m_view.controlPolygon;
    options.hull = m_view.hull;
    options.tessellation = m_view.tessellation;
    options.grid = m_view.grid;
    // A row of the inspector under the mouse marks what it names (a joint's anchor).
    options.hovered = m_canvas.hovered() ? m_canvas.hovered() : m_inspectorPointed;
    options.hoveredCurve = m_canvas.hoveredCurve();
    options.weightPreview = m_lecture->weightPreview(m_view.showsBasisPanel());
    options.selectedPreviewed = m_lecture->drawsOverSelected(m_view.showsBasisPanel());
    m_painter->paint(*m_renderer, options);
    m_lecture->paintCanvas(*m_renderer, m_camera, m_view.showsBasisPanel(),
                           m_canvas.dragging() ? m_canvas.hovered() : std::nullopt);
    m_renderer->endFrame();
}

}  // namespace curvedit::ui
