// SurfacePass, the surface: two-sided Lambert from a key light above the camera's left shoulder
// and a dim headlight, plus a small Blinn-Phong highlight. Front and back get their own colours.
uniform vec4 u_front;  // straight alpha; the side du x dv points to
uniform vec4 u_back;

in vec3 v_positionView;
in vec3 v_normalView;
out vec4 o_colour;

const vec3 kKeyLight = normalize(vec3(-0.45, 0.75, 0.5));  // view space, towards the light

void main() {
    vec3 toEye = normalize(-v_positionView);
    float len = length(v_normalView);
    // A degenerate patch corner has no normal: light it as if it faced the eye.
    vec3 n = len > 1e-6 ? v_normalView / len : toEye;
    if (!gl_FrontFacing) n = -n;
    vec3 base = gl_FrontFacing ? u_front.rgb : u_back.rgb;
    float key = max(dot(n, kKeyLight), 0.0);
    float head = max(dot(n, toEye), 0.0);
    float spec = pow(max(dot(n, normalize(kKeyLight + toEye)), 0.0), 40.0);
    vec3 c = base * (0.16 + 0.66 * key + 0.28 * head) + vec3(0.22 * spec);
    o_colour = vec4(min(c, vec3(1.0)), 1.0);
}
