// The after_shade stage: what a surface adds of other light, e.g. a mirror image (core/main.glsl calls it
// on a hit, right after the sun, the sky and the lights, before after_hit; rd the camera ray).
//
//     STAGE_AFTER_SHADE(colour, h, n, rd) -> vec3
//
// An effect declaring `stage=after_shade` provides `vec3 NAME_after_shade(vec3 colour, Hit h, vec3 n, vec3
// rd)`. The shader builder names the scene's effects of this stage, in file-name order,
// STAGE_AFTER_SHADE_EFFECT_0 to STAGE_AFTER_SHADE_EFFECT_3: `#define STAGE_AFTER_SHADE_EFFECT_0
// NAME_after_shade`. The hook passes the colour through each in turn, in that order. Without any, the
// colour as it came.
#ifndef STAGE_AFTER_SHADE
#ifdef STAGE_AFTER_SHADE_EFFECT_0
#define STAGE_AFTER_SHADE_SIGNATURE(f) vec3 f(vec3 colour, Hit h, vec3 n, vec3 rd)
#define STAGE_AFTER_SHADE_CALL(f) colour = f(colour, h, n, rd);
#include "core/stage_effects.glsl" as STAGE_AFTER_SHADE
vec3 stage_after_shade(vec3 colour, Hit h, vec3 n, vec3 rd) {
    STAGE_AFTER_SHADE_CALLS
    return colour;
}
#define STAGE_AFTER_SHADE(colour, h, n, rd) stage_after_shade(colour, h, n, rd)
#else
#define STAGE_AFTER_SHADE(colour, h, n, rd) (colour)
#endif
#endif
