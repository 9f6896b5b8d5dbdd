// Per-pixel entry point. Each effect appears here only inside its own #ifdef, so an effect the scene
// does not ask for is not in the program at all.
layout(location = 0) out vec4 out_colour; // sRGB colour
layout(location = 1) out vec4 out_aux;    // ray length (-1 on a miss), steps, DE evaluations, iterations
layout(location = 2) out vec4 out_normal; // surface normal (0 on a miss)
layout(location = 3) out vec4 out_stages; // DE evaluations by stage: march, normal, shadows, occlusion

void main() {
    vec2 pixel = gl_FragCoord.xy + u_tile_origin + u_jitter;
    vec3 rd = camera_direction(pixel);
    Hit h = march(u_cam_pos, rd);
    vec4 stages = vec4(float(g_de_evals), 0.0, 0.0, 0.0);
    vec3 colour;
    vec3 n = vec3(0.0);
    if (h.hit) {
        n = surface_normal(h.p, h.t, rd);
        stages.y = float(g_de_evals) - stages.x;
        g_material = material_at(vec3(h.p));
        vec3 albedo = g_material.base;
#ifdef HAS_SURFACE_COLOUR
        albedo = surface_colour(h.orbit);
#endif
        float visibility = 1.0;
#ifdef HAS_SHADOWS
        visibility = light_visibility(h.p, n, sun_direction(), h.t);
#endif
        stages.z = float(g_de_evals) - stages.x - stages.y;
        float occlusion = 1.0;
#ifdef FX_AO
        occlusion *= ao_sampled(h, n);
#endif
#ifdef FX_AO_STEPS
        occlusion *= ao_from_steps(h.steps);
#endif
        stages.w = float(g_de_evals) - stages.x - stages.y - stages.z;
        colour = shade(albedo, g_material.specular, n, -rd, visibility, occlusion);
#ifdef FX_FOG
        colour = apply_fog(colour, float(h.t));
#endif
    } else {
        colour = sky(rd);
    }
#ifdef FX_GLOW
    colour = apply_glow(colour, h.closest);
#endif
#ifdef FX_STEP_TINT
    colour = apply_step_tint(colour, h.steps);
#endif
    out_colour = vec4(encode_srgb(colour), 1.0);
    out_aux = vec4(h.hit ? float(h.t) : -1.0, float(h.steps), float(g_de_evals), float(g_fractal_iterations));
    out_normal = vec4(n, 0.0);
    out_stages = stages;
}
