// The stage of the lights' shadows: how much of a light reaches a hit, 0 to 1 (core/lights.glsl calls it
// for each light that casts shadows, where the hit faces it: l the unit vector towards the light, reach its
// distance, SAFE_HUGE for a directional one). An effect holds its function under #ifdef LIGHTS.
//
//     STAGE_LIGHT_VISIBILITY(p, n, l, t, reach) -> float
//
// An effect declaring `stage=light_visibility` provides `float NAME_light_visibility(vec3r p, vec3 n, vec3
// l, real t, real reach)`. The shader builder names the scene's effects of this stage, in file-name order,
// STAGE_LIGHT_VISIBILITY_EFFECT_0 to STAGE_LIGHT_VISIBILITY_EFFECT_3: `#define
// STAGE_LIGHT_VISIBILITY_EFFECT_0 NAME_light_visibility`. The hook is their product. Without any, 1.0: all
// of the light.
#ifndef STAGE_LIGHT_VISIBILITY
#ifdef STAGE_LIGHT_VISIBILITY_EFFECT_0
#define STAGE_LIGHT_VISIBILITY_SIGNATURE(f) float f(vec3r p, vec3 n, vec3 l, real t, real reach)
#define STAGE_LIGHT_VISIBILITY_CALL(f) value *= f(p, n, l, t, reach);
#include "core/stage_effects.glsl" as STAGE_LIGHT_VISIBILITY
float stage_light_visibility(vec3r p, vec3 n, vec3 l, real t, real reach) {
    float value = 1.0;
    STAGE_LIGHT_VISIBILITY_CALLS
    return value;
}
#define STAGE_LIGHT_VISIBILITY(p, n, l, t, reach) stage_light_visibility(p, n, l, t, reach)
#else
#define STAGE_LIGHT_VISIBILITY(p, n, l, t, reach) 1.0
#endif
#endif
