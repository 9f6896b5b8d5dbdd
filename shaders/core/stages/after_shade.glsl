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
vec3 STAGE_AFTER_SHADE_EFFECT_0(vec3 colour, Hit h, vec3 n, vec3 rd);  // declared here: the effects' files may come later
#ifdef STAGE_AFTER_SHADE_EFFECT_1
vec3 STAGE_AFTER_SHADE_EFFECT_1(vec3 colour, Hit h, vec3 n, vec3 rd);
#endif
#ifdef STAGE_AFTER_SHADE_EFFECT_2
vec3 STAGE_AFTER_SHADE_EFFECT_2(vec3 colour, Hit h, vec3 n, vec3 rd);
#endif
#ifdef STAGE_AFTER_SHADE_EFFECT_3
vec3 STAGE_AFTER_SHADE_EFFECT_3(vec3 colour, Hit h, vec3 n, vec3 rd);
#endif
vec3 stage_after_shade(vec3 colour, Hit h, vec3 n, vec3 rd) {
    colour = STAGE_AFTER_SHADE_EFFECT_0(colour, h, n, rd);
#ifdef STAGE_AFTER_SHADE_EFFECT_1
    colour = STAGE_AFTER_SHADE_EFFECT_1(colour, h, n, rd);
#endif
#ifdef STAGE_AFTER_SHADE_EFFECT_2
    colour = STAGE_AFTER_SHADE_EFFECT_2(colour, h, n, rd);
#endif
#ifdef STAGE_AFTER_SHADE_EFFECT_3
    colour = STAGE_AFTER_SHADE_EFFECT_3(colour, h, n, rd);
#endif
    return colour;
}
#define STAGE_AFTER_SHADE(colour, h, n, rd) stage_after_shade(colour, h, n, rd)
#else
#define STAGE_AFTER_SHADE(colour, h, n, rd) (colour)
#endif
#endif
