// The march_step stage: each step of the primary march and of any march() (core/march.glsl calls it after
// each DE evaluation: t the ray length, d the DE there, eps the hit threshold). What an effect keeps along
// the ray it keeps in a slot of Hit (h.closest), for a later stage.
//
//     STAGE_MARCH_STEP(h, t, d, eps)
//
// An effect declaring `stage=march_step` provides `void NAME_march_step(inout Hit h, real t, real d, real
// eps)`. The shader builder names the scene's effects of this stage, in file-name order,
// STAGE_MARCH_STEP_EFFECT_0 to STAGE_MARCH_STEP_EFFECT_3: `#define STAGE_MARCH_STEP_EFFECT_0
// NAME_march_step`. The hook calls each in turn, in that order (a statement). Without any, nothing.
#ifndef STAGE_MARCH_STEP
#ifdef STAGE_MARCH_STEP_EFFECT_0
#define STAGE_MARCH_STEP_SIGNATURE(f) void f(inout Hit h, real t, real d, real eps)
#define STAGE_MARCH_STEP_CALL(f) f(h, t, d, eps);
#include "core/stage_effects.glsl" as STAGE_MARCH_STEP
void stage_march_step(inout Hit h, real t, real d, real eps) {
    STAGE_MARCH_STEP_CALLS
}
#define STAGE_MARCH_STEP(h, t, d, eps) stage_march_step(h, t, d, eps)
#else
#define STAGE_MARCH_STEP(h, t, d, eps)
#endif
#endif
