// Entry point of the DE probe pass: the scene's DE at points read from a float texture, one per fragment.
// Tests compare it with the float64 reference DEs; the explorer could use it for the DE at the camera.
// Alone, with no scene file before it, it compiles on core/distance.glsl's default scene.
#include "core/prelude.glsl"
#include "core/library.glsl"
uniform sampler2D u_probe_points;    // rgb = a point in scene space (float32 part)
uniform sampler2D u_probe_points_lo; // rgb = what float32 lost of it (used under double precision)
layout(location = 0) out vec4 out_probe; // x = DE, y = iterations run, z = orbit radius, w = scene_bound()

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    vec3r p = vec3r(texelFetch(u_probe_points, texel, 0).xyz) + vec3r(texelFetch(u_probe_points_lo, texel, 0).xyz);
    Orbit orbit;
    real d = de_with_orbit(p, orbit);
    out_probe = vec4(float(d), float(orbit.iterations), orbit.radius, scene_bound());
}
