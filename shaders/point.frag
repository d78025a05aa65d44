// PointPass: a round marker, fill inside an outline ring, both anti-aliased.
uniform vec4 u_fill;           // straight alpha; alpha 0 gives an outlined ring
uniform vec4 u_outline;
uniform float u_radius;        // framebuffer pixels, outer edge
uniform float u_outlineWidth;  // framebuffer pixels; 0 for a plain disc

flat in vec2 v_centre;
flat in vec4 v_tint;  // multiplies fill and outline (one draw for markers of many colours)
out vec4 o_colour;

void main() {
    float d = length(gl_FragCoord.xy - v_centre);
    float outer = strokeCoverage(d, u_radius);
    float inner = strokeCoverage(d, u_radius - u_outlineWidth);
    if (outer <= 0.0) discard;
    o_colour = mix(premultiply(u_outline * v_tint), premultiply(u_fill * v_tint), inner) * outer;
}
