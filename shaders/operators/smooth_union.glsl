// @operator lipschitz=1 "Smooth union: the two objects joined by a fillet of blend radius k"
// Polynomial smooth min (Quilez): min(a, b) - e^2 / 4k with e = max(k - |a - b|, 0). In the blend band
// its gradient is (1 - e/2k) grad(nearer) + (e/2k) grad(other): weights in [0, 1] that sum to 1, so a
// convex combination of two unit-bounded gradients, and lipschitz=1. Outside the band it is min(a, b).
// k = 0 is the sharp union: e is then 0 and safe_div(0, 0) is 0, so nothing divides by zero.
uniform float smooth_union_k; // @param min=0 max=4 default=0.25 group=Blend "Blend radius"

vec2 smooth_union_op(float a, float b) {
    float k = smooth_union_k;
    float e = max(k - abs(a - b), 0.0);
    float d = min(a, b) - safe_div(e * e, 4.0 * k);
    // b's weight in the blend: 1/2 on the line a = b, 1 where b is nearer by k or more.
    float share = k > 0.0 ? clamp(0.5 + 0.5 * (a - b) / k, 0.0, 1.0) : (b < a ? 1.0 : 0.0);
    return vec2(d, share);
}

// How far the joined surface can reach beyond the two objects: the fillet lies at most k/4 below min(a, b).
float smooth_union_margin() {
    return 0.25 * smooth_union_k;
}
