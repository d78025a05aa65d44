// SurfacePass control-point markers: one screen-aligned quad per control, with the depth of the
// front of a ball of the marker's size, so a control lying on the surface is not cut by it.
layout(location = 0) in vec3 a_centre;

uniform mat4 u_viewProj;
uniform vec2 u_viewportPx;  // framebuffer pixels
uniform float u_radius;     // framebuffer pixels, outer edge
uniform int u_hovered;      // instance index, -1 for none
uniform int u_selected;
uniform vec3 u_eye;             // world space
uniform float u_worldPerPixel;  // world units per framebuffer pixel at unit depth

noperspective out vec2 v_offsetPx;
flat out int v_state;  // 0 plain, 1 hovered, 2 selected
flat out float v_radius;

void main() {
    vec4 c = u_viewProj * vec4(a_centre, 1.0);
    v_state = gl_InstanceID == u_selected ? 2 : (gl_InstanceID == u_hovered ? 1 : 0);
    // Highlighted markers grow, so the hit is visible even under a finger-sized cursor.
    v_radius = v_state == 0 ? u_radius : u_radius * 1.35;
    float r = v_radius + 1.0;
    vec2 corner = vec2((gl_VertexID & 1) == 0 ? -r : r, gl_VertexID < 2 ? -r : r);
    v_offsetPx = corner;
    if (c.z + c.w < 0.0) {  // behind the near plane: not drawn
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
        return;
    }
    vec3 toEye = u_eye - a_centre;
    vec3 front = a_centre + normalize(toEye) * min(v_radius * c.w * u_worldPerPixel, 0.5 * length(toEye));
    vec4 f = u_viewProj * vec4(front, 1.0);
    gl_Position = vec4(c.xy + corner / (0.5 * u_viewportPx) * c.w, f.z / f.w * c.w, c.w);
}
