// @fractal precision=float,double "Sierpinski tetrahedron by folding: three symmetry-plane folds, then scale about a vertex"
// DE: the exact distance to the base tetrahedron (vertices (1,1,1), (-1,-1,1), (1,-1,-1), (-1,1,-1))
// in the folded, scaled space, divided by scale^n (Knighty/Syntopia's "Sierpinski by folding", with the
// solid tetrahedron in place of its vertex). The set is defined as the points whose folded image lies in
// that tetrahedron; reference/sierpinski.py's inside() uses the same definition.
// Step factor 1: each fold is a reflection applied on one side of its plane (continuous, 1-Lipschitz),
// the scaling is undone exactly and the tetrahedron distance is exact, so the DE is 1-Lipschitz and zero
// on the set: a lower bound. Measured: 0 violated balls in 6000 points x 300 taps, 2200 of the points
// within 0.01 of the set; balls of 1.3 DE already hold set points at 1.002 DE (reference/sierpinski.py).
uniform int sierpinski_iterations; // @param min=1 max=20 default=8 group=Shape "Levels of subdivision"
uniform float sierpinski_scale;    // @param min=1.2 max=3 default=2 group=Shape "Scale per iteration (2 is the classic tetrahedron)"
uniform vec3 sierpinski_offset;    // @param min=-2 max=2 default=1,1,1 group=Shape "Point the scaling is centred on (1,1,1 is a vertex)"

const float sierpinski_step_factor = 1.0;

// The base tetrahedron has circumradius sqrt(3); every inverse map w(x) = (x + (s-1) o) / s, followed
// by a reflection through the origin's planes, keeps the ball of radius max(sqrt(3), |o|) in itself.
float sierpinski_bound() {
    return 1.01 * max(1.7321, length(sierpinski_offset));
}

// Folds across the three planes x+y=0, x+z=0, y+z=0: afterwards p is nearer (1,1,1) than the other vertices.
void sierpinski_fold(inout vec3r p) {
    if (p.x + p.y < 0.0) p.xy = -p.yx;
    if (p.x + p.z < 0.0) p.xz = -p.zx;
    if (p.y + p.z < 0.0) p.zy = -p.yz;
}

real sierpinski_dot2(vec3r v) { return dot(v, v); }

// Unsigned distance to the triangle abc (Quilez's udTriangle).
real sierpinski_triangle(vec3r p, vec3r a, vec3r b, vec3r c) {
    vec3r ba = b - a, pa = p - a;
    vec3r cb = c - b, pb = p - b;
    vec3r ac = a - c, pc = p - c;
    vec3r nor = cross(ba, ac);
    bool edge = sign(dot(cross(ba, nor), pa)) + sign(dot(cross(cb, nor), pb))
              + sign(dot(cross(ac, nor), pc)) < 2.0;
    real d2 = edge
        ? min(min(sierpinski_dot2(ba * clamp(dot(ba, pa) / dot(ba, ba), 0.0, 1.0) - pa),
                  sierpinski_dot2(cb * clamp(dot(cb, pb) / dot(cb, cb), 0.0, 1.0) - pb)),
              sierpinski_dot2(ac * clamp(dot(ac, pc) / dot(ac, ac), 0.0, 1.0) - pc))
        : dot(nor, pa) * dot(nor, pa) / dot(nor, nor);
    return sqrt(max(d2, 0.0));
}

// Exact signed distance to the base tetrahedron: the face planes inside, the nearest face outside.
// The faces meeting at (1,1,1) suffice after a fold (a symmetry of the tetrahedron), since a point nearer
// that vertex than the others has its nearest point on one of them.
real sierpinski_tetrahedron(vec3r p) {
    real planes = max(max(-p.x - p.y - p.z, p.x + p.y - p.z), max(-p.x + p.y + p.z, p.x - p.y + p.z));
    planes = (planes - 1.0) * 0.57735027;
    if (planes <= 0.0) return planes;
    sierpinski_fold(p);
    vec3r v0 = vec3r(1.0, 1.0, 1.0), v1 = vec3r(-1.0, -1.0, 1.0), v2 = vec3r(1.0, -1.0, -1.0), v3 = vec3r(-1.0, 1.0, -1.0);
    return min(sierpinski_triangle(p, v0, v1, v2),
               min(sierpinski_triangle(p, v0, v2, v3), sierpinski_triangle(p, v0, v3, v1)));
}

real sierpinski_de(vec3r p, inout Orbit orbit) {
    real s = real(sierpinski_scale);
    orbit.degree = sierpinski_scale;
    vec3r c = vec3r(sierpinski_offset) * (s - 1.0);
    vec3r z = p;
    real scale = 1.0;
    int count = iteration_limit(sierpinski_iterations);
    for (int i = 0; i < count; i++) {
        sierpinski_fold(z);
        z = s * z - c;
        scale *= s;
        orbit_step(orbit, vec3(z));
    }
    return sierpinski_tetrahedron(z) / scale;
}
