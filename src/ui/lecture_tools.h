// The lecture's pictures on the canvas (issue 6): the basis panel and its marker on the curve,
// the de Casteljau / de Boor construction at the panel's t, continuity badges, the curvature
// comb, the local-control tint of a drag, per-segment hulls with Catmull-Rom's hull exit, and the
// "Lecture" menu (split, knot insertion and degree elevation at t). The editor calls drawUi once
// a frame and paintCanvas while it draws the canvas.
#pragma once
#include "core/basis_demo.h"
#include "core/continuity.h"
#include "core/projective.h"
#include "core/result.h"
#include "model/editor.h"
#include "render/camera.h"
#include "ui/basis_panel.h"
#include "ui/matrix_window.h"
#include "ui/perspective_corners.h"
#include "ui/canvas.h"
#include "ui/item_locator.h"
#include "ui/lecture_gizmo.h"

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace curvedit::render {
class Renderer;
}

namespace curvedit::ui {

struct LectureOptions {
    bool construction = false;   ///< de Casteljau / de Boor levels at the panel's t
    bool continuity = false;     ///< a badge at every joint
    bool comb = false;           ///< the curvature comb
    bool supportTint = true;     ///< tint the part of the curve the selected or dragged control can change
    bool segmentHulls = false;   ///< the hull of each segment's Bézier controls, and the hull exit
    bool bezierControls = false; ///< the equivalent cubic Bézier controls of every segment
    bool tessellation = false;   ///< the selected curve's tessellation, vertices shown
    bool uniform = false;        ///< ...by forward differencing at uniform steps, not adaptive
    float tolerancePx = 0.25f;   ///< the tessellation view's tolerance, device pixels
    bool gizmo = false;          ///< the affine gizmo around the selected curve
    bool recurrence = false;     ///< the basis panel shows the Cox-de Boor levels (BasisPanel::setLevels)
    bool matrices = false;       ///< the geometry-matrix window of the segment under t
};

class LectureTools {
public:
    /// Teeth of the curvature comb reach this far (logical pixels) where the curvature is largest.
    static constexpr double kCombPixels = 60.0;
    static constexpr int kCombSamplesPerSegment = 24;
    /// The overshoot out of the hull of the points (0xRRGGBB): a red no control point uses.
    static constexpr std::uint32_t kHullExitColour = 0xff4040;
    /// The curvature comb's light grey (barely blue), so that it is not taken for the hull's
    /// mint, a badge's colour or a point's ring.
    static constexpr std::uint32_t kCombColour = 0xc8cdd8;
    /// The t marker on the canvas: a diamond this wide, corner to corner (logical pixels), and
    /// its handle at most this far from it either way (less where a control point is near).
    static constexpr float kMarkerDiameter = 17.0f;
    static constexpr double kMarkerHandleHalfSize = 8.0;

    explicit LectureTools(model::Editor& model);
    ~LectureTools();

    /// The "Lecture" menu (appended to the main menu bar), the basis panel (basisPanelHeight high)
    /// below `canvas` when `basisPanel` is on, and the text badges. Between NewFrame and Render; needs GL.
    void drawUi(core::Vec2 canvasMin, core::Vec2 canvasMax, const render::Camera2D& camera, bool basisPanel,
                float basisPanelHeight, ItemLocator& locator);
    /// The overlays on the canvas, after the editor's own drawing (between the renderer's
    /// beginFrame and endFrame). `dragged`: the handle being dragged, if any.
    void paintCanvas(render::Renderer& renderer, const render::Camera2D& camera, bool basisPanel,
                     const std::optional<Handle>& dragged) const;

    /// Height of the basis panel (ImGui units) when the canvas column, menu bar to status bar,
    /// is `space` high: its natural height, but at most kPanelShare of the space (and at least
    /// what holds the smallest plot), so that in a small window the canvas keeps the larger part
    /// (the plot shrinks with the panel). The editor keeps it free below the canvas and passes
    /// it to drawUi.
    /// With Lecture > Cox-de Boor levels on, a strip per order needs more height: kLevelsHeight,
    /// at most kLevelsShare of the space (for every curve, so that selecting a curve with no
    /// B-spline basis does not resize the canvas).
    static float panelHeight(float space, bool levels = false);
    static constexpr float kPanelShare = 0.45f;
    static constexpr float kLevelsShare = 0.6f;
    static constexpr float kLevelsHeight = 400.0f;

    LectureOptions& options() { return m_options; }
    BasisPanel& basisPanel() { return m_panel; }
    MatrixWindow& matrixWindow() { return m_matrices; }
    const AffineGizmo& gizmo() const { return m_gizmo; }
    /// Where the gizmo is centred for a curve: the middle of its control points' box.
    static core::Vec2 gizmoCentre(const core::Curve& curve);
    /// A joint's badge: its class (core::continuityLabel) and, below C2, the jump of the lowest
    /// derivative that breaks, |p(t+) - p(t-)| of p, p' or p'' ("C1: p'' jumps by 2.2e+03").
    static std::string badgeText(const core::JointContinuity& joint);
    /// What the gizmo moves: the selected controls when some but not all are selected (then it
    /// sits at the centre of their box), else nothing, meaning the whole curve.
    std::vector<model::ControlRef> gizmoControls() const;
    core::Vec2 gizmoCentre() const;
    /// The panel's parameter t (of the selected curve).
    double parameter() const { return m_panel.parameter(); }
    /// Chords of the tessellation view's two methods at its tolerance (last paint; 0 when off).
    std::size_t adaptiveChords() const { return m_adaptiveChords; }
    std::size_t uniformChords() const { return m_uniformChords; }
    /// The flattening view's tolerance in document units at the last paint (its pixels over the
    /// zoom and the device pixel scale; 0 when off).
    double flatteningToleranceUnits() const { return m_flatteningTolerance; }
    /// Uniform steps per segment that keep every chord within `tolerance` of a polynomial
    /// segment: a chord over h of u is off by at most h^2/8 max|p''|, and |p''| <= d(d-1)
    /// max|second difference of the controls| (rational segments: of their projected controls,
    /// an estimate). At least 1.
    static std::size_t uniformSteps(const core::Curve& curve, double tolerance);
    /// What the last lecture action said (an error or what it did).
    const std::string& message() const { return m_message; }
    /// A lecture action's result not yet shown: the editor moves it to the status bar (the one
    /// place messages go, with its fade and dismissal), each result once.
    struct Report {
        std::string text;
        bool error = false;
    };
    std::optional<Report> takeReport() { return std::exchange(m_report, std::nullopt); }
    /// Escape cancelled one of the lecture's gestures this frame (the gizmo's drag, a drag in the
    /// basis panel: a knot, the weight slider, t; the t marker, a perspective corner), or did so
    /// earlier and its mouse button is still held.
    bool tookEscape() const { return m_escapeTaken || m_heldAfterEscape; }

    /// The menu's actions at the panel's t, on the selected curve.
    /// Bézier: the segment under t split by de Casteljau, a new joint at t (one curve).
    core::Status subdivideAtT();
    core::Status splitAtT();
    core::Status insertKnotAtT();
    core::Status elevateDegree();
    /// "Seeing the basis functions": the controls on a constant-speed line, the selected one
    /// (or the first) lifted, so the curve traces its basis function. One undo step.
    core::Status seeBasisFunction();
    /// The perspective demo: the curve seen on a receding plane (its bounding box mapped to a
    /// trapezoid whose top is narrower), as an exact NURBS (core::projectCurve). One undo step.
    core::Status perspectiveDemo();
    /// Where Construction at t puts t: t itself, unless every level would collapse there (a
    /// domain end or a joint); then the middle of the segment nearest the domain's middle.
    static double constructionParameter(const core::Curve& curve, double t);
    /// The box of a curve and its control points and the trapezoid perspectiveDemo maps it onto
    /// (its top edge shrunk to 55% about its middle), corners counter-clockwise from the lower left.
    struct PerspectiveFrame {
        std::array<core::Vec2, 4> box, trapezoid;
    };
    static PerspectiveFrame perspectiveFrame(const core::Curve& curve);
    /// The map perspectiveDemo uses for a curve: perspectiveFrame's box onto its trapezoid.
    static core::Result<core::Homography> perspectiveFor(const core::Curve& curve);
    /// The map of a frame: its box onto its trapezoid, which must be convex.
    static core::Result<core::Homography> perspectiveMap(const PerspectiveFrame& frame);
    /// A curve seen through a frame's map: the exact image (spec, and the curve made of it) and
    /// the points projected alone, weights kept (flattened finely), the lecture's contrast.
    struct PerspectiveImage {
        core::CurveSpec spec;
        std::vector<core::Vec2> naive;
        std::optional<core::Curve> curve;
    };
    static core::Result<PerspectiveImage> perspectiveImage(const core::Curve& original, const PerspectiveFrame& frame);
    /// The box and trapezoid drawn after the perspective demo, while they are drawn (for tests).
    std::optional<PerspectiveFrame> shownPerspectiveFrame() const;
    /// Convert to...: the same curve in another family, exactly, or an error saying why not.
    core::Status convertTo(core::CurveType type);

    /// The canvas's Alt+drag on a NURBS point (CanvasTarget): the weight previewed on the canvas
    /// and in a tooltip, then committed as one setWeight. begin is false for a point without a
    /// weight. The weight stays within the slider's range, or the range widened to where it began.
    bool beginWeightDrag(std::size_t curve, std::size_t point);
    void updateWeightDrag(double factor);
    core::Status endWeightDrag();
    void cancelWeightDrag();
    /// (point, weight) of the Alt+drag going on, for the selected curve.
    std::optional<std::pair<std::size_t, double>> weightDragPreview() const;
    /// The weight being dragged by either route (Alt+drag on the canvas, or the basis panel's
    /// slider while the panel is shown): what every view of that weight shows until the edit.
    std::optional<std::pair<std::size_t, double>> weightPreview(bool basisPanel) const;
    /// Whether paintCanvas draws the selected curve as a drag will leave it (the gizmo's map,
    /// a weight, the ruler's knots).
    bool previewing(bool basisPanel) const;
    /// Whether paintCanvas draws something in the selected curve's place (a preview, or the
    /// flattening view's chords as the last paint drew them): the canvas then draws the curve
    /// as it is faint.
    bool drawsOverSelected(bool basisPanel) const;

    /// With segment hulls on, where the selected curve strays farthest outside the hull of its
    /// points (a Catmull-Rom can; a Bezier or B-spline cannot), found by drawUi each frame:
    /// that curve point, the hull point nearest to it and their distance (document units).
    struct HullOvershoot {
        core::Vec2 point{0.0}, onHull{0.0};
        double distance = 0.0;
        std::vector<core::Vec2> hull;
    };
    const std::optional<HullOvershoot>& hullOvershoot() const { return m_overshoot; }

    /// Runs `edit` of the selected curve (a cut, a conversion, or an undo or redo, whichever
    /// change that makes) and, if it returns true, moves t to the parameter of the point it
    /// marked (core::followParameter): the marker stays where it was, and undoing a split puts
    /// it back where the split was made. Returns what edit returned.
    bool keepingTOnItsPoint(const std::function<bool()>& edit);

    /// Why an action at t would be refused at the panel's t on the selected curve (empty: it
    /// would work), as its refusal would say it. The menu greys it and gives the reason before
    /// it is tried. Each is worked out when first asked for, and kept until the selected curve,
    /// the document's revision or t changes (the panel asks for Split every frame), and through
    /// a drag of points (which changes the revision every frame).
    enum class ActionAtT { Subdivide, Split, InsertKnot };
    const std::string& refusalAtT(ActionAtT action);
    /// Why Convert to `type` would refuse the selected curve ("" when it would not: the
    /// conversion is exact), found by converting it, once per document revision and selection.
    const std::string& conversionRefusal(core::CurveType type);
    /// The same for "Seeing the basis functions".
    const std::string& basisDemoRefusal();

private:
    /// conversionRefusal by CurveType, basisDemoRefusal by kBasisDemoRefusal.
    const std::string& curveRefusal(int slot);
    /// Split and Subdivide at t: `cut` on the selected curve at t, reported as "<verb> at t = ..<note>",
    /// t kept on its point.
    core::Status cutAtT(const std::function<core::Status(std::size_t, double)>& cut, const char* verb, const char* note);
    const core::Curve* selectedCurve() const;
    /// The selected curve as the drag in progress will leave it (a weight: Alt+drag or the
    /// panel's slider; knots on the ruler while the panel is shown), for the panel and the
    /// canvas alike: made once per change of the drag and kept while it holds still. Null when
    /// nothing is dragged or the drag's state is no valid curve. The curve lives in a memo that
    /// the next call may replace: valid until then.
    const core::Curve* draggedCurve(bool basisPanel) const;
    void report(const core::Status& status, const std::string& success);
    void drawMenu(ItemLocator& locator, bool basisPanel);
    /// The marker p(t) on the canvas as a handle: dragging it slides t along the curve.
    void drawMarkerHandle(const core::Curve& curve, const render::Camera2D& camera, ItemLocator& locator);
    /// The badges; each one's text box recorded as "Canvas/badge k" (joint k of analyzeContinuity).
    void drawBadges(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax,
                    ItemLocator& locator) const;
    /// Finds the overshoot (hullOvershoot) and labels it on the canvas.
    void drawHullOvershoot(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax);

    model::Editor& m_model;
    struct RefusalsKey {
        std::optional<std::size_t> curve;
        std::uint64_t revision = 0;
        double t = 0.0;
        bool operator==(const RefusalsKey&) const = default;
    };
    RefusalsKey m_refusalsKey;                    // of refusalAtT: what the answers are for
    std::optional<std::string> m_refusals[3];     // by ActionAtT; none: not asked yet
    // Of conversionRefusal and basisDemoRefusal: the same, for answers that do not depend on t.
    RefusalsKey m_curveRefusalsKey;
    std::map<int, std::string> m_curveRefusals;   // by CurveType, and -1 for the basis demo
    // The last "Seeing the basis functions": its curve, the revision it left, its layout and
    // the control it lifted (applied again to the same state, it reuses the line).
    struct DemoMemo {
        std::size_t curve = 0;
        std::uint64_t revision = 0;
        core::BasisDemoLayout layout;
        std::size_t lifted = 0;
    };
    std::optional<DemoMemo> m_lastDemo;
    std::optional<model::CurveId> m_panelCurve;  // the curve the basis panel showed last frame
    BasisPanel m_panel;
    MatrixWindow m_matrices;
    AffineGizmo m_gizmo;
    LectureOptions m_options;
    std::string m_message;
    std::optional<Report> m_report;
    bool m_escapeTaken = false;
    bool m_heldAfterEscape = false;              // a cancelled drag's button is still down
    std::optional<double> m_markerPress;         // t when the canvas's t marker was pressed
    struct WeightDrag {
        std::size_t curve = 0, point = 0;
        double start = 1.0, weight = 1.0;
    };
    std::optional<WeightDrag> m_weightDrag;
    std::optional<HullOvershoot> m_overshoot;
    // After the perspective demo, until the curve is edited again: the curve of the projected
    // points with their weights kept (not the image), drawn beside the exact one.
    struct PerspectiveGhost {
        std::size_t curve = 0;
        core::CurveSpec image;  // what the demo (or a corner's commit) made the curve
        std::vector<core::Vec2> line;
        PerspectiveFrame frame;
        core::CurveSpec original;  // the curve before the demo: every new trapezoid maps it again
    };
    // One per perspective of the demo going on, so that undo and redo, which bring an earlier
    // or later one back, find its frame and its handles again (a revision counter would not:
    // it counts on through undo). A new demo starts the list afresh.
    std::vector<PerspectiveGhost> m_ghosts;
    static constexpr std::size_t kMaxGhosts = 64;
    // The ghost whose image the selected curve is now, if any.
    const PerspectiveGhost* shownGhost() const;
    void rememberGhost(PerspectiveGhost ghost);
    // Escape cancelled `what` ("the map"): says so, and keeps Escape's other meaning away until
    // the drag's button is let go (tookEscape).
    void tookEscapeFor(const std::string& what);
    // The trapezoid's corners as handles while the demo is drawn; a drag previews the image.
    struct PerspectiveDrag {
        PerspectiveFrame frame;
        std::optional<PerspectiveImage> image;  // none: the trapezoid gives no map (error says why)
        std::string error;
    };
    PerspectiveCorners m_corners;
    std::optional<PerspectiveDrag> m_perspectiveDrag;
    void dragPerspectiveCorners(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax,
                                ItemLocator& locator);
    bool ghostShown() const { return shownGhost() != nullptr; }
    void drawPerspectiveLegend(core::Vec2 canvasMin, core::Vec2 canvasMax);
    // The flattening view's two polylines of the selected curve, kept while the document, the
    // curve and the tolerance stay (the view would otherwise flatten twice every frame).
    struct TessellationMemo {
        std::size_t curve = 0;
        std::uint64_t revision = 0;
        double tolerance = 0.0;
        std::optional<std::vector<core::Vec2>> adaptive, uniform;
    };
    mutable std::optional<TessellationMemo> m_tessellation;
    // draggedCurve's: what it was made from, and the curve (none: no valid curve).
    struct DraggedMemo {
        std::size_t curve = 0;
        std::uint64_t revision = 0;
        std::optional<std::vector<double>> knots;
        std::optional<std::pair<std::size_t, double>> weight;
        std::optional<core::Curve> made;
    };
    mutable std::optional<DraggedMemo> m_dragged;
    mutable std::size_t m_adaptiveChords = 0, m_uniformChords = 0;
    mutable double m_flatteningTolerance = 0.0;
    // The rings round the controls, uploaded once a frame and drawn a run of equal sizes a call
    // (a curve of thousands of points made as many draws). Made at the first paint, when a GL
    // context is current.
    struct Rings;
    mutable std::unique_ptr<Rings> m_rings;
};

}  // namespace curvedit::ui
