// @fractal precision=float,double "Knighty's kaleidoscopic IFS: fold into a polyhedral group's fundamental domain, rotate, scale about a point"
// DE: (|z_n| - radius) / scale^n, the exact distance to a ball in the last iteration's space divided back.
// The set is defined as the points whose iterate z_n lies in that ball (reference/kifs.py's inside()).
// Step factor 1: the folds are reflections applied on one side of their mirrors (1-Lipschitz), the
// rotation is an isometry and the scaling is undone exactly, so the DE is 1-Lipschitz and zero on the
// set: a lower bound up to float32 rounding. Measured (300 taps a ball): 2 of 48000 uniform outside
// points and 1 of 6000 near-surface ones for the scene, all at DE < 7e-5 with the set point at 0.998-1.0
// DE (the rounding of the point itself); 0 of 6000 near-surface points for tetrahedral and octahedral.
uniform int kifs_folds;        // @param choices=tetrahedral|octahedral|icosahedral default=icosahedral group=Shape "Symmetry group whose mirrors fold space"
uniform int kifs_iterations;   // @param min=1 max=24 default=8 group=Shape "Iterations of fold, rotate, scale"
uniform float kifs_scale;      // @param min=1.2 max=4 default=2.618 group=Shape "Scale per iteration"
uniform vec3 kifs_offset;      // @param min=-2 max=2 default=0.526,0,0.851 group=Shape "Point the scaling is centred on (the default is a vertex of the fold set's polyhedron)"
uniform float kifs_radius;     // @param min=0 max=2 default=1 group=Shape "Radius of the ball the last iterate must lie in"
uniform vec3 kifs_rotation;    // @param min=-180 max=180 default=0,0,0 group=Twist unit=degrees "Rotation between fold and scale, degrees about x, y, z"

const float kifs_step_factor = 1.0;

// |z'| = |s R F(z) - c| >= s|z| - (s-1)|o|: past max(|o|, radius) an orbit only grows, so it never ends in the ball.
float kifs_bound() {
    return 1.01 * max(length(kifs_offset), kifs_radius);
}

// Knighty's fold for the Coxeter group [3,k] (k = 3, 4, 5: tetrahedral, octahedral, icosahedral): mirrors
// x = 0, y = 0 and the plane through the origin normal to nc = (-1/2, -cos(pi/k), sqrt(3/4 - cos^2(pi/k))),
// repeated k times to reach the fundamental domain. nc is a constant per group: computing it in float32
// (3/4 - cos^2 cancels for k = 5) leaves it 3e-7 off unit length, and the fold then no longer an isometry.
vec3 kifs_mirror(int k) {
    if (k == 3) return vec3(-0.5, -0.5, 0.70710678);
    if (k == 4) return vec3(-0.5, -0.70710678, 0.5);
    return vec3(-0.5, -0.80901699, 0.30901699);
}

void kifs_fold(inout vec3r p, int k, vec3r nc) {
    for (int i = 0; i < k; i++) {
        p.xy = abs(p.xy);
        p -= 2.0 * min(0.0, dot(p, nc)) * nc;
    }
}

real kifs_de(vec3r p, inout Orbit orbit) {
    real s = real(kifs_scale);
    orbit.degree = kifs_scale;
    int k = 3 + clamp(kifs_folds, 0, 2);
    vec3r nc = vec3r(kifs_mirror(k));
    mat3r twist = mat3r(rotation_xyz(kifs_rotation));
    vec3r c = vec3r(kifs_offset) * (s - 1.0);
    vec3r z = p;
    real scale = 1.0;
    int count = iteration_limit(kifs_iterations);
    for (int i = 0; i < count; i++) {
        kifs_fold(z, k, nc);
        z = s * (twist * z) - c;
        scale *= s;
        orbit_step(orbit, vec3(z));
    }
    return (length(z) - real(kifs_radius)) / scale;
}
