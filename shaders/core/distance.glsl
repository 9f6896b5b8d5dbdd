// The scene's distance, as every core routine sees it. scene_de() and scene_bound() come from the
// fractal glue the shader builder writes; this file only counts the evaluations (an AOV for the benchmarks).
int g_de_evals = 0;

float de_with_orbit(vec3 p, out Orbit orbit) {
    g_de_evals += 1;
    orbit = orbit_start();
    return scene_de(p, orbit);
}

float de(vec3 p) {
    Orbit unused;
    return de_with_orbit(p, unused);
}

// Where the ray (ro, rd) is inside the sphere |p| < radius: span = (t_enter, t_exit). False if it misses.
// Measured from the chord's midpoint, which stays accurate for a camera far from the sphere.
bool sphere_span(vec3 ro, vec3 rd, float radius, out vec2 span) {
    float b = dot(ro, rd);
    vec3 nearest = ro - b * rd;
    float h = radius * radius - dot(nearest, nearest);
    if (h < 0.0) return false;
    h = sqrt(h);
    span = vec2(-b - h, -b + h);
    return span.y > 0.0;
}
