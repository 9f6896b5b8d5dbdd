// @operator lipschitz=1 "Intersection: what lies inside both objects"
// max of two 1-Lipschitz functions is 1-Lipschitz, so lipschitz=1; a lower bound, exact only where the
// nearest point of the result lies on one surface alone. Material: b's where b's surface defines the
// result (b > a; at a tie, a keeps it).
vec2 intersect_op(float a, float b) {
    return vec2(max(a, b), b > a ? 1.0 : 0.0);
}

// How far the joined surface can reach beyond the two objects: nowhere (only ever less than both).
float intersect_margin() {
    return 0.0;
}
