// @effect stage=surface_colour excludes=orbit_trap "Smooth (continuous) iteration count: colour bands that follow the escape time"
uniform float iteration_colour_scale; // @param min=0.001 max=10 default=0.1 "Palette position per iteration"

vec3 iteration_colour_surface_colour(Hit h, vec3 n) {
    // n + 1 - log(log|z|) / log(degree): the fractional part makes the bands continuous.
    float r = max(h.orbit.radius, 1.0001);
    float smooth_count = float(h.orbit.iterations) + 1.0 - safe_log(safe_log(r)) / safe_log(max(h.orbit.degree, 1.0001));
    return palette(iteration_colour_scale * smooth_count);
}
