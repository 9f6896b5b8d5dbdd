// Entry point of the DE probe pass: the scene's DE at points read from a float texture, one per fragment.
// Tests compare it with the float64 reference DEs; the explorer could use it for the DE at the camera.
uniform sampler2D u_probe_points; // rgb = a point in scene space
layout(location = 0) out vec4 out_probe; // x = DE, y = iterations run, z = orbit radius, w = scene_bound()

void main() {
    vec3 p = texelFetch(u_probe_points, ivec2(gl_FragCoord.xy), 0).xyz;
    Orbit orbit;
    float d = de_with_orbit(p, orbit);
    out_probe = vec4(d, float(orbit.iterations), orbit.radius, scene_bound());
}
