#version 330 core
// `fractalview bench mesh` (src/fractalview/bench/mesh.py): the triangle mesh of the Menger sponge, drawn
// from the Menger scene's camera to compare with the ray marcher. Positions in scene space.
uniform mat4 u_view_projection;
in vec3 in_position;
in vec3 in_normal;
out vec3 v_normal;

void main() {
    v_normal = in_normal;
    gl_Position = u_view_projection * vec4(in_position, 1.0);
}
