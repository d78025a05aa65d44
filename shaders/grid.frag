// GridPass: minor and major grid lines and the two axes, crisp strokes measured in framebuffer
// pixels from the pixel centre.
uniform vec2 u_gridOffset;    // camera centre minus a grid anchor (a multiple of the major step)
uniform float u_minorStep;    // document units
uniform float u_majorStep;
uniform float u_lineHalfWidth;  // framebuffer pixels
uniform float u_axisHalfWidth;
uniform vec2 u_axisPixels;    // framebuffer position of the document origin
uniform vec4 u_minorColour;   // straight alpha
uniform vec4 u_majorColour;
uniform vec4 u_axisXColour;
uniform vec4 u_axisYColour;
out vec4 o_colour;

// Lines are snapped so that their edges fall on pixel boundaries: a 1 px line covers exactly one
// column of pixels instead of smearing over two at half strength. The grid moves by at most half
// a pixel for it, which nobody sees and snapping (in document units) does not depend on.
float snappedLineCoverage(float p, float linePx, float halfWidth) {
    float centre = floor(linePx - halfWidth + 0.5) + halfWidth;
    return strokeCoverage(abs(p - centre), halfWidth);
}

// Coverage of the lattice with this step at pixel p; rel is p in document units from the anchor.
float latticeCoverage(vec2 p, vec2 rel, float step) {
    // The nearest line's position comes from its index, not from p, so that the pixels on both
    // sides compute the very same float and agree on where it snaps.
    vec2 index = floor(rel / step + 0.5);
    vec2 line = (index * step - u_gridOffset) * u_zoom + u_origin;
    return max(snappedLineCoverage(p.x, line.x, u_lineHalfWidth),
               snappedLineCoverage(p.y, line.y, u_lineHalfWidth));
}

void main() {
    vec2 p = gl_FragCoord.xy;
    // Relative to the anchor the numbers stay small, so fract() keeps its precision when the
    // user has panned far from the origin.
    vec2 rel = (p - u_origin) / u_zoom + u_gridOffset;
    vec4 c = premultiply(u_minorColour) * latticeCoverage(p, rel, u_minorStep);
    c = over(premultiply(u_majorColour) * latticeCoverage(p, rel, u_majorStep), c);
    c = over(premultiply(u_axisXColour) * snappedLineCoverage(p.y, u_axisPixels.y, u_axisHalfWidth), c);
    c = over(premultiply(u_axisYColour) * snappedLineCoverage(p.x, u_axisPixels.x, u_axisHalfWidth), c);
    o_colour = c;
}
