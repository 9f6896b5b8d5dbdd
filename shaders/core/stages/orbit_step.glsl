// The orbit_step stage: each iteration of every fractal's DE (core/orbit.glsl's orbit_step() calls it with
// the new z). What an effect keeps along the orbit it keeps in a slot of Orbit (orbit.trap).
//
//     STAGE_ORBIT_STEP(orbit, z)
//
// An effect declaring `stage=orbit_step` provides `void NAME_orbit_step(inout Orbit orbit, vec3 z)`. The
// shader builder names the scene's effects of this stage, in file-name order, STAGE_ORBIT_STEP_EFFECT_0 to
// STAGE_ORBIT_STEP_EFFECT_3: `#define STAGE_ORBIT_STEP_EFFECT_0 NAME_orbit_step`. The hook calls each in
// turn, in that order (a statement). Without any, nothing.
#ifndef STAGE_ORBIT_STEP
#ifdef STAGE_ORBIT_STEP_EFFECT_0
#define STAGE_ORBIT_STEP_SIGNATURE(f) void f(inout Orbit orbit, vec3 z)
#define STAGE_ORBIT_STEP_CALL(f) f(orbit, z);
#include "core/stage_effects.glsl" as STAGE_ORBIT_STEP
void stage_orbit_step(inout Orbit orbit, vec3 z) {
    STAGE_ORBIT_STEP_CALLS
}
#define STAGE_ORBIT_STEP(orbit, z) stage_orbit_step(orbit, z)
#else
#define STAGE_ORBIT_STEP(orbit, z)
#endif
#endif
