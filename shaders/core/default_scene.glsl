// The scene when no scene file comes before the library: a unit sphere, so that core/main.glsl composed
// alone (included right after #version) is the plain renderer, and the core compiles without
// any fractal, hybrid or tree of objects.
real scene_de(vec3r p, inout Orbit orbit) {
    return length(p) - 1.0;
}

float scene_bound() {
    return 2.0;
}

#define SCENE_STEP_FACTOR 1.0
