// Complex arithmetic on vec2r (x + i y), in the working precision: integer powers without trigonometry,
// which double precision lacks in GLSL.
vec2r cMul(vec2r a, vec2r b) {
    return vec2r(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x);
}

// a^n for 0 <= n < 32 by repeated squaring.
vec2r cPowInt(vec2r a, int n) {
    vec2r result = vec2r(1.0, 0.0);
    for (int bit = 0; bit < 5; bit++) {
        if (((n >> bit) & 1) == 1) result = cMul(result, a);
        a = cMul(a, a);
    }
    return result;
}

// x^n for a real x and 0 <= n < 32, by repeated squaring.
real powInt(real x, int n) {
    real result = 1.0;
    for (int bit = 0; bit < 5; bit++) {
        if (((n >> bit) & 1) == 1) result *= x;
        x *= x;
    }
    return result;
}
