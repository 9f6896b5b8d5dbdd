// The lights besides the sun ([[lights]] of a scene: up to 3, light_build.MAX_LIGHTS). The shader builder
// (src/fractalview/light_build.py) includes light k's kind file as `lights/KIND.glsl as lk`, then defines
// the hooks this file reads, and includes it only for a scene with lights (LIGHTS):
//   LIGHT_k(p, l, reach)   light k's radiance at p, l towards it, reach its distance: lk_light(p, l, reach)
//   LIGHT_k_SHADOWS        light k casts shadows: its shadow rays are the light_visibility stage (the
//                          scene's shadow effect), so without a shadow effect no light casts shadows
// Each light is Blinn-Phong, as the sun is, on the surface's albedo and specular; a light only sees what
// faces it, so shadow rays go only there. Their DE evaluations count as shadows (core/main.glsl).
#include "core/stages/light_visibility.glsl"

vec3 light_share(vec3 radiance, vec3 l, vec3 n, vec3 view, vec3 albedo, float specular_strength) {
    vec2 lit = blinn_phong(n, l, view);
    return radiance * (albedo * lit.x + specular_strength * lit.y);
}

vec3 lights_shade(Hit h, vec3 n, vec3 view, vec3 albedo, float specular_strength) {
    vec3 p = vec3(h.p), l, radiance, sum = vec3(0.0);
    float reach;
#ifdef LIGHT_0
    radiance = LIGHT_0(p, l, reach);
#ifdef LIGHT_0_SHADOWS
    if (dot(n, l) > 0.0) radiance *= STAGE_LIGHT_VISIBILITY(h.p, n, l, h.t, real(reach));
#endif
    sum += light_share(radiance, l, n, view, albedo, specular_strength);
#endif
#ifdef LIGHT_1
    radiance = LIGHT_1(p, l, reach);
#ifdef LIGHT_1_SHADOWS
    if (dot(n, l) > 0.0) radiance *= STAGE_LIGHT_VISIBILITY(h.p, n, l, h.t, real(reach));
#endif
    sum += light_share(radiance, l, n, view, albedo, specular_strength);
#endif
#ifdef LIGHT_2
    radiance = LIGHT_2(p, l, reach);
#ifdef LIGHT_2_SHADOWS
    if (dot(n, l) > 0.0) radiance *= STAGE_LIGHT_VISIBILITY(h.p, n, l, h.t, real(reach));
#endif
    sum += light_share(radiance, l, n, view, albedo, specular_strength);
#endif
    return sum;
}
