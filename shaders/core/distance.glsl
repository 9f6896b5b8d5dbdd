// The scene's distance, as every core routine sees it. scene_de(p, orbit), scene_bound() and
// SCENE_STEP_FACTOR come from the scene's file, spliced before the library (core/fractal.glsl for one
// fractal, core/hybrid.glsl for a chain of formulas, core/tree_root.glsl for a tree of objects), which
// defines SCENE_GIVEN; without one, core/default_scene.glsl's sphere, so that core/main.glsl compiles alone.
// This file only counts the evaluations (an AOV for the benchmarks).
#ifndef SCENE_GIVEN
#include "core/default_scene.glsl"
#endif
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
