// The visibility stage: how much of the sun reaches a hit, 0 to 1 (core/main.glsl calls it on a hit that
// faces the sun: p the point, n its normal, l the unit vector towards the sun, t the ray length).
//
//     STAGE_VISIBILITY(p, n, l, t) -> float
//
// An effect declaring `stage=visibility` provides `float NAME_visibility(vec3r p, vec3 n, vec3 l, real t)`.
// The shader builder names the scene's effects of this stage, in file-name order, STAGE_VISIBILITY_EFFECT_0
// to STAGE_VISIBILITY_EFFECT_3: `#define STAGE_VISIBILITY_EFFECT_0 NAME_visibility`. The hook is their
// product. Without any, 1.0: all of the sun.
#ifndef STAGE_VISIBILITY
#ifdef STAGE_VISIBILITY_EFFECT_0
#define STAGE_VISIBILITY_SIGNATURE(f) float f(vec3r p, vec3 n, vec3 l, real t)
#define STAGE_VISIBILITY_CALL(f) value *= f(p, n, l, t);
#include "core/stage_effects.glsl" as STAGE_VISIBILITY
float stage_visibility(vec3r p, vec3 n, vec3 l, real t) {
    float value = 1.0;
    STAGE_VISIBILITY_CALLS
    return value;
}
#define STAGE_VISIBILITY(p, n, l, t) stage_visibility(p, n, l, t)
#else
#define STAGE_VISIBILITY(p, n, l, t) 1.0
#endif
#endif
