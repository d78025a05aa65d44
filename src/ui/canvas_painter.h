// What the canvas shows, turned into vertex arrays for the renderer: each curve's tessellation
// (core::TessellatedCurve, all curves in one GPU buffer; a drag re-flattens only the moved
// control's support and uploads only the slots that changed), control polygons, hulls, handles
// and point markers with their hover and selection states.
#pragma once
#include "core/tessellation.h"
#include "model/editor.h"
#include "render/renderer.h"
#include "render/vertex_buffer.h"
#include "ui/canvas.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace curvedit::ui {

/// A Hermite tangent m is drawn as a handle at p + m / 3: the inner control of the equivalent
/// cubic Bézier, which is where users of drawing tools expect a tangent handle.
inline constexpr double kTangentHandleScale = 1.0 / 3.0;

struct PaintOptions {
    bool controlPolygon = true;
    bool hull = false;
    bool tessellation = false;
    bool grid = true;
    std::optional<Handle> hovered;
    std::optional<std::size_t> hoveredCurve;
    /// A weight of the selected curve being dragged (point, weight): its ring, and so the
    /// selection halo around it, grows before the edit is made.
    std::optional<std::pair<std::size_t, double>> weightPreview;
    /// The lecture draws something in the selected curve's place: the curve as an edit being
    /// dragged will leave it (a gizmo map, a weight, knots on the ruler), or the chords of the
    /// flattening view. The curve as it is is drawn faint, under it.
    bool selectedPreviewed = false;
};

class CanvasPainter : public model::DocumentObserver {
public:
    /// Needs a current GL context (it owns a vertex buffer). Observes `model` until destroyed.
    explicit CanvasPainter(model::Editor& model);
    ~CanvasPainter() override;
    CanvasPainter(const CanvasPainter&) = delete;
    CanvasPainter& operator=(const CanvasPainter&) = delete;

    /// The tessellation tolerance for a zoom in device pixels per unit: 0.25 device pixels,
    /// rounded down to a power of two of document units so that small zoom changes keep the
    /// tessellation (the error on screen stays between 0.125 and 0.25 px).
    static double toleranceForZoom(double deviceZoom);

    /// Re-flattens what changed (or everything, if the zoom asks for another tolerance).
    void update(double deviceZoom);
    /// Draws grid, hulls, control polygons, curves, handles and points. Call between
    /// Renderer::beginFrame and endFrame.
    void paint(render::Renderer& renderer, const PaintOptions& options) const;

    /// Everything that can be grabbed, in document units (points and Hermite tangent handles).
    std::vector<Handle> handles() const;
    /// The curves for picking (owned by the model).
    std::vector<const core::Curve*> curves() const;

    double tolerance() const { return m_tolerance; }
    /// The document point every canvas vertex is relative to (render::View::vertexOrigin):
    /// near the document, so that float32 vertices keep their precision however far from (0, 0)
    /// it lies. Chosen when a document is loaded (or gets its first curve) by vertexOriginFor.
    core::Vec2 origin() const { return m_origin; }
    /// The centre of the points' bounding box on a grid of 4 times its size rounded up to a power
    /// of two: (0, 0) for any document that lies near the origin (as every example does), and
    /// within a few of its sizes from each of its points otherwise. (0, 0) for no points.
    static core::Vec2 vertexOriginFor(std::span<const core::Vec2> points);
    /// Chords of curve i's tessellation (0 before the first update).
    std::size_t chordCount(std::size_t curve) const;
    /// The tolerance curve i is drawn at: tolerance(), or the finest its float32 vertices hold
    /// where that is coarser (see reflatten).
    double curveTolerance(std::size_t curve) const;
    /// Vertex slots uploaded since the previous call of update() returned (what a drag costs).
    std::size_t lastUpdateVertices() const { return m_lastUpdateVertices; }
    /// Vertex slots uploaded so far by drag updates (controlsMoved), for tests of incrementality.
    std::size_t incrementalUploads() const { return m_incrementalUploads; }

    // DocumentObserver
    void documentReset() override;
    void curveInserted(std::size_t index) override;
    void curveRemoved(std::size_t index, model::CurveId id) override;
    void curveChanged(std::size_t index) override;
    void controlsMoved(std::size_t index, std::span<const std::size_t> controls) override;

private:
    struct CurveGeometry {
        render::Range range;                       // its slots in m_vertices
        std::optional<core::TessellatedCurve> tess;  // none while dirty or when flattening failed
        bool dirty = true;
    };
    void reflatten(std::size_t index);
    /// Replaces oldCount slots from `first` of curve index's range by newCount slots of its
    /// tessellation from `first`, shifting the curves after it when the length changes.
    void upload(std::size_t index, std::size_t first, std::size_t oldCount, std::size_t newCount);
    render::Vertex vertexOf(core::Vec2 p) const;
    void chooseOrigin();

    model::Editor& m_model;
    render::VertexBuffer m_vertices;
    std::vector<CurveGeometry> m_curves;
    double m_tolerance = 0.0;
    core::Vec2 m_origin{0.0, 0.0};
    std::size_t m_lastUpdateVertices = 0;
    std::size_t m_incrementalUploads = 0;
};

}  // namespace curvedit::ui
