// @domain "Finite repetition: count copies along each axis, spacing apart, the block centred on the origin"
// Copy k (0 <= k < count) along an axis sits at spacing (k - (count - 1) / 2). The cell index is the
// nearest copy's, clamped to the block, so outside it the point maps to the nearest end copy. The DE
// stays a lower bound under the same condition as repeat (each copy within its own cell, e.g. a
// centred sphere of radius at most spacing / 2). The bound is the farthest copy's centre plus the
// object's radius.
uniform int repeat_limited_count_x; // @param min=1 max=100 default=3 group=Cells "Copies along x"
uniform int repeat_limited_count_y; // @param min=1 max=100 default=3 group=Cells "Copies along y"
uniform int repeat_limited_count_z; // @param min=1 max=100 default=1 group=Cells "Copies along z"
uniform vec3 repeat_limited_spacing; // @param min=0 max=1000 default=4,4,4 group=Cells "Distance between neighbouring copies along x, y, z"

vec3 repeat_limited_half_span() {
    vec3 n = vec3(repeat_limited_count_x, repeat_limited_count_y, repeat_limited_count_z);
    return 0.5 * (n - 1.0);
}

vec3 repeat_limited_domain(vec3 p) {
    vec3 s = repeat_limited_spacing;
    vec3 h = repeat_limited_half_span();
    vec3 q = vec3(safe_div(p.x, s.x), safe_div(p.y, s.y), safe_div(p.z, s.z)) + h;
    vec3 k = clamp(floor(q + 0.5), vec3(0.0), 2.0 * h);
    return p - s * (k - h);
}

float repeat_limited_bound(float radius) {
    return length(repeat_limited_spacing * repeat_limited_half_span()) + radius;
}
