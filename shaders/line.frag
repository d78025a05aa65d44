// LinePass: distance to the segment gives the anti-aliased coverage; the joint cuts keep each
// pixel to one segment.
uniform vec4 u_colour;       // straight alpha
uniform float u_halfWidth;   // framebuffer pixels, at least 0.5
uniform float u_alphaScale;  // < 1 for strokes thinner than a pixel

flat in vec2 v_a;
flat in vec2 v_b;
flat in vec3 v_startCut;
flat in vec3 v_endCut;
flat in vec4 v_tintA;
flat in vec4 v_tintB;
out vec4 o_colour;

float cutSide(vec2 p, vec2 through, vec3 cut) { return dot(p - through, cut.xy); }

void main() {
    vec2 p = gl_FragCoord.xy;
    // Complementary tests (>= here, < in the neighbour) so a pixel on a cut is drawn once.
    if (v_startCut.z > 0.5 && cutSide(p, v_a, v_startCut) < 0.0) discard;
    if (v_endCut.z > 0.5 && cutSide(p, v_b, v_endCut) >= 0.0) discard;
    vec2 ab = v_b - v_a;
    float l2 = dot(ab, ab);
    float h = l2 > 0.0 ? clamp(dot(p - v_a, ab) / l2, 0.0, 1.0) : 0.0;
    float d = length(p - v_a - h * ab);
    float coverage = strokeCoverage(d, u_halfWidth) * u_alphaScale;
    if (coverage <= 0.0) discard;
    o_colour = premultiply(u_colour * mix(v_tintA, v_tintB, h)) * coverage;
}
