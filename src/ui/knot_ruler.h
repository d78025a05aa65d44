// The knot ruler (issue 6 item 9): a B-spline's or NURBS's knot vector on a line, each distinct
// value a tick with one dot per copy (its multiplicity); a knot dragged along it stays valid
// (core::moveKnot), previewed while dragging and committed as one edit on release. Beside it,
// "Clamped" and "Uniform" buttons ask for those standard vectors.
#pragma once
#include "core/curve.h"
#include "ui/item_locator.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace curvedit::ui {

/// What the user asked of the ruler this frame: knots from a finished drag, or a preset.
struct KnotRulerRequest {
    std::optional<std::vector<double>> knots;
    std::optional<core::KnotKind> preset;  ///< Clamped or Uniform
    bool any() const { return knots || preset; }
};

class KnotRuler {
public:
    static constexpr float kHeight = 30.0f;     ///< ImGui units
    static constexpr float kMargin = 12.0f;     ///< left and right, so the end knots can be grabbed
    static constexpr float kPickRadius = 7.0f;  ///< how near a tick a press must be

    /// Draws the ruler and its preset buttons in a row `width` wide at the cursor (recorded as
    /// "Basis/knot ruler", "Basis/Clamped", "Basis/Uniform").
    KnotRulerRequest draw(const core::Curve& curve, float width, ItemLocator& locator);

    /// The knots while a drag is going on (the canvas previews the curve with them).
    const std::optional<std::vector<double>>& preview() const { return m_preview; }
    /// Screen x (ImGui units) of knot value u in the last draw.
    float xOf(double u) const;
    /// Screen y of the ruler's line in the last draw.
    float lineY() const { return m_lineY; }

private:
    std::optional<std::vector<double>> m_preview;
    std::vector<double> m_original;   // the knots when the drag began (moves are from them)
    std::size_t m_run = 0;            // the run grabbed (index into knotRuns of m_original)
    bool m_dragging = false;
    float m_pressX = 0.0f;
    float m_x0 = 0.0f, m_x1 = 1.0f, m_lineY = 0.0f;
    double m_u0 = 0.0, m_u1 = 1.0;
};

}  // namespace curvedit::ui
