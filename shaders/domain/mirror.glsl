// @domain "Mirror: the object's half on the positive side of each chosen plane, reflected onto the other side"
// p -> abs(p) on the chosen axes. abs is 1-Lipschitz (||a| - |b|| <= |a - b|), so the folded DE stays a
// lower bound whatever the object. abs keeps |p|: the bound is the object's.
uniform bool mirror_x; // @param default=true group=Axes "Mirror across the plane x = 0"
uniform bool mirror_y; // @param default=false group=Axes "Mirror across the plane y = 0"
uniform bool mirror_z; // @param default=false group=Axes "Mirror across the plane z = 0"

vec3 mirror_domain(vec3 p) {
    return vec3(mirror_x ? abs(p.x) : p.x, mirror_y ? abs(p.y) : p.y, mirror_z ? abs(p.z) : p.z);
}

float mirror_bound(float radius) {
    return radius;
}
