// The ray marcher: sphere tracing inside the fractal's bounding sphere, with a pixel-footprint epsilon,
// optionally over-relaxed (Keinert et al. 2014, "Enhanced Sphere Tracing": step omega * d, and when the
// new unbounding sphere does not overlap the last one, step back and continue with omega = 1).
struct Hit {
    bool hit;
    float t;       // ray length to the hit (or to where marching stopped)
    vec3 p;        // the hit point
    float d;       // the DE there (under the hit epsilon, not zero: surface effects offset by it)
    int steps;     // DE evaluations on the primary ray
    float closest; // smallest DE / t seen along the ray (angular closest approach, for glow)
    Orbit orbit;   // the orbit at the hit, for colouring
};

// The part of the ray worth marching: inside the bounding sphere (unless disabled) and max_distance.
bool march_span(vec3 ro, vec3 rd, out vec2 span) {
#ifdef QUALITY_BOUNDING_NONE
    span = vec2(0.0, quality_max_distance);
    return true;
#else
    if (!sphere_span(ro, rd, scene_bound(), span)) return false;
    span = vec2(max(span.x, 0.0), min(span.y, quality_max_distance));
    return span.y > span.x;
#endif
}

Hit march(vec3 ro, vec3 rd) {
    Hit h = Hit(false, SAFE_HUGE, ro, SAFE_HUGE, 0, SAFE_HUGE, orbit_start());
    vec2 span;
    if (!march_span(ro, rd, span)) return h;
    // March from where the ray enters the bound: a far camera then loses no precision in p.
    float t0 = span.x;
    float t_end = span.y - t0;
    vec3 origin = ro + rd * t0;
    float step_scale = quality_step_factor * SCENE_STEP_FACTOR;
    float footprint = quality_epsilon * pixel_angle();
    float omega = quality_relaxation;
    float previous_d = 0.0, step_length = 0.0;
    float t = 0.0;
    Orbit orbit = orbit_start();
    float d = SAFE_HUGE;
    for (int i = 0; i < quality_max_steps; i++) {
        vec3 p = origin + rd * t;
        d = de_with_orbit(p, orbit);
        h.steps += 1;
        bool overshot = omega > 1.0 && abs(d) + previous_d < step_length;
        if (overshot) {
            step_length -= omega * step_length;  // back into the last safe sphere
            omega = 1.0;
        } else {
            step_length = d * step_scale * omega;
        }
        previous_d = abs(d);
        float eps = max(footprint * (t0 + t), float_resolution(p));
#ifdef FX_GLOW
        h.closest = min(h.closest, max(d, 0.0) / max(t0 + t, eps));
#endif
        if (!overshot && d < eps) break;
        t += step_length;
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
