// GridPass: minor and major grid lines and the two axes, each a box-filtered stroke measured in
// framebuffer pixels from the pixel centre.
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

// Distance in pixels from `rel` (document units from the anchor) to the nearest line of the
// lattice with this step, along x and y.
vec2 latticeDistance(vec2 rel, float step) {
    return abs(fract(rel / step + 0.5) - 0.5) * step * u_zoom;
}

float latticeCoverage(vec2 rel, float step) {
    vec2 d = latticeDistance(rel, step);
    return max(strokeCoverage(d.x, u_lineHalfWidth), strokeCoverage(d.y, u_lineHalfWidth));
}

void main() {
    vec2 p = gl_FragCoord.xy;
    // Relative to the anchor the numbers stay small, so fract() keeps its precision when the
    // user has panned far from the origin.
    vec2 rel = (p - u_origin) / u_zoom + u_gridOffset;
    vec4 c = premultiply(u_minorColour) * latticeCoverage(rel, u_minorStep);
    c = over(premultiply(u_majorColour) * latticeCoverage(rel, u_majorStep), c);
    c = over(premultiply(u_axisXColour) * strokeCoverage(abs(p.y - u_axisPixels.y), u_axisHalfWidth), c);
    c = over(premultiply(u_axisYColour) * strokeCoverage(abs(p.x - u_axisPixels.x), u_axisHalfWidth), c);
    o_colour = c;
}
