// Visibility of a light from a surface point: 0 in shadow, 1 lit. k <= 0 gives a hard shadow;
// k > 0 a penumbra from the closest approach of the shadow ray, min(k * d / t) (Quilez).
// The ray ends where the scene's march would (march_span: the bound, or max_distance where the scene is
// unbounded, as a ground plane is) and, for a point light, at the light: `reach`, its distance.
float shadow_march_to(vec3r p, vec3 n, vec3 l, float k, real t_surface, real reach) {
    real eps = max(real(quality_shadow_epsilon * footprint_angle()) * t_surface, float_resolution(p));
    vec3r origin = p + vec3r(n) * (2.0 * eps);
    vec2r span;
    if (!march_span(origin, l, span)) return 1.0;
    real t_end = min(span.y, reach);
    float visibility = 1.0;
    real t = 2.0 * eps;
    real step_scale = real(quality_step_factor * SCENE_STEP_FACTOR);  // as the primary march: thin parts
    // Blocked once the DE falls under eps, or under half what it was at the first step: a conservative
    // DE (well under the true distance, as the Mandelbulb's is near its surface) reads under eps two eps
    // off the surface, and a fine hit epsilon puts the hit on the surface, so the ray would shadow itself
    // (final's Mandelbulb: 2.0 shadow evaluations a lit pixel, its surface 25% darker). Under half the
    // first DE, the ray has come nearer to some surface than where it started.
    real blocked = eps;
    for (int i = 0; i < quality_shadow_steps; i++) {
        real d = de(origin + vec3r(l) * t);
        if (i == 0) blocked = min(eps, 0.5 * d);
        if (d < blocked || d <= 0.0) return 0.0;
        if (k > 0.0) visibility = min(visibility, k * float(d / t));
        t += d * step_scale;
        if (t > t_end) break;
    }
    return clamp(visibility, 0.0, 1.0);
}

// The sun's: no end but the scene's.
float shadow_march(vec3r p, vec3 n, vec3 l, float k, real t_surface) {
    return shadow_march_to(p, n, l, k, t_surface, real(SAFE_HUGE));
}
