// @effect stage=after_hit "Fog by ray length: the surface fades into the horizon colour"
uniform float fog_density; // @param min=0 max=10 default=0.15 "Extinction per scene unit"
uniform vec3 fog_colour;   // @param min=0 max=1 default=0.75,0.8,0.85 "Colour of the fog"

vec3 fog_after_hit(vec3 colour, Hit h) {
    return mix(fog_colour, colour, exp(-fog_density * float(h.t)));
}
