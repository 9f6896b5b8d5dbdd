// @section hybrid "Formulas chained in one orbit with one running derivative (scenes with a [hybrid] table)"
// A chain of slots, each a formula with its own parameters and its own iterations. A formula takes part
// by declaring `// @fractal hybrid=true` and providing void NAME_map(inout vec3 z, inout float dr): one
// step z -> f(z), dr -> |f'| dr, without the constant. Every iteration steps one slot's formula, adds
// c (the point) and 1 to the derivative; at the end the DE is hybrid_distance().
//
// The log DE measures from the escape-time set, log r_count = log(bailout), as mandelbulb_de does: seen
// from iteration m, that level is log(bailout) g^(m - count), g the growth of log r over the last step
// (n for a power-n bulb far out, near 1 for a box). Without it the DE treated the set's own surface as
// log r = 0, and a little before the surface (1e-5 to 1e-2 of the bound) 3-4% of the Mandelbox-Mandelbulb
// hybrid's DE balls held set points at its step factor, 8-13% of the three-slot chain's; with it, none.
//
// Which slot takes iteration i: the slots take turns in order, 0, 1, ..., then 0 again; a turn is
// `repeat` iterations in a row, and a slot takes turns only in the iterations of its range
// (from <= i < to, declared in core/hybrid_slot.glsl); a slot whose turn is over, or that is out of its
// range, passes it to the next. That depends on the slots' tables alone, the same for every pixel, so
// the renderer works it out once (hybrid_build.schedule(), which the float64 reference uses too) and
// hands it over as u_hybrid_schedule: measured, this draws the two-slot scene in 128 ms at 640x360
// where working the turns out per iteration in GLSL took 157 ms.
//
// The shader builder (src/fractalview/compose/hybrid_build.py) includes slot k's formula as
// `fractals/NAME.glsl as hk` (a slot's range is no part of the program: core/hybrid_slot.glsl declares its
// keys, and the schedule above is worked out from them), then the slot's link of the chain,
// `core/hybrid_link.glsl as hk`, and defines the hooks this file calls, before including it:
//   HYBRID_SLOTS                  the number of slots (at most 6)
//   HYBRID_MAP                    the last slot's hk_chain_map(slot, z, dr): slot `slot`'s step
//   HYBRID_STEP_FACTOR            the last slot's hk_chain_step_factor(): the smallest of the slots'
// A slot the builder does not include takes no iteration and no part in the step factor.
#define SCENE_GIVEN // scene_de, scene_bound and SCENE_STEP_FACTOR are this file's (core/distance.glsl)
uniform int u_hybrid_schedule[64]; // the slot of each iteration (engine uniform: see above)
uniform int hybrid_iterations;       // @param min=1 max=64 default=12 "Iterations of the chained orbit"
uniform float hybrid_bailout;        // @param min=2 max=1000 default=8 "Escape radius of the chained orbit"
uniform float hybrid_bound;          // @param min=0.5 max=100 default=4 "Radius of a sphere holding the hybrid (verified by tests/test_hybrid.py for the shipped scenes)"
uniform float hybrid_step_factor;    // @param min=0.1 max=1 default=1 "Extra step factor for the hybrid, on top of the formulas' own"
// @option de choices=log|linear default=log "DE form at escape: 0.5 r log r / dr (Mandelbulb-like) or r / dr (Mandelbox-like)"

// One step of slot k's formula (the last slot's chain, core/hybrid_link.glsl; no slot: none).
void hybrid_map(int k, inout vec3 z, inout float dr) {
#ifdef HYBRID_MAP
    HYBRID_MAP(k, z, dr);
#endif
}

// The smallest of the formulas' declared step factors.
#ifndef HYBRID_STEP_FACTOR
#define HYBRID_STEP_FACTOR() 1.0
#endif

// r and dr at escape (or after the last iteration); level: the set's log r as seen from there.
float hybrid_distance(float r, float dr, float level) {
#ifdef HYBRID_DE_LINEAR
    return safe_div(r, dr);
#else
    return 0.5 * (safe_log(r) - level) * safe_div(r, dr);
#endif
}

real scene_de(vec3r point, inout Orbit orbit) {
    vec3 c = vec3(point);
    vec3 z = c;
    float dr = 1.0;
    float r = length(z);
    orbit.degree = 2.0;
    int count = min(iteration_limit(hybrid_iterations), 64);
    float before = r;
    int m = 0;
    for (; m < count && r <= hybrid_bailout; m++) {
        before = r;
        hybrid_map(u_hybrid_schedule[m], z, dr);
        z += c;
        dr = min(dr + 1.0, SAFE_HUGE);
        r = length(z);
        orbit_step(orbit, z);
    }
    float growth = max(safe_log(r) / max(safe_log(before), 1e-3), 1.0);
    // (a point past the bailout takes no step: no growth to go by, and its DE is far from the set anyway)
    float level = m > 0 ? safe_log(hybrid_bailout) * pow(growth, float(m - count)) : 0.0;
    return hybrid_distance(r, dr, level);
}

float scene_bound() { return hybrid_bound; }

#define SCENE_STEP_FACTOR (HYBRID_STEP_FACTOR() * hybrid_step_factor)
