// @shape exact=true "your own shape (to start from: a box with rounded edges)"
// What the DE is: the exact signed distance to a box of half extents size, grown by round (negative
// inside). A shape's DE must be a lower bound of the distance; say exact=false in the header where it is
// only that. `fractalview check THIS_FILE` measures it. The contract in full is shaders/CONTRACT.md,
// "A shape"; every global name starts with NAME_, and a shape works in float.
uniform vec3 NAME_size;   // @param min=0.01 max=10 default=1,0.6,0.4 group=Shape "Half extents before rounding"
uniform float NAME_round; // @param min=0 max=1 default=0.1 group=Shape "Rounding radius of the edges"

// The radius of a sphere at the origin that holds the shape (a negative number: unbounded).
float NAME_bound() {
    return length(NAME_size) + NAME_round;
}

float NAME_de(vec3 p) {
    vec3 q = abs(p) - NAME_size;
    return length(max(q, vec3(0.0))) + min(max(q.x, max(q.y, q.z)), 0.0) - NAME_round;
}
