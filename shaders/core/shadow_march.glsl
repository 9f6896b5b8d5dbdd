// Visibility of the sun from a surface point: 0 in shadow, 1 lit. k <= 0 gives a hard shadow;
// k > 0 a penumbra from the closest approach of the shadow ray, min(k * d / t) (Quilez).
float shadow_march(vec3 p, vec3 n, vec3 l, float k, float t_surface) {
    float eps = max(quality_shadow_epsilon * pixel_angle() * t_surface, float_resolution(p));
    vec3 origin = p + n * (2.0 * eps);
    vec2 span;
    if (!sphere_span(origin, l, scene_bound(), span)) return 1.0;
    float visibility = 1.0;
    float t = 2.0 * eps;
    for (int i = 0; i < quality_shadow_steps; i++) {
        float d = de(origin + l * t);
        if (d < eps) return 0.0;
        if (k > 0.0) visibility = min(visibility, k * d / t);
        t += d;
        if (t > span.y) break;
    }
    return clamp(visibility, 0.0, 1.0);
}
