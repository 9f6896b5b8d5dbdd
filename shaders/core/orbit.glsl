// What a fractal's iteration leaves behind for colouring, passed explicitly (inout), never a global.
struct Orbit {
    int iterations;  // iterations run
    float radius;    // |z| when the iteration stopped
    float degree;    // growth exponent of the map (2 for z^2 + c), for smooth iteration counts
    float trap;      // smallest orbit-trap distance seen (only kept when orbit-trap colouring is on)
};

#ifdef FX_ORBIT_TRAP
float orbit_trap_distance(vec3 z); // defined in effects/orbit_trap.glsl
#endif

int g_fractal_iterations = 0; // every iteration of every DE evaluation of this pixel (an AOV)

Orbit orbit_start() {
    return Orbit(0, 0.0, 2.0, SAFE_HUGE);
}

// Call once per iteration with the new z.
void orbit_step(inout Orbit orbit, vec3 z) {
    orbit.iterations += 1;
    g_fractal_iterations += 1;
    orbit.radius = length(z);
#ifdef FX_ORBIT_TRAP
    orbit.trap = min(orbit.trap, orbit_trap_distance(z));
#endif
}
