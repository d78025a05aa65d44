// GridPass: the canvas grid (minor and major lines with zoom-adaptive spacing) and the axes.
#pragma once
#include "core/result.h"
#include "render/gl_objects.h"
#include "render/grid_spacing.h"
#include "render/palette.h"
#include "render/pass_common.h"
#include "render/view.h"

namespace curvedit::render {

struct GridStyle {
    Rgba minor = kDarkPalette.gridMinor;
    Rgba major = kDarkPalette.gridMajor;
    Rgba axisX = kDarkPalette.axisX;
    Rgba axisY = kDarkPalette.axisY;
    float lineWidthPx = 1.0f;       ///< logical pixels
    float axisWidthPx = 1.5f;
    float minMinorSpacingPx = 12.0f;  ///< logical pixels between minor lines, at least
};

class GridPass {
public:
    static core::Result<GridPass> create();

    /// Covers the view's canvas with the grid, blended over what is there.
    void draw(const View& view, const GridStyle& style);

private:
    explicit GridPass(Program program);

    Program m_program;
    VertexArray m_vao;
    ViewUniforms m_view;
    GLint m_gridOffset, m_minorStep, m_majorStep, m_lineHalfWidth, m_axisHalfWidth, m_axisPixels,
        m_minorColour, m_majorColour, m_axisXColour, m_axisYColour;
};

}  // namespace curvedit::render
