#version 330 core
// `fractalview bench mesh`: one Lambert light (the scene's sun) on the ray marcher's default surface colour,
// plus a constant ambient term, encoded with gamma 2.2.
uniform vec3 u_sun; // unit vector towards the sun
in vec3 v_normal;
out vec4 colour;

void main() {
    float diffuse = max(dot(normalize(v_normal), u_sun), 0.0);
    vec3 linear = vec3(0.85, 0.55, 0.3) * (0.25 + diffuse);
    colour = vec4(pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
