// @shape exact=true "Half-space below a plane: dot(p, n) = offset, n the normalised normal"
// DE: dot(p, n) - offset with n of unit length, the exact signed distance to the plane (negative on the
// side away from n). A normal shorter than 1e-6 (the zero vector) is taken as +z. Unbounded.
uniform vec3 plane_normal;   // @param min=-1 max=1 default=0,0,1 group=Shape "Normal, pointing out of the solid (normalised; 0,0,0 is +z)"
uniform float plane_offset;  // @param min=-10 max=10 default=0 group=Shape "Signed distance of the plane from the origin along the normal"

float plane_bound() {
    return -1.0;
}

vec3 plane_unit_normal() {
    float len = length(plane_normal);
    return len > 1e-6 ? plane_normal / len : vec3(0.0, 0.0, 1.0);
}

float plane_de(vec3 p) {
    return dot(p, plane_unit_normal()) - plane_offset;
}
