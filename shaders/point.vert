// PointPass: one instance per point, a quad of the marker's size plus an anti-aliasing margin.
uniform int u_first;     // first point in u_vertices
uniform float u_radius;  // framebuffer pixels
uniform bool u_useTint;
uniform samplerBuffer u_tints;  // RGBA8 per point, parallel to u_vertices

flat out vec2 v_centre;
flat out vec4 v_tint;

void main() {
    vec2 c = worldToPixels(fetchVertex(u_first + gl_InstanceID).xy);
    v_centre = c;
    v_tint = u_useTint ? texelFetch(u_tints, u_first + gl_InstanceID) : vec4(1.0);
    float r = u_radius + 1.0;
    vec2 corner = vec2((gl_VertexID & 1) == 0 ? -r : r, gl_VertexID < 2 ? -r : r);
    gl_Position = pixelsToClip(c + corner);
}
