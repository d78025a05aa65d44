// Lecture > Geometry matrices (see matrix_window.h).
#include "ui/matrix_window.h"

#include "core/matrices.h"
#include "core/number_format.h"
#include "render/palette.h"
#include "render/vertex_buffer.h"
#include "ui/tooltip.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

namespace curvedit::ui {
namespace {

constexpr core::CubicBasis kBases[] = {core::CubicBasis::Bezier, core::CubicBasis::Hermite, core::CubicBasis::CatmullRom,
                                       core::CubicBasis::UniformBSpline};

const char* buttonLabel(core::CubicBasis b) {
    switch (b) {
        case core::CubicBasis::Bezier: return "Bezier";
        case core::CubicBasis::Hermite: return "Hermite";
        case core::CubicBasis::CatmullRom: return "Catmull-Rom";
        case core::CubicBasis::UniformBSpline: return "B-spline";
    }
    return "?";
}

// What the converted controls are, for the buttons' tooltips.
const char* controlsMeaning(core::CubicBasis b) {
    switch (b) {
        case core::CubicBasis::Bezier: return "the control polygon b0..b3 of the same segment";
        case core::CubicBasis::Hermite: return "its end points p0, p1 and end tangents m0, m1 (per unit u; drawn a third long)";
        case core::CubicBasis::CatmullRom: return "the four points c0..c3 a Catmull-Rom would pass through (c1 to c2 is the segment)";
        case core::CubicBasis::UniformBSpline: return "the four de Boor points d0..d3 of a uniform cubic B-spline";
    }
    return "";
}

// A matrix and a column of controls as a table, each under its name: the matrix's four columns
// (fractions), then the controls' rows (name, x, y). The headers keep the two apart: the
// matrix multiplies the P named in its caption, not the rows beside it.
void productTable(const char* id, const std::string& matrix, const std::string& column, const core::Matrix4& m,
                  const std::array<std::string, 4>& names, const core::Controls4& controls) {
    const ImGuiTableFlags flags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_NoHostExtendX;
    if (!ImGui::BeginTable(id, 8, flags)) return;
    ImGui::TableSetupColumn(matrix.c_str());
    for (const char* empty : {"##m1", "##m2", "##m3", "##gap"}) ImGui::TableSetupColumn(empty);
    ImGui::TableSetupColumn(column.c_str());
    ImGui::TableSetupColumn("x");
    ImGui::TableSetupColumn("y");
    ImGui::TableHeadersRow();
    for (int row = 0; row < 4; ++row) {
        ImGui::TableNextRow();
        for (int col = 0; col < 4; ++col) {
            ImGui::TableNextColumn();
            const std::string e = core::formatFraction(m(row, col));
            // Right-aligned, as numbers in a matrix are.
            ImGui::SetCursorPosX(ImGui::GetCursorPosX() + ImGui::CalcTextSize("-10/12").x - ImGui::CalcTextSize(e.c_str()).x);
            if (e == "0") ImGui::TextDisabled("%s", e.c_str());
            else ImGui::TextUnformatted(e.c_str());
        }
        ImGui::TableNextColumn();
        ImGui::TextDisabled(" ");
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(names[static_cast<std::size_t>(row)].c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%s", core::formatReadable(controls[static_cast<std::size_t>(row)].x).c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%s", core::formatReadable(controls[static_cast<std::size_t>(row)].y).c_str());
    }
    ImGui::EndTable();
}

}  // namespace

std::optional<double> MatrixWindow::draw(bool* open, const core::Curve* curve, double t, ImVec2 firstTopRight,
                                         ItemLocator& locator) {
    m_own.reset();
    m_converted.reset();
    m_refusal.clear();
    if (!*open) return std::nullopt;
    // At the canvas's top right, away from the grid's labels; it may be moved or collapsed.
    ImGui::SetNextWindowPos(firstTopRight, ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
    const bool shown = ImGui::Begin("Geometry matrices", open, flags);
    locator.recordLastItem("Matrices");
    if (!shown) {
        ImGui::End();
        return std::nullopt;
    }
    if (!curve) {
        ImGui::TextDisabled("Select a curve: its segment under t is shown here.");
        ImGui::End();
        return std::nullopt;
    }
    const core::Interval dom = curve->domain();
    t = std::clamp(t, dom.t0, dom.t1);
    const std::size_t k = curve->segmentAt(t), count = curve->segmentCount();
    // Steppers to the segment before or after (t moves to its middle): the window works with
    // the basis panel hidden too.
    std::optional<double> asked;
    ImGui::BeginDisabled(k == 0);
    if (ImGui::ArrowButton("##previous segment", ImGuiDir_Left)) {
        const core::Interval before = curve->segmentInterval(k - 1);
        asked = 0.5 * (before.t0 + before.t1);
    }
    ImGui::EndDisabled();
    locator.recordLastItem("Matrices/previous segment");
    ImGui::SameLine();
    ImGui::BeginDisabled(k + 1 >= count);
    if (ImGui::ArrowButton("##next segment", ImGuiDir_Right)) {
        const core::Interval after = curve->segmentInterval(k + 1);
        asked = 0.5 * (after.t0 + after.t1);
    }
    ImGui::EndDisabled();
    locator.recordLastItem("Matrices/next segment");
    ImGui::SameLine();
    auto own = core::segmentGeometry(*curve, k);
    if (!own) {
        m_refusal = own.error().message;
        ImGui::Text("Segment %zu (of 0..%zu) has no 4x4 form:", k, count - 1);
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
        ImGui::TextDisabled("%s.", m_refusal.c_str());
        ImGui::PopTextWrapPos();
        ImGui::End();
        return asked;
    }
    m_own = *own;
    const core::CubicBasis from = own->basis;
    m_shownTarget = m_target != from ? m_target : from == core::CubicBasis::Bezier ? core::CubicBasis::Hermite
                                                                                    : core::CubicBasis::Bezier;
    const core::Interval iv = own->interval;
    const double u = m_u = iv.t1 > iv.t0 ? std::clamp((t - iv.t0) / (iv.t1 - iv.t0), 0.0, 1.0) : 0.0;
    ImGui::Text("Segment %zu (of 0..%zu), t in [%s, %s]; at t = %.4f, u = %.4f", k, count - 1,
                core::formatNumber(iv.t0).c_str(), core::formatNumber(iv.t1).c_str(), t, u);
    const std::string ownName = core::matrixName(from);
    ImGui::Text("p(u) = [u^3 u^2 u 1] %s P", ownName.c_str());
    if (ImGui::IsItemHovered())
        tooltip("The %s geometry matrix: its rows are the coefficients of u^3, u^2, u and 1, its columns the\n"
                "four basis functions, one per control of P. The arrows, or t in the basis panel, go to\n"
                "another segment.",
                core::toString(from));
    productTable("##own", ownName, "P", core::geometryMatrix(from), own->names, own->controls);

    ImGui::Separator();
    ImGui::TextUnformatted("Convert to:");
    for (core::CubicBasis b : kBases) {
        ImGui::SameLine();
        ImGui::BeginDisabled(b == from);
        if (ImGui::RadioButton(buttonLabel(b), m_shownTarget == b)) m_target = m_shownTarget = b;
        ImGui::EndDisabled();
        locator.recordLastItem(std::string("Matrices/to ") + buttonLabel(b));
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            tooltip(b == from ? "The segment's own basis." : "P' = M'^-1 M P: %s.", controlsMeaning(b));
    }
    const core::CubicBasis to = m_shownTarget;
    const core::Matrix4 conversion = core::conversionMatrix(to, from);
    core::SegmentGeometry converted;
    converted.basis = to;
    converted.interval = iv;
    converted.controls = core::multiply(conversion, own->controls);
    converted.names = core::controlRowNames(to);
    m_converted = converted;
    const std::string toName = core::matrixName(to);
    // P' named after its basis: "P1" would read as the curve's second point.
    const std::string result = "P_" + toName.substr(2);
    ImGui::Text("%s = %s^-1 %s P, the same segment:", result.c_str(), toName.c_str(), ownName.c_str());
    productTable("##converted", toName + "^-1 " + ownName, result, conversion, converted.names, converted.controls);
    // The same point both ways: the conversion changes the controls, not the curve.
    const core::Vec2 a = core::evaluateCubic(from, own->controls, u), b = core::evaluateCubic(to, converted.controls, u);
    ImGui::TextDisabled("at u: T %s P = %s,  T %s %s = %s", ownName.c_str(), core::formatReadablePoint(a).c_str(),
                        toName.c_str(), result.c_str(), core::formatReadablePoint(b).c_str());
    ImGui::End();
    return asked;
}

std::array<core::Vec2, 4> MatrixWindow::markedPoints() const {
    const core::Controls4& c = m_converted->controls;
    if (m_converted->basis != core::CubicBasis::Hermite) return c;
    // p0 + m0/3 and p1 - m1/3: the Bézier handles the tangents make.
    return {c[0], c[1], c[0] + c[2] / 3.0, c[1] - c[3] / 3.0};
}

void MatrixWindow::paint(render::Renderer& r, core::Vec2 origin) const {
    if (!m_converted) return;
    const render::Rgba colour = render::rgb(kColour);
    const std::array<core::Vec2, 4> at = markedPoints();
    std::vector<render::Vertex> lines, points;
    if (m_converted->basis == core::CubicBasis::Hermite) {
        lines = {render::vertexAbout(at[0], origin), render::vertexAbout(at[2], origin)};
        lines.push_back(render::breakAfter(lines.back()));
        lines.insert(lines.end(), {render::vertexAbout(at[1], origin), render::vertexAbout(at[3], origin)});
        points = {render::vertexAbout(at[0], origin), render::vertexAbout(at[1], origin)};
    } else {
        for (const core::Vec2& p : at) points.push_back(render::vertexAbout(p, origin));
        lines = points;
    }
    r.drawLine(lines, {render::withAlpha(colour, 0.8f), 1.25f});
    r.drawPoints(points, {colour, render::kDarkPalette.pointOutline, 8.0f, 1.0f});
}

void MatrixWindow::label(const render::Camera2D& camera, core::Vec2 canvasMin, core::Vec2 canvasMax) const {
    if (!m_converted) return;
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    list->PushClipRect(ImVec2(static_cast<float>(canvasMin.x), static_cast<float>(canvasMin.y)),
                       ImVec2(static_cast<float>(canvasMax.x), static_cast<float>(canvasMax.y)), true);
    const std::array<core::Vec2, 4> at = markedPoints();
    const ImU32 teal = IM_COL32(kColour >> 16, (kColour >> 8) & 0xff, kColour & 0xff, 255);
    for (std::size_t r = 0; r < 4; ++r) {
        const core::Vec2 s = camera.worldToScreen(at[r]);
        list->AddText(ImVec2(static_cast<float>(s.x) + 7.0f, static_cast<float>(s.y) - 17.0f), teal, m_converted->names[r].c_str());
    }
    list->PopClipRect();
}

}  // namespace curvedit::ui
