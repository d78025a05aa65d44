// Shared by every pass (prepended to each stage by loadProgram): the view transform and helpers.
// Positions are worked in framebuffer pixels (origin bottom-left, y up, like gl_FragCoord):
// document y is up as well, so document -> pixels is one uniform scale and a shift.
uniform vec2 u_center;    // a document point (the camera centre, relative to the vertex origin)...
uniform vec2 u_origin;    // ...and where it lands, in framebuffer pixels
uniform float u_zoom;     // framebuffer pixels per document unit
uniform vec4 u_viewport;  // the canvas rectangle in framebuffer pixels: x, y, width, height

// Subtracting the centre first keeps float precision where the user is looking.
vec2 worldToPixels(vec2 world) { return (world - u_center) * u_zoom + u_origin; }
vec4 pixelsToClip(vec2 pixels) {
    return vec4((pixels - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0, 0.0, 1.0);
}

// Vertices as the tessellation gives them, 3 floats (x, y, t) each, fetched by index: GL 3.3
// has no storage buffers, and a texture buffer lets a segment read its neighbours.
uniform samplerBuffer u_vertices;
vec3 fetchVertex(int i) {
    return vec3(texelFetch(u_vertices, 3 * i).r, texelFetch(u_vertices, 3 * i + 1).r,
                texelFetch(u_vertices, 3 * i + 2).r);
}

// Blending is premultiplied everywhere (GL_ONE, GL_ONE_MINUS_SRC_ALPHA), as ImGui's is.
vec4 premultiply(vec4 c) { return vec4(c.rgb * c.a, c.a); }
vec4 over(vec4 top, vec4 below) { return top + below * (1.0 - top.a); }
// Coverage of a pixel whose centre is `distancePx` from the middle of a stroke: a box filter
// one pixel wide, so a 1 px line through a pixel centre covers exactly that pixel.
float strokeCoverage(float distancePx, float halfWidthPx) {
    return clamp(halfWidthPx + 0.5 - distancePx, 0.0, 1.0);
}
