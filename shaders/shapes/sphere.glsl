// @shape exact=true "Sphere of a given radius"
// DE: |p| - radius, the exact signed distance: the nearest surface point lies on the ray from the centre
// through p, outside and inside alike.
uniform float sphere_radius; // @param min=0.01 max=10 default=1 group=Shape "Radius"

float sphere_bound() {
    return sphere_radius;
}

float sphere_de(vec3 p) {
    return length(p) - sphere_radius;
}
