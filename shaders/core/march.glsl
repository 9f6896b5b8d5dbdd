// The ray marcher: sphere tracing inside the fractal's bounding sphere, with a pixel-footprint epsilon.
struct Hit {
    bool hit;
    float t;       // ray length to the hit (or to where marching stopped)
    vec3 p;        // the hit point
    float d;       // the DE there (under the hit epsilon, not zero: surface effects offset by it)
    int steps;     // DE evaluations on the primary ray
    float closest; // smallest DE / t seen along the ray (angular closest approach, for glow)
    Orbit orbit;   // the orbit at the hit, for colouring
};

Hit march(vec3 ro, vec3 rd) {
    Hit h = Hit(false, SAFE_HUGE, ro, SAFE_HUGE, 0, SAFE_HUGE, orbit_start());
    vec2 span;
    if (!sphere_span(ro, rd, scene_bound(), span)) return h;
    // March from where the ray enters the bound: a far camera then loses no precision in p.
    float t0 = max(span.x, 0.0);
    float t_end = min(span.y, quality_max_distance) - t0;
    if (t_end <= 0.0) return h;
    vec3 origin = ro + rd * t0;
    float step_scale = quality_step_factor * SCENE_STEP_FACTOR;
    float footprint = quality_epsilon * pixel_angle();
    float t = 0.0;
    Orbit orbit = orbit_start();
    float d = SAFE_HUGE;
    for (int i = 0; i < quality_max_steps; i++) {
        vec3 p = origin + rd * t;
        d = de_with_orbit(p, orbit);
        h.steps += 1;
        float eps = max(footprint * (t0 + t), float_resolution(p));
#ifdef FX_GLOW
        h.closest = min(h.closest, max(d, 0.0) / max(t0 + t, eps));
#endif
        if (d < eps) {
            h.hit = true;
            break;
        }
        t += d * step_scale;
        if (t > t_end) {
            h.t = t0 + t;
            return h;
        }
    }
    // A hit, or out of steps while still inside the bound: the ray is crawling along a surface.
    h.hit = true;
    h.t = t0 + t;
    h.p = origin + rd * t;
    h.d = d;
    h.orbit = orbit;
    return h;
}
