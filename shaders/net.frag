// SurfacePass lines: box-filtered coverage across the stroke, premultiplied.
uniform vec4 u_colour;       // straight alpha
uniform float u_halfWidth;   // framebuffer pixels, at least 0.5
uniform float u_alphaScale;  // < 1 for strokes thinner than a pixel

noperspective in float v_acrossPx;
out vec4 o_colour;

void main() {
    float coverage = strokeCoverage(abs(v_acrossPx), u_halfWidth) * u_alphaScale;
    if (coverage <= 0.0) discard;
    o_colour = premultiply(u_colour) * coverage;
}
