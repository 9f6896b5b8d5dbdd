// Domain transforms shared by fractals (hg_sdf-style prefixes: p* folds or moves the domain).

// Rotation by Euler angles in degrees, about x, then y, then z.
mat3 rotation_xyz(vec3 degrees) {
    vec3 a = radians(degrees);
    vec3 c = cos(a), s = sin(a);
    mat3 rx = mat3(1.0, 0.0, 0.0, 0.0, c.x, s.x, 0.0, -s.x, c.x);
    mat3 ry = mat3(c.y, 0.0, -s.y, 0.0, 1.0, 0.0, s.y, 0.0, c.y);
    mat3 rz = mat3(c.z, s.z, 0.0, -s.z, c.z, 0.0, 0.0, 0.0, 1.0);
    return rz * ry * rx;
}

// Sort the components of p into descending order (folds across the planes x=y, x=z, y=z).
// In real types: double-capable DEs use these in double, the others in float.
void pSortDescending(inout vec3r p) {
    if (p.x < p.y) p.xy = p.yx;
    if (p.x < p.z) p.xz = p.zx;
    if (p.y < p.z) p.yz = p.zy;
}

// Exact distance to an axis-aligned box of half-size b centred at the origin.
real fBox(vec3r p, vec3r b) {
    vec3r q = abs(p) - b;
    return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}
