// The after_frame stage: every pixel's colour, hit or sky, last (core/main.glsl calls it before the image
// transform; h.hit says which).
//
//     STAGE_AFTER_FRAME(colour, h) -> vec3
//
// An effect declaring `stage=after_frame` provides `vec3 NAME_after_frame(vec3 colour, Hit h)`. The shader
// builder names the scene's effects of this stage, in file-name order, STAGE_AFTER_FRAME_EFFECT_0 to
// STAGE_AFTER_FRAME_EFFECT_3: `#define STAGE_AFTER_FRAME_EFFECT_0 NAME_after_frame`. The hook passes the
// colour through each in turn, in that order. Without any, the colour as it came.
#ifndef STAGE_AFTER_FRAME
#ifdef STAGE_AFTER_FRAME_EFFECT_0
#define STAGE_AFTER_FRAME_SIGNATURE(f) vec3 f(vec3 colour, Hit h)
#define STAGE_AFTER_FRAME_CALL(f) colour = f(colour, h);
#include "core/stage_effects.glsl" as STAGE_AFTER_FRAME
vec3 stage_after_frame(vec3 colour, Hit h) {
    STAGE_AFTER_FRAME_CALLS
    return colour;
}
#define STAGE_AFTER_FRAME(colour, h) stage_after_frame(colour, h)
#else
#define STAGE_AFTER_FRAME(colour, h) (colour)
#endif
#endif
