// PointPass: a round (or diamond) marker, fill inside an outline ring, both anti-aliased.
uniform vec4 u_fill;           // straight alpha; alpha 0 gives an outlined ring
uniform vec4 u_outline;
uniform float u_radius;        // framebuffer pixels, outer edge
uniform float u_outlineWidth;  // framebuffer pixels; 0 for a plain disc
uniform bool u_diamond;        // |x| + |y| <= radius instead of a disc

flat in vec2 v_centre;
flat in vec4 v_tint;  // multiplies fill and outline (one draw for markers of many colours)
out vec4 o_colour;

void main() {
    vec2 p = gl_FragCoord.xy - v_centre;
    // A diamond's edge |x| + |y| = r is (|x| + |y| - r) / sqrt(2) away, measured square to it:
    // the same anti-aliasing and outline width as the disc, with the corners at the radius.
    const float kHalfRoot2 = 0.70710678;
    float d = u_diamond ? (abs(p.x) + abs(p.y)) * kHalfRoot2 : length(p);
    float radius = u_diamond ? u_radius * kHalfRoot2 : u_radius;
    float outer = strokeCoverage(d, radius);
    float inner = strokeCoverage(d, radius - u_outlineWidth);
    if (outer <= 0.0) discard;
    o_colour = mix(premultiply(u_outline * v_tint), premultiply(u_fill * v_tint), inner) * outer;
}
