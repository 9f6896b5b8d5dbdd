// Visibility of the sun from a surface point: 0 in shadow, 1 lit. k <= 0 gives a hard shadow;
// k > 0 a penumbra from the closest approach of the shadow ray, min(k * d / t) (Quilez).
float shadow_march(vec3r p, vec3 n, vec3 l, float k, real t_surface) {
    real eps = max(real(quality_shadow_epsilon * pixel_angle()) * t_surface, float_resolution(p));
    vec3r origin = p + vec3r(n) * (2.0 * eps);
    vec2r span;
    if (!sphere_span(origin, l, scene_bound(), span)) return 1.0;
    float visibility = 1.0;
    real t = 2.0 * eps;
    real step_scale = real(quality_step_factor * SCENE_STEP_FACTOR);  // as the primary march: thin parts
    for (int i = 0; i < quality_shadow_steps; i++) {
        real d = de(origin + vec3r(l) * t);
        if (d < eps) return 0.0;
        if (k > 0.0) visibility = min(visibility, k * float(d / t));
        t += d * step_scale;
        if (t > span.y) break;
    }
    return clamp(visibility, 0.0, 1.0);
}
