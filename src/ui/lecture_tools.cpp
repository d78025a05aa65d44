// The lecture overlays and menu: core's constructions, continuity, curvature, supports and hulls
// turned into canvas drawing, and the lecture's edits turned into model commands at the panel's t.
//
// [SECTION] actions and menu
// [SECTION] panel and badges
// [SECTION] canvas overlays
#include "ui/lecture_tools.h"

#include "ui/point_rings.h"

#include "core/construction.h"
#include "core/basis_demo.h"
#include "core/bounds.h"
#include "core/continuity.h"
#include "core/convert.h"
#include "core/cox_de_boor_levels.h"
#include "core/curvature.h"
#include "core/flatten.h"
#include "core/forward_difference.h"
#include "core/hull.h"
#include "core/knot_insertion.h"
#include "core/nearest.h"
#include "core/number_format.h"
#include "core/transform.h"
#include "render/renderer.h"
#include "model/curve_edits.h"
#include "model/split_edits.h"
#include "ui/canvas_painter.h"
#include "ui/keys.h"
#include "ui/menus.h"
#include "ui/tooltip.h"

#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID: Escape lets go of the t marker

#include <algorithm>
#include <functional>
#include <cmath>
#include <cstdio>

namespace curvedit::ui {

namespace {

// Canvas vertices are relative to the view's vertex origin (render::View::vertexOrigin).
std::vector<render::Vertex> vertices(const std::vector<core::Vec2>& points, core::Vec2 origin) {
    std::vector<render::Vertex> v;
    v.reserve(points.size());
    for (const core::Vec2& p : points) v.push_back(render::vertexAbout(p, origin));
    return v;
}

// Construction levels fade from cyan (the polygon it starts from) to amber at the curve point.
render::Rgba levelColour(std::size_t level, std::size_t levels) {
    const render::Rgba a = render::rgb(0x56b6c2);
    const render::Rgba b = render::rgb(0xf2b450);
    const float u = levels > 1 ? static_cast<float>(level) / static_cast<float>(levels - 1) : 1.0f;
    return {a.r + (b.r - a.r) * u, a.g + (b.g - a.g) * u, a.b + (b.b - a.b) * u, 1.0f};
}

ImU32 badgeColour(const core::JointContinuity& j) {
    if (!j.c0) return IM_COL32(224, 108, 117, 255);   // a gap
    if (j.c2) return IM_COL32(152, 195, 121, 255);
    if (j.c1) return IM_COL32(86, 182, 194, 255);
    if (j.g1) return IM_COL32(229, 192, 123, 255);
    return IM_COL32(209, 154, 102, 255);              // a corner
}

// The top-left corner of a label of `size` put `gap` pixels from `anchor` towards `away` (a unit
// screen direction), its box's near side facing the anchor, and kept whole inside the canvas.
ImVec2 labelCorner(core::Vec2 anchor, core::Vec2 away, ImVec2 size, double gap, core::Vec2 canvasMin, core::Vec2 canvasMax) {
    const core::Vec2 centre = anchor + away * (gap + 0.5 * std::abs(away.x) * size.x + 0.5 * std::abs(away.y) * size.y);
    const double x = std::clamp(centre.x - 0.5 * size.x, canvasMin.x + 4.0, std::max(canvasMin.x + 4.0, canvasMax.x - size.x - 4.0));
    const double y = std::clamp(centre.y - 0.5 * size.y, canvasMin.y + 2.0, std::max(canvasMin.y + 2.0, canvasMax.y - size.y - 2.0));
    return ImVec2(static_cast<float>(std::round(x)), static_cast<float>(std::round(y)));
}

// The box drawn round a label's text of `size` at `at`: a little padding on each side.
struct LabelBox {
    ImVec2 lo, hi;
};
LabelBox labelBox(ImVec2 at, ImVec2 size) {
    return {ImVec2(at.x - 3.0f, at.y - 1.0f), ImVec2(at.x + size.x + 3.0f, at.y + size.y + 1.0f)};
}

// A label's text on a dark box (the badges outline theirs in the text's colour).
void drawLabel(ImDrawList* list, ImVec2 at, ImVec2 size, ImU32 colour, const char* text, bool outlined) {
    const auto [lo, hi] = labelBox(at, size);
    list->AddRectFilled(lo, hi, IM_COL32(21, 23, 28, 220), 3.0f);
    if (outlined) list->AddRect(lo, hi, colour, 3.0f);
    list->AddText(at, colour, text);
}

// The screen direction at a joint where the curve is not. At a corner: away from both its
// arriving and its leaving branch (their directions sampled a little way off). Where it runs on
// smoothly: to the outside of its bend, or, with the curvature comb drawn there, to the inside;
// where it runs straight through, to the side above it.
core::Vec2 awayFromJoint(const core::Curve& curve, const core::JointContinuity& j, const render::Camera2D& camera,
                         bool combShown) {
    const core::Interval left = curve.segmentInterval(j.leftSegment), right = curve.segmentInterval(j.rightSegment);
    const core::Vec2 at = camera.worldToScreen(j.point);
    auto direction = [&](double t) {
        const core::Vec2 d = camera.worldToScreen(curve.point(t)) - at;
        return glm::length(d) > 0.0 ? glm::normalize(d) : core::Vec2(0.0);
    };
    const core::Vec2 in = direction(left.t1 - 0.05 * left.length()), out = direction(right.t0 + 0.05 * right.length());
    const core::Vec2 both = in + out;
    if (glm::length(both) > 0.2) return j.g1 && combShown ? glm::normalize(both) : -glm::normalize(both);
    const core::Vec2 side(out.y, -out.x);  // perpendicular; screen y grows downwards
    return glm::length(side) == 0.0 ? core::Vec2(0.0, -1.0) : side.y <= 0.0 ? side : -side;
}

// Badge placement: the samples of each of a joint's two segments it keeps off, the distance
// from which a leader ties it to its joint, and the places tried (turns of the preferred
// direction, at two distances).
constexpr int kBadgeCurveSamples = 24;
constexpr double kBadgeLeaderFrom = 16.0, kBadgeLeaderStart = 10.0;
constexpr double kBadgeTurns[] = {0.0, 0.7, -0.7, 1.4, -1.4, 2.1, -2.1, 3.14159265358979};
constexpr double kBadgeGaps[] = {12.0, 34.0};

bool boxHits(const ImVec2& lo, const ImVec2& hi, core::Vec2 p, double margin) {
    return p.x > lo.x - margin && p.x < hi.x + margin && p.y > lo.y - margin && p.y < hi.y + margin;
}

// The first place, in kBadgeTurns x kBadgeGaps order, where a badge of `size` covers no control
// point, no curve sample and no badge already placed; the preferred one when none is free.
ImVec2 badgeCorner(core::Vec2 joint, core::Vec2 away, ImVec2 size, const std::vector<core::Vec2>& points,
                   const std::vector<core::Vec2>& curve, const std::vector<ItemRect>& placed, core::Vec2 canvasMin,
                   core::Vec2 canvasMax) {
    for (const double gap : kBadgeGaps) {
        for (const double turn : kBadgeTurns) {
            const double c = std::cos(turn), s = std::sin(turn);
            const core::Vec2 dir(c * away.x - s * away.y, s * away.x + c * away.y);
            const ImVec2 at = labelCorner(joint, dir, size, gap, canvasMin, canvasMax);
            const auto [lo, hi] = labelBox(at, size);
            const auto hit = [&](const std::vector<core::Vec2>& v, double margin) {
                return std::any_of(v.begin(), v.end(), [&](core::Vec2 p) { return boxHits(lo, hi, p, margin); });
            };
            const bool overBadge = std::any_of(placed.begin(), placed.end(), [&](const ItemRect& r) {
                return lo.x < r.max.x + 6.0f && hi.x > r.min.x - 6.0f && lo.y < r.max.y + 4.0f && hi.y > r.min.y - 4.0f;
            });
            if (!overBadge && !hit(points, 9.0) && !hit(curve, 2.0)) return at;
        }
    }
    return labelCorner(joint, away, size, kBadgeGaps[0], canvasMin, canvasMax);
}

// The perspective demo's contrast curve (points projected, weights kept): a light grey, apart
// from the control polygon's darker one.
constexpr std::uint32_t kPerspectiveGhostColour = 0xc8ccd4;
constexpr const char* kPerspectiveNote =
    "grey: the points projected alone, weights kept; dim: the box and its trapezoid";

// Hull fills alternate between two tints so that neighbouring segments' hulls are told apart.
constexpr render::Rgba kSegmentHullFill[2] = {render::rgb(0x61afef, 0.12f), render::rgb(0xc678dd, 0.12f)};
constexpr render::Rgba kSegmentHullOutline[2] = {render::rgb(0x61afef, 0.6f), render::rgb(0xc678dd, 0.6f)};

}  // namespace

struct LectureTools::Rings {
    render::VertexBuffer points;
    render::ColourBuffer colours;
};

LectureTools::LectureTools(model::Editor& model) : m_model(model) {}
LectureTools::~LectureTools() = default;

const core::Curve* LectureTools::selectedCurve() const {
    const auto c = m_model.selection().curve;
    return c && *c < m_model.curveCount() ? &m_model.curve(*c) : nullptr;
}

// ---------------------------------------------------------------------------------------------
// [SECTION] actions and menu
// ---------------------------------------------------------------------------------------------

void LectureTools::report(const core::Status& status, const std::string& success) {
    m_message = status ? success : status.error().message;
    if (!m_message.empty()) m_report = Report{m_message, !status};
}

core::Status LectureTools::cutAtT(const std::function<core::Status(std::size_t, double)>& cut, const char* verb,
                                  const char* note) {
    const auto c = m_model.selection().curve;
    if (!selectedCurve()) return core::makeError("select a curve first");
    char at[48];
    std::snprintf(at, sizeof at, " at t = %.4f", parameter());
    // t stays on its point: the first part's end after a split, the new joint after a subdivision.
    core::Status status = core::Ok{};
    keepingTOnItsPoint([&] { return (status = cut(*c, parameter())).ok(); });
    report(status, std::string(verb) + at + note);
    return status;
}

namespace {

constexpr int kBasisDemoRefusal = -1;  // m_curveRefusals' key for the basis demo
// The most control points of a curve whose conversions the menu tries ahead (a few ms each).
constexpr std::size_t kMostTriedControls = 1000;

// The basis demo's line over the curve's own extent, so the picture stays where the user looks.
core::BasisDemoLayout freshDemoLayout(const core::Curve& curve) {
    const core::BoundingBox box = core::boundingBox(curve);
    core::BasisDemoLayout layout;
    layout.x0 = box.min.x;
    layout.width = std::max(box.max.x - box.min.x, 100.0);
    layout.y0 = box.min.y;
    layout.lift = 0.5 * layout.width;
    return layout;
}

}  // namespace

const std::string& LectureTools::conversionRefusal(core::CurveType type) { return curveRefusal(static_cast<int>(type)); }

const std::string& LectureTools::basisDemoRefusal() { return curveRefusal(kBasisDemoRefusal); }

const std::string& LectureTools::curveRefusal(int slot) {
    const RefusalsKey key{m_model.selection().curve, m_model.revision(), 0.0};
    if (!(key == m_curveRefusalsKey)) {
        m_curveRefusalsKey = key;
        m_curveRefusals.clear();
    }
    if (const auto known = m_curveRefusals.find(slot); known != m_curveRefusals.end()) return known->second;
    std::string& why = m_curveRefusals[slot];
    if (const core::Curve* curve = selectedCurve()) {
        if (slot == kBasisDemoRefusal) {
            if (auto demo = core::basisDemoSpec(*curve, 0, freshDemoLayout(*curve)); !demo) why = demo.error().message;
        } else if (curve->controlCount() <= kMostTriedControls) {
            // Larger curves are not tried ahead (knot removal took 0.5 s at 10k points, 54 s at
            // 100k): their items stay on, and a conversion that cannot be exact says why when
            // chosen.
            if (auto converted = model::convertedTo(*curve, static_cast<core::CurveType>(slot)); !converted)
                why = converted.error().message;
        }
    }
    return why;
}

const std::string& LectureTools::refusalAtT(ActionAtT action) {
    // A drag changes the document every frame; the answers from before it stand until it ends
    // (nothing at t can be chosen during a drag), so a drag costs no trial edits.
    std::optional<std::string>& known = m_refusals[static_cast<int>(action)];
    if (m_model.dragging() && known) return *known;
    const RefusalsKey key{m_model.selection().curve, m_model.revision(), parameter()};
    if (!(key == m_refusalsKey)) {
        m_refusalsKey = key;
        for (auto& known : m_refusals) known.reset();
    }
    std::optional<std::string>& why = m_refusals[static_cast<int>(action)];
    if (why) return *why;
    why.emplace();
    const core::Curve* curve = selectedCurve();
    if (!curve) return *why;
    const double t = parameter();
    const core::CurveType type = curve->type();
    const bool knotted = type == core::CurveType::BSpline || type == core::CurveType::Nurbs;
    auto keep = [&](const auto& result) {
        if (!result) *why = result.error().message;
    };
    switch (action) {
        case ActionAtT::Subdivide:
            if (type == core::CurveType::Bezier) keep(model::insertPointAt(*curve, t));
            break;
        case ActionAtT::Split: keep(model::cutAt(*curve, t)); break;
        case ActionAtT::InsertKnot:
            if (knotted) keep(core::insertKnot(*curve, t, 1));
            break;
    }
    return *why;
}

core::Status LectureTools::splitAtT() {
    return cutAtT([&](std::size_t c, double t) { return m_model.splitCurve(c, t); }, "split", "");
}

core::Status LectureTools::subdivideAtT() {
    // A mirrored (C1) joint at an end of the subdivided segment cannot stay mirrored: the half
    // beside it runs at another speed, so its handle is shorter. The curve is the same; its
    // parameter is not, and C1 is about the parameter (G1, the geometry, holds). Said, since
    // the joint's label changes under the user's eyes.
    std::vector<core::JointMode> before;
    std::size_t k = 0;  // the segment under t; its joints are k - 1 and k, and k + 1 after the edit
    if (const core::Curve* curve = selectedCurve()) {
        before = curve->spec().joints;
        k = curve->segmentAt(parameter());
    }
    const core::Status status = cutAtT([&](std::size_t c, double t) { return m_model.insertPointAt(c, t); },
                                       "subdivided", " (the same curve, a new joint)");
    const core::Curve* after = selectedCurve();
    if (!status || !after) return status;
    const std::vector<core::JointMode>& now = after->spec().joints;
    auto lostMirror = [&](std::size_t old, std::size_t next) {
        return old < before.size() && next < now.size() && before[old] == core::JointMode::Mirrored &&
               now[next] != core::JointMode::Mirrored;
    };
    const int lost = (k > 0 && lostMirror(k - 1, k - 1) ? 1 : 0) + (lostMirror(k, k + 1) ? 1 : 0);
    if (lost > 0) {
        report(status, m_message + "; " + (lost == 1 ? "the mirrored (C1) joint beside it is" : "the mirrored (C1) joints at its ends are") +
                           " aligned (G1) now: a half runs at another speed, so the handles' lengths differ");
    }
    return status;
}

double LectureTools::constructionParameter(const core::Curve& curve, double t) {
    // At a domain end or a joint every level of the construction collapses onto one point:
    // nothing to see. The middle of the segment nearest the domain's middle shows it all.
    // (A joint belongs to the segment after it: there t is that segment's start.)
    const core::Interval d = curve.domain();
    const bool degenerate = t <= d.t0 || t >= d.t1 || curve.segmentInterval(curve.segmentAt(t)).t0 == t;
    if (!degenerate) return t;
    const core::Interval s = curve.segmentInterval(curve.segmentAt(0.5 * (d.t0 + d.t1)));
    return 0.5 * (s.t0 + s.t1);
}

core::Status LectureTools::insertKnotAtT() {
    const auto c = m_model.selection().curve;
    if (!selectedCurve()) return core::makeError("select a curve first");
    auto status = m_model.insertKnot(*c, parameter());
    char buf[80];
    std::snprintf(buf, sizeof buf, "inserted knot %.4f (the curve is unchanged)", parameter());
    report(status, buf);
    return status;
}

core::Status LectureTools::elevateDegree() {
    const auto c = m_model.selection().curve;
    if (!selectedCurve()) return core::makeError("select a curve first");
    auto status = m_model.elevateDegree(*c);
    report(status, status ? "degree " + std::to_string(m_model.curve(*c).degree()) + " (the curve is unchanged)" : "");
    return status;
}

core::Status LectureTools::seeBasisFunction() {
    const auto c = m_model.selection().curve;
    const core::Curve* curve = selectedCurve();
    if (!curve) return core::makeError("select a curve first");
    const auto& controls = m_model.selection().controls;
    const std::size_t lifted = controls.empty() ? 0 : model::coreIndex(curve->spec(), controls.front());
    // On the demo it made itself (nothing edited since), the line stays where it is: the same
    // control again changes nothing, another one is lifted instead.
    const bool onItsDemo = m_lastDemo && m_lastDemo->curve == *c && m_lastDemo->revision == m_model.revision();
    if (onItsDemo && m_lastDemo->lifted == lifted) {
        report(core::Ok{}, "the curve traces the basis function of control " + std::to_string(lifted) +
                               " already: select another point to see its function");
        return core::Ok{};
    }
    core::BasisDemoLayout layout;
    if (onItsDemo) {
        layout = m_lastDemo->layout;
    } else {
        layout = freshDemoLayout(*curve);
    }
    auto spec = core::basisDemoSpec(*curve, lifted, layout);
    if (!spec) {
        report(spec.error(), "");
        return spec.error();
    }
    auto status = m_model.setSpec(*c, std::move(spec).value(), "seeing the basis functions");
    if (status) m_lastDemo = DemoMemo{*c, m_model.revision(), layout, lifted};
    report(status, "the curve now traces the basis function of control " + std::to_string(lifted));
    return status;
}

LectureTools::PerspectiveFrame LectureTools::perspectiveFrame(const core::Curve& curve) {
    // The box of the curve and of its points: every point then maps inside the trapezoid, none
    // past the map's vanishing line or off the view. (The points' box alone does not hold a
    // Hermite or Catmull-Rom curve, which may bulge out past its points.)
    const core::BoundingBox box = core::boundingBox(curve);
    core::Vec2 lo = box.min, hi = box.max;
    for (const core::Vec2& p : curve.points()) lo = glm::min(lo, p), hi = glm::max(hi, p);
    // And the Bézier controls the projection maps (a Hermite's P + T/3 may lie far outside
    // both): inside the box, every one keeps W > 0 for any convex trapezoid.
    for (const core::BezierSegment& seg : curve.bezierSegments())
        for (const core::Vec2& p : seg.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    hi = glm::max(hi, lo + core::Vec2(1.0));
    const double inset = 0.225 * (hi.x - lo.x);  // each side: the top keeps 55% of the width
    return {{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}, {lo, {hi.x, lo.y}, {hi.x - inset, hi.y}, {lo.x + inset, hi.y}}};
}

core::Result<core::Homography> LectureTools::perspectiveFor(const core::Curve& curve) {
    return perspectiveMap(perspectiveFrame(curve));
}

core::Result<core::Homography> LectureTools::perspectiveMap(const PerspectiveFrame& frame) {
    if (!core::isConvexQuad(frame.trapezoid.data()))
        return core::makeError("the trapezoid's corners must make a convex quadrilateral: a perspective image of the box "
                               "is one");
    const core::Vec2 min = frame.box[0], size = frame.box[2] - frame.box[0];
    auto square = core::homographyFromSquare(frame.trapezoid.data());
    if (!square) return square.error();
    // H = (unit square -> trapezoid) after (box -> unit square).
    core::Homography toUnit;
    toUnit.h[0][0] = 1.0 / size.x;
    toUnit.h[0][2] = -min.x / size.x;
    toUnit.h[1][1] = 1.0 / size.y;
    toUnit.h[1][2] = -min.y / size.y;
    core::Homography h;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            h.h[r][c] = 0.0;
            for (int k = 0; k < 3; ++k) h.h[r][c] += square->h[r][k] * toUnit.h[k][c];
        }
    return h;
}

core::Result<LectureTools::PerspectiveImage> LectureTools::perspectiveImage(const core::Curve& original,
                                                                            const PerspectiveFrame& frame) {
    auto h = perspectiveMap(frame);
    if (!h) return h.error();
    auto spec = core::projectCurve(original, *h);
    if (!spec) return spec.error();
    PerspectiveImage image{std::move(spec).value(), {}, std::nullopt};
    if (auto made = core::makeCurve(image.spec)) image.curve = std::move(made).value();
    else return made.error();
    // The contrast: the points alone projected, weights kept, trace another curve.
    if (auto keep = core::projectPointsKeepingWeights(original, *h)) {
        if (auto naiveCurve = core::makeCurve(std::move(keep).value())) {
            const core::BoundingBox box = core::boundingBox(*naiveCurve);
            if (auto line = core::flatten(*naiveCurve, 1e-4 * std::max(1e-6, glm::length(box.max - box.min))))
                image.naive = std::move(line->points);
        }
    }
    return image;
}

core::Status LectureTools::perspectiveDemo() {
    const auto c = m_model.selection().curve;
    const core::Curve* curve = selectedCurve();
    if (!curve) return core::makeError("select a curve first");
    // Before the edit: `curve` is the model's own, and shows the image after it.
    const PerspectiveFrame frame = perspectiveFrame(*curve);
    const core::CurveSpec original = curve->spec();
    auto image = perspectiveImage(*curve, frame);
    if (!image) {
        report(image.error(), "");
        return image.error();
    }
    std::vector<core::Vec2> naive = std::move(image->naive);
    auto status = m_model.setSpec(*c, std::move(image->spec), "perspective");
    report(status, "seen in perspective: an exact NURBS (weights times w of the map); grey: the points projected "
                   "with their weights kept, another curve. Drag the trapezoid's corners for another perspective");
    m_ghosts.clear();
    if (status) rememberGhost(PerspectiveGhost{*c, m_model.entry(*c).spec, std::move(naive), frame, original});
    return status;
}

void LectureTools::dragPerspectiveCorners(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax,
                                          ItemLocator& locator) {
    const PerspectiveGhost* ghost = shownGhost();
    if (!ghost) {
        m_corners.cancel();
        m_perspectiveDrag.reset();
        return;
    }
    PerspectiveFrame frame = m_perspectiveDrag ? m_perspectiveDrag->frame : ghost->frame;
    const PerspectiveCorners::Step step = m_corners.draw(frame.trapezoid, camera, canvasMin, canvasMax, locator);
    if (m_corners.cancelledByEscape()) {
        m_perspectiveDrag.reset();
        tookEscapeFor("the perspective");
        return;
    }
    if (step.moved || (m_corners.dragging() && !m_perspectiveDrag)) {
        // The image of the curve as it was before the demo, under the map to the new trapezoid.
        PerspectiveDrag drag{frame, std::nullopt, {}};
        auto original = core::makeCurve(ghost->original);
        auto image = original ? perspectiveImage(*original, frame) : core::Result<PerspectiveImage>(original.error());
        if (image) {
            drag.image = std::move(image).value();
        } else {
            drag.error = image.error().message;
        }
        m_perspectiveDrag = std::move(drag);
    }
    if (m_perspectiveDrag && !m_perspectiveDrag->image) tooltip("%s", m_perspectiveDrag->error.c_str());
    if (step.released && m_perspectiveDrag) {
        const PerspectiveDrag drag = std::move(*m_perspectiveDrag);
        m_perspectiveDrag.reset();
        if (drag.frame.trapezoid == ghost->frame.trapezoid) return;  // a click: nothing to change
        if (!drag.image) {
            report(core::makeError("perspective not changed: " + drag.error), "");
            return;
        }
        const std::size_t c = ghost->curve;
        const core::CurveSpec original = ghost->original;  // the ghost may move when the list grows
        auto status = m_model.setSpec(c, drag.image->spec, "perspective");
        report(status, "another perspective: the exact NURBS image again, of the curve before the demo");
        if (status) rememberGhost(PerspectiveGhost{c, m_model.entry(c).spec, drag.image->naive, drag.frame, original});
    }
    if (!m_corners.dragging()) m_perspectiveDrag.reset();
}

core::Status LectureTools::convertTo(core::CurveType type) {
    const auto c = m_model.selection().curve;
    if (!selectedCurve()) return core::makeError("select a curve first");
    core::Status status = core::Ok{};
    keepingTOnItsPoint([&] { return (status = m_model.changeType(*c, type, model::TypeChange::Convert)).ok(); });
    report(status, std::string("converted to ") + typeLabel(type) + " (the same curve)");
    return status;
}

bool LectureTools::keepingTOnItsPoint(const std::function<bool()>& edit) {
    // The copy costs a curve per undo, not per frame.
    std::optional<core::Curve> before;
    if (const core::Curve* curve = selectedCurve()) before = *curve;
    const bool done = edit();
    // After an undo of the curve's own making there is no selected curve to follow it on.
    if (const core::Curve* after = selectedCurve(); done && before && after)
        m_panel.setParameter(core::followParameter(*before, parameter(), *after));
    return done;
}

bool LectureTools::beginWeightDrag(std::size_t curve, std::size_t point) {
    m_weightDrag.reset();
    if (curve >= m_model.curveCount()) return false;
    const core::CurveSpec& spec = m_model.entry(curve).spec;
    if (spec.type != core::CurveType::Nurbs || point >= spec.weights.size()) return false;
    m_weightDrag = WeightDrag{curve, point, spec.weights[point], spec.weights[point]};
    return true;
}

void LectureTools::updateWeightDrag(double factor) {
    if (!m_weightDrag || !std::isfinite(factor) || !(factor > 0.0)) return;
    const double w0 = m_weightDrag->start;
    m_weightDrag->weight = std::clamp(w0 * factor, std::min(w0, static_cast<double>(BasisPanel::kMinWeight)),
                                      std::max(w0, static_cast<double>(BasisPanel::kMaxWeight)));
}

core::Status LectureTools::endWeightDrag() {
    if (!m_weightDrag) return core::Ok{};
    const WeightDrag drag = *m_weightDrag;
    m_weightDrag.reset();
    if (drag.weight == drag.start || drag.curve >= m_model.curveCount()) return core::Ok{};
    char buf[48];
    std::snprintf(buf, sizeof buf, "weight of P%zu: %.3f", drag.point, drag.weight);
    auto status = m_model.setWeight(drag.curve, drag.point, drag.weight);
    report(status, buf);
    return status;
}

void LectureTools::cancelWeightDrag() { m_weightDrag.reset(); }

std::optional<std::pair<std::size_t, double>> LectureTools::weightDragPreview() const {
    if (!m_weightDrag || m_model.selection().curve != m_weightDrag->curve) return std::nullopt;
    return std::pair<std::size_t, double>{m_weightDrag->point, m_weightDrag->weight};
}

std::optional<std::pair<std::size_t, double>> LectureTools::weightPreview(bool basisPanel) const {
    if (m_weightDrag) return weightDragPreview();
    return basisPanel ? m_panel.weightPreview() : std::nullopt;
}

const core::Curve* LectureTools::draggedCurve(bool basisPanel) const {
    const core::Curve* curve = selectedCurve();
    if (!curve) return nullptr;
    if (m_perspectiveDrag && m_perspectiveDrag->image && m_perspectiveDrag->image->curve)
        return &*m_perspectiveDrag->image->curve;
    std::optional<std::vector<double>> knots;
    if (basisPanel && m_panel.ruler().preview()) knots = *m_panel.ruler().preview();
    const auto weight = weightPreview(basisPanel);
    if (!knots && !weight) return nullptr;
    const std::size_t c = *m_model.selection().curve;
    if (!m_dragged || m_dragged->curve != c || m_dragged->revision != m_model.revision() || m_dragged->knots != knots ||
        m_dragged->weight != weight) {
        DraggedMemo memo{c, m_model.revision(), knots, weight, std::nullopt};
        core::CurveSpec spec = curve->spec();
        if (knots) {
            spec.knotKind = core::KnotKind::Explicit;
            spec.knots = *knots;
        }
        if (weight && weight->first < spec.weights.size()) spec.weights[weight->first] = weight->second;
        if (auto made = core::makeCurve(std::move(spec))) memo.made = std::move(made.value());
        m_dragged = std::move(memo);
    }
    return m_dragged->made ? &*m_dragged->made : nullptr;
}

bool LectureTools::drawsOverSelected(bool basisPanel) const {
    if (previewing(basisPanel)) return true;
    if (!m_options.tessellation || !selectedCurve()) return false;
    // The canvas paints before the lecture flattens this frame's state: going by the last
    // polylines of this curve, whatever revision (a drag changes it every frame), only a
    // flattening that failed leaves the curve as it is.
    if (!m_tessellation || m_tessellation->curve != *m_model.selection().curve) return true;
    const auto& shown = m_options.uniform ? m_tessellation->uniform : m_tessellation->adaptive;
    return shown.has_value();
}

bool LectureTools::previewing(bool basisPanel) const {
    if (!selectedCurve()) return false;
    return m_gizmo.preview() || weightPreview(basisPanel) || (basisPanel && m_panel.ruler().preview()) ||
           (m_perspectiveDrag && m_perspectiveDrag->image);
}

std::size_t LectureTools::uniformSteps(const core::Curve& curve, double tolerance) {
    double steps = 1.0;
    for (const core::BezierSegment& seg : curve.bezierSegments()) {
        const int d = seg.degree();
        if (d < 2) continue;
        double second = 0.0;
        for (std::size_t i = 0; i + 2 < seg.points.size(); ++i)
            second = std::max(second, glm::length(seg.points[i + 2] - 2.0 * seg.points[i + 1] + seg.points[i]));
        const double bound = d * (d - 1) * second;  // max |p''(u)|
        steps = std::max(steps, std::ceil(std::sqrt(bound / (8.0 * tolerance))));
    }
    return static_cast<std::size_t>(std::min(steps, 1e5));
}

void LectureTools::drawMenu(ItemLocator& locator, bool basisPanel) {
    // A second BeginMainMenuBar appends to the bar the editor drew this frame.
    if (!ImGui::BeginMainMenuBar()) return;
    const bool open = ImGui::BeginMenu("Lecture");
    locator.recordLastItem("Lecture");
    if (open) {
        const bool hasCurve = selectedCurve() != nullptr;
        // tip: what the item shows or does, on hover (the overlays have no legend of their own).
        auto item = [&](const char* label, bool* toggle, bool enabled = true, const char* tip = nullptr) {
            const bool chosen = ImGui::MenuItem(label, nullptr, toggle ? *toggle : false, enabled);
            locator.recordLastItem(std::string("Lecture/") + label);
            if (tip && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) tooltip("%s", tip);
            if (chosen && toggle) *toggle = !*toggle;
            return chosen;
        };
        if (item("Construction at t", &m_options.construction, true,
                 "The de Casteljau (Bezier) or de Boor (B-spline) levels at the basis panel's t.\n"
                 "Drag t in the panel, or the diamond on the curve.") &&
            m_options.construction) {
            if (const core::Curve* curve = selectedCurve()) m_panel.setParameter(constructionParameter(*curve, parameter()));
        }
        const core::CurveType type = hasCurve ? selectedCurve()->type() : core::CurveType::Polyline;
        const bool knotted = type == core::CurveType::BSpline || type == core::CurveType::Nurbs;
        const bool elevatable = knotted || type == core::CurveType::Bezier;
        // The actions at t are greyed where t's place refuses them (t = 0 at first, a domain
        // end; a knot already full), and say why and what to do before they are tried.
        std::string tipAtT;
        auto atT = [&](const char* tip, const std::string& why) {
            tipAtT = tip;
            if (!why.empty()) {
                char at[48];
                std::snprintf(at, sizeof at, "%.4f", parameter());
                tipAtT += std::string("\n\nNot at t = ") + at + ": " + why +
                          ".\nDrag t in the basis panel, or the diamond on the curve.";
            }
            return tipAtT.c_str();
        };
        const std::string& noSubdivide = refusalAtT(ActionAtT::Subdivide);
        if (item("Subdivide at t", nullptr, hasCurve && type == core::CurveType::Bezier && noSubdivide.empty(),
                 atT((std::string("De Casteljau subdivision: the Bezier segment under t becomes two, with a new joint at t.\n") +
                      (type == core::CurveType::Bezier || !hasCurve
                           ? "The same curve, one more segment (double-click on a curve does it where you click)."
                           : "Bezier curves only: Convert to > Bezier first (on a B-spline or NURBS, Insert knot\n"
                             "at t is its counterpart)."))
                         .c_str(),
                     noSubdivide))) {
            subdivideAtT();
        }
        const std::string& noSplit = refusalAtT(ActionAtT::Split);
        if (item("Split at t", nullptr, hasCurve && noSplit.empty(),
                 atT("Cuts the curve in two at t: two curves, each exactly its part of this one.", noSplit))) {
            splitAtT();
        }
        const std::string& noKnot = refusalAtT(ActionAtT::InsertKnot);
        if (item("Insert knot at t", nullptr, hasCurve && knotted && noKnot.empty(),
                 atT("B-splines and NURBS: t joins the knot vector and one control point becomes two\n"
                     "(Boehm's knot insertion). The same curve.",
                     noKnot))) {
            insertKnotAtT();
        }
        if (item("Elevate degree", nullptr, hasCurve && elevatable,
                 "Bezier, B-spline, NURBS: the same curve written with one degree more\n"
                 "(and more control points). The Degree field changes the curve instead.")) {
            elevateDegree();
        }
        const std::string noDemo = hasCurve ? basisDemoRefusal() : std::string();
        const std::string demoTip =
            "Replaces the curve by one whose points lie on a level line along its lower edge, at the\n"
            "knot averages (Greville abscissae: points there make the curve's x run linearly with t),\n"
            "all but the selected one (or P0) on the line, that one lifted above it: the curve's height\n"
            "over the line then draws that point's basis function (times the lift).\n"
            "Ctrl+Z brings it back." + (noDemo.empty() ? std::string() : "\n\nNot for this curve: " + noDemo + ".");
        if (item("Seeing the basis functions", nullptr, hasCurve && noDemo.empty(), demoTip.c_str())) {
            seeBasisFunction();
        }
        const core::Result<core::RecurrenceKnots> levels =
            hasCurve ? core::recurrenceKnots(*selectedCurve()) : core::Result<core::RecurrenceKnots>(core::makeError("no curve"));
        const std::string levelsTip =
            "The basis panel shows the Cox-de Boor recurrence order by order: the boxes of order 1 at the\n"
            "top, each order below a blend of two neighbours above it by two ramps, the curve's own basis\n"
            "at the bottom. The values at t, each with its recurrence, beside it; 0/0 where knots repeat,\n"
            "taken as 0. Select a point to follow the functions that build its own." +
            (hasCurve && !levels ? "\n\nNot for this curve: " + levels.error().message + "." : std::string());
        if (item("Cox-de Boor levels", &m_options.recurrence, true, levelsTip.c_str()) && m_options.recurrence) {
            if (!basisPanel) report(core::Ok{}, "Cox-de Boor levels: shown in the basis panel (View > Basis Functions, B)");
            else if (hasCurve && !levels) report(core::makeError("Cox-de Boor levels, not for this curve: " + levels.error().message), "");
        }
        if (item("Perspective demo", nullptr, hasCurve,
                 "Projects the curve through a perspective map (a box around it and its points onto a\n"
                 "trapezoid, both drawn) and writes the image as a NURBS: projected points with new weights,\n"
                 "exactly the projected curve.\n"
                 "Projecting the points alone (weights kept) would not be: that curve is drawn in grey.\n"
                 "Ctrl+Z brings the curve back.")) {
            perspectiveDemo();
        }
        const bool convertOpen = ImGui::BeginMenu("Convert to", hasCurve);
        locator.recordLastItem("Lecture/Convert to");
        if (!convertOpen && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            tooltip("The same curve in another family, exactly (P1 = M1^-1 M2 P2),\n"
                              "or a reason why it cannot be.");
        if (convertOpen) {
            // The curve's own family is ticked and off: converting to it would change nothing.
            // A family the curve has no exact form in is off, with the reason (from trying).
            // NURBS: weights all 1 on the B-spline form; Polyline: only what is degree 1 already.
            for (core::CurveType to : {core::CurveType::Bezier, core::CurveType::BSpline, core::CurveType::Nurbs,
                                       core::CurveType::CatmullRom, core::CurveType::Hermite, core::CurveType::Polyline}) {
                const std::string& why = to == type ? std::string() : conversionRefusal(to);
                const bool chosen = ImGui::MenuItem(typeLabel(to), nullptr, to == type, to != type && why.empty());
                locator.recordLastItem(std::string("Lecture/Convert to/") + typeLabel(to));
                if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
                    if (to == type) tooltip("The curve is a %s already.", typeLabel(to));
                    else if (why.empty() && to == core::CurveType::Nurbs)
                        tooltip("Exactly the same curve as a NURBS: its B-spline form, every weight 1.");
                    else if (why.empty() && to == core::CurveType::Polyline)
                        tooltip("Exactly the same curve as a polyline: the ends of its straight segments.");
                    else if (why.empty()) tooltip("Exactly the same curve as a %s (P1 = M1^-1 M2 P2).", typeLabel(to));
                    else tooltip("No %s is exactly this curve:\n%s.", typeLabel(to), why.c_str());
                }
                if (chosen) convertTo(to);
            }
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (item("Affine gizmo", &m_options.gizmo, true,
                 "Move, rotate, scale or shear the curve (or the selected points) by its handles:\n"
                 "the curve of the mapped controls is the mapped curve.") &&
            m_options.gizmo && !hasCurve) {
            report(core::Ok{}, "affine gizmo: select a curve (or some of its points) to map");
        }
        item("Equivalent Bezier controls", &m_options.bezierControls, true,
             "Purple: each segment's controls as a Bezier curve (P1 = M1^-1 M2 P2).");
        item("Geometry matrices", &m_options.matrices, true,
             "A window with the segment under t as the lecture writes it, p(u) = [u^3 u^2 u 1] M P: its\n"
             "matrix and controls as numbers, and the same segment in another basis, P1 = M1^-1 M2 P2,\n"
             "the converted controls also drawn on the canvas (teal).");
        item("Flattening: adaptive vs uniform", &m_options.tessellation, true,
             "The chords the curve is drawn with at the tolerance below: adaptive, or uniform steps.");
        // A choice within the flattening view, and off without it (it changed nothing then).
        item("Uniform steps (forward differencing)", &m_options.uniform, m_options.tessellation,
             m_options.tessellation ? "Show uniform steps in t (forward differencing) instead of the adaptive chords."
                                    : "A choice of the flattening view: turn on \"Flattening: adaptive vs uniform\" first.");
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
        ImGui::SliderFloat("Tolerance (px)", &m_options.tolerancePx, 0.05f, 16.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
        locator.recordLastItem("Lecture/Tolerance (px)");
        // Not while it is dragged: the tooltip, at the mouse, covered the slider's own label.
        if (ImGui::IsItemHovered() && !ImGui::IsItemActive())
            tooltip("The flattening view's tolerance, in screen pixels: how far its chords may\n"
                              "stray from the curve. (The canvas itself draws to a quarter pixel: the\n"
                              "status bar's \"tolerance\", in document units.)");
        item("Continuity badges", &m_options.continuity, true,
             "At each joint: the highest C^k, and G2 or G1 (curvature, or only the direction, agrees),\n"
             "with the jump of the first derivative that breaks; !G1: the curve halts there.");
        item("Curvature comb", &m_options.comb, true, "Teeth along the normal, as long as the curvature there.");
        item("Local control tint", &m_options.supportTint, true,
             "The part of the curve the selected point can change (its support): faint while\n"
             "it is selected, stronger while it is dragged.");
        item("Segment hulls (and overshoot)", &m_options.segmentHulls, true,
             "Each segment's Bezier controls' hull: the segment lies inside it.\n"
             "Red: where the curve leaves the hull of all its points, and by how much.");
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

// ---------------------------------------------------------------------------------------------
// [SECTION] panel and badges
// ---------------------------------------------------------------------------------------------

float LectureTools::panelHeight(float space, bool levels) {
    const float unit = ImGui::GetFontSize() / 13.0f;
    const float natural = levels ? kLevelsHeight : BasisPanel::kHeight, share = levels ? kLevelsShare : kPanelShare;
    const float wanted = std::min(natural * unit, std::max(BasisPanel::kMinHeight * unit, share * space));
    // Never taller than the column: in a window too small for even the smallest panel it would
    // reach over the menu bar (at 200x150 only "...ine View" of the menus was left).
    return std::min(wanted, std::max(space, 0.0f));
}

void LectureTools::drawUi(core::Vec2 canvasMin, core::Vec2 canvasMax, const render::Camera2D& camera,
                          bool basisPanel, float basisPanelHeight, ItemLocator& locator) {
    drawMenu(locator, basisPanel);
    m_escapeTaken = false;
    // A cancelled drag's button let go: Escape means stepping the selection back again.
    if (!ImGui::IsAnyMouseDown()) m_heldAfterEscape = false;
    if (m_options.tessellation) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "%s: adaptive %zu chords, uniform %zu chords at %.2f px",
                      m_options.uniform ? "uniform shown" : "adaptive shown", m_adaptiveChords, m_uniformChords,
                      m_options.tolerancePx);
        m_panel.setNote(buf, false);
    } else if (ghostShown()) {
        // What the perspective demo's drawing means, while it is drawn (the status line fades).
        m_panel.setNote(kPerspectiveNote, false);
    } else {
        m_panel.setNote({}, false);
    }
    // A drag in the panel belongs to the curve it began on, while the panel is drawn.
    const std::optional<model::CurveId> shownCurve =
        selectedCurve() ? std::optional(m_model.curveId(*m_model.selection().curve)) : std::nullopt;
    if (!basisPanel || shownCurve != m_panelCurve) m_panel.cancelDrags();
    m_panelCurve = shownCurve;
    if (basisPanel) {
        std::vector<std::size_t> highlighted;
        const auto c = m_model.selection().curve;
        if (selectedCurve()) {
            for (const model::ControlRef& ref : m_model.selection().controls)
                highlighted.push_back(model::coreIndex(m_model.entry(*c).spec, ref));
        }
        const ImVec2 min(static_cast<float>(canvasMin.x), static_cast<float>(canvasMax.y));
        const ImVec2 max(static_cast<float>(canvasMax.x), static_cast<float>(canvasMax.y) + basisPanelHeight);
        m_panel.followWeight(weightDragPreview());
        m_panel.setSplitRefusal(refusalAtT(ActionAtT::Split));
        m_panel.setLevels(m_options.recurrence);
        switch (m_panel.draw(selectedCurve(), draggedCurve(true), highlighted, min, max, locator)) {
            case BasisPanelRequest::None:
                if (const std::string& what = m_panel.cancelledByEscape(); !what.empty()) tookEscapeFor(what);
                break;
            case BasisPanelRequest::SplitAtT: splitAtT(); break;
            case BasisPanelRequest::SetWeight: {
                const auto [point, weight] = m_panel.requestedWeight();
                char buf[48];
                std::snprintf(buf, sizeof buf, "weight of P%zu: %.3f", point, weight);
                report(m_model.setWeight(*c, point, weight), buf);
                break;
            }
            case BasisPanelRequest::MoveKnots:
                report(m_model.setKnots(*c, core::KnotKind::Explicit, m_panel.requestedKnots()), "moved a knot");
                break;
            case BasisPanelRequest::SetKnotKind: {
                const core::KnotKind kind = m_panel.requestedKnotKind();
                report(m_model.setKnots(*c, kind), std::string(core::toString(kind)) + " knots");
                break;
            }
        }
    }
    if (const auto w = weightDragPreview()) tooltip("P%zu  w = %.3f  (drag up: heavier, down: lighter)", w->first, w->second);
    // The window shows the curve as a drag in hand will leave it (knots, a weight), as the
    // panel does; its steppers move t.
    const core::Curve* dragged = draggedCurve(basisPanel);
    const core::Curve* forMatrices = dragged ? dragged : selectedCurve();
    if (const auto t = m_matrices.draw(&m_options.matrices, forMatrices, parameter(),
                                       ImVec2(static_cast<float>(canvasMax.x) - 12.0f, static_cast<float>(canvasMin.y) + 12.0f),
                                       locator))
        m_panel.setParameter(*t);
    if (m_options.matrices) m_matrices.label(camera, canvasMin, canvasMax);
    if (basisPanel && selectedCurve()) drawMarkerHandle(*selectedCurve(), camera, locator);
    if (m_options.continuity) drawBadges(camera, canvasMin, canvasMax, locator);
    drawHullOvershoot(camera, canvasMin, canvasMax);
    // On the canvas where the panel's note line cannot say it (no panel, or the flattening
    // view's counts there).
    if (!basisPanel || m_options.tessellation) drawPerspectiveLegend(canvasMin, canvasMax);
    dragPerspectiveCorners(camera, canvasMin, canvasMax, locator);
    if (m_options.gizmo && selectedCurve()) {
        const auto c = m_model.selection().curve;
        const auto map = m_gizmo.draw(gizmoCentre(), camera, locator);
        if (m_gizmo.cancelledByEscape()) tookEscapeFor("the map");
        if (map) {
            const std::vector<model::ControlRef> controls = gizmoControls();
            if (controls.empty()) {
                report(m_model.transformCurves({*c}, *map), "transformed the curve (one affine map, exact)");
            } else {
                report(m_model.transformControls(*c, controls, *map, 1.0 / kTangentHandleScale),
                       "transformed " + std::to_string(controls.size()) + " selected controls");
            }
        }
    } else {
        m_gizmo.cancel();  // not drawn (no curve, or the gizmo put away): it would never see its release
    }
}

std::vector<model::ControlRef> LectureTools::gizmoControls() const {
    const core::Curve* curve = selectedCurve();
    const std::vector<model::ControlRef>& controls = m_model.selection().controls;
    if (!curve) return {};
    // Every point selected (a Hermite's tangents go alone, so Ctrl+A takes its points only):
    // the whole curve.
    const std::size_t points = static_cast<std::size_t>(std::count_if(
        controls.begin(), controls.end(), [](const model::ControlRef& r) { return r.kind == model::ControlKind::Point; }));
    if (points >= curve->points().size()) return {};
    return controls;
}

core::Vec2 LectureTools::gizmoCentre() const {
    const core::Curve* curve = selectedCurve();
    const std::vector<model::ControlRef> controls = gizmoControls();
    if (controls.empty()) return curve ? gizmoCentre(*curve) : core::Vec2(0.0);
    core::Vec2 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const model::ControlRef& ref : controls) {
        core::Vec2 p = curve->spec().points[ref.index];
        if (ref.kind == model::ControlKind::Tangent) p += kTangentHandleScale * curve->spec().tangents[ref.index];
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return 0.5 * (lo + hi);
}

core::Vec2 LectureTools::gizmoCentre(const core::Curve& curve) {
    core::Vec2 lo = curve.points().front(), hi = lo;
    for (const core::Vec2& p : curve.points()) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return 0.5 * (lo + hi);
}

void LectureTools::drawMarkerHandle(const core::Curve& curve, const render::Camera2D& camera, ItemLocator& locator) {
    const core::Vec2 at = camera.worldToScreen(curve.point(parameter()));
    // Control points keep the pixels nearer to them than to the marker: its handle shrinks to
    // about half the way to the nearest one, and goes where one lies under it (t at a clamped
    // end), so that every point can still be dragged.
    double half = kMarkerHandleHalfSize;
    for (std::size_t i = 0; i < curve.controlCount(); ++i) {
        const model::ControlRef ref = model::refOfCoreIndex(curve.spec(), i);
        core::Vec2 p = curve.spec().points[ref.index];
        if (ref.kind == model::ControlKind::Tangent) p += kTangentHandleScale * curve.spec().tangents[ref.index];
        half = std::min(half, 0.35 * glm::length(camera.worldToScreen(p) - at));
    }
    if (half < 2.0) return;
    const float size = static_cast<float>(2.0 * half);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(at.x - half), static_cast<float>(at.y - half)));
    ImGui::SetNextWindowSize(ImVec2(size, size));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("##t marker", nullptr, flags)) {
        // Escape during the drag: t back where the press found it (before the button, so that
        // the held button does not take the drag up again).
        if (m_markerPress && ImGui::IsKeyPressed(key::Escape, false)) {
            m_panel.setParameter(*m_markerPress);
            m_markerPress.reset();
            ImGui::ClearActiveID();
            tookEscapeFor("the move of t");
        }
        ImGui::InvisibleButton("marker", ImVec2(size, size));
        locator.recordLastItem("Canvas/t marker");
        if (ImGui::IsItemActivated()) m_markerPress = parameter();
        if (!ImGui::IsItemActive()) m_markerPress.reset();
        if (ImGui::IsItemActive()) {
            const ImVec2 m = ImGui::GetIO().MousePos;
            if (auto nearest = core::nearestPoint(curve, camera.screenToWorld({m.x, m.y}))) m_panel.setParameter(nearest->t);
        } else if (ImGui::IsItemHovered()) {
            tooltip("t = %.4f (drag along the curve)", parameter());
        }
    }
    ImGui::End();
    ImGui::PopStyleVar(3);
}

std::string LectureTools::badgeText(const core::JointContinuity& j) {
    std::string text = core::continuityLabel(j);
    // Below C2 the jump of the first derivative that breaks says how far from smooth it is.
    if (!j.c2) {
        if (!j.c0) text += ": p jumps by " + core::formatReadable(j.positionJump);
        else if (!j.c1) text += ": p' jumps by " + core::formatReadable(j.firstDerivativeJump);
        else text += ": p'' jumps by " + core::formatReadable(j.secondDerivativeJump);
    }
    return text;
}

void LectureTools::drawBadges(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax,
                              ItemLocator& locator) const {
    const core::Curve* curve = selectedCurve();
    if (!curve) return;
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    list->PushClipRect(ImVec2(static_cast<float>(canvasMin.x), static_cast<float>(canvasMin.y)),
                       ImVec2(static_cast<float>(canvasMax.x), static_cast<float>(canvasMax.y)), true);
    const std::vector<core::JointContinuity> joints = core::analyzeContinuity(*curve);
    // What a badge must not cover: the control points, the curve near its joint (its two
    // segments, sampled), and the badges placed before it.
    // Sorted by x, so that each badge looks only at the points within its reach.
    std::vector<core::Vec2> points;
    points.reserve(curve->points().size());
    for (const core::Vec2& p : curve->points()) points.push_back(camera.worldToScreen(p));
    std::sort(points.begin(), points.end(), [](core::Vec2 a, core::Vec2 b) { return a.x < b.x; });
    std::vector<ItemRect> placed;
    for (const core::JointContinuity& j : joints) {
        const std::string text = badgeText(j);
        const ImVec2 size = ImGui::CalcTextSize(text.c_str());
        const core::Vec2 joint = camera.worldToScreen(j.point);
        // Only what a badge near its joint could reach.
        const double reach = kBadgeGaps[1] + size.x + size.y + 20.0;
        std::vector<core::Vec2> near, nearPoints;
        const auto first = std::lower_bound(points.begin(), points.end(), joint.x - reach,
                                            [](core::Vec2 p, double x) { return p.x < x; });
        for (auto p = first; p != points.end() && p->x <= joint.x + reach; ++p) {
            if (std::abs(p->y - joint.y) < reach) nearPoints.push_back(*p);
        }
        for (const std::size_t k : {j.leftSegment, j.rightSegment}) {
            const core::Interval span = curve->segmentInterval(k);
            for (int i = 0; i <= kBadgeCurveSamples; ++i)
                near.push_back(camera.worldToScreen(curve->point(span.t0 + span.length() * i / kBadgeCurveSamples)));
        }
        const ImVec2 at = badgeCorner(joint, awayFromJoint(*curve, j, camera, m_options.comb), size, nearPoints, near, placed,
                                      canvasMin, canvasMax);
        const ItemRect box{at, ImVec2(at.x + size.x, at.y + size.y)};
        const ImU32 colour = badgeColour(j);
        // Tied to its joint by a leader once it is not right beside it.
        const core::Vec2 nearest(std::clamp(joint.x, double(box.min.x) - 3.0, double(box.max.x) + 3.0),
                                 std::clamp(joint.y, double(box.min.y) - 1.0, double(box.max.y) + 1.0));
        if (const double apart = glm::length(nearest - joint); apart > kBadgeLeaderFrom) {
            const core::Vec2 from = joint + (nearest - joint) * (kBadgeLeaderStart / apart);  // outside the point's ring
            list->AddLine(ImVec2(float(from.x), float(from.y)), ImVec2(float(nearest.x), float(nearest.y)), colour, 1.0f);
        }
        drawLabel(list, at, size, colour, text.c_str(), true);
        // What the badge says, in words, on hover (over the canvas, not over a window on it).
        // (Not clipped to the current window: drawn after every panel, that is ImGui's hidden
        // fallback window, whose rectangle covers only a corner of the screen.) Not while a
        // button is held: a drag, a pan or a rubber band going over it.
        if (ImGui::IsMouseHoveringRect(box.min, box.max, false) && !ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow) &&
            !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId) && !ImGui::IsAnyMouseDown() && !ImGui::IsAnyItemActive())
            tooltip("%s", core::explainContinuity(j).c_str());
        placed.push_back(box);
        locator.record("Canvas/badge " + std::to_string(&j - joints.data()), box);
    }
    list->PopClipRect();
}

void LectureTools::drawHullOvershoot(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax) {
    m_overshoot.reset();
    const core::Curve* curve = selectedCurve();
    if (!m_options.segmentHulls || !curve) return;
    double extent = 1.0;
    for (const core::Vec2& p : curve->points()) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
    core::HullContainment inHull = core::checkCurveInHull(*curve, 1e-9 * extent);
    if (inHull.inside) return;
    HullOvershoot o;
    o.point = curve->point(inHull.maxOutsideT);
    o.onHull = core::closestPointOfHull(inHull.hull, o.point);
    o.distance = inHull.maxOutsideDistance;
    o.hull = std::move(inHull.hull);
    m_overshoot = std::move(o);

    char text[64];
    std::snprintf(text, sizeof text, "%.3g units outside the hull of its points", m_overshoot->distance);
    // Beyond the curve point, away from the hull, where the label covers neither.
    const core::Vec2 s = camera.worldToScreen(m_overshoot->point), h = camera.worldToScreen(m_overshoot->onHull);
    const core::Vec2 away = glm::length(s - h) > 0.5 ? glm::normalize(s - h) : core::Vec2(0.0, -1.0);
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at = labelCorner(s, away, size, 16.0, canvasMin, canvasMax);
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    list->PushClipRect(ImVec2(static_cast<float>(canvasMin.x), static_cast<float>(canvasMin.y)),
                       ImVec2(static_cast<float>(canvasMax.x), static_cast<float>(canvasMax.y)), true);
    const ImU32 red = IM_COL32((kHullExitColour >> 16) & 0xff, (kHullExitColour >> 8) & 0xff, kHullExitColour & 0xff, 255);
    drawLabel(list, at, size, red, text, false);
    list->PopClipRect();
}

void LectureTools::tookEscapeFor(const std::string& what) {
    m_report = Report{"Escape cancelled " + what + ": nothing changed", false};
    // A second Escape while the cancelled drag's button is still held steps nothing back either
    // (the canvas's own cancel waits for the release the same way).
    m_escapeTaken = m_heldAfterEscape = true;
}

const LectureTools::PerspectiveGhost* LectureTools::shownGhost() const {
    const auto c = m_model.selection().curve;
    if (!c || *c >= m_model.curveCount()) return nullptr;
    const core::CurveSpec& now = m_model.entry(*c).spec;
    for (const PerspectiveGhost& g : m_ghosts)
        if (g.curve == *c && model::sameSpec(g.image, now)) return &g;
    return nullptr;
}

void LectureTools::rememberGhost(PerspectiveGhost ghost) {
    if (m_ghosts.size() >= kMaxGhosts) m_ghosts.erase(m_ghosts.begin());
    m_ghosts.push_back(std::move(ghost));
}

std::optional<LectureTools::PerspectiveFrame> LectureTools::shownPerspectiveFrame() const {
    const PerspectiveGhost* ghost = shownGhost();
    return ghost ? std::optional(ghost->frame) : std::nullopt;
}

void LectureTools::drawPerspectiveLegend(core::Vec2 canvasMin, core::Vec2 canvasMax) {
    // Where the basis panel's note line cannot say it (no panel, or the flattening counts hold
    // it), the note goes in the canvas's corner.
    if (!ghostShown()) return;
    const char* text = kPerspectiveNote;
    const ImVec2 size = ImGui::CalcTextSize(text);
    // Top right: the grid's labels run along the left and bottom edges.
    const ImVec2 at(std::max(static_cast<float>(canvasMin.x) + 12.0f, static_cast<float>(canvasMax.x) - 12.0f - size.x),
                    static_cast<float>(canvasMin.y) + 10.0f);
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    list->PushClipRect(ImVec2(static_cast<float>(canvasMin.x), static_cast<float>(canvasMin.y)),
                       ImVec2(static_cast<float>(canvasMax.x), static_cast<float>(canvasMax.y)), true);
    drawLabel(list, at, size, IM_COL32(200, 204, 212, 255), text, false);
    list->PopClipRect();
}

// ---------------------------------------------------------------------------------------------
// [SECTION] canvas overlays
// ---------------------------------------------------------------------------------------------

void LectureTools::paintCanvas(render::Renderer& r, const render::Camera2D& camera, bool basisPanel,
                               const std::optional<Handle>& dragged) const {
    const core::Vec2 o = r.view().vertexOrigin;
    const core::Curve* curve = selectedCurve();
    if (!curve) return;
    const render::Palette& pal = render::kDarkPalette;
    const double tolerance = 0.25 / (camera.zoom * r.view().pixelScale);

    if (const PerspectiveGhost* ghost = shownGhost()) {
        // The map itself: the box (dim) and the trapezoid it goes to, under both curves; while a
        // corner is dragged, the trapezoid and the points' curve as the drag has them.
        const PerspectiveFrame& frame = m_perspectiveDrag ? m_perspectiveDrag->frame : ghost->frame;
        for (const auto* corners : {&frame.box, &frame.trapezoid}) {
            std::vector<core::Vec2> outline(corners->begin(), corners->end());
            outline.push_back(corners->front());
            const bool box = corners == &frame.box;
            r.drawLine(vertices(outline, o), {render::rgb(kPerspectiveGhostColour, box ? 0.3f : 0.55f), 1.0f});
        }
        const std::vector<core::Vec2>& naive =
            m_perspectiveDrag && m_perspectiveDrag->image ? m_perspectiveDrag->image->naive : ghost->line;
        r.drawLine(vertices(naive, o), {render::rgb(kPerspectiveGhostColour, 0.85f), 2.0f});
    }
    if (m_options.segmentHulls) {
        const auto hulls = core::segmentControlHulls(*curve);
        for (std::size_t k = 0; k < hulls.size(); ++k) {
            const auto v = vertices(hulls[k], o);
            const render::Range range{0, v.size()};
            r.drawHull(v, std::span(&range, 1), {kSegmentHullFill[k % 2], kSegmentHullOutline[k % 2], 1.0f});
        }
    }
    // The support of the dragged control, under the curve's own line: what may change. Fainter
    // for a single selected point, before it moves: what moving it would change.
    const std::vector<model::ControlRef>& selected = m_model.selection().controls;
    const std::optional<model::ControlRef> tinted = dragged ? std::optional(dragged->control)
                                                    : selected.size() == 1 ? std::optional(selected.front())
                                                                           : std::nullopt;
    const bool moving = dragged || m_model.dragging();  // by the mouse or the arrow keys
    if (m_options.supportTint && tinted) {
        const std::size_t control = model::coreIndex(curve->spec(), *tinted);
        if (control < curve->controlCount()) {
            for (std::size_t k : curve->supportSegments(control)) {
                const core::BezierSegment seg = curve->bezierSegment(k);
                if (auto line = core::flatten(std::span(&seg, 1), tolerance))
                    r.drawLine(vertices(line->points, o), {render::rgb(0xf2b450, moving ? 0.35f : 0.16f), 10.0f});
            }
        }
    }
    if (m_options.comb) {
        auto teeth = core::curvatureComb(*curve, kCombSamplesPerSegment, 1.0);
        double most = 0.0;
        for (const core::CombTooth& tooth : teeth) most = std::max(most, std::abs(tooth.curvature));
        if (most > 0.0) {
            // Scaled so that the largest tooth is kCombPixels long whatever the zoom.
            const double scale = kCombPixels / camera.zoom / most;
            // The teeth in one draw, each its own stroke (a break vertex after it).
            std::vector<render::Vertex> tips, strokes;
            for (const core::CombTooth& tooth : teeth) {
                const core::Vec2 tip = tooth.base + (tooth.tip - tooth.base) * scale;
                strokes.push_back(render::vertexAbout(tooth.base, o));
                strokes.push_back(render::vertexAbout(tip, o));
                strokes.push_back(render::breakAfter(strokes.back()));
                tips.push_back(strokes[strokes.size() - 2]);
            }
            r.drawLine(strokes, {render::rgb(kCombColour, 0.55f), 1.0f});
            r.drawLine(tips, {render::rgb(kCombColour, 0.9f), 1.5f});
        }
    }
    if (m_options.segmentHulls && m_overshoot) {
        // The hull of the points, and how far the curve gets out of it: a gap from the hull to
        // the farthest curve point, ringed (drawUi found it this frame).
        const render::Rgba red = render::rgb(kHullExitColour);
        r.drawLine(vertices(m_overshoot->hull, o), {render::withAlpha(red, 0.55f), 1.25f, true});
        const render::Vertex gap[] = {render::vertexAbout(m_overshoot->onHull, o), render::vertexAbout(m_overshoot->point, o)};
        r.drawLine(gap, {red, 2.0f});
        r.drawPoints(std::span(gap + 1, 1), {render::withAlpha(red, 0.0f), red, 16.0f, 2.5f});
    }
    if (m_options.matrices) m_matrices.paint(r, o);
    if (m_options.bezierControls) {
        // Polynomial curves of degree <= 3 as cubic Béziers; anything else as its own segments.
        auto cubic = core::toCubicBezierSegments(*curve);
        const std::vector<core::BezierSegment> segments = cubic ? std::move(cubic).value() : curve->bezierSegments();
        for (const core::BezierSegment& seg : segments) {
            const auto v = vertices(seg.points, o);
            r.drawLine(v, {render::rgb(0xc678dd, 0.8f), 1.25f});
            r.drawPoints(v, {render::rgb(0xc678dd), pal.pointOutline, 7.0f, 1.0f});
        }
    }
    m_adaptiveChords = m_uniformChords = 0;
    m_flatteningTolerance = 0.0;
    if (m_options.tessellation) {
        // Both methods at the same tolerance, for the counts; the chosen one drawn.
        const double tol = std::max(0.01f, m_options.tolerancePx) / (camera.zoom * r.view().pixelScale);
        m_flatteningTolerance = tol;
        const std::size_t c = *m_model.selection().curve;
        if (!m_tessellation || m_tessellation->curve != c || m_tessellation->revision != m_model.revision() ||
            m_tessellation->tolerance != tol) {
            TessellationMemo memo{c, m_model.revision(), tol, std::nullopt, std::nullopt};
            if (auto adaptive = core::flatten(*curve, tol)) memo.adaptive = std::move(adaptive->points);
            if (auto uniform = core::sampleCurve(*curve, uniformSteps(*curve, tol))) memo.uniform = std::move(uniform.value());
            m_tessellation = std::move(memo);
        }
        const auto& adaptive = m_tessellation->adaptive;
        const auto& uniform = m_tessellation->uniform;
        if (adaptive) m_adaptiveChords = adaptive->size() - 1;
        if (uniform) m_uniformChords = uniform->size() - 1;
        const std::optional<std::vector<core::Vec2>>& shown = m_options.uniform ? uniform : adaptive;
        if (shown) {
            const auto v = vertices(*shown, o);
            // 2 px over the curve, which the canvas draws faint meanwhile (drawsOverSelected):
            // the chords lie within the tolerance of it, and at 1.25 px they hid in its stroke.
            r.drawLine(v, {render::rgb(0x98c379), 2.0f});
            // Outlined in the dark of the point outlines, so they stand out on any curve colour.
            r.drawPoints(v, {pal.tessellationVertex, pal.pointOutline, 6.0f, 1.25f});
        }
    }
    if (m_options.construction) {
        const core::Construction c = core::constructionAt(*curve, parameter());
        for (std::size_t level = 0; level < c.levels.size(); ++level) {
            const auto v = vertices(c.levels[level], o);
            const render::Rgba colour = levelColour(level, c.levels.size());
            if (v.size() >= 2) r.drawLine(v, {colour, 2.0f});
            // Level 0 is the control points themselves, already drawn (and showing whether they
            // are selected): dots there would hide that.
            if (level > 0) r.drawPoints(v, {colour, pal.pointOutline, level + 1 == c.levels.size() ? 12.0f : 7.0f, 1.0f});
        }
    }
    // A preview is the curve as the drag will leave it, in the curve's own colour and width;
    // the canvas draws the curve as it is faint meanwhile (previewing()).
    const render::LineStyle previewStyle{pal.curveSelected, 2.5f, false};
    if (m_gizmo.preview()) {
        // The curve under the gizmo's map, before the edit is committed on release.
        const std::vector<model::ControlRef> controls = gizmoControls();
        std::optional<core::Curve> moved;
        if (controls.empty()) {
            if (auto whole = core::transformCurve(*curve, *m_gizmo.preview())) moved = std::move(whole.value());
        } else if (auto spec = model::transformControls(curve->spec(), controls, *m_gizmo.preview(),
                                                          1.0 / kTangentHandleScale)) {
            if (auto made = core::makeCurve(std::move(spec.value()))) moved = std::move(made.value());
        }
        if (moved) {
            if (auto line = core::flatten(*moved, tolerance)) r.drawLine(vertices(line->points, o), previewStyle);
        }
    }
    // A weight (Alt+drag on the canvas, or the panel's slider) or knots on the ruler being
    // dragged: the curve as the drag will leave it, before the edit is committed.
    if (const core::Curve* moved = draggedCurve(basisPanel)) {
        if (auto line = core::flatten(*moved, tolerance)) r.drawLine(vertices(line->points, o), previewStyle);
    }
    const auto weightPreview = this->weightPreview(basisPanel);
    // Each control ringed in its basis function's colour, and the panel's t on the curve.
    // Without the panel the colours key nothing, but a NURBS weight still shows in the ring's
    // size: then the points of weight other than 1 are ringed, in the control polygon's grey,
    // and the point whose weight is being dragged in its colour.
    const std::size_t n = curve->points().size();
    const bool nurbs = curve->type() == core::CurveType::Nurbs;
    std::vector<render::Vertex> rings;
    std::vector<render::Rgba8> colours;
    std::vector<float> diameters;
    for (std::size_t i = 0; i < curve->controlCount(); ++i) {
        const model::ControlRef ref = model::refOfCoreIndex(curve->spec(), i);
        const bool weighted = weightPreview && ref.kind == model::ControlKind::Point && ref.index == weightPreview->first;
        const bool unitWeight = !nurbs || ref.index >= curve->spec().weights.size() || curve->spec().weights[ref.index] == 1.0;
        if (!basisPanel && !weighted && unitWeight) continue;
        core::Vec2 at = curve->spec().points[ref.index];
        if (ref.kind == model::ControlKind::Tangent) at += kTangentHandleScale * curve->spec().tangents[ref.index];
        const float diameter = ringDiameter(curve->spec(), ref, weightPreview);
        rings.push_back(render::vertexAbout(at, o));
        colours.push_back(render::toRgba8(basisPanel || weighted ? basisColour(i, n) : render::withAlpha(pal.controlPolygon, 1.0f)));
        diameters.push_back(diameter);
    }
    if (!rings.empty()) {
        if (!m_rings) m_rings = std::make_unique<Rings>();
        m_rings->points.assign(rings);
        m_rings->colours.assign(colours);
        const render::Rgba white{1, 1, 1, 1};
        render::forEachRun(rings.size(), [&](std::size_t a, std::size_t b) { return diameters[a] == diameters[b]; },
                           [&](render::Range run) {
                               r.drawPoints(m_rings->points, run,
                                            {render::withAlpha(white, 0.0f), white, diameters[run.first], 2.5f},
                                            &m_rings->colours);
                           });
    }
    if (basisPanel) {
        // A hollow diamond: no control point is one, and a point under it still shows.
        const render::Vertex marker[] = {render::vertexAbout(curve->point(parameter()), o)};
        r.drawPoints(marker, {render::withAlpha(pal.pointHovered, 0.0f), pal.pointHovered, kMarkerDiameter, 2.0f,
                              render::PointShape::Diamond});
    }
}

}  // namespace curvedit::ui
