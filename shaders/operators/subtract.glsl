// @operator lipschitz=1 "Subtraction: the new object carved out of what came before"
// max(a, -b): both a and -b are 1-Lipschitz, so is their max; lipschitz=1, a lower bound like
// intersect. Material: b's on the carved faces (where -b > a; at a tie, a keeps it).
vec2 subtract_op(float a, float b) {
    return vec2(max(a, -b), -b > a ? 1.0 : 0.0);
}

// How far the joined surface can reach beyond the two objects: nowhere (only ever less than the first).
float subtract_margin() {
    return 0.0;
}
