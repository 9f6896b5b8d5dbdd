// The surface colour stage: the albedo of a hit, in place of the material's base colour (core/main.glsl
// calls it on a hit, right after the material; an effect that marches rays of its own may call it at what
// they meet).
//
//     STAGE_SURFACE_COLOUR(value, h, n) -> vec3
//
// An effect declaring `stage=surface_colour` provides `vec3 NAME_surface_colour(Hit h, vec3 n)`. The shader
// builder names the scene's effects of this stage, in file-name order, STAGE_SURFACE_COLOUR_EFFECT_0 (one
// at most: those providing it exclude each other, and the builder refuses two): `#define
// STAGE_SURFACE_COLOUR_EFFECT_0 NAME_surface_colour`. The hook is that effect's value, in place of `value`.
// Without any, the material's base colour (value).
#ifndef STAGE_SURFACE_COLOUR
#ifdef STAGE_SURFACE_COLOUR_EFFECT_0
#define STAGE_SURFACE_COLOUR_SIGNATURE(f) vec3 f(Hit h, vec3 n)
STAGE_SURFACE_COLOUR_SIGNATURE(STAGE_SURFACE_COLOUR_EFFECT_0);  // declared here: the effect's file may come later
#define STAGE_SURFACE_COLOUR(value, h, n) STAGE_SURFACE_COLOUR_EFFECT_0(h, n)
#else
#define STAGE_SURFACE_COLOUR(value, h, n) (value)
#endif
#endif
