// @fractal "Power-n Mandelbulb (White and Nylander's triplex power), z -> z^n + c"
// DE: 0.5 log(r) r / dr with the scalar running derivative dr -> n r^(n-1) dr + 1.
// Step factor 1, though the DE is not strictly a lower bound: see LOWER_BOUND in reference/mandelbulb.py.
uniform float mandelbulb_power;      // @param min=2 max=16 default=8 group=Shape "Exponent n of the triplex power"
uniform int mandelbulb_iterations;   // @param min=1 max=64 default=12 group=Shape "Iterations of z -> z^n + c"
uniform float mandelbulb_bailout;    // @param min=2 max=64 default=4 group=Shape "Escape radius"

const float mandelbulb_step_factor = 1.0;

// Every orbit of a point with |c| > 2^(1/(n-1)) escapes, so the set lies inside that sphere.
float mandelbulb_bound() {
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
    vec3 z = p;
    float dr = 1.0;
    float r = length(z);
    int count = iteration_limit(mandelbulb_iterations);
    for (int i = 0; i < count && r <= mandelbulb_bailout; i++) {
        dr = min(n * safe_pow(r, n - 1.0) * dr + 1.0, SAFE_HUGE);
        z = mandelbulb_triplex_power(z, r, n) + p;
        r = length(z);
        orbit_step(orbit, z);
    }
    return 0.5 * safe_log(r) * r / dr;
}
