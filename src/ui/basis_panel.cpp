// The basis panel: graphs from core::plotBasisFunctions drawn by render::Renderer into a
// TextureTarget that ImGui shows as an image; the marker t is dragged on that image.
#include "ui/basis_panel.h"

#include "core/basis_plot.h"
#include "core/number_format.h"
#include "render/gl_objects.h"
#include "render/renderer.h"
#include "render/texture_target.h"
#include "ui/basis_panel_gpu.h"
#include "ui/basis_plot_support.h"
#include "ui/keys.h"
#include "ui/knot_labels.h"
#include "ui/number_field.h"
#include "ui/tooltip.h"

#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID: Escape lets go of a drag in hand

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace curvedit::ui {

namespace {

// The label of the basis values' sum, which affine invariance needs to be 1, and its width
// with a value.
constexpr const char* kSumPrefix = "partition of unity";
float sumLineWidth() { return ImGui::CalcTextSize(kSumPrefix).x + ImGui::CalcTextSize(" 1.0000").x; }

// The slider works in float, and its value is shown beside it to 4 significant digits ("w =
// 2.225", "0.7071"): the document gets that decimal, not the float's tail (2.2250630855...).
constexpr const char* kWeightFormat = "%#.4g";
double shownDecimal(float value) {
    char text[32];
    std::snprintf(text, sizeof text, kWeightFormat, static_cast<double>(value));
    return std::strtod(text, nullptr);
}

// Ten hues that stay apart on the dark background; neighbours differ most.
constexpr std::uint32_t kHues[] = {0xe06c75, 0xe5c07b, 0x98c379, 0x56b6c2, 0x61afef,
                                   0xc678dd, 0xd19a66, 0xff79c6, 0x4fd6be, 0xb8e986};

// The panel draws into its own texture in the middle of ImGui's frame: put back the
// framebuffers and viewport the frame was using.
class FramebufferGuard {
public:
    FramebufferGuard() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_draw);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_read);
        glGetIntegerv(GL_VIEWPORT, m_viewport);
    }
    ~FramebufferGuard() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(m_draw));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(m_read));
        glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
    }
    FramebufferGuard(const FramebufferGuard&) = delete;
    FramebufferGuard& operator=(const FramebufferGuard&) = delete;

private:
    GLint m_draw = 0, m_read = 0, m_viewport[4] = {0, 0, 0, 0};
};

// Escape this frame (keyboard navigation is off: ImGui itself gives it no meaning here).
bool escapePressed() { return ImGui::IsKeyPressed(key::Escape, false); }

using basis_plot::contains;
using basis_plot::kManyFunctions;
using basis_plot::imColour;
using basis_plot::knotDotDiameter;
using basis_plot::vertex;

// Knot values in the domain with their multiplicities (B-spline, NURBS); the segment ends of
// every other family, each once.
std::vector<std::pair<double, int>> knotMarks(const core::Curve& curve) {
    const core::Interval d = curve.domain();
    if (curve.type() == core::CurveType::BSpline || curve.type() == core::CurveType::Nurbs)
        return basis_plot::knotMarks(curve.knots(), d.t0, d.t1);
    std::vector<std::pair<double, int>> marks{{d.t0, 1}};
    for (double j : curve.joints()) marks.push_back({j, 1});
    marks.push_back({d.t1, 1});
    return marks;
}

std::string controlName(const core::Curve& curve, std::size_t i) {
    const std::size_t n = curve.points().size();
    char buf[32];
    if (i < n) std::snprintf(buf, sizeof buf, "P%zu", i);
    else std::snprintf(buf, sizeof buf, "m%zu", i - n);  // a Hermite tangent
    return buf;
}

}  // namespace

render::Rgba basisColour(std::size_t control, std::size_t points) {
    const bool tangent = points > 0 && control >= points;
    const std::size_t k = tangent ? control - points : control;
    render::Rgba c = render::rgb(kHues[k % std::size(kHues)]);
    // Past ten points the hues come round again: every second round paler, so that P10 is not
    // taken for P0 (and the same ring on the canvas for the same graph).
    if ((k / std::size(kHues)) % 2 == 1) {
        constexpr float kPale = 0.45f;
        c = {c.r + (1.0f - c.r) * kPale, c.g + (1.0f - c.g) * kPale, c.b + (1.0f - c.b) * kPale, 1.0f};
    }
    if (tangent) c = {c.r * 0.62f, c.g * 0.62f, c.b * 0.62f, 1.0f};
    return c;
}

BasisPanel::BasisPanel() = default;
BasisPanel::~BasisPanel() = default;

render::Image BasisPanel::readback() const {
    if (!m_gpu || !m_gpu->target) return {};
    const FramebufferGuard guard;
    return m_gpu->target->read();
}

BasisPanelRequest BasisPanel::draw(const core::Curve* curve, const core::Curve* previewed,
                                   const std::vector<std::size_t>& highlighted, ImVec2 min, ImVec2 max,
                                   ItemLocator& locator) {
    BasisPanelRequest request = BasisPanelRequest::None;
    m_escaped.clear();
    ImGui::SetNextWindowPos(min);
    ImGui::SetNextWindowSize(ImVec2(max.x - min.x, max.y - min.y));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    // A NURBS plots its rational functions, not the B-spline ones its weights divide (one
    // window whatever the title: "###").
    const bool rational = curve && curve->type() == core::CurveType::Nurbs;
    // While a knot or a weight is dragged, the plot, the values and p(t) show the curve as the
    // drag will leave it; the ruler and the slider work from the curve as it is. A knot moved
    // past a domain end would rescale the plot under the ruler: such a drag previews on the
    // canvas only.
    const core::Curve* shownCurve =
        curve && previewed && previewed->domain() == curve->domain() ? previewed : curve;
    m_recurrence.reset();
    m_triangle.clear();
    if (shownCurve && m_levels) {
        if (auto rk = core::recurrenceKnots(*shownCurve)) m_recurrence = std::move(rk).value();
    }
    std::string levelsTitle;
    if (m_recurrence) {
        levelsTitle = "Basis functions: the Cox-de Boor recurrence, N_i,r of order r = 1 to " +
                      std::to_string(m_recurrence->order) + (rational ? " (before the weights)" : "") +
                      "###Basis functions";
    }
    const char* title = m_recurrence ? levelsTitle.c_str()
                        : rational   ? "Basis functions: rational, R_i = w_i N_i / sum_j w_j N_j###Basis functions"
                                     : "Basis functions###Basis functions";
    if (!ImGui::Begin(title, nullptr, flags) || !curve) {
        if (!curve) ImGui::TextDisabled("Select a curve to see its basis functions.");
        ImGui::End();
        ImGui::PopStyleVar();
        return request;
    }
    const core::Curve& shown = *shownCurve;
    const core::Interval dom = shown.domain();
    m_t = std::clamp(m_t, dom.t0, dom.t1);
    m_marginRight = marginRight(*curve);
    const float rightMargin = m_marginRight;

    // p(t) where the row has room for it beside the button (the canvas marks the point too): in
    // a narrow panel it pushed "Split at t" out of it, and t's tooltip gives it instead.
    const std::string at = pointText(shown, m_t);
    const ImGuiStyle& rowStyle = ImGui::GetStyle();
    const float button = ImGui::CalcTextSize("Split at t").x + 2.0f * rowStyle.FramePadding.x;
    char tText[48];
    std::snprintf(tText, sizeof tText, "t = %.4f", m_t);
    const float tWidth = ImGui::CalcTextSize(tText).x;  // as the text is drawn (the field is there briefly)
    const bool pointFits = ImGui::CalcTextSize(at.c_str()).x + 2.0f * rowStyle.ItemSpacing.x + button <=
                           ImGui::GetContentRegionAvail().x - tWidth;
    drawParameter(dom, pointFits ? std::string() : at, locator);
    if (pointFits) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", at.c_str());
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!m_splitRefusal.empty());
    if (ImGui::SmallButton("Split at t")) request = BasisPanelRequest::SplitAtT;
    ImGui::EndDisabled();
    locator.recordLastItem("Basis/Split at t");
    if (!m_splitRefusal.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        tooltip("Not at t = %.4f: %s.\nDrag t in the plot, or the diamond on the curve.", m_t,
                          m_splitRefusal.c_str());
    if (!m_note.empty()) {
        if (m_noteIsError) ImGui::TextColored(ImVec4(0.88f, 0.42f, 0.46f, 1.0f), "%s", m_note.c_str());
        else ImGui::TextDisabled("%s", m_note.c_str());
    }

    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float unit = ImGui::GetFontSize() / 13.0f;
    // The list as wide as its sum line and a scroll bar need, and never narrower than kListWidth.
    const float listWidth = std::max(kListWidth * unit, sumLineWidth() + ImGui::GetStyle().ScrollbarSize);
    const ImVec2 size(std::max(kMinPlotWidth, avail.x - listWidth - ImGui::GetStyle().ItemSpacing.x),
                      std::max(kMinPlotHeight, avail.y - KnotRuler::kHeight * unit - ImGui::GetStyle().ItemSpacing.y));
    ImGui::BeginGroup();
    // Escape during a drag of t puts t back where the press found it (before the plot's
    // button is submitted, so that the held button does not take it up again).
    if (m_tPress && escapePressed()) {
        m_t = *m_tPress;
        m_tPress.reset();
        ImGui::ClearActiveID();
        m_escaped = "the move of t";
    }
    ImGui::InvisibleButton("##basis plot", size);
    locator.recordLastItem("Basis/plot");
    const ImVec2 pmin = ImGui::GetItemRectMin();
    m_plotRect = {pmin, ImGui::GetItemRectMax()};
    if (ImGui::IsItemActivated()) m_tPress = m_t;
    if (!ImGui::IsItemActive()) m_tPress.reset();
    // Drag (or click) the marker: x maps linearly onto the domain between the margins.
    if (ImGui::IsItemActive()) {
        const double inner = std::max(1.0f, size.x - kMarginLeft - rightMargin);
        const double u = (ImGui::GetIO().MousePos.x - pmin.x - kMarginLeft) / inner;
        m_t = dom.t0 + std::clamp(u, 0.0, 1.0) * (dom.t1 - dom.t0);
    }
    m_values = shown.basis(m_t);
    if (m_recurrence) m_triangle = core::recurrenceTriangle(m_recurrence->knots, m_recurrence->order, m_t);
    m_plotHeight = size.y;

    const ImGuiIO& io = ImGui::GetIO();
    ImDrawList* list = ImGui::GetWindowDrawList();
    if (auto status = render(shown, highlighted, size, io.DisplayFramebufferScale.x); status) {
        m_error.clear();
        list->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(m_gpu->target->texture())), pmin,
                       m_plotRect.max, ImVec2(0.0f, 1.0f), ImVec2(1.0f, 0.0f));
        // Labels: b = 0 and b = 1 at the left, the multiplicity of repeated knots under them.
        const float plotH = size.y - kMarginTop - kMarginBottom;
        auto yOf = [&](double b) {
            return pmin.y + size.y - kMarginBottom - static_cast<float>((b - m_yMin) / (m_yMax - m_yMin)) * plotH;
        };
        const float h = ImGui::GetTextLineHeight();
        const ImU32 grey = IM_COL32(141, 150, 168, 255);
        if (m_recurrence) {
            drawLevelLabels(list, pmin);
        } else {
            list->AddText(ImVec2(pmin.x + 6.0f, yOf(1.0) - h * 0.5f), grey, "1");
            list->AddText(ImVec2(pmin.x + 6.0f, yOf(0.0) - h * 0.5f), grey, "0");
        }
        const double inner = size.x - kMarginLeft - rightMargin;
        // Beside each repeated knot's dot, where no other dot or label is (knot_labels.h).
        const auto knots = m_recurrence ? basis_plot::knotMarks(m_recurrence->knots, dom.t0, dom.t1) : knotMarks(shown);
        std::vector<KnotMark> marks;
        std::vector<std::string> texts;
        for (const auto& [k, mult] : knots) {
            texts.push_back(mult >= 2 ? "x" + std::to_string(mult) : std::string());
            const float x = pmin.x + kMarginLeft + static_cast<float>((k - dom.t0) / (dom.t1 - dom.t0) * inner);
            marks.push_back({x, 0.5f * knotDotDiameter(mult), mult >= 2 ? ImGui::CalcTextSize(texts.back().c_str()).x : 0.0f,
                             k == dom.t1});
        }
        const auto lefts = placeKnotLabels(marks, pmin.x, pmin.x + size.x, 2.0f);
        for (std::size_t i = 0; i < marks.size(); ++i)
            if (lefts[i]) list->AddText(ImVec2(*lefts[i], pmin.y + size.y - h - 1.0f), grey, texts[i].c_str());
    } else {
        m_error = status.error().message;
        list->AddRectFilled(pmin, m_plotRect.max, IM_COL32(27, 30, 36, 255));
        list->AddText(ImVec2(pmin.x + 8.0f, pmin.y + 8.0f), IM_COL32(224, 108, 117, 255), m_error.c_str());
    }

    if (m_ruler.dragging() && escapePressed()) {
        m_ruler.cancel();
        ImGui::ClearActiveID();
        m_escaped = "the knot move";
    }
    // The ruler shares the plot's x axis: its domain spans the plot's, between the margins.
    if (KnotRulerRequest asked = m_ruler.draw(*curve, size.x, pmin.x + kMarginLeft, pmin.x + size.x - rightMargin, locator);
        asked.knots) {
        m_requestedKnots = std::move(*asked.knots);
        request = BasisPanelRequest::MoveKnots;
    }
    ImGui::EndGroup();
    ImGui::SameLine();
    // Beside the plot the list, and beside the ruler its presets (B-splines and NURBS).
    const bool knots = KnotRuler::appliesTo(*curve);
    ImGui::BeginGroup();
    ImGui::BeginChild("##basis values", ImVec2(0.0f, knots ? size.y : avail.y), false);
    if (m_recurrence) {
        m_weightPreview.reset();  // the levels are the weights' N_i: no slider
        drawLevelList(shown, highlighted, locator);
    } else if (const auto r = drawList(*curve, highlighted, locator); r != BasisPanelRequest::None) request = r;
    ImGui::EndChild();
    if (knots) {
        if (KnotRulerRequest asked = m_ruler.drawPresets(*curve, ImGui::GetContentRegionAvail().x, locator); asked.preset) {
            m_requestedKnotKind = *asked.preset;
            request = BasisPanelRequest::SetKnotKind;
        }
    }
    ImGui::EndGroup();
    ImGui::End();
    ImGui::PopStyleVar();
    return request;
}

float BasisPanel::marginRight(const core::Curve& curve) {
    if (!KnotRuler::appliesTo(curve) || curve.knots().empty()) return kMarginRight;
    return curve.knots().back() > curve.domain().t1 ? kMarginLeft : kMarginRight;
}

std::string BasisPanel::pointText(const core::Curve& curve, double t) {
    // Two decimals at the usual sizes, more for a small curve (one 0.003 wide read (0.00, 0.00)
    // at every t): steps of at most a hundredth of the points' extent.
    double extent = 0.0;
    const core::Vec2 p0 = curve.points().front();
    for (const core::Vec2& q : curve.points()) extent = std::max({extent, std::abs(q.x - p0.x), std::abs(q.y - p0.y)});
    const int decimals = extent > 0.0 ? std::clamp(2 + static_cast<int>(std::ceil(std::log10(100.0 / extent))), 2, 12) : 2;
    const core::Vec2 at = curve.point(t);
    char text[96];
    std::snprintf(text, sizeof text, "p(t) = (%.*f, %.*f)", decimals, at.x, decimals, at.y);
    return text;
}

void BasisPanel::drawParameter(core::Interval domain, const std::string& pointTip, ItemLocator& locator) {
    // The lecture's exercises are at round values (de Casteljau at t = 0.25), which a drag
    // across a plot some hundred pixels wide rarely hits: a click on t makes it a field. The
    // click is taken before the row is drawn, so that the field has the keyboard in the frame
    // of the click (keys typed right after it are not lost).
    if (!m_typingT && ImGui::IsWindowHovered() && ImGui::IsMouseHoveringRect(m_tTextMin, m_tTextMax) &&
        ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        m_typingT = true;
        m_focusFrames = 3;
    }
    ImGui::BeginGroup();
    if (m_typingT) {
        ImGui::TextUnformatted("t =");
        ImGui::SameLine(0.0f, ImGui::CalcTextSize(" ").x);
        // No vertical padding: the row keeps the height of its text, and the plot stays put.
        ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(ImGui::GetStyle().FramePadding.x, 0.0f));
        ImGui::SetNextItemWidth(ImGui::CalcTextSize("0.00000000").x + 2.0f * ImGui::GetStyle().FramePadding.x);
        if (m_focusFrames > 0) ImGui::SetKeyboardFocusHere();
        double t = m_t;
        if (exactNumberField("##t", t)) m_t = std::clamp(t, domain.t0, domain.t1);
        locator.recordLastItem("Basis/t field");
        const bool active = ImGui::IsItemActive();
        ImGui::PopStyleVar();
        if (active) m_focusFrames = 0;
        else if (m_focusFrames > 0) --m_focusFrames;
        else m_typingT = false;  // the edit ended: Enter, Tab, Escape or a click elsewhere
    } else {
        ImGui::Text("t = %.4f", m_t);  // as tText in draw
        locator.recordLastItem("Basis/t");
        m_tTextMin = ImGui::GetItemRectMin();
        m_tTextMax = ImGui::GetItemRectMax();
        if (ImGui::IsItemHovered()) {
            ImGui::SetMouseCursor(ImGuiMouseCursor_TextInput);
            tooltip("t in [%s, %s]: click to type it, or drag in the plot (or the diamond on the curve).%s%s",
                    core::formatNumber(domain.t0).c_str(), core::formatNumber(domain.t1).c_str(),
                    pointTip.empty() ? "" : "\nThe point there: ", pointTip.c_str());
        }
    }
    ImGui::EndGroup();
}

BasisPanelRequest BasisPanel::drawList(const core::Curve& curve, const std::vector<std::size_t>& highlighted,
                                       ItemLocator& locator) {
    BasisPanelRequest request = BasisPanelRequest::None;
    const std::size_t points = curve.points().size();
    if (curve.type() == core::CurveType::Nurbs && highlighted.size() == 1 && highlighted.front() < points) {
        // The selected point's weight; committed as one edit when the slider is let go.
        const std::size_t i = highlighted.front();
        if (!m_weightPreview)
            m_weight = static_cast<float>(m_followed && m_followed->first == i ? m_followed->second : curve.spec().weights.at(i));
        // The value beside the slider, not on it: its grab covered a digit.
        ImGui::AlignTextToFramePadding();
        char shown[32];
        std::snprintf(shown, sizeof shown, kWeightFormat, static_cast<double>(m_weight));
        ImGui::Text("w = %s", shown);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(-1.0f);
        // The range comes from the stored weight, which stays put while the slider is held.
        const float stored = static_cast<float>(curve.spec().weights.at(i));
        const float lo = std::clamp(stored / kSliderSpan, kMinWeight, kMaxWeight / kSliderSpan);
        const float hi = std::clamp(stored * kSliderSpan, kMinWeight * kSliderSpan, kMaxWeight);
        const float low = std::min(lo, stored), high = std::max(hi, stored);
        if (m_weightPreview && escapePressed()) {  // the weight as stored; no edit
            m_weightPreview.reset();
            m_weight = stored;
            ImGui::ClearActiveID();
            m_escaped = "the weight change";
        }
        ImGui::SliderFloat("##weight", &m_weight, low, high, "", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_NoRoundToFormat);
        locator.recordLastItem("Basis/weight");
        // A click on the grab, without a drag, keeps the weight as it is: ImGui would set it to
        // the value under the mouse, a few percent off (an exact conic's 0.70710678... lost).
        const ImGuiStyle& style = ImGui::GetStyle();
        const float track = std::max(1.0f, ImGui::GetItemRectSize().x - 2.0f * style.FramePadding.x - style.GrabMinSize);
        const double perPixel = std::log(static_cast<double>(high) / low) / track;
        const bool clickOnGrab = ImGui::GetIO().MouseDragMaxDistanceSqr[0] < 9.0f &&
                                 std::abs(std::log(static_cast<double>(m_weight) / stored)) <= perPixel * (0.5 * style.GrabMinSize + 1.0);
        if (ImGui::IsItemActive()) m_weightPreview = std::pair<std::size_t, double>{i, shownDecimal(m_weight)};
        if (ImGui::IsItemDeactivated()) {
            if (m_weightPreview && !clickOnGrab && m_weightPreview->second != curve.spec().weights.at(i)) {
                m_requestedWeight = *m_weightPreview;
                request = BasisPanelRequest::SetWeight;
            }
            m_weightPreview.reset();
        }
    } else {
        m_weightPreview.reset();
    }
    ImDrawList* list = ImGui::GetWindowDrawList();
    const float h = ImGui::GetTextLineHeight();
    double sum = 0.0;
    const std::size_t n = curve.points().size();
    // With many functions, the ones not 0 at t (degree + 1 at most, by local support) and the
    // highlighted ones, as the plot's dots: a list of thousands of zeros says nothing.
    std::vector<std::size_t> listed;
    const bool many = m_values.size() > kManyFunctions;
    for (std::size_t i = 0; i < m_values.size(); ++i)
        if (!many || m_values[i] != 0.0 || contains(highlighted, i)) listed.push_back(i);
    const std::size_t count = listed.size();
    for (std::size_t i = 0; i < std::min(n, m_values.size()); ++i) sum += m_values[i];
    // The entries close together (2 px apart), in one column while they fit above the sum
    // line; then in two, read down (P0 .. P4, then P5 ..), with three decimals and the colour
    // alone marking the highlighted ones, so that both fit; past that the list scrolls.
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(style.ItemSpacing.x, 2.0f));
    const float line = h + 2.0f;
    const ImVec2 room = ImGui::GetContentRegionAvail();
    const float entryWidth = h + style.ItemSpacing.x + ImGui::CalcTextSize("P00 0.000").x;
    const bool twoColumns = static_cast<float>(count) * line > room.y - 2.0f * ImGui::GetTextLineHeightWithSpacing() &&
                            room.x >= 2.0f * entryWidth + style.ItemSpacing.x;
    ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(0.0f, 0.0f));
    // (A table ImGui does not lay out, in a clipped window, falls back to one column.)
    const bool table = twoColumns && ImGui::BeginTable("##legend", 2, ImGuiTableFlags_SizingStretchSame);
    const std::size_t columns = table ? 2 : 1, rows = (count + columns - 1) / columns;
    m_legend = {columns, static_cast<float>(rows) * line <= room.y - 2.0f * ImGui::GetTextLineHeightWithSpacing()};
    // Short of room for the sum line under two columns with a cell to spare (an odd count: a
    // B-spline's 7 values at 640x400), the sum takes that cell rather than the list scroll.
    const bool sumInCell = table && count % 2 == 1 && !m_legend.fits && static_cast<float>(rows) * line <= room.y;
    if (sumInCell) m_legend.fits = true;
    // Affine invariance needs the points' basis values to sum to 1 (Hermite tangents are
    // vectors). Not "weights": a NURBS has weights of its own, shown just above.
    auto sumTooltip = [&] {
        if (ImGui::IsItemHovered())
            tooltip("%s: the sum of the points' basis values at t: 1 everywhere, so moving all points\n"
                              "by the same affine map moves the curve by it%s",
                              kSumPrefix, curve.type() == core::CurveType::Hermite ? " (the tangents are vectors, not counted)" : "");
    };
    // Every line ends inside its room: the list's, inside the scroll bar, or a table cell's
    // (GetContentRegionMax is the cell's inside a table).
    bool whole = true;
    auto endsInside = [&] { whole = whole && ImGui::GetItemRectMax().x <= ImGui::GetWindowPos().x + ImGui::GetContentRegionMax().x + 0.5f; };
    for (std::size_t row = 0; row < rows; ++row) {
        for (std::size_t column = 0; column < columns; ++column) {
            const std::size_t k = row + column * rows;
            if (table) ImGui::TableNextColumn();
            if (k >= count) {
                if (sumInCell) {  // the last cell
                    ImGui::TextDisabled("sum %.3f", sum);
                    endsInside();
                    sumTooltip();
                }
                continue;
            }
            const std::size_t i = listed[k];
            const ImVec2 at = ImGui::GetCursorScreenPos();
            list->AddRectFilled(ImVec2(at.x, at.y + 2.0f), ImVec2(at.x + h - 4.0f, at.y + h - 2.0f), imColour(basisColour(i, n)));
            ImGui::Dummy(ImVec2(h, h));
            ImGui::SameLine();
            const std::string name = controlName(curve, i);
            const bool hi = contains(highlighted, i);
            const ImVec4 colour = hi ? ImVec4(0.95f, 0.71f, 0.31f, 1.0f) : style.Colors[ImGuiCol_Text];
            // A value within rounding of 0 reads 0, not "-0.0000".
            const double v = std::abs(m_values[i]) < 5e-5 ? 0.0 : m_values[i];
            if (table) ImGui::TextColored(colour, "%s %.3f", name.c_str(), std::abs(v) < 5e-4 ? 0.0 : v);
            else ImGui::TextColored(colour, "%s  %.4f%s", name.c_str(), v, hi ? "  <" : "");
            endsInside();
        }
    }
    if (table) ImGui::EndTable();
    ImGui::PopStyleVar(2);
    if (count < m_values.size()) ImGui::TextDisabled("%zu more are 0 at t", m_values.size() - count);
    if (!sumInCell) {
        ImGui::Separator();
        // Shortened where the list is narrow (a wide inspector): the tooltip says what it is.
        const bool fits = sumLineWidth() <= ImGui::GetContentRegionAvail().x;
        ImGui::TextDisabled("%s %.4f", fits ? kSumPrefix : "sum", sum);
        endsInside();
        sumTooltip();
    }
    m_legend.whole = whole;
    return request;
}

core::Status BasisPanel::render(const core::Curve& curve, const std::vector<std::size_t>& highlighted, ImVec2 size,
                                float pixelScale) {
    const FramebufferGuard guard;
    if (!m_gpu) {
        auto renderer = render::Renderer::create();
        if (!renderer) return renderer.error();
        m_gpu = std::make_unique<Gpu>(Gpu{std::move(renderer).value(), std::nullopt, {}, {}, {}, {}, {}});
    }
    const double s = pixelScale > 0.0f ? pixelScale : 1.0;
    const int w = std::max(1, static_cast<int>(std::lround(size.x * s)));
    const int h = std::max(1, static_cast<int>(std::lround(size.y * s)));
    if (m_gpu->target && m_rendered && core::sameBasisFunctions(m_rendered->spec, curve.spec()) &&
        m_rendered->highlighted == highlighted && m_rendered->width == w && m_rendered->height == h &&
        m_rendered->t == m_t && m_rendered->pixelScale == s && m_rendered->marginRight == m_marginRight &&
        m_rendered->levels == m_recurrence.has_value())
        return core::Ok{};
    m_rendered.reset();
    if (!m_gpu->target || m_gpu->target->width() != w || m_gpu->target->height() != h) {
        m_gpu->target.reset();
        auto target = render::TextureTarget::create(w, h, 4);
        if (!target) return target.error();
        m_gpu->target.emplace(std::move(target).value());
    }

    if (m_recurrence) {
        m_gpu->target->bind();
        m_gpu->renderer.beginFrame(render::fullView({size.x * 0.5, size.y * 0.5}, 1.0, w, h, s),
                                   render::kDarkPalette.background);
        renderLevels(curve, highlighted, size.x, size.y, s);
        m_gpu->renderer.endFrame();
        m_gpu->target->resolve();
        m_rendered = Rendered{curve.spec(), highlighted, w, h, m_t, s, m_marginRight, true};
        ++m_plotRenders;
        return core::Ok{};
    }

    // The b range: [0, 1] widened to what the functions reach (Hermite tangent functions and
    // Catmull-Rom's go below 0), sampled densely enough for a frame, padded a little.
    const core::Interval dom = curve.domain();
    double lo = 0.0, hi = 1.0;
    constexpr int kRangeSamples = 256;
    for (int k = 0; k <= kRangeSamples; ++k) {
        for (double b : curve.basis(dom.t0 + (dom.t1 - dom.t0) * k / kRangeSamples)) {
            lo = std::min(lo, b);
            hi = std::max(hi, b);
        }
    }
    const double pad = 0.04 * (hi - lo);
    m_yMin = lo < 0.0 ? lo - pad : 0.0;
    m_yMax = hi + pad;

    // Plot units = logical pixels of the image, y up, origin at its bottom-left corner.
    const double W = size.x, H = size.y;
    const double sx = (W - kMarginLeft - m_marginRight) / (dom.t1 - dom.t0);
    const double sy = (H - kMarginTop - kMarginBottom) / (m_yMax - m_yMin);
    core::PlotFrame frame;
    frame.origin = {kMarginLeft - dom.t0 * sx, kMarginBottom - m_yMin * sy};
    frame.scale = {sx, sy};
    const bool many = curve.controlCount() > kManyFunctions;
    auto plots = core::plotBasisFunctions(curve, frame, 0.2 / s, many ? core::PlotExtent::Support : core::PlotExtent::Domain);
    if (!plots) return plots.error();
    auto X = [&](double t) { return frame.origin.x + sx * t; };
    auto Y = [&](double b) { return frame.origin.y + sy * b; };

    m_gpu->target->bind();
    render::Renderer& r = m_gpu->renderer;
    r.beginFrame(render::fullView({W * 0.5, H * 0.5}, 1.0, w, h, s), render::kDarkPalette.background);
    const render::Palette& pal = render::kDarkPalette;
    // The lines b = 0 and b = 1, and the knots as vertical lines (not when there are many: they
    // would fill the plot) with a mark sized by multiplicity below the plot. Marks and lines do
    // not overlap, so all lines go first, in one draw (a break between them), and then the
    // marks, a run of equal marks a draw.
    for (double b : {0.0, 1.0}) {
        const render::Vertex line[] = {vertex(X(dom.t0), Y(b)), vertex(X(dom.t1), Y(b))};
        r.drawLine(line, {pal.gridMajor, 1.0f});
    }
    basis_plot::drawKnots(r, m_gpu->knotLines, m_gpu->knotDots, knotMarks(curve), X, Y(m_yMin), Y(m_yMax),
                          kMarginBottom * 0.5, !many);
    // The graphs: the highlighted ones last and wider, so they stay on top. Each width is one
    // draw: the graphs back to back with a break between them, coloured by per-vertex tints.
    const std::size_t n = curve.points().size();
    std::vector<render::Vertex> all;
    std::vector<render::Rgba8> tints;
    render::Range widths[2];
    for (int pass = 0; pass < 2; ++pass) {
        widths[pass].first = all.size();
        for (std::size_t i = 0; i < plots->size(); ++i) {
            if (contains(highlighted, i) != (pass == 1)) continue;
            basis_plot::appendGraph(all, widths[pass].first, (*plots)[i]);
            tints.resize(all.size(), render::toRgba8(basisColour(i, n)));
        }
        widths[pass].count = all.size() - widths[pass].first;
    }
    m_gpu->graphs.assign(all);
    m_gpu->graphTints.assign(tints);
    for (int pass = 0; pass < 2; ++pass)
        r.drawLine(m_gpu->graphs, widths[pass], {{1, 1, 1, 1}, pass == 1 ? 4.0f : 1.75f}, &m_gpu->graphTints);
    // The marker: a vertical line at t and a dot on every graph at b_i(t).
    const render::Vertex marker[] = {vertex(X(m_t), Y(m_yMin)), vertex(X(m_t), Y(m_yMax))};
    r.drawLine(marker, {render::withAlpha(pal.pointFill, 0.7f), 1.5f});
    // With many functions, only those that are not 0 at t get a dot (at most degree + 1): the
    // rest would pile up at one spot of the b = 0 line. A draw per dot, as a tint would colour
    // the dark outline too.
    const std::vector<double> values = curve.basis(m_t);
    std::vector<render::Vertex> dots;
    std::vector<std::size_t> dotOf;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (many && values[i] == 0.0 && !contains(highlighted, i)) continue;
        dots.push_back(vertex(X(m_t), Y(values[i])));
        dotOf.push_back(i);
    }
    m_gpu->dots.assign(dots);
    for (std::size_t k = 0; k < dots.size(); ++k) {
        const std::size_t i = dotOf[k];
        r.drawPoints(m_gpu->dots, {k, 1}, {basisColour(i, n), pal.pointOutline, contains(highlighted, i) ? 9.0f : 7.0f, 1.0f});
    }
    r.endFrame();
    m_gpu->target->resolve();
    m_rendered = Rendered{curve.spec(), highlighted, w, h, m_t, s, m_marginRight, m_recurrence.has_value()};
    ++m_plotRenders;
    return core::Ok{};
}

}  // namespace curvedit::ui
