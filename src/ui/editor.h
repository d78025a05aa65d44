// The editor as a person sees it: menu bar, canvas, inspector, basis panel, status bar, dialogs.
// It owns the editing session (model::Editor), the camera and the canvas drawing, and turns menu
// choices, shortcuts and canvas gestures into model commands. Platform-free: the window, the
// headless runner and the tests all drive it through ui::runFrame.
#pragma once
#include "core/result.h"
#include "io/autosave.h"
#include "io/view_preferences.h"
#include "model/editor.h"
#include "render/camera.h"
#include "render/offscreen.h"
#include "ui/canvas.h"
#include "ui/file_dialog.h"
#include "ui/frame.h"
#include "ui/item_locator.h"
#include "ui/menus.h"
#include "ui/patch_view.h"
#include "ui/status_bar.h"

#include <array>
#include <filesystem>
#include <memory>
#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace curvedit::render {
class Renderer;
}

namespace curvedit::ui {

class CanvasPainter;
class LectureTools;

struct ViewOptions {
    bool controlPolygon = true;
    bool hull = false;
    bool basisPanel = true;
    bool inspector = true;
    /// Tab: both panels out of the way for the canvas, each keeping its own setting for Tab again.
    bool panelsHidden = false;
    bool tessellation = false;
    bool grid = true;
    bool canvasOnly = false;  ///< no menus or panels: the canvas fills the frame
    /// The inspector's width as the user dragged its left edge to, in ImGui units at scale 1;
    /// 0: the default for the window's width (Editor::inspectorWidth).
    float inspectorWidth = 0.0f;

    bool showsBasisPanel() const { return basisPanel && !panelsHidden && !canvasOnly; }
    bool showsInspector() const { return inspector && !panelsHidden && !canvasOnly; }
};

/// A rectangle in ImGui units (logical pixels, y down).
struct Rect {
    core::Vec2 min{0, 0};
    core::Vec2 max{0, 0};
    core::Vec2 size() const { return max - min; }
    bool contains(core::Vec2 p) const { return p.x >= min.x && p.y >= min.y && p.x < max.x && p.y < max.y; }
};

class Editor : private CanvasTarget {
public:
    /// Needs a current OpenGL 3.3 core context (it compiles the renderer's shaders) and a current
    /// ImGui context. Starts with an empty document.
    Editor();
    ~Editor() override;
    Editor(const Editor&) = delete;
    Editor& operator=(const Editor&) = delete;

    // ---- documents -------------------------------------------------------------------------
    /// Loads a document; on failure the current document stays and the status bar says why.
    core::Status openFile(const std::filesystem::path& path);
    /// The file the editor was started with: as openFile, and where it cannot be read, the Open
    /// dialog comes up on it with the reason (the path there to mend or to choose again), over
    /// an empty document, rather than the reason in the status bar alone.
    core::Status openFileAtStart(const std::filesystem::path& path);
    /// A small built-in document (an S-shaped cubic B-spline), for a start without files.
    void openBuiltInSample();
    core::Status saveFile(const std::filesystem::path& path);
    const std::optional<std::filesystem::path>& filePath() const { return m_path; }

    // ---- frame (ui::runFrame calls these) --------------------------------------------------
    /// Builds this frame's UI and handles its input. Between ImGui::NewFrame and ImGui::Render.
    void buildUi();
    /// Draws the canvas into the bound framebuffer. After ImGui::Render, before ImGui's draw data.
    void renderCanvas(const FrameTarget& target);

    // ---- application -----------------------------------------------------------------------
    /// The window's close button: asks about unsaved changes first.
    void requestQuit();
    bool quitConfirmed() const { return m_quitConfirmed; }
    int exitCode() const { return m_exitCode; }
    /// The process is being stopped by a signal (SIGTERM from a logout or `kill`, SIGINT,
    /// SIGHUP): nobody can answer a dialog now, so unsaved changes go to the recovery file at
    /// once, marked with the signal (the next start offers them and says why), and the editor
    /// quits with exitCode. Returns the line to print: what was kept where, or that nothing was
    /// unsaved. A recovery offer not yet answered stays on disk for the next start.
    std::string stopForSignal(const std::string& signalName, int exitCode);
    /// Seconds until a frame must run without input (an autosave falls due, or a notice in the
    /// status bar starts to fade; 0 while it fades), or +infinity when nothing is pending: the
    /// window sleeps until then or until the user does something.
    double secondsUntilDue() const;
    /// Autosave and recovery offers (on by default). `curvedit render` turns them off: a
    /// picture must not depend on, or leave, recovery files.
    void setRecoveryEnabled(bool enabled) { m_recoveryEnabled = enabled; }
    /// Keeps File > Open Recent in `file` between sessions (the app: io::recentFilesPath()):
    /// reads it now and rewrites it whenever the list changes. A broken file is reported (the
    /// returned error, and the status bar) and the list starts empty. Without this call the list
    /// lasts as long as the editor: `curvedit render` and most tests leave no trace.
    core::Status keepRecentFilesIn(const std::filesystem::path& file);
    /// Keeps the view's panels, overlays and dragged inspector width in `file` between sessions
    /// (the app: io::viewPreferencesPath()): applies it now and rewrites it when they change,
    /// not while a mouse button is held (a drag of the inspector's edge is written once, let
    /// go). A broken file is reported (the returned error, and the status bar) and the defaults
    /// stay. Without this call nothing is kept: `curvedit render` and tests leave no trace.
    core::Status keepViewPreferencesIn(const std::filesystem::path& file);
    /// File > Open Recent's entries, newest first (absolute paths).
    const std::vector<std::string>& recentFiles() const { return m_recent; }
    /// At a start without a file: offers the newest recovered untitled document, if any.
    void offerUntitledRecovery();
    /// The recovery file offered in the "Recover" dialog, if one is being offered.
    const std::optional<io::RecoveryFile>& recoveryOffer() const { return m_recoveryOffer; }
    /// "name.json - curvedit", with a * when modified.
    std::string windowTitle() const;

    // ---- state, for the panels' owners and for tests ---------------------------------------
    model::Editor& model() { return m_model; }
    const model::Editor& model() const { return m_model; }
    render::Camera2D& camera() { return m_camera; }
    ViewOptions& viewOptions() { return m_view; }
    ItemLocator& locator() { return m_locator; }
    /// The lecture panel and overlays (issue 6, lecture_tools.h).
    LectureTools& lecture() { return *m_lecture; }
    const CanvasController& canvas() const { return m_canvas; }
    /// The B-spline patch window (View > B-spline Patch (3D)).
    PatchView& patchView() { return m_patchView; }
    const CanvasPainter& painter() const { return *m_painter; }
    const FileDialog& fileDialog() const { return m_fileDialog; }
    /// The canvas area of the last frame, ImGui units.
    Rect canvasRect() const { return m_canvasRect; }
    /// The basis panel's height below it in the last frame (0 when the panel is off).
    float basisPanelHeight() const { return m_basisPanelHeight; }
    /// Screen position (ImGui units) where a control is drawn (a Hermite tangent: its handle).
    core::Vec2 screenOf(std::size_t curve, model::ControlRef control) const;
    /// Frames the whole document in the canvas.
    void zoomToFit();
    /// The latest message, shown or not (a notice goes after kNoticeSeconds, an error when
    /// clicked; statusInfo().message is what the bar showed).
    const std::string& statusMessage() const { return m_message; }
    /// Whether the status bar shows statusMessage() now (notices fade, and some give way).
    bool messageShown() const;
    /// A notice stays this long in the status bar, its last second fading out; an error stays
    /// until it is clicked or another message replaces it (it may be the only word of what failed).
    static constexpr double kNoticeSeconds = 6.0;
    /// What the status bar showed in the last frame.
    const StatusInfo& statusInfo() const { return m_status; }
    bool statusIsError() const { return m_messageIsError; }
    /// The canvas alone as File > Export PNG... writes it: the canvas's size at the screen's
    /// scale times factor (the dialog offers kPngFactors).
    core::Result<render::Image> renderCanvasImage(double factor = 1.0);
    static constexpr std::array<double, 3> kPngFactors{1.0, 2.0, 4.0};
    /// The most pixels an export offers beyond the first size (an 8K picture, 7680 x 4320): a
    /// 4x export of a full-HD HiDPI canvas, 133 million pixels, took a minute and 3.8 GB here.
    static constexpr double kMostPngPixels = 7680.0 * 4320.0;
    /// Export PNG's choices for a canvas of that logical size: "W x H" in pixels for each of
    /// kPngFactors in turn, as long as both fit in `largest` (the GL's limit) and the picture
    /// holds at most kMostPngPixels (the first is always offered, and a failure to draw it is
    /// reported as any export error is).
    static std::vector<std::string> pngExportSizes(core::Vec2 canvas, double pixelScale, int largest);
    /// Applies a menu action as if chosen (the menus and the shortcuts call this too).
    void perform(const MenuChoice& choice);

private:
    // The tooltip of a Catmull-Rom's phantom end point under the mouse, if one is there.
    void explainPhantomUnderMouse(const CanvasInput& in);
    static constexpr double kPhantomHoverPixels = 6.0;
    enum class Dialog { None, Open, SaveAs, ImportSvg, ExportSvg, ExportPng };
    enum class Pending { None, Quit, New, Open, OpenRecent };

    // CanvasTarget
    void select(const model::Selection& selection) override;
    void explain(const std::string& notice) override;
    void beginDrag(std::size_t curve, const std::vector<model::ControlRef>& controls) override;
    void updateDrag(core::Vec2 offset) override;
    void endDrag() override;
    void cancelDrag() override;
    bool beginWeightDrag(std::size_t curve, std::size_t point) override;
    void updateWeightDrag(double factor) override;
    void endWeightDrag() override;
    void cancelWeightDrag() override;
    void insertPoint(std::size_t curve, double t) override;
    void appendPoint(std::size_t curve, core::Vec2 world) override;
    void deleteSelection() override;
    /// Edit > Copy, Cut, Paste, Duplicate: the selected curve (whole) to the clipboard as a
    /// curvedit document; curves from it (or a copy of the selected one) back into the document,
    /// one undo step, moved 16 px on screen from where they were each time, so that a copy is
    /// not hidden under its original.
    void copySelectedCurve(bool cut);
    void pasteCurves();
    void duplicateSelectedCurve();

    /// Edit > Undo and Ctrl+Z go to the patch window's own history while the user works there.
    bool patchOwnsUndo() const { return m_showPatchView && m_patchView.ownsUndo(); }
    void report(const core::Status& status, const std::string& success = {});
    /// report() for a menu or inspector edit: when it changed the document (its revision moved
    /// from revisionBefore), its undo label is the message.
    /// The model's setDegree; a Bézier's refusal to go up also names Lecture > Elevate degree.
    core::Status setDegree(std::size_t curve, int degree);
    /// Keeps the file dialog open with the current (error) message, which the status bar shows too.
    void reopenDialogWithError();
    void reportEdit(const core::Status& status, std::uint64_t revisionBefore, const char* aside = nullptr);
    void message(std::string text, bool error);
    /// A lecture action's result, if one came, onto the status bar.
    void showLectureReport();
    /// Whether the status bar shows the message now (a notice until kNoticeSeconds, an error
    /// until clicked).
    MenuState menuState() const;
    void handleShortcuts();
    void layoutAndPanels(float menuHeight);
    /// The inspector's width in a window windowWidth wide (ImGui units; unit: 1 at scale 1), and
    /// the range its left edge can be dragged over.
    struct WidthRange {
        float least = 0.0f, most = 0.0f;
    };
    static WidthRange inspectorWidthRange(float windowWidth, float unit);
    float inspectorWidth(float windowWidth, float unit) const;
    /// The inspector's left edge at x from top to bottom: its drag sets the width, a double
    /// click gives back the default.
    void inspectorEdge(float x, float top, float bottom, float windowWidth, float unit);
    void canvasInput();
    void drawDialogs();
    void drawConfirmUnsaved();
    void drawRecoveryOffer();
    void autosave();
    /// Forgets this document's recovery file (its changes were saved or discarded).
    void dropRecovery();
    /// Runs `pending` now if the document is clean, else asks first.
    void guardUnsaved(Pending pending, int argument = 0);
    void runPending(Pending pending, int argument);
    void newDocument();
    void openDialog(Dialog dialog);
    void fileChosen(Dialog dialog, const std::filesystem::path& path);
    void addRecent(const std::filesystem::path& path);
    void storeRecent();
    void setDocument(model::Document doc, std::optional<std::filesystem::path> path);

    model::Editor m_model;
    std::unique_ptr<render::Renderer> m_renderer;
    std::unique_ptr<CanvasPainter> m_painter;
    std::unique_ptr<LectureTools> m_lecture;
    PatchView m_patchView;  // declared after the renderer: its GL objects die first
    bool m_showPatchView = false;
    render::Camera2D m_camera;
    // The control an inspector row under the mouse names, marked on the canvas as if hovered.
    std::optional<Handle> m_inspectorPointed;
    // Pastes of the same clipboard text in a row (each one 16 px further on), and that text.
    int m_pasteCount = 0;
    std::string m_pastedText;
    CanvasController m_canvas;
    ItemLocator m_locator;
    FileDialog m_fileDialog;
    std::string m_dialogError;  // the error the file dialog was reopened with (also in the status bar)
    ViewOptions m_view;
    Rect m_canvasRect;
    float m_basisPanelHeight = 0.0f;
    StatusInfo m_status;  // of the last frame
    Dialog m_dialog = Dialog::None;
    Pending m_pending = Pending::None;
    int m_pendingArgument = 0;
    /// What runs once the Save As that the unsaved-changes question opened has saved.
    std::optional<std::pair<Pending, int>> m_afterSaveAs;
    bool m_confirmRequested = false;
    bool m_quitConfirmed = false;
    int m_exitCode = 0;
    bool m_fitPending = true;
    std::optional<render::Camera2D> m_fitted;  // the camera as the last zoom to fit left it
    bool m_dragTangent = false;              // the current drag moves a Hermite tangent handle
    double m_pixelScale = 1.0;               // device pixels per ImGui unit, of the last frame drawn
    std::optional<core::Vec2> m_firstPoint;  // first Ctrl+click of a new curve
    std::optional<std::filesystem::path> m_path;
    /// The folder of the last file opened, saved, imported or exported: an untitled document's
    /// dialogs start there (after File > New they started in the current folder, wherever the
    /// user had been working).
    std::optional<std::filesystem::path> m_lastFolder;
    std::optional<std::filesystem::path> m_recoveryPath;  // where autosaves of this document go
    std::optional<io::RecoveryFile> m_recoveryOffer;
    bool m_recoveryRequested = false;
    bool m_recoveryEnabled = true;
    static constexpr double kAutosaveInterval = 1.0;  // seconds: at most one autosave per interval
    double m_sinceAutosave = 0.0;  // seconds of ImGui time since the last autosave
    std::vector<std::string> m_recent;
    std::optional<std::filesystem::path> m_recentStore;  // where m_recent is kept, if anywhere
    std::optional<std::filesystem::path> m_viewStore;    // where m_view is kept, if anywhere
    io::ViewPreferences m_viewStored;                    // what m_viewStore holds (or was tried)
    void storeView();
    std::string m_message;
    bool m_messageIsError = false;
    double m_messageAge = 0.0;       // seconds of ImGui time since it was set
    bool m_messageDismissed = false; // clicked away
    bool m_escapeClosedPopup = false; // this frame's Escape closed a menu (it clears nothing else)
    /// Ctrl+S (or Ctrl+Shift+S) pressed in a text field: the field is left first, so that what
    /// it holds is committed, and the save follows in the same frame.
    std::optional<Action> m_saveAfterField;
    bool m_messageIsRefusal = false; // an edit's error (report()), which the next edit that works dismisses
    bool m_messageExplainsClick = false; // explain()'s answer to a click, which the next selection dismisses
};

}  // namespace curvedit::ui
