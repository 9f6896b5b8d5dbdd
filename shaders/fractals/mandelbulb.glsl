// @fractal "Power-n Mandelbulb (White and Nylander's triplex power), z -> z^n + c; or its Julia set with a fixed c"
// DE: 0.5 log(r) r / dr with the scalar running derivative dr -> n r^(n-1) dr + 1 (no + 1 in the Julia
// variant, where c does not depend on the point).
// Step factor 1, though the DE is not strictly a lower bound (about 0.6% of balls in the lower-bound
// test's sampling hold set points, in both variants): see LOWER_BOUND in reference/mandelbulb.py.
uniform float mandelbulb_power;      // @param min=2 max=16 default=8 group=Shape "Exponent n of the triplex power"
uniform int mandelbulb_iterations;   // @param min=1 max=64 default=12 group=Shape "Iterations of z -> z^n + c"
uniform float mandelbulb_bailout;    // @param min=2 max=64 default=4 group=Shape "Escape radius"
uniform bool mandelbulb_julia;       // @param default=false group=Julia "Julia variant: add the constant julia_c instead of the point"
uniform vec3 mandelbulb_julia_c;     // @param min=-2 max=2 default=0.4,-0.5,0.3 group=Julia "The Julia variant's constant c"

const float mandelbulb_step_factor = 1.0;

// Every orbit of a point with |c| > 2^(1/(n-1)) escapes, so the set lies inside that sphere.
// Julia: |z^n + c| >= |z|^n - |c|, which exceeds |z| by a gain that grows with |z| once
// |z|^(n-1) > 1 + |c| (then |z| > 1, and |z|^n > |z| (1 + |c|) >= |z| + |c|): the Julia set lies
// inside |z| <= (1 + |c|)^(1/(n-1)), and so does every orbit that stays bounded. Checked with 60
// iterations and an escape radius of 1e6 from 200000 points in 1.4x that radius, for eight (n, c):
// no bounded orbit started beyond it (for n = 8, c = (0.4, -0.5, 0.3) the set reaches 0.989 of it).
float mandelbulb_julia_radius() {
    return pow(1.0 + length(mandelbulb_julia_c), 1.0 / (mandelbulb_power - 1.0));
}

float mandelbulb_bound() {
    if (mandelbulb_julia) return 1.05 * mandelbulb_julia_radius();
    return 1.05 * pow(2.0, 1.0 / (mandelbulb_power - 1.0));
}

// z^n in spherical coordinates: radius to the n, both angles times n.
vec3 mandelbulb_triplex_power(vec3 z, float r, float n) {
    float theta = n * safe_acos(safe_div(z.z, r));
    float phi = n * safe_atan(z.y, z.x);
    return safe_pow(r, n) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
}

float mandelbulb_de(vec3 p, inout Orbit orbit) {
    float n = mandelbulb_power;
    orbit.degree = n;
    vec3 c = mandelbulb_julia ? mandelbulb_julia_c : p;
    float dc = mandelbulb_julia ? 0.0 : 1.0;
    // The Julia set can reach past the bailout for a large c: escape no nearer than its radius.
    float bailout = mandelbulb_julia ? max(mandelbulb_bailout, mandelbulb_julia_radius()) : mandelbulb_bailout;
    vec3 z = p;
    float dr = 1.0;
    float r = length(z);
    int count = iteration_limit(mandelbulb_iterations);
    for (int i = 0; i < count && r <= bailout; i++) {
        dr = min(n * safe_pow(r, n - 1.0) * dr + dc, SAFE_HUGE);
        z = mandelbulb_triplex_power(z, r, n) + c;
        r = length(z);
        orbit_step(orbit, z);
    }
    return safe_div(0.5 * safe_log(r) * r, dr); // dr >= 1, but 0 from a Julia orbit's critical point z = 0 on
}
