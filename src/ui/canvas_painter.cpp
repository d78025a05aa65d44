// Document -> vertex arrays -> renderer calls. The tessellation of every curve shares one GPU
// buffer; a changed curve splices only its own range (the renderer uploads from there on).
#include "ui/canvas_painter.h"

#include "core/convert.h"
#include "core/hull.h"
#include "model/joints.h"
#include "render/palette.h"
#include "ui/point_rings.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace curvedit::ui {

namespace {

using render::Vertex;

bool drawsControlPolygon(core::CurveType type) {
    // A Hermite curve's points are not a control polygon: its tangent handles are drawn instead.
    return type != core::CurveType::Hermite;
}

}  // namespace

CanvasPainter::CanvasPainter(model::Editor& model) : m_model(model) {
    m_model.addObserver(this);
    documentReset();
}

CanvasPainter::~CanvasPainter() { m_model.removeObserver(this); }

double CanvasPainter::toleranceForZoom(double deviceZoom) {
    const double wanted = 0.25 / deviceZoom;  // document units that are 0.25 px on screen
    return std::exp2(std::floor(std::log2(wanted)));
}

core::Vec2 CanvasPainter::vertexOriginFor(std::span<const core::Vec2> points) {
    if (points.empty()) return core::Vec2(0.0);
    core::Vec2 lo = points.front(), hi = points.front();
    for (core::Vec2 p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const double size = std::max({hi.x - lo.x, hi.y - lo.y, 1.0});
    const double cell = 4.0 * std::exp2(std::ceil(std::log2(size)));
    const core::Vec2 centre = 0.5 * (lo + hi);
    return {cell * std::round(centre.x / cell), cell * std::round(centre.y / cell)};
}

Vertex CanvasPainter::vertexOf(core::Vec2 p) const { return render::vertexAbout(p, m_origin); }

void CanvasPainter::chooseOrigin() {
    std::vector<core::Vec2> points;
    for (const Handle& h : handles()) points.push_back(h.world);
    m_origin = vertexOriginFor(points);
}

void CanvasPainter::documentReset() {
    m_curves.clear();
    m_curves.resize(m_model.curveCount());
    m_vertices.assign({});
    chooseOrigin();
}

void CanvasPainter::curveInserted(std::size_t index) {
    if (m_model.curveCount() == 1) chooseOrigin();  // the first curve of an empty document
    const std::size_t first = index < m_curves.size() ? m_curves[index].range.first : m_vertices.size();
    CurveGeometry g;
    g.range = {first, 0};
    m_curves.insert(m_curves.begin() + static_cast<std::ptrdiff_t>(index), std::move(g));
}

void CanvasPainter::curveRemoved(std::size_t index, model::CurveId) {
    if (index >= m_curves.size()) return;
    const render::Range gone = m_curves[index].range;
    m_vertices.replace(gone.first, gone.count, {});
    m_curves.erase(m_curves.begin() + static_cast<std::ptrdiff_t>(index));
    for (std::size_t i = index; i < m_curves.size(); ++i) m_curves[i].range.first -= gone.count;
}

void CanvasPainter::curveChanged(std::size_t index) {
    if (index < m_curves.size()) m_curves[index].dirty = true;
}

void CanvasPainter::controlsMoved(std::size_t index, std::span<const std::size_t> controls) {
    if (index >= m_curves.size()) return;
    CurveGeometry& g = m_curves[index];
    if (g.dirty || !g.tess) return;  // rebuilt whole at the next update anyway
    // Made coarser than the zoom asks (coordinates far from the origin, past what float32
    // resolves): rebuilt whole, which finds the tolerance afresh, so that a point moved back
    // near the others does not leave the curve drawn coarse until the zoom changes.
    if (g.tess->tolerance() > m_tolerance) {
        g.dirty = true;
        return;
    }
    const core::CurveSpec& spec = m_model.entry(index).spec;
    for (std::size_t c : controls) {
        const core::Vec2 value = model::controlValue(spec, model::refOfCoreIndex(spec, c));
        const std::size_t before = g.tess->vertices().size();
        if (!g.tess->moveControl(c, value)) {
            g.dirty = true;  // e.g. coordinates beyond the float budget: flatten afresh
            return;
        }
        // Only the support of the control was re-flattened; upload just those slots.
        const core::VertexRange changed = g.tess->lastChange();
        const std::size_t after = g.tess->vertices().size();
        const bool shifted = g.tess->lastChangeShifted() || after != before;
        const std::size_t oldCount = shifted ? before - changed.first : changed.count;
        const std::size_t newCount = shifted ? after - changed.first : changed.count;
        upload(index, changed.first, oldCount, newCount);
        m_incrementalUploads += newCount;
    }
}

void CanvasPainter::upload(std::size_t index, std::size_t first, std::size_t oldCount, std::size_t newCount) {
    CurveGeometry& g = m_curves[index];
    const auto all = g.tess ? g.tess->vertices() : std::span<const core::TessVertex>{};
    std::vector<Vertex> verts(newCount);
    for (std::size_t k = 0; k < newCount; ++k) {
        const core::TessVertex& v = all[first + k];
        verts[k] = {v.x, v.y, v.t};
    }
    // Same length: only these slots go to the GPU. Otherwise the buffer's tail shifts.
    m_vertices.replace(g.range.first + first, oldCount, verts);
    if (all.size() != g.range.count) {
        for (std::size_t i = index + 1; i < m_curves.size(); ++i) {
            m_curves[i].range.first = m_curves[i].range.first + all.size() - g.range.count;
        }
        g.range.count = all.size();
    }
    m_lastUpdateVertices += newCount;
}

void CanvasPainter::reflatten(std::size_t index) {
    CurveGeometry& g = m_curves[index];
    const std::size_t oldCount = g.range.count;
    // Zoomed in past what float32 vertices resolve at this curve's coordinates, the curve is
    // drawn at the finest tolerance they allow (a power of two, like the zoom's) rather than
    // not at all. Up to the camera's zoom limit (Editor) that stays within half a pixel.
    const core::Curve& curve = m_model.curve(index);
    double tolerance = m_tolerance;
    if (const double floor = core::TessellatedCurve::smallestTolerance(curve, m_origin); tolerance < floor)
        tolerance = std::exp2(std::ceil(std::log2(floor)));
    auto tess = core::TessellatedCurve::make(curve, tolerance, m_origin);
    if (tess) g.tess.emplace(std::move(tess).value());
    else g.tess.reset();  // a curve make() refuses at any tolerance (non-finite): nothing to draw
    upload(index, 0, oldCount, g.tess ? g.tess->vertices().size() : 0);
    g.dirty = false;
}

void CanvasPainter::update(double deviceZoom) {
    m_lastUpdateVertices = 0;
    if (m_curves.size() != m_model.curveCount()) documentReset();
    const double tolerance = toleranceForZoom(deviceZoom);
    if (tolerance != m_tolerance) {
        m_tolerance = tolerance;
        for (CurveGeometry& g : m_curves) g.dirty = true;
    }
    for (std::size_t i = 0; i < m_curves.size(); ++i) {
        if (m_curves[i].dirty) reflatten(i);
    }
}

double CanvasPainter::curveTolerance(std::size_t curve) const {
    if (curve >= m_curves.size() || !m_curves[curve].tess) return m_tolerance;
    return m_curves[curve].tess->tolerance();
}

std::size_t CanvasPainter::chordCount(std::size_t curve) const {
    if (curve >= m_curves.size() || !m_curves[curve].tess) return 0;
    const core::TessellatedCurve& t = *m_curves[curve].tess;
    return t.vertexCount() - t.segmentCount();  // each segment's polyline has count - 1 chords
}

std::vector<Handle> CanvasPainter::handles() const {
    std::vector<Handle> out;
    for (std::size_t c = 0; c < m_model.curveCount(); ++c) {
        const core::CurveSpec& spec = m_model.entry(c).spec;
        for (std::size_t i = 0; i < spec.points.size(); ++i) out.push_back({c, model::pointRef(i), spec.points[i]});
        if (spec.type == core::CurveType::Hermite) {
            for (std::size_t i = 0; i < spec.tangents.size() && i < spec.points.size(); ++i) {
                out.push_back({c, model::tangentRef(i), spec.points[i] + kTangentHandleScale * spec.tangents[i]});
            }
        }
    }
    return out;
}

std::vector<const core::Curve*> CanvasPainter::curves() const {
    std::vector<const core::Curve*> out;
    for (std::size_t c = 0; c < m_model.curveCount(); ++c) out.push_back(&m_model.curve(c));
    return out;
}

void CanvasPainter::paint(render::Renderer& r, const PaintOptions& o) const {
    const render::Palette& pal = render::kDarkPalette;
    const model::Selection& sel = m_model.selection();
    if (o.grid) r.drawGrid();

    if (o.hull) {
        std::vector<Vertex> verts;
        std::vector<render::Range> polygons;
        for (std::size_t c = 0; c < m_model.curveCount(); ++c) {
            const auto hull = core::convexHull(m_model.entry(c).spec.points);
            if (hull.size() < 3) continue;
            polygons.push_back({verts.size(), hull.size()});
            for (core::Vec2 p : hull) verts.push_back(vertexOf(p));
        }
        if (!polygons.empty()) r.drawHull(verts, polygons);
    }

    // An open Catmull-Rom's end tangents come from phantom points beyond its ends (extrapolated:
    // 2 p0 - p1), drawn faint and hollow so that the end condition can be seen. With zero end
    // tangents they lie on p1 and p[n-2], and are not drawn over them.
    // Strokes of one style go in one draw, a break vertex after each.
    std::vector<Vertex> phantoms, phantomStrokes, tangentStrokes;
    const render::Rgba phantomGrey = render::withAlpha(pal.controlPolygon, 0.45f);
    for (std::size_t c = 0; c < m_model.curveCount(); ++c) {
        const core::CurveSpec& spec = m_model.entry(c).spec;
        if (o.controlPolygon && drawsControlPolygon(spec.type) && spec.points.size() >= 2) {
            std::vector<Vertex> polygon;
            for (core::Vec2 p : spec.points) polygon.push_back(vertexOf(p));
            r.drawLine(polygon, render::LineStyle{pal.controlPolygon, 1.25f, spec.closed});
            const auto phantom = core::catmullRomPhantoms(spec);
            if (phantom && spec.endTangents == core::EndTangents::Extrapolate) {
                const Vertex start = vertexOf(phantom->first), end = vertexOf(phantom->second);
                phantoms.insert(phantoms.end(), {start, end});
                phantomStrokes.insert(phantomStrokes.end(), {start, polygon.front(), render::breakAfter(polygon.front()),
                                                             polygon.back(), end, render::breakAfter(end)});
            }
        }
        if (spec.type == core::CurveType::Hermite) {
            for (std::size_t i = 0; i < spec.tangents.size() && i < spec.points.size(); ++i) {
                const Vertex tip = vertexOf(spec.points[i] + kTangentHandleScale * spec.tangents[i]);
                tangentStrokes.insert(tangentStrokes.end(), {vertexOf(spec.points[i]), tip, render::breakAfter(tip)});
            }
        }
    }
    if (!phantomStrokes.empty()) r.drawLine(phantomStrokes, render::LineStyle{phantomGrey, 1.0f, false});
    if (!tangentStrokes.empty()) r.drawLine(tangentStrokes, render::LineStyle{pal.handle, 1.25f, false});

    // The selected curve last, over the others: among many it was drawn under them, only a few
    // of its rings showing through.
    std::vector<std::size_t> order;
    for (std::size_t c = 0; c < m_curves.size() && c < m_model.curveCount(); ++c)
        if (sel.curve != c) order.push_back(c);
    if (sel.curve && *sel.curve < m_curves.size() && *sel.curve < m_model.curveCount()) order.push_back(*sel.curve);
    for (const std::size_t c : order) {
        const bool selected = sel.curve == c;
        const bool hovered = o.hoveredCurve == c;
        render::LineStyle style{selected ? pal.curveSelected : pal.curve, hovered ? 3.5f : 2.5f, false};
        if (selected && o.selectedPreviewed) style = {render::withAlpha(pal.curveSelected, 0.35f), 2.0f, false};
        if (m_curves[c].range.count >= 2) r.drawLine(m_vertices, m_curves[c].range, style);
        // Degree 0 (order 1): each piece of the curve is one point, a control point, where a
        // line of no length would hide under its marker. A soft disc in the curve's colour,
        // wider than the rings, shows where the curve is.
        const core::Curve& curve = m_model.curve(c);
        if (curve.degree() == 0 && curve.segmentCount() > 0) {
            std::vector<Vertex> pieces;
            for (std::size_t k = 0; k < curve.segmentCount(); ++k)
                pieces.push_back(vertexOf(curve.point(curve.segmentInterval(k).t0)));
            const render::Rgba colour = render::withAlpha(style.colour, 0.45f);
            r.drawPoints(pieces, render::PointStyle{colour, colour, hovered ? 30.0f : 28.0f, 0.0f});
        }
        if (o.tessellation && m_curves[c].range.count > 0) {
            r.drawPoints(m_vertices, m_curves[c].range,
                         render::PointStyle{pal.tessellationVertex, pal.pointOutline, 5.0f, 1.0f});
        }
    }

    // Markers last, so that they sit on top of every line. Grouped by style: one draw each.
    std::vector<Vertex> plain, handleMarks, selectedMarks, hoveredMarks;
    std::vector<std::pair<float, Vertex>> halos;  // diameter, centre
    for (const Handle& h : handles()) {
        const core::CurveSpec& spec = m_model.entry(h.curve).spec;
        const bool isHandle = h.control.kind == model::ControlKind::Tangent ||
                              (spec.type == core::CurveType::Bezier && !model::isAnchor(spec, h.control.index));
        const bool isHovered = o.hovered && o.hovered->curve == h.curve && o.hovered->control == h.control;
        const bool isSelected = sel.curve == h.curve && sel.contains(h.control);
        if (isSelected) halos.push_back({selectionHaloDiameter(ringDiameter(spec, h.control, o.weightPreview)), vertexOf(h.world)});
        if (isHovered) hoveredMarks.push_back(vertexOf(h.world));
        else if (isSelected) selectedMarks.push_back(vertexOf(h.world));
        else if (isHandle) handleMarks.push_back(vertexOf(h.world));
        else plain.push_back(vertexOf(h.world));
    }
    // A selected point's amber centre alone is 3 px of colour: a halo in the selection colour,
    // just outside its basis or weight ring, shows the selection at a glance and over any curve.
    std::sort(halos.begin(), halos.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Vertex> haloCentres;
    for (const auto& [diameter, centre] : halos) haloCentres.push_back(centre);
    render::forEachRun(halos.size(), [&](std::size_t a, std::size_t b) { return halos[a].first == halos[b].first; },
                       [&](render::Range run) {
                           r.drawPoints(std::span(haloCentres.data() + run.first, run.count),
                                        render::PointStyle{render::withAlpha(pal.pointSelected, 0.0f), pal.pointSelected,
                                                           halos[run.first].first, 2.0f});
                       });
    if (!phantoms.empty())
        r.drawPoints(phantoms, render::PointStyle{render::withAlpha(phantomGrey, 0.0f), phantomGrey, 8.0f, 1.25f});
    if (!handleMarks.empty()) r.drawPoints(handleMarks, render::PointStyle{pal.handle, pal.pointOutline, 7.0f, 1.25f});
    if (!plain.empty()) r.drawPoints(plain, render::PointStyle{pal.pointFill, pal.pointOutline, 9.0f, 1.5f});
    if (!selectedMarks.empty()) r.drawPoints(selectedMarks, render::PointStyle{pal.pointSelected, pal.pointOutline, 10.0f, 1.5f});
    if (!hoveredMarks.empty()) r.drawPoints(hoveredMarks, render::PointStyle{pal.pointHovered, pal.curveSelected, 12.0f, 2.0f});
}

}  // namespace curvedit::ui
