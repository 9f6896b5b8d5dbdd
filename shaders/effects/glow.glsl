// @effect stage=march_step,after_frame "Glow from the ray's closest approach to the surface (a halo around edges and thin parts)"
uniform vec3 glow_colour;    // @param min=0 max=4 default=1.0,0.7,0.35 "Colour and strength of the glow"
uniform float glow_spread;   // @param min=0.0001 max=1 default=0.02 "Angular width of the halo (radians)"

// Each march step: the smallest DE / t seen so far, the angle by which the ray missed the surface.
void glow_march_step(inout Hit h, real t, real d, real eps) {
    h.closest = min(h.closest, float(max(d, 0.0) / max(t, eps)));
}

vec3 glow_after_frame(vec3 colour, Hit h) {
    return colour + glow_colour * exp(-h.closest / glow_spread);
}
