// @effect stage=visibility,light_visibility excludes=soft_shadows "Hard shadows from the sun and the lights: one shadow ray per lit pixel and light"
#include "core/shadow_march.glsl"

float hard_shadows_visibility(vec3r p, vec3 n, vec3 l, real t) {
    return shadow_march(p, n, l, 0.0, t);
}

// A light's shadow rays (core/light_link.glsl): a program without lights has none of this.
#ifdef LIGHTS
float hard_shadows_light_visibility(vec3r p, vec3 n, vec3 l, real t, real reach) {
    return shadow_march_to(p, n, l, 0.0, t, reach);
}
#endif
