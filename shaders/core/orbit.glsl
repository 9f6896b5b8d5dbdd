// What a fractal's iteration leaves behind for colouring, passed explicitly (inout), never a global.
struct Orbit {
    int iterations;  // iterations run
    float radius;    // |z| when the iteration stopped
    float degree;    // growth exponent of the map (2 for z^2 + c), for smooth iteration counts
    float trap;      // smallest orbit-trap distance seen (SAFE_HUGE unless an orbit_step effect keeps it)
};

// The orbit_step stage's hook, called below: declared here, after the struct its effects take (their files
// come after the library, so that they may use all of it: the stage file declares their functions).
#include "core/stages/orbit_step.glsl"

int g_fractal_iterations = 0; // every iteration of every DE evaluation of this pixel (an AOV)

Orbit orbit_start() {
    return Orbit(0, 0.0, 2.0, SAFE_HUGE);
}

// Call once per iteration with the new z.
void orbit_step(inout Orbit orbit, vec3 z) {
    orbit.iterations += 1;
    g_fractal_iterations += 1;
    orbit.radius = length(z);
    STAGE_ORBIT_STEP(orbit, z);
}
