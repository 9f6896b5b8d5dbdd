// @operator lipschitz=1 "Smooth intersection: the common part of the two objects, its edges rounded by blend radius k"
// Polynomial smooth max: max(a, b) + e^2 / 4k with e = max(k - |a - b|, 0), i.e. -smin(-a, -b). As for
// the smooth min, its gradient is a convex combination of grad a and grad b (weights in [0, 1] summing
// to 1), so lipschitz=1. k = 0 is the sharp intersection (e = 0, safe_div(0, 0) = 0).
uniform float smooth_intersect_k; // @param min=0 max=4 default=0.25 group=Blend "Blend radius"

vec2 smooth_intersect_op(float a, float b) {
    float k = smooth_intersect_k;
    float e = max(k - abs(a - b), 0.0);
    float d = max(a, b) + safe_div(e * e, 4.0 * k);
    // b's weight: 1/2 on the line a = b, 1 where b's surface defines the result by k or more.
    float share = k > 0.0 ? clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0) : (b > a ? 1.0 : 0.0);
    return vec2(d, share);
}

// How far the joined surface can reach beyond the two objects: nowhere (at least max(a, b): it only shrinks).
float smooth_intersect_margin() {
    return 0.0;
}
