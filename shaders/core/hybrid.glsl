// @section hybrid "Two formulas chained in one orbit with one running derivative (scenes with a [hybrid] table)"
// The glue the shader builder writes for a hybrid calls FIRST_map or SECOND_map for each iteration, as
// hybrid_second_at() says, adds c (the point) and 1 to the derivative, then takes hybrid_distance().
// A formula takes part by declaring `// @fractal hybrid=true` and providing
// void NAME_map(inout vec3 z, inout float dr): one step z -> f(z), dr -> |f'| dr, without the constant.
uniform int hybrid_iterations;       // @param min=1 max=64 default=12 "Iterations of the chained orbit"
uniform int hybrid_first_iterations; // @param min=0 max=64 default=2 "ranges: iterations of the first formula before the second takes over"
uniform float hybrid_bailout;        // @param min=2 max=1000 default=8 "Escape radius of the chained orbit"
uniform float hybrid_bound;          // @param min=0.5 max=100 default=4 "Radius of a sphere holding the hybrid (verified by tests/test_hybrid.py for the shipped scene)"
uniform float hybrid_step_factor;    // @param min=0.1 max=1 default=1 "Extra step factor for the hybrid, on top of the formulas' own"
// @option mode choices=alternate|ranges default=ranges "alternate: first, second, first, ...; ranges: the first formula, then the second"
// @option de choices=log|linear default=log "DE form at escape: 0.5 r log r / dr (Mandelbulb-like) or r / dr (Mandelbox-like)"

bool hybrid_second_at(int i) {
#ifdef HYBRID_MODE_ALTERNATE
    return i % 2 == 1;
#else
    return i >= hybrid_first_iterations;
#endif
}

float hybrid_distance(float r, float dr) {
#ifdef HYBRID_DE_LINEAR
    return safe_div(r, dr);
#else
    return 0.5 * safe_log(r) * safe_div(r, dr);
#endif
}
