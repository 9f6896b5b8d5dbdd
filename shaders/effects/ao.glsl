// @effect stage=occlusion "Ambient occlusion sampled along the normal: DE taps at growing heights, each compared with its height"
uniform int ao_samples;    // @param min=1 max=32 default=5 "DE samples along the normal"
uniform float ao_radius;   // @param min=0.001 max=1 default=0.06 "Farthest sample, as a fraction of the ray length (scale-free)"
uniform float ao_strength; // @param min=0 max=4 default=1 "How dark occluded creases get"

// An unoccluded surface has DE = d0 + height at each tap, d0 being the DE at the hit itself.
float ao_occlusion(Hit h, vec3 n) {
    real radius = real(ao_radius) * h.t;
    float occluded = 0.0, weight = 1.0, total = 0.0;
    for (int i = 1; i <= ao_samples; i++) {
        real height = radius * real(i) / real(ao_samples);
        real expected = height + max(h.d, 0.0);
        occluded += weight * clamp(float((expected - de(h.p + vec3r(n) * height)) / height), 0.0, 1.0);
        total += weight;
        weight *= 0.6;
    }
    return clamp(1.0 - ao_strength * occluded / total, 0.0, 1.0);
}
