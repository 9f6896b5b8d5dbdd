// Safe math: the one place where every DE gets its guards against log 0, 0/0, atan(0,0) and overflow.
const float SAFE_TINY = 1e-30;
const float SAFE_HUGE = 1e30;

float safe_log(float x) {
    return log(max(x, SAFE_TINY));
}

// a / b with b kept away from zero (its sign kept) so the result stays finite.
float safe_div(float a, float b) {
    float guarded = abs(b) < SAFE_TINY ? (b < 0.0 ? -SAFE_TINY : SAFE_TINY) : b;
    return clamp(a / guarded, -SAFE_HUGE, SAFE_HUGE);
}

float safe_atan(float y, float x) {
    return (x == 0.0 && y == 0.0) ? 0.0 : atan(y, x);
}

float safe_acos(float x) {
    return acos(clamp(x, -1.0, 1.0));
}

// pow for a non-negative base, finite for every finite input.
float safe_pow(float base, float e) {
    return min(pow(max(base, 0.0), e), SAFE_HUGE);
}

vec3 safe_normalize(vec3 v, vec3 fallback) {
    float len = length(v);
    return len > SAFE_TINY ? v / len : fallback;
}

// Smallest meaningful distance at point p: a few float32 ulps of its coordinates.
float float_resolution(vec3 p) {
    return 4.0 * 1.1920929e-7 * max(max(abs(p.x), abs(p.y)), max(abs(p.z), 1e-3));
}
