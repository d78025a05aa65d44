// PointPass: one instance per point, a quad of the marker's size plus an anti-aliasing margin.
uniform int u_first;     // first point in u_vertices
uniform float u_radius;  // framebuffer pixels

flat out vec2 v_centre;

void main() {
    vec2 c = worldToPixels(fetchVertex(u_first + gl_InstanceID).xy);
    v_centre = c;
    float r = u_radius + 1.0;
    vec2 corner = vec2((gl_VertexID & 1) == 0 ? -r : r, gl_VertexID < 2 ? -r : r);
    gl_Position = pixelsToClip(c + corner);
}
