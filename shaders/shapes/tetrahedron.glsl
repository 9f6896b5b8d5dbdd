// @shape exact=true "Regular tetrahedron with vertices at size * (-1,-1,-1), (-1,1,1), (1,-1,1), (1,1,-1)"
// DE, exact (the common max-of-planes formula is only a lower bound: it falls short near edges and
// vertices). Its faces are n . p = s for n = (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1). The
// symmetries (even sign changes, permutations) carry the face of largest n . p to x + y + z = s, the
// triangle with corners s(-1,1,1), s(1,-1,1), s(1,1,-1), i.e. the plane points with every coordinate <= s.
// That face holds the nearest surface point. Inside, the distance is m / sqrt(3), m = x + y + z - s; outside
// it is the distance to the triangle: to its plane when the projection p - m/3 has no coordinate above s,
// else to the edge where the largest coordinate equals s (projection onto a simplex clips it there).
uniform float tetrahedron_size; // @param min=0.01 max=10 default=1 group=Shape "Half the edge of the cube whose corners hold its vertices"

float tetrahedron_bound() {
    return 1.7320508075688772 * tetrahedron_size;
}

float tetrahedron_de(vec3 p) {
    float s = tetrahedron_size;
    vec3 q = abs(p);
    // An odd number of negative coordinates: flip back the smallest, the largest n . p that stays.
    if ((p.x < 0.0) ^^ (p.y < 0.0) ^^ (p.z < 0.0)) {
        if (q.x <= q.y && q.x <= q.z) q.x = -q.x;
        else if (q.y <= q.z) q.y = -q.y;
        else q.z = -q.z;
    }
    float m = q.x + q.y + q.z - s;
    // Permute so that q.z is the largest coordinate.
    if (q.x > q.z) q.xz = q.zx;
    if (q.y > q.z) q.yz = q.zy;
    if (m <= 0.0 || 3.0 * q.z - m <= 3.0 * s) return m * 0.5773502691896258;
    // Nearest point on the edge z = s from s(-1,1,1) to s(1,-1,1): (u, -u, s).
    float u = clamp(0.5 * (q.x - q.y), -s, s);
    return length(vec3(q.x - u, q.y + u, q.z - s));
}
