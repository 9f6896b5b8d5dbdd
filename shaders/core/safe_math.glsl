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

// Smallest meaningful distance at point p: a few ulps of its coordinates in the working precision.
real float_resolution(vec3r p) {
    return 4.0 * REAL_EPSILON * max(max(abs(p.x), abs(p.y)), max(abs(p.z), real(1e-3)));
}

#ifdef QUALITY_PRECISION_DOUBLE
// Double overloads of the helpers double-capable DEs use (the float ones above serve shading).
double safe_div(double a, double b) {
    double guarded = abs(b) < double(SAFE_TINY) ? (b < 0.0 ? -double(SAFE_TINY) : double(SAFE_TINY)) : b;
    return clamp(a / guarded, -double(SAFE_HUGE), double(SAFE_HUGE));
}

dvec3 safe_normalize(dvec3 v, dvec3 fallback) {
    double len = length(v);
    return len > double(SAFE_TINY) ? v / len : fallback;
}

// log for a double argument, through float: the DEs use it in products (0.5 r log r / dr), where
// float's relative precision is enough even when the product is tiny.
double safe_log(double x) {
    return double(log(max(float(x), SAFE_TINY)));
}
#endif
