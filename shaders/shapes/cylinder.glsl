// @shape exact=true "Capped cylinder along the z axis"
// DE: the exact distance to the rectangle [0, radius] x [-half_height, half_height] in the half-plane
// (distance from the axis, z). The solid is a surface of revolution, so its nearest point to p lies in p's
// own half-plane and the 2D rectangle distance (the same formula as fBox) is the exact 3D distance.
uniform float cylinder_radius;      // @param min=0.01 max=10 default=0.5 group=Shape "Radius"
uniform float cylinder_half_height; // @param min=0.01 max=10 default=1 group=Shape "Half the height (the caps are at z = +-half_height)"

float cylinder_bound() {
    return length(vec2(cylinder_radius, cylinder_half_height));
}

float cylinder_de(vec3 p) {
    vec2 d = vec2(length(p.xy) - cylinder_radius, abs(p.z) - cylinder_half_height);
    return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}
