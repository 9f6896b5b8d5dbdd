// The lights besides the sun ([[lights]] of a scene: up to 3, light_build.MAX_LIGHTS). The shader builder
// (src/fractalview/compose/light_build.py) includes, for a scene with lights (LIGHTS) only, light k's kind
// file as `lights/KIND.glsl as lk` and its link, `core/light_link.glsl as lk` (its share, added to the
// lights' before it), then this file, and defines the hook it reads:
//   LIGHTS_SHADE    the last light's lk_shade: every light's share of a hit's colour
// Their shadow rays' DE evaluations count as shadows (core/main.glsl).
vec3 lights_shade(Hit h, vec3 n, vec3 view, vec3 albedo, float specular_strength) {
#ifdef LIGHTS_SHADE
    return LIGHTS_SHADE(h, n, view, albedo, specular_strength);
#else
    return vec3(0.0);
#endif
}
