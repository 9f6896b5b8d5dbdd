// @deform kind=point "Twist about the z axis: the cross-section at height z turns by rate x z radians"
// The point is turned back by -rate z in the xy plane before the object's DE. Lipschitz bound: the
// map's Jacobian is R (I + w e_z^T) with R a rotation and w = rate (y, -x, 0), orthogonal to e_z, of
// length |rate| r (r = distance from the z axis, at most `radius` within the bound). Its largest
// singular value is that of the shear [[1, u], [0, 1]], u = |rate| r: u/2 + sqrt(1 + u^2/4), the
// bound returned (tight at r = radius). The often quoted sqrt(1 + u^2) is the stretch of e_z alone
// and undershoots it in a diagonal direction (u = 1: 1.414 against 1.618). So the deformed DE is
// that many times steeper at most, along any segment inside the ball (balls are convex).
// Turning about z keeps |p|, so the bound is unchanged.
uniform float twist_rate; // @param min=-10 max=10 default=1 group=Shape "Twist, radians per unit of z"

vec3 twist_deform(vec3 p) {
    float angle = -twist_rate * p.z;
    float c = cos(angle), s = sin(angle);
    return vec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
}

float twist_lipschitz(float radius) {
    float u = abs(twist_rate) * radius;
    return 0.5 * u + sqrt(1.0 + 0.25 * u * u);
}

float twist_bound(float radius) {
    return radius;
}
