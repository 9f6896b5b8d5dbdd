// @shape exact=true "Torus around the z axis: a tube of the minor radius around a circle of the major radius"
// DE: the distance to the core circle in the plane z = 0, minus the minor radius. Outside this is exact
// for any set grown by a radius; inside it is exact while the tube does not cross the axis (minor <=
// major), which is why the minor radius is clamped to the major one (at most a horn torus).
uniform float torus_major; // @param min=0.01 max=10 default=1 group=Shape "Radius of the core circle"
uniform float torus_minor; // @param min=0.01 max=10 default=0.25 group=Shape "Radius of the tube (at most the major radius: clamped)"

float torus_bound() {
    return torus_major + min(torus_minor, torus_major);
}

float torus_de(vec3 p) {
    vec2 q = vec2(length(p.xy) - torus_major, p.z);
    return length(q) - min(torus_minor, torus_major);
}
