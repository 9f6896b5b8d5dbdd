// What the joins of a scene of objects share (spliced once; core/object.glsl is spliced per object).

// The radius holding two things of bounds a and b joined by an operator whose surface can reach `margin`
// beyond both (negative: unbounded, and so is the result).
float bound_join(float a, float b, float margin) {
    return (a < 0.0 || b < 0.0) ? -1.0 : max(a, b) + margin;
}
