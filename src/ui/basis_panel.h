// The basis-function panel (issue 6 item 1): every b_i(t) of the selected curve drawn by our
// renderer into a texture, coloured like its control, with knots marked and a parameter marker t
// that the user drags; the values b_i(t) are listed beside the plot.
#pragma once
#include "core/cox_de_boor_levels.h"
#include "core/curve.h"
#include "core/result.h"
#include "render/offscreen.h"
#include "render/palette.h"
#include "ui/item_locator.h"
#include "ui/knot_ruler.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace curvedit::ui {

/// The colour of control `control` of a curve with `points` points (Hermite tangents, indices
/// points.., take their point's hue, darker), shared by the panel's graphs and the canvas rings.
render::Rgba basisColour(std::size_t control, std::size_t points);

/// What the user asked of the panel this frame.
enum class BasisPanelRequest { None, SplitAtT, MoveKnots, SetKnotKind, SetWeight };

class BasisPanel {
public:
    // Layout, ImGui units at the default font size.
    static constexpr float kHeight = 236.0f;
    static constexpr float kListWidth = 190.0f;
    /// Inside the plot image: room for the axis labels and the knot marks.
    static constexpr float kMarginLeft = 30.0f;
    /// The right margin, widened to the left one's width where knots reach past the domain's
    /// end (periodic and uniform vectors): the ruler below shares the plot's x axis and puts
    /// those knots in the margin, and they need the room the ones on the left have.
    static constexpr float kMarginRight = 12.0f;
    static constexpr float kMarginTop = 10.0f;
    static constexpr float kMarginBottom = 20.0f;
    /// The smallest plot image: its margins and 24 units of curves (a smaller window clips the
    /// panel rather than squeezing the plot to nothing).
    static constexpr float kMinPlotWidth = kMarginLeft + kMarginLeft + 24.0f;
    static constexpr float kMinPlotHeight = kMarginTop + kMarginBottom + 24.0f;
    /// The panel's height that still holds the smallest plot with the line above it and the
    /// knot ruler below.
    static constexpr float kMinHeight = 150.0f;

    BasisPanel();
    ~BasisPanel();
    BasisPanel(const BasisPanel&) = delete;
    BasisPanel& operator=(const BasisPanel&) = delete;

    /// The panel as an ImGui window at [min, max] (ImGui units). `curve` is the selected curve
    /// (none: the panel says so); `highlighted` its selected controls (core indices). While a
    /// knot or a weight is dragged, `previewed` is the curve as the drag will leave it
    /// (LectureTools::draggedCurve): the plot, the values and p(t) show it where its domain is
    /// the curve's (the ruler maps the curve's), and the ruler and the slider work from the
    /// curve as it is. Needs GL.
    BasisPanelRequest draw(const core::Curve* curve, const core::Curve* previewed,
                           const std::vector<std::size_t>& highlighted, ImVec2 min, ImVec2 max, ItemLocator& locator);

    /// Lecture > Cox-de Boor levels: the plot shows the recurrence order by order, one strip per
    /// order (the boxes of order 1 at the top, the curve's own order at the bottom), and the list
    /// the triangle of values at t, each with its recurrence and its 0/0 terms in a tooltip.
    /// Only for curves whose basis is a B-spline basis (core::recurrenceKnots); others show
    /// their basis functions as usual.
    void setLevels(bool on) { m_levels = on; }
    /// The last draw showed the levels.
    bool levelsShown() const { return m_recurrence.has_value(); }
    /// The levels' strips: order r (1-based) takes [min.y, max.y] of the plot image (ImGui
    /// units; its value 0 at max.y, 1 at min.y). Empty when the levels are not shown.
    ItemRect levelStrip(int order) const;
    /// The recurrence of the level value hovered in the list in the last draw (its tooltip), or
    /// what was hovered before.
    const std::string& hoveredExplanation() const { return m_hoveredExplanation; }
    /// The triangle at t of the last draw that showed the levels.
    const std::vector<std::vector<core::RecurrenceValue>>& triangle() const { return m_triangle; }

    /// "p(t) = (x, y)", with as many decimals as the curve's size needs (two from 100 units up).
    static std::string pointText(const core::Curve& curve, double t);
    /// The marker's parameter (clamped into the curve's domain by every draw).
    double parameter() const { return m_t; }
    void setParameter(double t) { m_t = t; }
    /// b_i(t) of the last draw, one per control.
    const std::vector<double>& values() const { return m_values; }
    /// The plot image of the last draw, ImGui units (also recorded as "Basis/plot").
    ItemRect plotRect() const { return m_plotRect; }
    /// The right margin inside the plot for this curve: kMarginRight, or kMarginLeft where its
    /// knots reach past the domain's end.
    static float marginRight(const core::Curve& curve);
    /// The plot's margins of the last draw: the domain runs from plotRect().min.x + kMarginLeft
    /// to plotRect().max.x - plotMarginRight().
    float plotMarginRight() const { return m_marginRight; }
    /// The knots a finished ruler drag asks for (with BasisPanelRequest::MoveKnots).
    const std::vector<double>& requestedKnots() const { return m_requestedKnots; }
    /// The preset a ruler button asks for (with BasisPanelRequest::SetKnotKind).
    core::KnotKind requestedKnotKind() const { return m_requestedKnotKind; }
    const KnotRuler& ruler() const { return m_ruler; }
    /// NURBS: the weight slider of the one selected point. While it is dragged, (point, weight)
    /// for the canvas's preview; with BasisPanelRequest::SetWeight, the weight to commit.
    std::optional<std::pair<std::size_t, double>> weightPreview() const { return m_weightPreview; }
    /// A weight being changed elsewhere (the canvas's Alt+drag): the slider follows it while it
    /// lasts. Set before draw(), each frame.
    void followWeight(std::optional<std::pair<std::size_t, double>> preview) { m_followed = preview; }
    /// The weight the slider shows.
    float shownWeight() const { return m_weight; }
    std::pair<std::size_t, double> requestedWeight() const { return m_requestedWeight; }
    static constexpr float kMinWeight = 0.1f, kMaxWeight = 40.0f;
    /// The slider spans the weight it starts from divided and multiplied by this (within
    /// [kMinWeight, kMaxWeight], which may move the weight off its middle), so that a pixel
    /// changes it by a few percent, not by 20, and each drag goes on from where the last ended.
    static constexpr float kSliderSpan = 4.0f;
    /// How the last frame laid out the list of basis values: in one or two columns, whether all
    /// of it fitted above the sum line without scrolling, and whether every line of it (the
    /// values and the sum) ended inside the list's width.
    struct LegendLayout {
        std::size_t columns = 1;
        bool fits = true;
        bool whole = true;
    };
    LegendLayout legendLayout() const { return m_legend; }
    /// The last rendered plot, top row first (for tests).
    render::Image readback() const;
    /// How many times the plot image was drawn (for tests: it is drawn again only when the
    /// basis functions, the marker, the highlight or the size changed).
    std::size_t plotRenders() const { return m_plotRenders; }
    const std::string& error() const { return m_error; }
    /// A line shown beside the marker's value (what the last lecture action said).
    void setNote(std::string note, bool isError) { m_note = std::move(note); m_noteIsError = isError; }
    const std::string& note() const { return m_note; }
    /// Why Split at t would be refused at the panel's t (empty: it would work): the button is
    /// greyed and its tooltip says why.
    void setSplitRefusal(std::string why) { m_splitRefusal = std::move(why); }
    /// What Escape cancelled in the last draw: "the knot move", "the weight change", "the move
    /// of t", or "" (a drag in hand goes back to where it began, and commits nothing).
    const std::string& cancelledByEscape() const { return m_escaped; }
    /// Drops a knot or weight drag whose release the panel will not see (it is not drawn, or
    /// shows another curve now): nothing is committed, no preview stays.
    void cancelDrags() {
        m_ruler.cancel();
        m_weightPreview.reset();
        m_typingT = false;  // a t field left open would come back later and take the keyboard
        m_focusFrames = 0;
        m_tPress.reset();
    }

private:
    struct Gpu;
    core::Status render(const core::Curve& curve, const std::vector<std::size_t>& highlighted, ImVec2 size,
                        float pixelScale);
    BasisPanelRequest drawList(const core::Curve& curve, const std::vector<std::size_t>& highlighted,
                               ItemLocator& locator);

    // The levels (basis_panel_levels.cpp): their graphs into the bound target, the order labels
    // over the image, the triangle's list.
    void renderLevels(const core::Curve& curve, const std::vector<std::size_t>& highlighted, double width,
                      double height, double pixelScale);
    void drawLevelLabels(ImDrawList* list, ImVec2 plotMin) const;
    void drawLevelList(const core::Curve& curve, const std::vector<std::size_t>& highlighted, ItemLocator& locator);
    // Strip r of order r (1-based) in plot units, y up from the image's bottom edge: [bottom, bottom + height].
    struct Strip {
        double bottom = 0.0, height = 0.0;
    };
    Strip strip(int order, double imageHeight) const;
    // The top-order functions whose building the levels highlight: the one selected point's
    // (and on a closed curve its wrapped copy's), or none.
    static std::vector<std::size_t> chainOf(const core::Curve& curve, const std::vector<std::size_t>& highlighted);
    // N_{i,order} builds one of the chain's functions: c <= i <= c + k - order.
    bool inChain(const std::vector<std::size_t>& chain, std::size_t i, int order) const;
    static render::Rgba levelColour(const core::Curve& curve, std::size_t i);
    // Every level's graphs for the plot of this size, cached apart from t and the selection.
    const std::vector<std::vector<core::Polyline>>* levelGraphs(const core::Curve& curve, double width, double height,
                                                                double pixelScale);
    struct LevelGraphs {
        std::vector<double> knots;
        int order = 0;
        double from = 0.0, to = 0.0, width = 0.0, height = 0.0, tolerance = 0.0;
        std::vector<std::vector<core::Polyline>> graphs;
    };
    std::optional<LevelGraphs> m_levelGraphs;

    // t's row: "t = 0.2500" as text, or (after a click on it) a field to type t in. pointTip:
    // p(t), for the text's tooltip where the row has no room to show it.
    void drawParameter(core::Interval domain, const std::string& pointTip, ItemLocator& locator);

    double m_t = 0.0;
    std::optional<double> m_tPress;                         // t when the plot was pressed, while t is dragged
    std::string m_escaped;                                  // cancelledByEscape
    std::string m_hoveredExplanation;                       // hoveredExplanation
    bool m_levels = false;                                  // setLevels
    std::optional<core::RecurrenceKnots> m_recurrence;      // the levels' knots, while shown
    std::vector<std::vector<core::RecurrenceValue>> m_triangle;  // at m_t, while the levels are shown
    float m_plotHeight = 0.0f;                              // of the last draw (levelStrip)
    bool m_typingT = false;  // the t field is shown instead of its text
    ImVec2 m_tTextMin{}, m_tTextMax{};  // where the text was drawn last (a click there opens the field)
    int m_focusFrames = 0;   // frames left to give the new t field the keyboard
    std::vector<double> m_values;

    ItemRect m_plotRect{};
    std::string m_splitRefusal;  // setSplitRefusal
    float m_marginRight = kMarginRight;  // of the last draw (marginRight)
    double m_yMin = 0.0, m_yMax = 1.0;  // the plot's b range, of the last render
    /// What the plot image shows: it is drawn again only when one of these changed, so that
    /// idle frames and drags of control points (which leave every b_i as it was) cost nothing
    /// here; a 20,000-point B-spline took half a second a frame in software rendering.
    struct Rendered {
        core::CurveSpec spec;  // compared by core::sameBasisFunctions
        std::vector<std::size_t> highlighted;
        int width = 0, height = 0;
        double t = 0.0, pixelScale = 0.0;
        float marginRight = 0.0f;
        bool levels = false;
    };
    std::optional<Rendered> m_rendered;
    std::size_t m_plotRenders = 0;
    KnotRuler m_ruler;
    std::vector<double> m_requestedKnots;
    core::KnotKind m_requestedKnotKind = core::KnotKind::Clamped;
    float m_weight = 1.0f;  // the slider's value
    std::optional<std::pair<std::size_t, double>> m_weightPreview;
    LegendLayout m_legend;
    std::optional<std::pair<std::size_t, double>> m_followed;  // followWeight's
    std::pair<std::size_t, double> m_requestedWeight{0, 1.0};
    std::unique_ptr<Gpu> m_gpu;
    std::string m_error;
    std::string m_note;
    bool m_noteIsError = false;
};

}  // namespace curvedit::ui
