// The knot ruler (issue 6 item 9): a B-spline's or NURBS's knot vector on a line, each distinct
// value a tick with one dot per copy (its multiplicity); a knot dragged along it stays valid
// (core::moveKnot), previewed while dragging and committed as one edit on release. "Clamped"
// and "Uniform" buttons (drawn where the panel puts them) ask for those standard vectors.
//
// The ruler lies under the basis plot and shares its x axis: the domain [u_p, u_n] spans the
// plot's, so every tick is right under the plot's knot line. Knots outside the domain (an
// unclamped vector) take the room beyond its ends, each side scaled to fit.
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
    static constexpr float kEndPad = 4.0f;      ///< the outermost knots stay this far inside the row
    static constexpr float kPickRadius = 7.0f;  ///< how near a tick a press must be

    /// B-splines and NURBS: the curves with knots.
    static bool appliesTo(const core::Curve& curve) {
        return curve.type() == core::CurveType::BSpline || curve.type() == core::CurveType::Nurbs;
    }

    /// Draws the ruler in a row `width` wide at the cursor (recorded as "Basis/knot ruler"),
    /// with the curve's domain from screen x domainX0 to domainX1 (the plot's). Returns knots
    /// from a finished drag.
    KnotRulerRequest draw(const core::Curve& curve, float width, float domainX0, float domainX1, ItemLocator& locator);
    /// The preset buttons side by side in a row `width` wide at the cursor ("Basis/Clamped",
    /// "Basis/Uniform"); waiting while a knot is dragged; off, with the reason in a tooltip, on a
    /// closed curve. Returns the preset chosen.
    KnotRulerRequest drawPresets(const core::Curve& curve, float width, ItemLocator& locator);

    /// Drops a drag without asking for anything: the ruler was not drawn (the panel hidden, the
    /// selection gone or changed), so its release will never be seen.
    void cancel() {
        m_dragging = false;
        m_preview.reset();
    }
    bool dragging() const { return m_dragging; }
    /// The knots while a drag is going on (the canvas previews the curve with them).
    const std::optional<std::vector<double>>& preview() const { return m_preview; }
    /// Screen x (ImGui units) of knot value u in the last draw, and back.
    float xOf(double u) const;
    double uOf(float x) const;
    /// Screen y of the ruler's line in the last draw.
    float lineY() const { return m_lineY; }

private:
    std::optional<std::vector<double>> m_preview;
    std::vector<double> m_original;   // the knots when the drag began (moves are from them)
    std::size_t m_run = 0;            // the run grabbed (index into knotRuns of m_original)
    std::size_t m_index = 0;          // the knot of that run the drag moves (knots[m_index])
    bool m_dragging = false;
    float m_pressX = 0.0f;
    // The map of the last draw: knots [m_u0, m_t0] onto [m_left, m_x0], the domain [m_t0, m_t1]
    // onto [m_x0, m_x1], knots [m_t1, m_u1] onto [m_x1, m_right].
    float m_left = 0.0f, m_x0 = 0.0f, m_x1 = 1.0f, m_right = 1.0f, m_lineY = 0.0f;
    double m_u0 = 0.0, m_t0 = 0.0, m_t1 = 1.0, m_u1 = 1.0;
};

}  // namespace curvedit::ui
