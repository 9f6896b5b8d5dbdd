// The effects of one stage, declared and called in turn (the template of core/stages/NAME.glsl, which
// splices it as STAGE_NAME where the builder named an effect of the stage: every stage_effects_ below
// becomes STAGE_NAME_). The stage's file defines first
//   stage_effects_SIGNATURE(f)   an effect function's declaration, named f: `float f(Hit h, vec3 n)`
//   stage_effects_CALL(f)        the statement that calls f and combines its value by the stage's rule:
//                                `value *= f(h, n);` (product), `colour = f(colour, h);` (chain), `f(h, n);`
// and the builder names the effects stage_effects_EFFECT_0 to _3, in file-name order. This declares each
// (the effects' files may come later), and defines stage_effects_CALLS: CALL of each, in that order.
stage_effects_SIGNATURE(stage_effects_EFFECT_0);
#ifdef stage_effects_EFFECT_1
stage_effects_SIGNATURE(stage_effects_EFFECT_1);
#define stage_effects_CALL_1 stage_effects_CALL(stage_effects_EFFECT_1)
#else
#define stage_effects_CALL_1
#endif
#ifdef stage_effects_EFFECT_2
stage_effects_SIGNATURE(stage_effects_EFFECT_2);
#define stage_effects_CALL_2 stage_effects_CALL(stage_effects_EFFECT_2)
#else
#define stage_effects_CALL_2
#endif
#ifdef stage_effects_EFFECT_3
stage_effects_SIGNATURE(stage_effects_EFFECT_3);
#define stage_effects_CALL_3 stage_effects_CALL(stage_effects_EFFECT_3)
#else
#define stage_effects_CALL_3
#endif
#define stage_effects_CALLS stage_effects_CALL(stage_effects_EFFECT_0) stage_effects_CALL_1 stage_effects_CALL_2 stage_effects_CALL_3
