// @effect stage=visibility,light_visibility excludes=hard_shadows "Soft shadows with a penumbra: min(k d / t) along the shadow ray"
#include "core/shadow_march.glsl"
uniform float soft_shadows_k; // @param min=1 max=256 default=16 "Penumbra factor k: larger is sharper"

float soft_shadows_visibility(vec3r p, vec3 n, vec3 l, real t) {
    return shadow_march(p, n, l, soft_shadows_k, t);
}

// A light's shadow rays (core/light_link.glsl): a program without lights has none of this.
#ifdef LIGHTS
float soft_shadows_light_visibility(vec3r p, vec3 n, vec3 l, real t, real reach) {
    return shadow_march_to(p, n, l, soft_shadows_k, t, reach);
}
#endif
