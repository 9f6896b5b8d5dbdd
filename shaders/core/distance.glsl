// The scene's distance, as every core routine sees it. scene_de() and scene_bound() come from the
// fractal glue the shader builder writes; this file only counts the evaluations (an AOV for the benchmarks).
int g_de_evals = 0;

real de_with_orbit(vec3r p, out Orbit orbit) {
    g_de_evals += 1;
    orbit = orbit_start();
    return scene_de(p, orbit);
}

real de(vec3r p) {
    Orbit unused;
    return de_with_orbit(p, unused);
}

// Where the ray (ro, rd) is inside the sphere |p| < radius: span = (t_enter, t_exit). False if it misses.
// Measured from the chord's midpoint, which stays accurate for a camera far from the sphere.
bool sphere_span(vec3r ro, vec3 rd, float radius, out vec2r span) {
    real b = dot(ro, vec3r(rd));
    vec3r nearest = ro - b * vec3r(rd);
    real h = real(radius) * real(radius) - dot(nearest, nearest);
    if (h < 0.0) return false;
    h = sqrt(h);
    span = vec2r(-b - h, -b + h);
    return span.y > 0.0;
}
