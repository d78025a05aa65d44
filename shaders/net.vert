// SurfacePass lines (isolines, patch borders, floor, control net): one instance per 3D segment,
// four vertices making a quad around it, widened in pixels after projection.
layout(location = 0) in vec3 a_start;
layout(location = 1) in vec3 a_end;

uniform mat4 u_viewProj;
uniform vec2 u_viewportPx;   // framebuffer pixels
uniform float u_halfWidth;   // framebuffer pixels

noperspective out float v_acrossPx;  // signed distance from the middle of the stroke

// Distance to the near plane in clip space (z = -w there): negative behind it.
float nearDistance(vec4 c) { return c.z + c.w; }

void main() {
    vec4 a = u_viewProj * vec4(a_start, 1.0);
    vec4 b = u_viewProj * vec4(a_end, 1.0);
    // A segment crossing the near plane is cut there; one wholly behind it collapses.
    float da = nearDistance(a), db = nearDistance(b);
    if (da < 0.0 && db < 0.0) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
        v_acrossPx = 0.0;
        return;
    }
    if (da < 0.0) a = mix(a, b, da / (da - db));
    if (db < 0.0) b = mix(b, a, db / (db - da));

    vec2 halfPx = 0.5 * u_viewportPx;
    vec2 sa = a.xy / a.w * halfPx;
    vec2 sb = b.xy / b.w * halfPx;
    vec2 d = sb - sa;
    float len = length(d);
    vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
    vec2 normal = vec2(-dir.y, dir.x);
    float r = u_halfWidth + 1.0;  // one pixel of margin for the anti-aliased edge
    bool atEnd = gl_VertexID >= 2;
    float side = (gl_VertexID & 1) == 0 ? -1.0 : 1.0;
    // Half a width past each end closes the notch on the outside of a joint.
    vec2 offsetPx = normal * side * r + dir * (atEnd ? 0.5 : -0.5) * u_halfWidth;
    vec4 c = atEnd ? b : a;
    v_acrossPx = side * r;
    gl_Position = c + vec4(offsetPx / halfPx * c.w, 0.0, 0.0);
}
