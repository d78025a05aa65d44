// Joint layout of composite Béziers and the drag plan that keeps aligned and mirrored joints.
#include "model/joints.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <deque>
#include <limits>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace curvedit::model {

using core::CurveSpec;
using core::JointMode;
using core::Vec2;

std::size_t bezierSegmentCount(const CurveSpec& spec) {
    if (spec.type != core::CurveType::Bezier || spec.degree < 1) return 0;
    const std::size_t d = static_cast<std::size_t>(spec.degree);
    const std::size_t n = spec.points.size();
    if (spec.closed) return (n >= d && n % d == 0) ? n / d : 0;
    return (n >= d + 1 && (n - 1) % d == 0) ? (n - 1) / d : 0;
}

std::size_t jointCount(const CurveSpec& spec) {
    const std::size_t m = bezierSegmentCount(spec);
    if (m == 0) return 0;
    return spec.closed ? m : m - 1;
}

std::size_t jointAnchor(const CurveSpec& spec, std::size_t j) {
    const std::size_t d = static_cast<std::size_t>(spec.degree);
    if (spec.closed && j + 1 == jointCount(spec)) return 0;
    return (j + 1) * d;
}

std::optional<BezierJoint> bezierJoint(const CurveSpec& spec, std::size_t j) {
    if (j >= jointCount(spec) || spec.degree < 2) return std::nullopt;
    const std::size_t n = spec.points.size();
    const std::size_t a = jointAnchor(spec, j);
    // Indices wrap only at a closed curve's seam; open inner joints never reach the ends.
    BezierJoint joint{a, (a + n - 1) % n, (a + 1) % n};
    if (joint.in == joint.out) return std::nullopt;
    return joint;
}

JointMode jointMode(const CurveSpec& spec, std::size_t j) {
    return j < spec.joints.size() ? spec.joints[j] : JointMode::Free;
}

bool isAnchor(const CurveSpec& spec, std::size_t i) {
    return spec.degree >= 1 && i % static_cast<std::size_t>(spec.degree) == 0;
}

double jointModeMiss(const CurveSpec& spec, std::size_t j) {
    const JointMode mode = jointMode(spec, j);
    const auto joint = bezierJoint(spec, j);
    if (mode == JointMode::Free || !joint || joint->anchor >= spec.points.size()) return 0.0;
    const Vec2 a = spec.points[joint->anchor], in = spec.points[joint->in], out = spec.points[joint->out];
    if (mode == JointMode::Mirrored) return glm::length(out - (2.0 * a - in));
    const Vec2 forward = a - in, after = out - a;
    const double lf = glm::length(forward), la = glm::length(after);
    if (!(lf > 0.0) || !(la > 0.0)) return 0.0;
    // The distance from the ray a + s forward, s >= 0: across it, or to a itself when behind.
    const double along = glm::dot(after, forward) / lf;
    return along >= 0.0 ? std::abs(core::cross(forward, after)) / lf : la;
}

std::string jointModeWarning(const Document& doc) {
    std::string first;
    std::size_t count = 0;
    for (const CurveEntry& entry : doc.curves) {
        if (entry.spec.type != core::CurveType::Bezier) continue;
        const double extent = controlExtent(entry.spec);
        for (std::size_t j = 0; j < jointCount(entry.spec); ++j) {
            if (jointModeHolds(entry.spec, j, extent)) continue;
            if (count++ == 0) {
                char miss[32];
                std::snprintf(miss, sizeof miss, "%.4g", jointModeMiss(entry.spec, j));
                first = "\"" + entry.name + "\" joint " + std::to_string(j + 1) + " misses its mode (" +
                        core::toString(jointMode(entry.spec, j)) + ") by " + miss + " units";
            }
        }
    }
    if (count == 0) return {};
    if (count > 1) first += " (and " + std::to_string(count - 1) + (count == 2 ? " more joint)" : " more joints)");
    return first + ": a drag of a handle, or choosing the mode again, makes it hold";
}

double controlExtent(const CurveSpec& spec) {
    double extent = 1.0;
    for (const Vec2 p : spec.points) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
    return extent;
}

bool jointModeHolds(const CurveSpec& spec, std::size_t j, double extent) {
    return jointModeMiss(spec, j) <= 1e-9 * extent;
}

bool jointModeHolds(const CurveSpec& spec, std::size_t j) { return jointModeHolds(spec, j, controlExtent(spec)); }

namespace {

/// The joint whose anchor is point a, if any.
std::optional<std::size_t> jointOfAnchor(const CurveSpec& spec, std::size_t a) {
    const std::size_t count = jointCount(spec);
    if (count == 0 || !isAnchor(spec, a)) return std::nullopt;
    if (a == 0) return spec.closed ? std::optional<std::size_t>(count - 1) : std::nullopt;
    const std::size_t j = a / static_cast<std::size_t>(spec.degree) - 1;
    return j < count ? std::optional<std::size_t>(j) : std::nullopt;
}

/// The joints a Bézier handle belongs to (0, 1, or 2 of them on quadratics): those of the
/// anchors next to it. O(1), so that planning a drag does not grow with the curve.
std::vector<std::size_t> jointsOfHandle(const CurveSpec& spec, std::size_t handle) {
    std::vector<std::size_t> result;
    const std::size_t n = spec.points.size();
    std::vector<std::size_t> anchors;  // the neighbours; an open curve does not wrap
    if (handle > 0) anchors.push_back(handle - 1);
    else if (spec.closed) anchors.push_back(n - 1);
    if (handle + 1 < n) anchors.push_back(handle + 1);
    else if (spec.closed) anchors.push_back(0);
    for (std::size_t a : anchors) {
        auto j = jointOfAnchor(spec, a);
        if (!j) continue;
        auto joint = bezierJoint(spec, *j);
        if (joint && (joint->in == handle || joint->out == handle) &&
            std::find(result.begin(), result.end(), *j) == result.end())
            result.push_back(*j);
    }
    return result;
}

/// Builds the steps; remembers which controls already move (a map: plans stay O(grabbed)).
class Planner {
public:
    Planner(const CurveSpec& spec, DragPlan& plan) : m_spec(spec), m_plan(plan) {}

    void translate(std::size_t control) {
        if (moves(control)) return;
        m_stepOf[control] = m_plan.steps.size();
        m_plan.steps.push_back({control, DragPlan::Rule::Translate, 0, 0, -1, 0.0});
    }
    bool moves(std::size_t control) const { return m_stepOf.count(control) != 0; }

    using Rule = std::tuple<std::size_t, std::size_t, std::size_t>;  // joint, leader, follower

    /// At each seed's joint the follower obeys the mode relative to the leader; then, on
    /// quadratics, each follower's other joint is satisfied in turn. Breadth first over all
    /// seeds together, so the joints next to what was grabbed are served before any chain
    /// comes round a closed loop to them; each control moves by one rule only.
    void follow(const std::vector<Rule>& seeds) {
        std::deque<Rule> queue(seeds.begin(), seeds.end());
        while (!queue.empty()) {
            auto [joint, lead, fol] = queue.front();
            queue.pop_front();
            const JointMode mode = jointMode(m_spec, joint);
            if (mode == JointMode::Free || moves(fol)) continue;
            const std::size_t a = jointAnchor(m_spec, joint);
            if (moves(a)) continue;  // a moving anchor carries its handles instead
            DragPlan::Step step;
            step.control = fol;
            step.anchor = a;
            step.leader = lead;
            const auto leadStep = m_stepOf.find(lead);
            step.leaderStep = leadStep == m_stepOf.end() ? -1 : static_cast<std::ptrdiff_t>(leadStep->second);
            step.rule = mode == JointMode::Mirrored ? DragPlan::Rule::Mirror : DragPlan::Rule::Align;
            step.length = glm::length(m_spec.points[fol] - m_spec.points[a]);
            m_stepOf[fol] = m_plan.steps.size();
            m_plan.steps.push_back(step);
            for (std::size_t next : jointsOfHandle(m_spec, fol)) {
                if (next == joint) continue;
                auto nj = bezierJoint(m_spec, next);
                queue.emplace_back(next, fol, nj->in == fol ? nj->out : nj->in);
            }
        }
    }

private:
    const CurveSpec& m_spec;
    DragPlan& m_plan;
    std::unordered_map<std::size_t, std::size_t> m_stepOf;  // control -> its step
};

}  // namespace

DragPlan planDrag(const CurveSpec& spec, const std::vector<ControlRef>& grabbed) {
    DragPlan plan;
    Planner planner(spec, plan);
    const std::size_t n = spec.points.size();
    const bool hermite = spec.type == core::CurveType::Hermite;
    const bool bezier = bezierSegmentCount(spec) > 0 && spec.degree >= 2;

    // Points in grab order (a carried handle right after the anchor carrying it), with the
    // rank of the grab that brought each in.
    std::unordered_map<std::size_t, std::size_t> rank;
    std::vector<std::size_t> order;
    auto grab = [&](std::size_t point, std::size_t r) {
        if (point < n && rank.emplace(point, r).second) order.push_back(point);
    };
    for (std::size_t r = 0; r < grabbed.size(); ++r) {
        const ControlRef ref = grabbed[r];
        if (!isValid(spec, ref) || ref.kind == ControlKind::Tangent) continue;
        grab(ref.index, r);
        if (bezier && isAnchor(spec, ref.index)) {
            if (ref.index > 0 || spec.closed) grab((ref.index + n - 1) % n, r);
            if (ref.index + 1 < n || spec.closed) grab((ref.index + 1) % n, r);
        }
    }
    auto ranked = [&](std::size_t point) { return rank.find(point) != rank.end(); };

    if (!bezier) {
        for (std::size_t i : order) planner.translate(i);
        if (hermite)
            for (const ControlRef& ref : grabbed)
                if (ref.kind == ControlKind::Tangent && isValid(spec, ref) && !ranked(ref.index))
                    planner.translate(n + ref.index);
        return plan;
    }

    // Both handles of a joint grabbed without its anchor: the later one follows the earlier.
    std::unordered_set<std::size_t> demoted;
    for (std::size_t i : order) {
        if (isAnchor(spec, i)) continue;
        for (std::size_t j : jointsOfHandle(spec, i)) {
            auto joint = bezierJoint(spec, j);
            if (jointMode(spec, j) == JointMode::Free || ranked(joint->anchor)) continue;
            if (ranked(joint->in) && ranked(joint->out))
                demoted.insert(rank[joint->in] <= rank[joint->out] ? joint->out : joint->in);
        }
    }
    for (std::size_t i : order)
        if (!demoted.count(i)) planner.translate(i);
    // Then each moving handle turns the other handle of its joints.
    std::vector<Planner::Rule> seeds;
    for (std::size_t i : order) {
        if (demoted.count(i) || isAnchor(spec, i)) continue;
        for (std::size_t j : jointsOfHandle(spec, i)) {
            auto joint = bezierJoint(spec, j);
            seeds.emplace_back(j, i, joint->in == i ? joint->out : joint->in);
        }
    }
    planner.follow(seeds);
    return plan;
}

DragPlan planJointEnforcement(const CurveSpec& spec, std::size_t j) {
    DragPlan plan;
    auto joint = bezierJoint(spec, j);
    if (!joint) return plan;
    Planner planner(spec, plan);
    const bool inIsZero = spec.points[joint->in] == spec.points[joint->anchor];
    const std::size_t leader = inIsZero ? joint->out : joint->in;
    planner.follow({{j, leader, inIsZero ? joint->in : joint->out}});
    return plan;
}

std::vector<Vec2> startValues(const DragPlan& plan, const CurveSpec& spec) {
    std::vector<Vec2> values;
    values.reserve(plan.steps.size());
    const std::size_t n = spec.points.size();
    for (const DragPlan::Step& step : plan.steps)
        values.push_back(step.control < n ? spec.points[step.control]
                                          : spec.tangents[step.control - n]);
    return values;
}

namespace {

// The plan's values in step order: Translate steps from moved(i, step), followers by their rule.
template <class Moved>
std::vector<Vec2> planValues(const DragPlan& plan, const std::vector<Vec2>& start, const CurveSpec& spec,
                             Moved moved) {
    std::vector<Vec2> values;
    values.reserve(plan.steps.size());
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const DragPlan::Step& step = plan.steps[i];
        if (step.rule == DragPlan::Rule::Translate) {
            values.push_back(moved(i, step));
            continue;
        }
        // Anchors of following handles never move (a moving anchor carries its handles).
        const Vec2 a = spec.points[step.anchor];
        const Vec2 lead = step.leaderStep >= 0 ? values[static_cast<std::size_t>(step.leaderStep)]
                                               : spec.points[step.leader];
        if (step.rule == DragPlan::Rule::Mirror) {
            values.push_back(2.0 * a - lead);
            continue;
        }
        const Vec2 dir = lead - a;
        const double len = glm::length(dir);
        // A leader on its anchor has no direction: the follower keeps its place.
        values.push_back(len > 0.0 ? a - dir * (step.length / len) : start[i]);
    }
    return values;
}

}  // namespace

std::vector<Vec2> dragValues(const DragPlan& plan, const std::vector<Vec2>& start,
                             const CurveSpec& spec, Vec2 offset, double tangentScale) {
    const std::size_t n = spec.points.size();
    return planValues(plan, start, spec, [&](std::size_t i, const DragPlan::Step& step) {
        return start[i] + (step.control < n ? offset : offset * tangentScale);
    });
}

std::vector<Vec2> mappedValues(const DragPlan& plan, const std::vector<Vec2>& start, const CurveSpec& spec,
                               const core::Affine2& map, double tangentScale) {
    const std::size_t n = spec.points.size();
    return planValues(plan, start, spec, [&](std::size_t i, const DragPlan::Step& step) {
        if (step.control < n) return map.apply(start[i]);
        // A tangent moved without its point: its handle, drawn at p + m / tangentScale, goes
        // through the map and the point stays.
        const Vec2 p = spec.points[step.control - n];
        return (map.apply(p + start[i] / tangentScale) - p) * tangentScale;
    });
}

}  // namespace curvedit::model
