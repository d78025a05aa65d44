// LinePass: one instance per polyline segment, four vertices making a quad around it, expanded
// in pixels. The fragment stage cuts the quad at each joint's bisector so that every pixel is
// shaded by exactly one segment: no double blending at joints, round joins and caps for free.
uniform int u_first;        // first vertex of the polyline in u_vertices
uniform int u_count;        // its vertex count (>= 2)
uniform bool u_closed;      // the last vertex joins the first
uniform float u_halfWidth;  // framebuffer pixels
uniform bool u_useTint;
uniform samplerBuffer u_tints;  // RGBA8 per vertex, parallel to u_vertices

flat out vec2 v_a;
flat out vec2 v_b;
flat out vec3 v_startCut;  // xy: unit normal of the cut through v_a; z: 1 when there is a cut
flat out vec3 v_endCut;    // the same through v_b
flat out vec4 v_tintA;
flat out vec4 v_tintB;

// Points closer than this (framebuffer pixels) are one point: a segment between them draws
// nothing, and its neighbours join across it.
const float kSamePointPx = 1e-3;

int wrapped(int k) { return u_closed ? (k + u_count) % u_count : k; }
// A vertex with t = +inf (render::breakAfter) ends one polyline and the next starts after it:
// many polylines in one draw. The segments touching it draw nothing and it is nobody's neighbour.
bool isBreak(int k) { return fetchVertex(u_first + wrapped(k)).z > 3.0e38; }
bool exists(int k) { return (u_closed || (k >= 0 && k < u_count)) && !isBreak(k); }
vec2 pixelsOf(int k) { return worldToPixels(fetchVertex(u_first + wrapped(k)).xy); }
bool samePoint(vec2 p, vec2 q) { return distance(p, q) < kSamePointPx; }

// The boundary at joint `a` between segments p->a and a->b: the line through a along the
// bisector of the turn. Both segments call this with the same three points, so they agree on it
// to the bit. Without a usable neighbour there is no cut (a round cap).
vec3 jointCut(vec2 p, vec2 a, vec2 b) {
    vec2 d0 = a - p;
    vec2 d1 = b - a;
    float l0 = length(d0);
    float l1 = length(d1);
    if (l0 < kSamePointPx || l1 < kSamePointPx) return vec3(0.0);
    vec2 n = d0 / l0 + d1 / l1;
    float ln = length(n);
    if (ln < 1e-3) return vec3(d1 / l1, 1.0);  // a hairpin: cut square across
    return vec3(n / ln, 1.0);
}

// The nearest vertex before k that is not the same point as `a` (vertex k), looking past runs
// of repeats: core's tessellation pads each segment's block by repeating its last vertex. Both
// neighbours of a run therefore join across it with the same cut. False at an open end.
bool previousDistinct(int k, vec2 a, out vec2 p) {
    p = a;
    for (int j = k - 1, steps = 0; steps < u_count; --j, ++steps) {
        if (!exists(j)) return false;
        p = pixelsOf(j);
        if (!samePoint(p, a)) return true;
    }
    return false;
}

// The same after vertex k + 1 (which is `b`).
bool nextDistinct(int k, vec2 b, out vec2 n) {
    n = b;
    for (int j = k + 2, steps = 0; steps < u_count; ++j, ++steps) {
        if (!exists(j)) return false;
        n = pixelsOf(j);
        if (!samePoint(n, b)) return true;
    }
    return false;
}

void main() {
    int k = gl_InstanceID;
    if (isBreak(k) || isBreak(k + 1)) {
        gl_Position = vec4(0.0, 0.0, 0.0, 1.0);  // all four corners at one point: no area
        return;
    }
    vec2 a = pixelsOf(k);
    vec2 b = pixelsOf(k + 1);
    v_a = a;
    v_b = b;
    v_startCut = vec3(0.0);
    v_endCut = vec3(0.0);
    v_tintA = vec4(1.0);
    v_tintB = vec4(1.0);
    if (samePoint(a, b)) {  // an empty segment collapses; its neighbours join across it
        gl_Position = pixelsToClip(a);
        return;
    }
    vec2 p, n;
    if (previousDistinct(k, a, p)) v_startCut = jointCut(p, a, b);
    if (nextDistinct(k, b, n)) v_endCut = jointCut(a, b, n);
    if (u_useTint) {
        v_tintA = texelFetch(u_tints, u_first + wrapped(k));
        v_tintB = texelFetch(u_tints, u_first + wrapped(k + 1));
    }

    vec2 dir = normalize(b - a);
    vec2 normal = vec2(-dir.y, dir.x);
    float r = u_halfWidth + 1.0;  // one pixel of margin for the anti-aliased edge
    vec2 end = gl_VertexID < 2 ? a - dir * r : b + dir * r;
    vec2 side = ((gl_VertexID & 1) == 0 ? -normal : normal) * r;
    gl_Position = pixelsToClip(end + side);
}
