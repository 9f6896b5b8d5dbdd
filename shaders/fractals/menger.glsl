// @fractal precision=float,double "Menger sponge by folds: abs, sort, scale about a corner, with a rotation between iterations"
// DE: the unit box's exact distance in the folded space divided by scale^n (exact up to that scale).
// Step factor 1: the folds are reflections applied on one side of their mirrors (1-Lipschitz), the
// rotation is an isometry and the scaling is undone exactly, so the DE is a lower bound.
uniform int menger_iterations; // @param min=1 max=12 default=5 group=Shape "Levels of holes"
uniform float menger_scale;    // @param min=1.5 max=4 default=3 group=Shape "Scale per iteration (3 is the classic sponge)"
uniform vec3 menger_offset;    // @param min=0 max=2 default=1,1,1 group=Shape "Corner the scaling is centred on"
uniform vec3 menger_rotation;  // @param min=-180 max=180 default=0,0,0 group=Twist unit=degrees "Rotation between iterations, degrees about x, y, z"

const float menger_step_factor = 1.0;

float menger_bound() {
    vec3 o = menger_offset;
    return 1.7321 * max(1.0, max(o.x, max(o.y, o.z)));
}

// Written in real types: abs, sorting, scaling and a box need no trigonometry, so it runs in double.
real menger_de(vec3r p, inout Orbit orbit) {
    orbit.degree = menger_scale;
    mat3r twist = mat3r(rotation_xyz(menger_rotation));
    real s = real(menger_scale);
    vec3r c = vec3r(menger_offset) * (s - 1.0);
    real scale = 1.0;
    int count = iteration_limit(menger_iterations);
    for (int i = 0; i < count; i++) {
        p = abs(p);
        pSortDescending(p);
        p = s * p - c;
        // The middle layer along z stays centred: fold it back so the holes go through. A reflection in
        // z = -c.z / 2, not the usual shift by c.z (the same after the next abs() and the box, which are
        // even in z): under a rotation the shift jumps at that plane, and 12% of balls 1e-5 to 1e-2 from
        // the twisted sponge (rotation 10, 20, 30) held points of it.
        if (p.z < -0.5 * c.z) p.z = -c.z - p.z;
        p = twist * p;
        scale *= s;
        orbit_step(orbit, vec3(p));
    }
    return fBox(p, vec3r(1.0)) / scale;
}
