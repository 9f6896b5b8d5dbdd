// @operator lipschitz=1 "Union: the nearer of the two objects"
// min of two 1-Lipschitz functions is 1-Lipschitz, so lipschitz=1. Exact outside when both inputs are
// exact distances; inside it is a lower bound (the deeper of the two insides is not the distance).
// Material: b's where b is the nearer (at a tie, a keeps it).
vec2 union_op(float a, float b) {
    return vec2(min(a, b), b < a ? 1.0 : 0.0);
}

// How far the joined surface can reach beyond the two objects: nowhere (the nearer of two surfaces).
float union_margin() {
    return 0.0;
}
