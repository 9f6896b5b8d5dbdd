// @deform kind=distance "Displacement: the surface pushed out and in by a field, a sine lattice or value noise"
// d -> d + amplitude g(frequency p), |g| <= 1, so the surface moves by |amplitude| at most and the
// bound grows by that much (for an object whose DE is its distance near the surface).
// Lipschitz bound 1 + |amplitude| frequency G, G bounding |grad g| per unit of its argument:
// - sine, g = sin x sin y sin z: |grad g|^2 = c1^2 s2^2 s3^2 + s1^2 c2^2 s3^2 + s1^2 s2^2 c3^2 is
//   multilinear in t_i = s_i^2 in [0, 1], so its maximum is at a corner of the cube: 1 (t = 1, 1, 0).
//   G = 1, independent of the radius.
// - noise, value noise on the unit lattice (corner values in [-1, 1], smoothstep fade F): with
//   s_i = 2 F(t_i) - 1 the noise is the mean corner value when each corner coordinate is drawn
//   independently with mean s_i; Parseval for that product measure gives
//   sum (1 - s_i^2) (dn/ds_i)^2 <= 1, and (ds/dt)^2 = 36 (1 - s^2) / (4 - x^2) <= 12 (1 - s^2) with
//   x = 2t - 1, so G = 2 sqrt(3) (a search over the corner signs finds 3 at most).
uniform float displace_amplitude; // @param min=-1 max=1 default=0.05 group=Field "Height of the bumps (negative: inverted)"
uniform float displace_frequency; // @param min=0 max=100 default=10 group=Field "Angular frequency of the field (noise: lattice cells per unit)"
uniform int displace_field;       // @param choices=sine|noise default=sine group=Field "Field: sin x sin y sin z, or value noise"

const float displace_noise_slope = 3.4641016; // 2 sqrt(3)

// A corner value in [-1, 1] from an integer hash of the lattice point (exact in float and in numpy).
float displace_corner(ivec3 cell) {
    uvec3 u = uvec3(cell + 65536);  // non-negative: int -> uint needs no sign convention
    uint h = (u.x * 0x8da6b343u) ^ (u.y * 0xd8163841u) ^ (u.z * 0xcb1ab31fu);
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (2.0 / 16777215.0) - 1.0;
}

float displace_noise(vec3 q) {
    q = clamp(q, -60000.0, 60000.0);
    vec3 cell = floor(q);
    vec3 t = q - cell;
    vec3 w = t * t * (3.0 - 2.0 * t);
    ivec3 c = ivec3(cell);
    float x00 = mix(displace_corner(c), displace_corner(c + ivec3(1, 0, 0)), w.x);
    float x10 = mix(displace_corner(c + ivec3(0, 1, 0)), displace_corner(c + ivec3(1, 1, 0)), w.x);
    float x01 = mix(displace_corner(c + ivec3(0, 0, 1)), displace_corner(c + ivec3(1, 0, 1)), w.x);
    float x11 = mix(displace_corner(c + ivec3(0, 1, 1)), displace_corner(c + ivec3(1, 1, 1)), w.x);
    return mix(mix(x00, x10, w.y), mix(x01, x11, w.y), w.z);
}

float displace_field_at(vec3 p) {
    vec3 q = displace_frequency * p;
    if (displace_field == 1) return displace_noise(q);
    return sin(q.x) * sin(q.y) * sin(q.z);
}

float displace_displace(vec3 p, float d) {
    return d + displace_amplitude * displace_field_at(p);
}

float displace_lipschitz(float radius) {
    float slope = displace_field == 1 ? displace_noise_slope : 1.0;
    return 1.0 + abs(displace_amplitude) * displace_frequency * slope;
}

float displace_bound(float radius) {
    return radius + abs(displace_amplitude);
}
