// @shape exact=true "Capsule along the z axis: a segment grown by a radius"
// DE: the distance to the segment from z = -half_length to z = +half_length (p to its closest point,
// z clamped), minus the radius. The segment is convex, so the grown set's distance is exact inside too.
uniform float capsule_radius;      // @param min=0.01 max=10 default=0.5 group=Shape "Radius"
uniform float capsule_half_length; // @param min=0 max=10 default=0.75 group=Shape "Half the length of the core segment (0 is a sphere)"

float capsule_bound() {
    return capsule_half_length + capsule_radius;
}

float capsule_de(vec3 p) {
    vec3 nearest = vec3(0.0, 0.0, clamp(p.z, -capsule_half_length, capsule_half_length));
    return length(p - nearest) - capsule_radius;
}
