// The occlusion stage: how much of the sky's ambient light reaches a hit, 0 to 1 (core/main.glsl calls it
// on a hit, after the sun's visibility; it is also output 5's x).
//
//     STAGE_OCCLUSION(h, n) -> float
//
// An effect declaring `stage=occlusion` provides `float NAME_occlusion(Hit h, vec3 n)`. The shader builder
// names the scene's effects of this stage, in file-name order, STAGE_OCCLUSION_EFFECT_0 to
// STAGE_OCCLUSION_EFFECT_3: `#define STAGE_OCCLUSION_EFFECT_0 NAME_occlusion`. The hook is their product.
// Without any, 1.0: all of the sky's light.
#ifndef STAGE_OCCLUSION
#ifdef STAGE_OCCLUSION_EFFECT_0
#define STAGE_OCCLUSION_SIGNATURE(f) float f(Hit h, vec3 n)
#define STAGE_OCCLUSION_CALL(f) value *= f(h, n);
#include "core/stage_effects.glsl" as STAGE_OCCLUSION
float stage_occlusion(Hit h, vec3 n) {
    float value = 1.0;
    STAGE_OCCLUSION_CALLS
    return value;
}
#define STAGE_OCCLUSION(h, n) stage_occlusion(h, n)
#else
#define STAGE_OCCLUSION(h, n) 1.0
#endif
#endif
