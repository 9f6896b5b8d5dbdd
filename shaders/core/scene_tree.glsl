// What the joins of a scene of objects share (spliced once; core/object.glsl is spliced per object).

// The radius holding two things of bounds a and b (negative: unbounded, and so is the result).
float bound_union(float a, float b) {
    return (a < 0.0 || b < 0.0) ? -1.0 : max(a, b);
}
