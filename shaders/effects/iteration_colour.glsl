// @effect excludes=orbit_trap "Smooth (continuous) iteration count: colour bands that follow the escape time"
#define HAS_SURFACE_COLOUR
uniform float iteration_colour_scale; // @param min=0.001 max=10 default=0.1 "Palette position per iteration"

vec3 surface_colour(Orbit orbit) {
    // n + 1 - log(log|z|) / log(degree): the fractional part makes the bands continuous.
    float r = max(orbit.radius, 1.0001);
    float smooth_count = float(orbit.iterations) + 1.0 - safe_log(safe_log(r)) / safe_log(max(orbit.degree, 1.0001));
    return palette(iteration_colour_scale * smooth_count);
}
