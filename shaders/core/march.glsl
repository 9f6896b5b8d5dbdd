// The ray marcher: sphere tracing inside the fractal's bounding sphere, with a pixel-footprint epsilon,
// optionally over-relaxed (Keinert et al. 2014, "Enhanced Sphere Tracing": step omega * d, and when the
// new unbounding sphere does not overlap the last one, step back and continue with omega = 1).
struct Hit {
    bool hit;
    real t;        // ray length to the hit (or to where marching stopped)
    vec3r p;       // the hit point
    real d;        // the DE there (under the hit epsilon, not zero: surface effects offset by it)
    int steps;     // DE evaluations on the primary ray
    float closest; // smallest DE / t seen along the ray (angular closest approach; SAFE_HUGE unless a
                   // march_step effect keeps it)
    Orbit orbit;   // the orbit at the hit, for colouring
};

// The march_step stage's hook, called in march(): declared here, after the struct its effects take (their
// files come after the library, so that they may use all of it: the stage file declares their functions).
#include "core/stages/march_step.glsl"

// The part of the ray worth marching: inside the bounding sphere (unless disabled, or the scene is
// unbounded: scene_bound() < 0, as for an infinite repetition) and max_distance.
bool march_span(vec3r ro, vec3 rd, out vec2r span) {
#ifdef QUALITY_BOUNDING_NONE
    span = vec2r(0.0, quality_max_distance);
    return true;
#else
    float bound = scene_bound();
    if (bound < 0.0) {
        span = vec2r(0.0, quality_max_distance);
        return true;
    }
    if (!sphere_span(ro, rd, bound, span)) return false;
    span = vec2r(max(span.x, 0.0), min(span.y, real(quality_max_distance)));
    return span.y > span.x;
#endif
}

Hit march(vec3r ro, vec3 rd) {
    Hit h = Hit(false, real(SAFE_HUGE), ro, real(SAFE_HUGE), 0, SAFE_HUGE, orbit_start());
    vec2r span;
    if (!march_span(ro, rd, span)) return h;
    // March from where the ray enters the bound: a far camera then loses no precision in p.
    real t0 = span.x;
#ifdef CONE_PREPASS
    // Start where the cone pre-pass (core/cone_main.glsl) has shown that no ray of this pixel's block meets
    // the surface, nor comes within its hit epsilon of it; a block whose cone crossed the bound misses.
    t0 = max(t0, cone_start());
    if (t0 >= span.y) return h;
#endif
    real t_end = span.y - t0;
    vec3r origin = ro + vec3r(rd) * t0;
    real step_scale = real(quality_step_factor * SCENE_STEP_FACTOR);
    real footprint = real(quality_epsilon * footprint_angle());
    real omega = real(quality_relaxation);
    real previous_d = 0.0, step_length = 0.0;
    real t = 0.0;
    Orbit orbit = orbit_start();
    real d = real(SAFE_HUGE);
    for (int i = 0; i < quality_max_steps; i++) {
        vec3r p = origin + vec3r(rd) * t;
        d = de_with_orbit(p, orbit);
        h.steps += 1;
        // Overshot: the new unbounding sphere does not reach the last one, or the step landed inside
        // (for a plane the spheres touch exactly, so only the sign tells).
        bool overshot = omega > 1.0 && (d < 0.0 || abs(d) + previous_d < step_length);
        if (overshot) {
            step_length -= omega * step_length;  // back into the last safe sphere
            omega = 1.0;
        } else {
            step_length = d * step_scale * omega;
        }
        previous_d = abs(d);
        real eps = max(footprint * (t0 + t), float_resolution(p));
        STAGE_MARCH_STEP(h, t0 + t, d, eps);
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
    h.p = origin + vec3r(rd) * t;
    h.d = d;
    h.orbit = orbit;
    return h;
}
