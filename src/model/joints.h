// Composite Bézier joints (which points are anchors, which are handles) and the rules that keep
// an aligned or mirrored joint so while some of its controls move: the plan of a drag.
#pragma once
#include "core/curve_spec.h"
#include "core/transform.h"
#include "model/document.h"
#include "model/selection.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace curvedit::model {

/// An inner joint of a composite Bézier of degree >= 2: point indices of its anchor and of the
/// handles before (in) and after (out) it.
struct BezierJoint {
    std::size_t anchor = 0;
    std::size_t in = 0;
    std::size_t out = 0;
};

/// Number of segments of a Bézier spec whose point count fits its degree (else 0):
/// open d*m+1 points, closed d*m points.
std::size_t bezierSegmentCount(const core::CurveSpec& spec);
/// Number of joint modes a Bézier spec takes (spec.joints.size() when not empty):
/// open m-1 inner joints, closed m (the last one is the seam at points[0]).
std::size_t jointCount(const core::CurveSpec& spec);
/// The anchor of joint j (j < jointCount): (j+1)*d, except a closed curve's last joint: 0.
std::size_t jointAnchor(const core::CurveSpec& spec, std::size_t j);
/// Joint j with its handles; none when the degree is 1 (no handles) or the handles coincide
/// (a closed quadratic of one segment).
std::optional<BezierJoint> bezierJoint(const core::CurveSpec& spec, std::size_t j);
/// The mode of joint j; an empty joints list means every joint is Free.
core::JointMode jointMode(const core::CurveSpec& spec, std::size_t j);
/// Whether point i of a Bézier spec is an anchor (a segment end), not a handle.
bool isAnchor(const core::CurveSpec& spec, std::size_t i);

/// How far joint j's handles are from what its mode asks, in document units: mirrored, the
/// distance of the handle after the anchor from the mirror image of the one before; aligned,
/// its distance from the ray that continues the one before through the anchor. 0 for free
/// joints, for handles of zero length (they set no direction) and where the mode holds. A
/// document can say "mirrored" of handles that are not (written by hand, or by another tool):
/// the editor keeps them as they are and says so (jointModeWarning); the next drag of one of
/// them, or choosing the mode again, makes the joint obey.
double jointModeMiss(const core::CurveSpec& spec, std::size_t j);
/// Whether joint j's mode holds up to rounding: jointModeMiss at most 1e-9 of `extent`, the
/// curve's largest |coordinate| (controlExtent; at least 1). The second form computes it.
bool jointModeHolds(const core::CurveSpec& spec, std::size_t j, double extent);
bool jointModeHolds(const core::CurveSpec& spec, std::size_t j);
/// max(1, the largest |coordinate| of spec's points).
double controlExtent(const core::CurveSpec& spec);
/// One line about the joints of `doc` whose handles do not obey their mode, naming the first
/// (curve, joint as the inspector numbers it from 1, mode, miss) and counting the rest, with what
/// restores them; empty when every joint holds.
std::string jointModeWarning(const Document& doc);

/// How a drag moves the controls of one curve, decided once when it starts.
///  - Grabbed controls translate by the drag offset.
///  - A Bézier anchor carries its handles (translating a joint keeps any constraint).
///  - A Hermite tangent whose point is grabbed too stays as it is: the tangent handle is drawn
///    relative to its point and so follows it.
///  - At an aligned or mirrored joint whose anchor stays, moving one handle turns the other:
///    mirrored puts it opposite at the same distance, aligned opposite keeping its own length.
///    If both handles are grabbed, the one grabbed first leads. On quadratic curves a handle is
///    shared by two joints, so the rule propagates along the curve until a free joint, an end,
///    or a control that moves already (grabbed, or reached the other way round a closed loop:
///    that one joint then cannot hold too).
struct DragPlan {
    enum class Rule { Translate, Mirror, Align };
    struct Step {
        std::size_t control = 0;     ///< core control index (points, then Hermite tangents)
        Rule rule = Rule::Translate;
        std::size_t anchor = 0;      ///< Mirror/Align: point index of the joint's anchor
        std::size_t leader = 0;      ///< Mirror/Align: point index of the other handle
        std::ptrdiff_t leaderStep = -1;  ///< the step that moves the leader, -1: it stays
        double length = 0.0;         ///< Align: the length this handle keeps
    };
    std::vector<Step> steps;  ///< in dependency order: a leader comes before what follows it
};

/// The plan for dragging `grabbed` (valid refs of spec, in the order they were grabbed).
DragPlan planDrag(const core::CurveSpec& spec, const std::vector<ControlRef>& grabbed);
/// The plan that makes joint j of spec obey its mode without moving anything else needlessly:
/// the handle before the joint leads (the one after it if the first has zero length).
DragPlan planJointEnforcement(const core::CurveSpec& spec, std::size_t j);
/// Values of the plan's controls in spec (core indices: points, then Hermite tangents).
std::vector<core::Vec2> startValues(const DragPlan& plan, const core::CurveSpec& spec);
/// New values of the plan's controls, in step order, for a total offset from `start` (the
/// values the plan's controls had when it was made). `spec` supplies the controls the plan does
/// not move, so it may already hold earlier results of this plan. A translated Hermite tangent
/// changes by offset * tangentScale (a UI drawing the handle at p + m/3 passes 3).
std::vector<core::Vec2> dragValues(const DragPlan& plan, const std::vector<core::Vec2>& start,
                                   const core::CurveSpec& spec, core::Vec2 offset,
                                   double tangentScale = 1.0);

/// The same when the grabbed controls go through an affine map instead of a translation (the
/// gizmo on a selection of points): grabbed points and the handles their anchors carry through
/// `map`; a tangent grabbed without its point keeps the point and sends its handle (drawn at
/// p + m / tangentScale) through `map`; followers by their joint's rule, as in a drag.
std::vector<core::Vec2> mappedValues(const DragPlan& plan, const std::vector<core::Vec2>& start,
                                     const core::CurveSpec& spec, const core::Affine2& map,
                                     double tangentScale = 1.0);

}  // namespace curvedit::model
