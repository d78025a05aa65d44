// SurfacePass control-point markers: a round fill inside an outline ring, anti-aliased.
uniform vec4 u_fill;  // straight alpha
uniform vec4 u_hoveredFill;
uniform vec4 u_selectedFill;
uniform vec4 u_outline;
uniform float u_outlineWidth;  // framebuffer pixels
uniform float u_opacity;       // < 1 for markers hidden behind the surface

noperspective in vec2 v_offsetPx;
flat in int v_state;
flat in float v_radius;
out vec4 o_colour;

void main() {
    float d = length(v_offsetPx);
    float outer = strokeCoverage(d, v_radius);
    if (outer <= 0.0) discard;
    float inner = strokeCoverage(d, v_radius - u_outlineWidth);
    vec4 fill = v_state == 2 ? u_selectedFill : (v_state == 1 ? u_hoveredFill : u_fill);
    o_colour = mix(premultiply(u_outline), premultiply(fill), inner) * outer * u_opacity;
}
