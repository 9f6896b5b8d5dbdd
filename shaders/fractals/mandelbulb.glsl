// @fractal hybrid=true precision=float,double "Power-n Mandelbulb (White and Nylander's triplex power), z -> z^n + c; or its Julia set with a fixed c"
// DE: 0.5 log(r) r / dr with the scalar running derivative dr -> n r^(n-1) dr + 1 (no + 1 in the Julia
// variant, where c does not depend on the point).
// Double precision: for a whole power n the triplex power is (z + i rho)^n and ((x + i y) / rho)^n in
// complex arithmetic (rho = |z.xy|), with no trigonometry, so the orbit runs in double; a fractional
// power in a double scene computes its orbit in float.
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
vec3 mandelbulb_triplex_power_trig(vec3 z, float r, float n) {
    float theta = n * safe_acos(safe_div(z.z, r));
    float phi = n * safe_atan(z.y, z.x);
    return safe_pow(r, n) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
}

bool mandelbulb_whole_power() {
    return fract(mandelbulb_power) == 0.0;
}

// z^n and n r^(n-1) in the working precision: complex powers in double when n is whole.
vec3r mandelbulb_triplex_power(vec3r z, real r) {
#ifdef QUALITY_PRECISION_DOUBLE
    if (mandelbulb_whole_power()) {
        int n = int(mandelbulb_power);
        real rho = length(z.xy);
        vec2r polar = cPowInt(vec2r(z.z, rho), n);                  // r^n (cos n theta, sin n theta)
        vec2r turn = cPowInt(rho > 0.0 ? z.xy / rho : vec2r(1.0, 0.0), n); // (cos n phi, sin n phi)
        return vec3r(polar.y * turn.x, polar.y * turn.y, polar.x);
    }
#endif
    return vec3r(mandelbulb_triplex_power_trig(vec3(z), float(r), mandelbulb_power));
}

real mandelbulb_derivative_gain(real r) {
#ifdef QUALITY_PRECISION_DOUBLE
    if (mandelbulb_whole_power()) return real(mandelbulb_power) * powInt(r, int(mandelbulb_power) - 1);
#endif
    return real(mandelbulb_power * safe_pow(float(r), mandelbulb_power - 1.0));
}

#ifndef QUALITY_PRECISION_DOUBLE
// One step without the constant, for hybrids: z -> z^n, dr -> n r^(n-1) dr.
void mandelbulb_map(inout vec3 z, inout float dr) {
    float r = length(z);
    dr = dr * mandelbulb_derivative_gain(r);
    z = mandelbulb_triplex_power(z, r);
}
#endif

real mandelbulb_de(vec3r p, inout Orbit orbit) {
    orbit.degree = mandelbulb_power;
    vec3r c = mandelbulb_julia ? vec3r(mandelbulb_julia_c) : p;
    real dc = mandelbulb_julia ? 0.0 : 1.0;
    // The Julia set can reach past the bailout for a large c: escape no nearer than its radius.
    real bailout = real(mandelbulb_julia ? max(mandelbulb_bailout, mandelbulb_julia_radius()) : mandelbulb_bailout);
    vec3r z = p;
    real dr = 1.0;
    real r = length(z);
    int count = iteration_limit(mandelbulb_iterations);
    for (int i = 0; i < count && r <= bailout; i++) {
        dr = min(mandelbulb_derivative_gain(r) * dr + dc, real(SAFE_HUGE));
        z = mandelbulb_triplex_power(z, r) + c;
        r = length(z);
        orbit_step(orbit, vec3(z));
    }
    return safe_div(0.5 * safe_log(r) * r, dr); // dr >= 1, but 0 from a Julia orbit's critical point z = 0 on
}
