// @shape exact=true "Box of given half-sizes, its edges and corners optionally rounded"
// DE: the exact box distance (fBox) to the box shrunk by the rounding r, minus r. The rounded box is the
// set of points within r of that inner convex box, and for a convex set K the distance to the boundary of
// K grown by r is d(p, K) - r outside and (distance to K's boundary) + r inside, so it stays exact.
// The rounding is clamped to the smallest half-size (the inner box may go flat, never inside out), so
// the outer half-sizes are always `size`.
uniform vec3 box_size;      // @param min=0.01 max=10 default=1,1,1 group=Shape "Half-size along x, y, z"
uniform float box_rounding; // @param min=0 max=10 default=0 group=Shape "Radius of the rounded edges (at most the smallest half-size: clamped)"

float box_rounding_clamped() {
    return min(box_rounding, min(box_size.x, min(box_size.y, box_size.z)));
}

// The farthest points are the rounded corners: the inner box's corner plus the rounding.
float box_bound() {
    float r = box_rounding_clamped();
    return length(box_size - r) + r;
}

float box_de(vec3 p) {
    float r = box_rounding_clamped();
    return fBox(p, box_size - r) - r;
}
