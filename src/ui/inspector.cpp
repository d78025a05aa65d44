// The inspector's widgets. Numbers are edited in place and committed when the field is left or
// Enter is pressed, so that typing "12.5" is one undo step and not four; each field shows 7
// digits and edits the exact value (number_field.h).
#include "ui/inspector.h"

#include "core/number_format.h"
#include "model/curve_edits.h"
#include "model/joints.h"
#include "ui/canvas_painter.h"
#include "ui/menus.h"
#include "ui/number_field.h"
#include "ui/text_field.h"
#include "ui/tooltip.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace curvedit::ui {

namespace {

// Amber: something about the curve that is legal but probably not meant (a joint off its mode,
// points that do nothing).
const ImVec4 kWarningColour(1.0f, 0.7f, 0.3f, 1.0f);


using core::CurveType;

// More curves than this scroll in a list of their own.
constexpr std::size_t kListedCurves = 10;

constexpr CurveType kTypes[] = {CurveType::Polyline, CurveType::Hermite, CurveType::Bezier,
                                CurveType::CatmullRom, CurveType::BSpline, CurveType::Nurbs};

// An editable double: returns true when the edit is finished with a new value.
bool numberField(const char* label, double& value, ItemLocator& locator) {
    ImGui::SetNextItemWidth(-FLT_MIN);
    const bool changed = exactNumberField(label, value);
    locator.recordLastItem(std::string("Inspector/") + label);
    return changed;
}

bool vec2Field(const char* label, core::Vec2& value, ItemLocator& locator) {
    bool changed = false;
    ImGui::PushID(label);
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label);
    ImGui::SameLine(90);
    const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
    const char* names[2] = {"x", "y"};
    for (int k = 0; k < 2; ++k) {
        if (k > 0) ImGui::SameLine();
        ImGui::SetNextItemWidth(w);
        double v = value[k];
        const bool typed = exactNumberField(k == 0 ? "##x" : "##y", v);
        locator.recordLastItem(std::string("Inspector/") + label + "/" + names[k]);
        if (typed) {
            value[k] = v;
            changed = true;
        }
    }
    ImGui::PopID();
    return changed;
}

// "0 to 6", "1, 2, 3 or 6": the degrees a curve's points take (fittingDegrees up to
// kMostListed + 1), listed up to kMostListed, "and more" when one above it fits too.
constexpr int kMostListed = 12;
std::string degreesText(std::vector<int> degrees) {
    const bool beyond = !degrees.empty() && degrees.back() > kMostListed;
    if (beyond) degrees.pop_back();
    if (degrees.empty()) return beyond ? "above " + std::to_string(kMostListed) : "none";
    const bool run = degrees.back() - degrees.front() + 1 == static_cast<int>(degrees.size());
    const std::string more = beyond ? " and more" : "";
    if (run && degrees.size() > 2) return std::to_string(degrees.front()) + " to " + std::to_string(degrees.back()) + more;
    std::string out;
    for (std::size_t i = 0; i < degrees.size(); ++i) {
        if (i > 0) out += i + 1 == degrees.size() && more.empty() ? " or " : ", ";
        out += std::to_string(degrees[i]);
    }
    return out + more;
}

void labelColumn(const char* label) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label);
    ImGui::SameLine(90);
    ImGui::SetNextItemWidth(-FLT_MIN);
}

// pointed: the control a row under the mouse names (a joint's anchor), if any.
std::optional<InspectorEdit> curveSection(std::size_t index, const model::CurveEntry& entry,
                                          const core::Curve* curve, ItemLocator& locator,
                                          std::optional<model::ControlRef>& pointed) {
    std::optional<InspectorEdit> edit;
    const core::CurveSpec& spec = entry.spec;
    auto make = [&](InspectorEdit::Kind kind) {
        InspectorEdit e;
        e.kind = kind;
        e.curve = index;
        return e;
    };

    std::string name = entry.name;
    labelColumn("Name");
    if (textField("##name", name)) {
        // An empty name too: the model refuses it with its reason, and the old name stays.
        edit = make(InspectorEdit::Kind::Rename);
        edit->text = name;
    }
    locator.recordLastItem("Inspector/Name");

    labelColumn("Type");
    if (ImGui::BeginCombo("##type", typeLabel(spec.type))) {
        for (CurveType t : kTypes) {
            if (ImGui::Selectable(typeLabel(t), t == spec.type) && t != spec.type) {
                edit = make(InspectorEdit::Kind::SetType);
                edit->integer = static_cast<int>(t);
            }
            if (t != spec.type && ImGui::IsItemHovered()) tooltip("%s", kTypeKeepsPointsTip);
            locator.recordLastItem(std::string("Inspector/Type/") + typeLabel(t));
        }
        ImGui::EndCombo();
    }
    locator.recordLastItem("Inspector/Type");

    const bool hasDegree = spec.type == CurveType::Bezier || spec.type == CurveType::BSpline ||
                           spec.type == CurveType::Nurbs;
    if (hasDegree) {
        labelColumn("Degree");
        int degree = spec.degree, step = 0;
        // Below the lowest too: the model refuses it with a reason, where the button would do nothing.
        if (integerField("##degree", degree, &step) && degree != spec.degree) {
            // A Bézier's points take only some degrees (d m + 1 of them): + and - go on to the
            // next that they take, where there is one (typed degrees are taken as typed).
            if (step != 0 && spec.type == CurveType::Bezier && !model::degreeFits(spec, degree)) {
                // Ascending: the first above, or the last below, the degree it has.
                for (int d : model::fittingDegrees(spec, static_cast<int>(spec.points.size()))) {
                    if (step > 0 && d > spec.degree) {
                        degree = d;
                        break;
                    }
                    if (step < 0 && d < spec.degree) degree = d;
                }
            }
            edit = make(InspectorEdit::Kind::SetDegree);
            edit->integer = degree;
        }
        locator.recordLastItem("Inspector/Degree");
        // The lecture counts B-splines by their order k as often as by degree.
        // And which degrees these points take, so that + and - need no trial.
        if (ImGui::IsItemHovered()) {
            const std::string fits = degreesText(model::fittingDegrees(spec, kMostListed + 1));
            const bool bezier = spec.type == CurveType::Bezier;
            if (bezier)
                tooltip("degree p = %d: each segment weighs its %d points by the Bernstein polynomials of degree %d\n"
                        "These %zu points take degree %s (+ and - step to the next of them); %s.",
                        spec.degree, spec.degree + 1, spec.degree, spec.points.size(), fits.c_str(), kElevateDegreeHint);
            else
                tooltip("degree p = %d: pieces of degree %d, order k = p + 1 = %d (the Cox-de Boor recurrence's k)\n"
                        "These %zu points take degree %s.",
                        spec.degree, spec.degree, spec.degree + 1, spec.points.size(), fits.c_str());
        }
    }

    bool closed = spec.closed;
    if (ImGui::Checkbox("Closed", &closed)) {
        edit = make(InspectorEdit::Kind::SetClosed);
        edit->integer = closed ? 1 : 0;
    }
    locator.recordLastItem("Inspector/Closed");

    if (spec.type == CurveType::CatmullRom && !spec.closed) {
        labelColumn("Ends");
        const char* ends[] = {"zero tangent", "extrapolate"};
        int current = spec.endTangents == core::EndTangents::Zero ? 0 : 1;
        if (ImGui::Combo("##ends", &current, ends, 2)) {
            edit = make(InspectorEdit::Kind::SetEndTangents);
            edit->integer = static_cast<int>(current == 0 ? core::EndTangents::Zero : core::EndTangents::Extrapolate);
        }
        locator.recordLastItem("Inspector/Ends");
        if (ImGui::IsItemHovered())
            tooltip("The tangent at each end point, where (p[k+1] - p[k-1]) / 2 has no neighbour:\n"
                              "zero tangent, or extrapolate from the phantom point 2 p0 - p1 (end: 2 pn - pn-1),\n"
                              "which makes the end tangent p1 - p0. With the control polygon shown, the canvas\n"
                              "draws the phantom points as faint hollow rings beyond the ends.");
    }

    if (spec.type == CurveType::Bezier) {
        const std::size_t joints = model::jointCount(spec);
        const double extent = model::controlExtent(spec);  // once per frame, not once per joint
        // The lecture's names beside the document's: what each mode keeps at the joint.
        const char* modes[] = {"free (C0)", "aligned (G1)", "mirrored (C1)"};
        for (std::size_t j = 0; j < joints; ++j) {
            char label[32];
            std::snprintf(label, sizeof label, "Joint %zu", j + 1);
            labelColumn(label);
            int mode = static_cast<int>(model::jointMode(spec, j));
            ImGui::PushID(static_cast<int>(j));
            if (ImGui::Combo("##joint", &mode, modes, 3)) {
                edit = make(InspectorEdit::Kind::SetJointMode);
                edit->index = j;
                edit->integer = mode;
            }
            ImGui::PopID();
            locator.recordLastItem(std::string("Inspector/") + label);
            // Which joint this is: its anchor is marked on the canvas, and named here.
            if (ImGui::IsItemHovered()) {
                const std::size_t anchor = model::jointAnchor(spec, j);
                pointed = model::pointRef(anchor);
                if (const auto joint = model::bezierJoint(spec, j))
                    tooltip("the joint at P%zu (marked on the canvas), between its handles P%zu and P%zu",
                                      anchor, joint->in, joint->out);
            }
            if (!model::jointModeHolds(spec, j, extent)) {
                // As loaded from a file: kept, and said (jointModeWarning) until a drag or a
                // choice of the mode makes it hold.
                ImGui::SetCursorPosX(90);
                ImGui::TextColored(kWarningColour, "not held: off by %s",
                                   core::formatReadable(model::jointModeMiss(spec, j)).c_str());
                locator.recordLastItem(std::string("Inspector/") + label + " not held");
            }
        }
    }

    if ((spec.type == CurveType::BSpline || spec.type == CurveType::Nurbs) && curve) {
        labelColumn("Knots");
        const char* kinds[] = {"clamped", "uniform", "explicit"};
        int kind = static_cast<int>(spec.knotKind);
        if (ImGui::Combo("##knotkind", &kind, kinds, 3) && kind != static_cast<int>(spec.knotKind)) {
            edit = make(InspectorEdit::Kind::SetKnotKind);
            edit->integer = kind;
        }
        locator.recordLastItem("Inspector/Knots");
        const bool knotsOpen = ImGui::TreeNode("Knot values");
        locator.recordLastItem("Inspector/Knot values");
        if (knotsOpen) {
            // Editing any knot makes the vector explicit; the model refuses invalid vectors
            // (decreasing, multiplicity above the order) with a message.
            std::vector<double> knots = curve->knots();
            // In the label column of the rows above, not indented: "knots[10]" fills it.
            const float indent = ImGui::GetStyle().IndentSpacing;
            ImGui::Unindent(indent);
            for (std::size_t i = 0; i < knots.size(); ++i) {
                // Named as the file and the model's messages name them ("knots[5] = 0.5 < ...").
                char label[32];
                std::snprintf(label, sizeof label, "knots[%zu]", i);
                labelColumn(label);
                char id[32];
                std::snprintf(id, sizeof id, "##knot%zu", i);
                double v = knots[i];
                if (numberField(id, v, locator)) {
                    knots[i] = v;
                    edit = make(InspectorEdit::Kind::SetKnots);
                    edit->values = knots;
                }
            }
            ImGui::Indent(indent);
            ImGui::TreePop();
        }
    }
    const std::size_t points = spec.points.size(), segments = curve ? curve->segmentCount() : 0u;
    ImGui::TextDisabled("%s, %s", core::counted(points, "point").c_str(), core::counted(segments, "segment").c_str());
    // Knots typed by hand can leave points that do nothing when dragged: say which, and why.
    if (curve) {
        if (const std::string idle = core::describeIdleControls(*curve); !idle.empty()) {
            ImGui::PushTextWrapPos(0.0f);
            ImGui::TextColored(kWarningColour, "%s.", idle.c_str());
            ImGui::PopTextWrapPos();
            locator.recordLastItem("Inspector/Idle controls");
        }
    }
    return edit;
}

// Several points selected: the centre of their bounding box, typed to move them all (as a drag
// of them would, handles following their anchors), and the box's size.
std::optional<InspectorEdit> groupSection(std::size_t curveIndex, const core::CurveSpec& spec,
                                          const model::Selection& selection, ItemLocator& locator) {
    std::optional<InspectorEdit> edit;
    ImGui::Text("%s selected", core::counted(selection.controls.size(), "control").c_str());
    core::Vec2 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const model::ControlRef& ref : selection.controls) {
        if (ref.kind != model::ControlKind::Point || !model::isValid(spec, ref)) continue;
        lo = glm::min(lo, spec.points[ref.index]);
        hi = glm::max(hi, spec.points[ref.index]);
    }
    if (!(lo.x <= hi.x)) return edit;  // no point among them (tangent handles only)
    const core::Vec2 centre = 0.5 * (lo + hi);
    core::Vec2 typed = centre;
    if (vec2Field("Centre", typed, locator)) {
        edit = InspectorEdit{InspectorEdit::Kind::MoveSelection, curveIndex, 0, 0, {}, typed - centre, {}, {}};
    }
    const core::Vec2 size = hi - lo;
    ImGui::TextDisabled("centre of their bounding box, %s x %s", core::formatReadable(size.x).c_str(),
                        core::formatReadable(size.y).c_str());
    return edit;
}

std::optional<InspectorEdit> controlSection(std::size_t curveIndex, const core::CurveSpec& spec,
                                            const model::Selection& selection,
                                            const std::optional<std::pair<std::size_t, double>>& weightPreview,
                                            ItemLocator& locator) {
    std::optional<InspectorEdit> edit;
    if (selection.controls.size() > 1) return groupSection(curveIndex, spec, selection, locator);
    if (selection.controls.size() != 1) return edit;
    model::ControlRef ref = selection.controls.front();
    if (!model::isValid(spec, ref)) return edit;
    const std::size_t i = ref.index;
    if (ref.kind == model::ControlKind::Point) {
        ImGui::Text("Point %zu", i);
        core::Vec2 p = spec.points[i];
        if (vec2Field("Position", p, locator)) {
            edit = InspectorEdit{InspectorEdit::Kind::SetControl, curveIndex, i, 0, ref, p, {}, {}};
        }
    } else {
        ImGui::Text("Tangent of point %zu", i);
    }
    if (spec.type == CurveType::Hermite && i < spec.tangents.size()) {
        core::Vec2 m = spec.tangents[i];
        if (vec2Field("Tangent", m, locator)) {
            edit = InspectorEdit{InspectorEdit::Kind::SetControl, curveIndex, i, 0, model::tangentRef(i), m, {}, {}};
        }
        // The canvas's handle is a third as long: without this the two look inconsistent.
        static_assert(kTangentHandleScale == 1.0 / 3.0, "the hint below says m/3");
        ImGui::TextDisabled("its handle: P + m/3, the Bezier control");
    }
    if (spec.type == CurveType::Nurbs && i < spec.weights.size()) {
        labelColumn("Weight");
        double w = weightPreview && weightPreview->first == i ? weightPreview->second : spec.weights[i];
        if (numberField("##weight", w, locator)) {
            edit = InspectorEdit{InspectorEdit::Kind::SetWeight, curveIndex, i, 0, ref, {}, {w}, {}};
        }
    }
    if (spec.type == CurveType::Bezier) {
        ImGui::TextDisabled(model::isAnchor(spec, i) ? "anchor (on the curve)" : "handle");
    }
    return edit;
}

}  // namespace

InspectorResult drawInspector(const InspectorInput& input, ItemLocator& locator) {
    InspectorResult out;
    std::optional<InspectorEdit>& edit = out.edit;
    if (!input.doc || !input.selection) return out;
    const model::Document& doc = *input.doc;
    const model::Selection& selection = *input.selection;

    if (ImGui::CollapsingHeader("Curves", ImGuiTreeNodeFlags_DefaultOpen)) {
        // Many curves scroll in a list of their own, kept on the selected one, so that the
        // selected curve's fields stay in view (with 300 curves they came after 300 rows).
        const bool scrolls = doc.curves.size() > kListedCurves;
        // The selected curve the list was last kept on, in the window's ImGui storage: it
        // scrolls to a newly selected one only, so that the wheel can move it away.
        ImGuiStorage* storage = ImGui::GetStateStorage();
        const ImGuiID keptOn = ImGui::GetID("curve list kept on");
        const int shown = storage->GetInt(keptOn, -1);
        const int selected = selection.curve ? static_cast<int>(*selection.curve) : -1;
        storage->SetInt(keptOn, selected);
        if (scrolls) {
            const float rows = static_cast<float>(kListedCurves) + 0.5f;  // half a row shows there is more
            ImGui::BeginChild("curve list", ImVec2(0.0f, rows * ImGui::GetTextLineHeightWithSpacing()), false);
        }
        for (std::size_t i = 0; i < doc.curves.size(); ++i) {
            ImGui::PushID(static_cast<int>(i));
            std::string label = doc.curves[i].name + "  (" + typeLabel(doc.curves[i].spec.type) + ")";
            if (ImGui::Selectable(label.c_str(), selection.curve == i)) {
                edit = InspectorEdit{InspectorEdit::Kind::SelectCurve, i, 0, 0, {}, {}, {}, {}};
            }
            if (scrolls && selection.curve == i && selected != shown) ImGui::SetScrollHereY(0.5f);
            // Only where it can be clicked: a row scrolled out of the list is not there.
            if (ImGui::IsItemVisible()) locator.recordLastItem("Inspector/Curves/" + doc.curves[i].name);
            ImGui::PopID();
        }
        if (scrolls) ImGui::EndChild();
        if (doc.curves.empty()) {
            // Wrapped: the inspector is narrower than the line.
            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
            ImGui::TextWrapped("No curves. File > Open... or Ctrl+click to draw.");
            ImGui::PopStyleColor();
        }
    }
    if (!selection.curve || *selection.curve >= doc.curves.size()) return out;
    const std::size_t c = *selection.curve;
    const core::Curve* curve = c < input.curves.size() ? input.curves[c] : nullptr;
    if (ImGui::CollapsingHeader("Curve", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (auto e = curveSection(c, doc.curves[c], curve, locator, out.pointed)) edit = e;
    }
    if (!selection.controls.empty() && ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (auto e = controlSection(c, doc.curves[c].spec, selection, input.weightPreview, locator)) edit = e;
    }
    return out;
}

}  // namespace curvedit::ui
