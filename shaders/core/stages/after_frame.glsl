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
vec3 STAGE_AFTER_FRAME_EFFECT_0(vec3 colour, Hit h);  // declared here: the effects' files may come later
#ifdef STAGE_AFTER_FRAME_EFFECT_1
vec3 STAGE_AFTER_FRAME_EFFECT_1(vec3 colour, Hit h);
#endif
#ifdef STAGE_AFTER_FRAME_EFFECT_2
vec3 STAGE_AFTER_FRAME_EFFECT_2(vec3 colour, Hit h);
#endif
#ifdef STAGE_AFTER_FRAME_EFFECT_3
vec3 STAGE_AFTER_FRAME_EFFECT_3(vec3 colour, Hit h);
#endif
vec3 stage_after_frame(vec3 colour, Hit h) {
    colour = STAGE_AFTER_FRAME_EFFECT_0(colour, h);
#ifdef STAGE_AFTER_FRAME_EFFECT_1
    colour = STAGE_AFTER_FRAME_EFFECT_1(colour, h);
#endif
#ifdef STAGE_AFTER_FRAME_EFFECT_2
    colour = STAGE_AFTER_FRAME_EFFECT_2(colour, h);
#endif
#ifdef STAGE_AFTER_FRAME_EFFECT_3
    colour = STAGE_AFTER_FRAME_EFFECT_3(colour, h);
#endif
    return colour;
}
#define STAGE_AFTER_FRAME(colour, h) stage_after_frame(colour, h)
#else
#define STAGE_AFTER_FRAME(colour, h) (colour)
#endif
#endif
