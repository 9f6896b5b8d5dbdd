// @fractal "Hopf fibration (not a fractal): the great-circle fibres over rings of base points on S2, stereographically projected, as tubes"
// With the Hopf map h(z1, z2) = (2 z1 conj(z2), |z1|^2 - |z2|^2) from S3 in C2 to S2, the fibre over the base
// point at polar angle theta and azimuth phi is z1 = cos(theta/2) e^(i(t + phi)), z2 = sin(theta/2) e^(it).
// Projected from (0, 0, 0, 1) into R3 it is the circle with (c = cos(theta/2), s = sin(theta/2))
//   centre (s / c) (-sin phi, cos phi, 0),   radius 1 / c,   unit normal (-s cos phi, -s sin phi, c),
// which is the fibre at phi = 0 turned by phi about z. theta = 0 gives the unit circle in the xy plane;
// theta -> 180 degrees grows it into the line through the pole, so the bands stop at spread < 180.
// Base points: bands k = 1..bands at theta_k = spread k / bands, each with count points at
// phi = 360 (j + (k - 1) phase) / count degrees.
// DE: the minimum over the fibres of the exact distance to the circle, less the tube radius: the exact
// signed distance to the union of tubes outside it. Step factor 1: an exact distance is a lower bound
// (measured: 0 violated balls in 6000 uniform and 6000 near-surface points x 300 taps; balls of 1.1 DE
// already hold tube points; reference/hopf.py).
// Bound: the farthest point of the fibre over polar angle theta is (1 + s) / c from the origin, growing
// with theta, so bound = (1 + sin(spread/2)) / cos(spread/2) + tube radius: 3.2 at the default spread of
// 110 degrees, 7.7 at the largest, 150 (the fibre over the south pole, theta = 180, is the z axis).
// Colouring: there is no iteration; orbit_step runs once per fibre with the point in that fibre's frame,
// and afterwards orbit.iterations holds the index of the nearest fibre (band-major, from 1) and
// orbit.radius e, so a smooth iteration count is exactly that index and colours vary fibre by fibre.
uniform int hopf_bands;     // @param min=1 max=8 default=3 group=Fibres "Latitude bands of base points on S2"
uniform int hopf_count;     // @param min=1 max=32 default=10 group=Fibres "Base points (fibres) per band"
uniform float hopf_spread;  // @param min=10 max=150 default=110 group=Fibres unit=degrees "Polar angle of the last band, degrees (the fibres grow without bound towards 180)"
uniform float hopf_phase;   // @param min=0 max=1 default=0.5 group=Fibres "Azimuth offset of each band from the one before, in fibre spacings"
uniform float hopf_radius;  // @param min=0.005 max=0.25 default=0.05 group=Tubes "Tube radius"

const float hopf_step_factor = 1.0;

// The farthest point of a fibre is |centre| + radius = (1 + s) / c, largest for the last band.
float hopf_bound() {
    float half_angle = radians(hopf_spread) * 0.5;
    return 1.01 * ((1.0 + sin(half_angle)) / cos(half_angle) + hopf_radius);
}

float hopf_de(vec3 p, inout Orbit orbit) {
    orbit.degree = 2.0;
    int bands = max(hopf_bands, 1), count = max(hopf_count, 1);
    float step_angle = 6.2831853 / float(count);
    float d = SAFE_HUGE;
    int nearest = 0, index = 0;
    for (int k = 1; k <= bands; k++) {
        float half_angle = radians(hopf_spread) * 0.5 * float(k) / float(bands);
        float c = cos(half_angle), s = sin(half_angle);
        vec3 centre = vec3(0.0, s / c, 0.0), normal = vec3(-s, 0.0, c);
        float radius = 1.0 / c;
        float phi0 = step_angle * float(k - 1) * hopf_phase;
        for (int j = 0; j < count; j++) {
            index += 1;
            // The point turned by -phi about z, phi placed directly (a running turn drifts by 1e-6).
            float phi = phi0 + step_angle * float(j);
            vec2 cs = vec2(cos(phi), sin(phi));
            vec3 w = vec3(cs.x * p.x + cs.y * p.y, cs.x * p.y - cs.y * p.x, p.z) - centre;
            float h = dot(w, normal);
            float rho = length(w - h * normal);
            float fibre = length(vec2(rho - radius, h));
            orbit_step(orbit, w);
            if (fibre < d) {
                d = fibre;
                nearest = index;
            }
        }
    }
    orbit.iterations = nearest;
    orbit.radius = 2.7182818;
    return d - hopf_radius;
}
