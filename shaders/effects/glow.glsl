// @effect "Glow from the ray's closest approach to the surface (a halo around edges and thin parts)"
uniform vec3 glow_colour;    // @param min=0 max=4 default=1.0,0.7,0.35 "Colour and strength of the glow"
uniform float glow_spread;   // @param min=0.0001 max=1 default=0.02 "Angular width of the halo (radians)"

vec3 apply_glow(vec3 colour, float closest) {
    return colour + glow_colour * exp(-closest / glow_spread);
}
