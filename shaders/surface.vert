// SurfacePass, the surface: positions and normals to view space for lighting there.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_viewProj;
uniform mat4 u_view;

out vec3 v_positionView;
out vec3 v_normalView;

void main() {
    v_positionView = (u_view * vec4(a_position, 1.0)).xyz;
    // The view matrix is a rotation and a shift, so it turns normals as it turns directions.
    v_normalView = mat3(u_view) * a_normal;
    gl_Position = u_viewProj * vec4(a_position, 1.0);
}
