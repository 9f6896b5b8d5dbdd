// @fractal precision=float,double "Quaternion Julia set q -> q^2 + c, a 3D slice (x, y, z, w) of 4D; or the quaternion Mandelbrot set"
// Quaternions are (real, i, j, k) = (x, y, z, w); the slice fixes w = slice_w.
// DE: 0.5 |q| (log|q| - level) / |q'|, with the quaternion running derivative q' -> 2 q q' (+ 1 in the
// Mandelbrot variant, where c is the point), q' starting at 1. Without "level" this is the usual
// 0.5 |q| log|q| / |q'|, an estimate of the distance to the limit set; but the set the renderer and
// the membership test share is the escape-time set |q_n| <= R after n iterations, which is larger,
// and that DE overshoots it: 5 of 6000 balls (worst at 0.11 DE) in the test's sampling, and 190 of
// the 6000 points closest to the surface (worst at 0.06 DE), in float64 too. The escape-time set is
// the potential's level set log|q| / 2^n = log(R) / 2^n; seen from the iteration m where the orbit
// stopped, that level is level = 2^(m - n) log R, which is negligible for points that escaped early
// and makes the DE vanish on the escape-time set's surface.
// Step factor 1: with the level term, no ball held a set point in 6000 points x 300 taps (the test's
// sampling) nor in the 6000 closest of 200000 outside points, for the scene's c and for the
// Mandelbrot variant, Hart's c, the rabbit, c = -1.5, other slices, bailout 16, 16 and 20 iterations;
// see LOWER_BOUND in reference/quaternion_julia.py. Not for a c whose orbit of 0 escapes (a Julia set
// that is dust, c outside the Mandelbrot set): q' vanishes at the critical point q = 0 and the DE
// overshoots around it and its preimages (214 of 300 balls around points 0.01 from 0, for c = 0.5 + 0.5i).
uniform int quaternion_julia_iterations; // @param min=1 max=64 default=12 group=Shape "Iterations of q -> q^2 + c"
uniform float quaternion_julia_bailout;  // @param min=2 max=64 default=4 group=Shape "Escape radius (never below the set's own radius)"
uniform vec3 quaternion_julia_c;         // @param min=-2 max=2 default=-0.8,0.156,0 group=Julia "Julia constant c: its real, i and j parts"
uniform float quaternion_julia_c_w;      // @param min=-2 max=2 default=0 group=Julia "Julia constant c: its k part"
uniform float quaternion_julia_slice_w;  // @param min=-2 max=2 default=0 group=Shape "Which 3D slice of 4D: the k part of every point"
uniform bool quaternion_julia_mandelbrot; // @param default=false group=Julia "Mandelbrot variant: c is the point, q starts at the point"

const float quaternion_julia_step_factor = 1.0;

// Components beyond this are clamped: |q'| only grows inside the set, and the DE there is ~0 anyway.
const float quaternion_julia_max_derivative = 1e18;

// Radius of a 4D ball holding the set, and the smallest escape radius. |q^2| = |q|^2 in the quaternions,
// so |q^2 + c| >= |q|^2 - |c|. Julia: when |q| > R = (1 + sqrt(1 + 4 |c|)) / 2, |q|^2 - |c| > |q|, and
// the gain |q|^2 - |c| - |q| grows with |q|, so the orbit escapes (R <= 2 for |c| <= 2). Mandelbrot
// (q starts at c): if |c| > 2, then |q_(n+1)| >= |q_n| (|q_n| - 1) with |q_n| >= |c|, a growth by at
// least |c| - 1 > 1 per step; and an orbit past |q| > 2 >= |c| escapes the same way. So R = 2.
// Checked with 60 iterations and an escape radius of 1e6 from 300000 points in 1.3x the bound, for
// eight settings: no bounded orbit started beyond the bound (the scene's set reaches 0.988 of it).
float quaternion_julia_radius() {
    if (quaternion_julia_mandelbrot) return 2.0;
    float c = length(vec4(quaternion_julia_c, quaternion_julia_c_w));
    return 0.5 * (1.0 + sqrt(1.0 + 4.0 * c));
}

// The slice w = slice_w meets that ball in a 3D ball of radius sqrt(R^2 - w^2).
float quaternion_julia_bound() {
    float r = quaternion_julia_radius();
    float w = quaternion_julia_slice_w;
    return sqrt(max(r * r - w * w, 0.0));
}

vec4r quaternion_julia_mul(vec4r a, vec4r b) {
    return vec4r(a.x * b.x - dot(a.yzw, b.yzw), a.x * b.yzw + b.x * a.yzw + cross(a.yzw, b.yzw));
}

vec4r quaternion_julia_square(vec4r q) {
    return vec4r(q.x * q.x - dot(q.yzw, q.yzw), 2.0 * q.x * q.yzw);
}

real quaternion_julia_de(vec3r p, inout Orbit orbit) {
    orbit.degree = 2.0;
    bool mandelbrot = quaternion_julia_mandelbrot;
    vec4r q = vec4r(p, real(quaternion_julia_slice_w));
    vec4r c = mandelbrot ? q : vec4r(vec3r(quaternion_julia_c), real(quaternion_julia_c_w));
    vec4r dc = mandelbrot ? vec4r(1.0, 0.0, 0.0, 0.0) : vec4r(0.0);
    vec4r dq = vec4r(1.0, 0.0, 0.0, 0.0);
    real escape = real(max(quaternion_julia_bailout, quaternion_julia_radius()));
    real r = length(q);
    int count = iteration_limit(quaternion_julia_iterations);
    int m = 0;
    for (; m < count && r <= escape; m++) {
        dq = clamp(2.0 * quaternion_julia_mul(q, dq) + dc,
                   -real(quaternion_julia_max_derivative), real(quaternion_julia_max_derivative));
        q = quaternion_julia_square(q) + c;
        r = length(q);
        orbit_step(orbit, vec3(q.xyz));
        orbit.radius = float(r); // orbit_step measures the 3D part only
    }
    // The set is |q_count| <= escape, the potential's level log(escape) / 2^count: measured from the
    // iteration m the orbit stopped at, that level is 2^(m - count) log(escape).
    real level = real(exp2(float(m - count))) * safe_log(escape);
    return safe_div(0.5 * r * (safe_log(r) - level), length(dq));
}
