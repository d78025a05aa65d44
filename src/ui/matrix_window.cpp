// Lecture > Geometry matrices (see matrix_window.h).
#include "ui/matrix_window.h"

#include "core/matrices.h"
#include "core/number_format.h"
#include "render/palette.h"
#include "render/vertex_buffer.h"
#include "ui/tooltip.h"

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
        case core::CubicBasis::Hermite: return "its end points p0, p1 and end tangents v0, v1 (per unit u)";
        case core::CubicBasis::CatmullRom: return "the four points c0..c3 a Catmull-Rom would pass through (c1 to c2 is the segment)";
        case core::CubicBasis::UniformBSpline: return "the four de Boor points d0..d3 of a uniform cubic B-spline";
    }
    return "";
}

// One product M P as a table: the matrix's four columns (fractions), then P's rows (name, x, y).
void productTable(const char* id, const core::Matrix4& m, const std::array<std::string, 4>& names,
                  const core::Controls4& controls) {
    const ImGuiTableFlags flags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_NoHostExtendX;
    if (!ImGui::BeginTable(id, 8, flags)) return;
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

void MatrixWindow::draw(bool* open, const core::Curve* curve, double t, ImVec2 firstPos, ItemLocator& locator) {
    m_own.reset();
    m_converted.reset();
    m_refusal.clear();
    if (!*open) return;
    ImGui::SetNextWindowPos(firstPos, ImGuiCond_FirstUseEver);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoFocusOnAppearing;
    const bool shown = ImGui::Begin("Geometry matrices", open, flags);
    locator.recordLastItem("Matrices");
    if (!shown) {
        ImGui::End();
        return;
    }
    if (!curve) {
        ImGui::TextDisabled("Select a curve: its segment under t is shown here.");
        ImGui::End();
        return;
    }
    const std::size_t k = curve->segmentAt(t);
    auto own = core::segmentGeometry(*curve, k);
    if (!own) {
        m_refusal = own.error().message;
        ImGui::Text("Segment %zu of %zu has no 4x4 form:", k, curve->segmentCount());
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
        ImGui::TextDisabled("%s.", m_refusal.c_str());
        ImGui::PopTextWrapPos();
        ImGui::End();
        return;
    }
    m_own = *own;
    const core::CubicBasis from = own->basis;
    if (m_target == from) m_target = from == core::CubicBasis::Bezier ? core::CubicBasis::Hermite : core::CubicBasis::Bezier;
    const core::Interval iv = own->interval;
    const double u = iv.t1 > iv.t0 ? (t - iv.t0) / (iv.t1 - iv.t0) : 0.0;
    ImGui::Text("Segment %zu of %zu, t in [%s, %s]; at t = %.4f, u = %.4f", k, curve->segmentCount(),
                core::formatNumber(iv.t0).c_str(), core::formatNumber(iv.t1).c_str(), t, u);
    ImGui::Text("p(u) = [u^3 u^2 u 1] %s P", core::matrixName(from));
    if (ImGui::IsItemHovered())
        tooltip("The %s geometry matrix: its rows are the coefficients of u^3, u^2, u and 1, its columns the\n"
                "four basis functions, one per control of P. Drag t in the basis panel to move to another segment.",
                core::toString(from));
    productTable("##own", core::geometryMatrix(from), own->names, own->controls);

    ImGui::Separator();
    ImGui::TextUnformatted("Convert to:");
    for (core::CubicBasis b : kBases) {
        ImGui::SameLine();
        ImGui::BeginDisabled(b == from);
        if (ImGui::RadioButton(buttonLabel(b), m_target == b)) m_target = b;
        ImGui::EndDisabled();
        locator.recordLastItem(std::string("Matrices/to ") + buttonLabel(b));
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            tooltip(b == from ? "The segment's own basis." : "P1 = M1^-1 M2 P2: %s.", controlsMeaning(b));
    }
    const core::Matrix4 conversion = core::conversionMatrix(m_target, from);
    core::SegmentGeometry converted;
    converted.basis = m_target;
    converted.interval = iv;
    converted.controls = core::multiply(conversion, own->controls);
    converted.names = core::controlRowNames(m_target);
    m_converted = converted;
    ImGui::Text("%s^-1 %s, and P1 = %s^-1 %s P:", core::matrixName(m_target), core::matrixName(from),
                core::matrixName(m_target), core::matrixName(from));
    productTable("##converted", conversion, converted.names, converted.controls);
    // The same point both ways: the conversion changes the controls, not the curve.
    const core::Vec2 a = core::evaluateCubic(from, own->controls, u), b = core::evaluateCubic(m_target, converted.controls, u);
    ImGui::TextDisabled("at u: T %s P = %s,  T %s P1 = %s", core::matrixName(from), core::formatReadablePoint(a).c_str(),
                        core::matrixName(m_target), core::formatReadablePoint(b).c_str());
    ImGui::End();
}

void MatrixWindow::paint(render::Renderer& r, core::Vec2 origin) const {
    if (!m_converted) return;
    const render::Rgba colour = render::rgb(kColour);
    const core::Controls4& c = m_converted->controls;
    std::vector<render::Vertex> lines, points;
    if (m_converted->basis == core::CubicBasis::Hermite) {
        // p0 -> p0 + v0/3 and p1 -> p1 - v1/3: the Bézier handles the tangents make.
        const core::Vec2 h0 = c[0] + c[2] / 3.0, h1 = c[1] - c[3] / 3.0;
        lines = {render::vertexAbout(c[0], origin), render::vertexAbout(h0, origin)};
        lines.push_back(render::breakAfter(lines.back()));
        lines.insert(lines.end(), {render::vertexAbout(c[1], origin), render::vertexAbout(h1, origin)});
        points = {render::vertexAbout(c[0], origin), render::vertexAbout(c[1], origin)};
    } else {
        for (const core::Vec2& p : c) points.push_back(render::vertexAbout(p, origin));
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
    const core::Controls4& c = m_converted->controls;
    const bool hermite = m_converted->basis == core::CubicBasis::Hermite;
    for (std::size_t r = 0; r < 4; ++r) {
        // Hermite's v0, v1 label their handles' tips.
        const core::Vec2 at = !hermite || r < 2 ? c[r] : r == 2 ? c[0] + c[2] / 3.0 : c[1] - c[3] / 3.0;
        const core::Vec2 s = camera.worldToScreen(at);
        list->AddText(ImVec2(static_cast<float>(s.x) + 7.0f, static_cast<float>(s.y) - 17.0f), IM_COL32(79, 214, 190, 255),
                      m_converted->names[r].c_str());
    }
    list->PopClipRect();
}

}  // namespace curvedit::ui
