// @deform kind=point "Bend in the xz plane: a bar along x curls towards +z (rate > 0), rate radians per unit of x"
// Quilez's opCheapBend, turned into the xz plane: the point's xz is turned by -rate x before the
// object's DE (about the y axis; y is untouched). A bar along x then follows z = x tan(rate x).
// Lipschitz bound: the Jacobian is R (I + w e_x^T) with R a rotation and w = -rate (-z, x) in the xz
// plane, of length |rate| rho (rho = |p.xz| <= `radius` within the bound). A rank-one update of I
// has norm at most 1 + |w|, reached where w is along e_x (x = 0, z = +-radius): 1 + |rate| radius.
// Turning xz keeps |p|, so the bound is unchanged.
uniform float bend_rate; // @param min=-4 max=4 default=0.5 group=Shape "Bend, radians per unit of x"

vec3 bend_deform(vec3 p) {
    float angle = -bend_rate * p.x;
    float c = cos(angle), s = sin(angle);
    return vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z);
}

float bend_lipschitz(float radius) {
    return 1.0 + abs(bend_rate) * radius;
}

float bend_bound(float radius) {
    return radius;
}
