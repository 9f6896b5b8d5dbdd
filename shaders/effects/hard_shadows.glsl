// @effect stage=visibility excludes=soft_shadows "Hard shadows from the sun: one shadow ray per lit pixel"
#include "core/shadow_march.glsl"

float hard_shadows_visibility(vec3r p, vec3 n, vec3 l, real t) {
    return shadow_march(p, n, l, 0.0, t);
}
