// The after_hit stage: the colour of a hit once shaded, changed by what lies between it and the eye
// (core/main.glsl calls it on a hit, after after_shade).
//
//     STAGE_AFTER_HIT(colour, h) -> vec3
//
// An effect declaring `stage=after_hit` provides `vec3 NAME_after_hit(vec3 colour, Hit h)`. The shader
// builder names the scene's effects of this stage, in file-name order, STAGE_AFTER_HIT_EFFECT_0 to
// STAGE_AFTER_HIT_EFFECT_3: `#define STAGE_AFTER_HIT_EFFECT_0 NAME_after_hit`. The hook passes the colour
// through each in turn, in that order. Without any, the colour as it came.
#ifndef STAGE_AFTER_HIT
#ifdef STAGE_AFTER_HIT_EFFECT_0
#define STAGE_AFTER_HIT_SIGNATURE(f) vec3 f(vec3 colour, Hit h)
#define STAGE_AFTER_HIT_CALL(f) colour = f(colour, h);
#include "core/stage_effects.glsl" as STAGE_AFTER_HIT
vec3 stage_after_hit(vec3 colour, Hit h) {
    STAGE_AFTER_HIT_CALLS
    return colour;
}
#define STAGE_AFTER_HIT(colour, h) stage_after_hit(colour, h)
#else
#define STAGE_AFTER_HIT(colour, h) (colour)
#endif
#endif
