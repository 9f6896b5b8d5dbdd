// @shape exact=true "Regular octahedron |x| + |y| + |z| <= size (vertices on the axes at distance size)"
// DE, exact: by symmetry work in the positive octant, whose face is the triangle x + y + z = s with
// corners on the axes. Inside, the distance is to the nearest face plane, m / sqrt(3) with m = x + y + z - s.
// Outside, it is the distance to that triangle: to its plane when p's projection (p - m/3) has no negative
// coordinate; otherwise the nearest point has that coordinate 0 (projection onto a simplex clips it), so
// it lies on the opposite edge, a segment whose closest point is found in closed form.
uniform float octahedron_size; // @param min=0.01 max=10 default=1 group=Shape "Distance of the vertices from the centre"

float octahedron_bound() {
    return octahedron_size;
}

float octahedron_de(vec3 p) {
    float s = octahedron_size;
    p = abs(p);
    float m = p.x + p.y + p.z - s;
    // Rotate the coordinates so that q.x is one whose projection is negative, if there is one.
    vec3 q;
    if (3.0 * p.x < m) q = p;
    else if (3.0 * p.y < m) q = p.yzx;
    else if (3.0 * p.z < m) q = p.zxy;
    else return m * 0.5773502691896258; // inside, or outside over the face: the plane distance
    // Nearest point on the edge x = 0 from (0, s, 0) to (0, 0, s): (0, s - t, t).
    float t = clamp(0.5 * (q.z - q.y + s), 0.0, s);
    return length(vec3(q.x, q.y - s + t, q.z - t));
}
