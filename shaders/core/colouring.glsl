// @section colouring "Surface colour: a base colour, and a palette that colouring effects index"
uniform vec3 colouring_base;   // @param min=0 max=1 default=0.85,0.55,0.3 "Surface colour when no colouring effect is on"
uniform vec3 colouring_accent; // @param min=0 max=1 default=0.2,0.45,0.8 "Second colour of the palette"
uniform float colouring_cycles; // @param min=0 max=16 default=1 "How often the palette repeats over the colouring value"

// Palette lookup for a colouring value x (any real): a cosine ramp base -> accent -> base.
vec3 palette(float x) {
    float w = 0.5 - 0.5 * cos(6.2831853 * colouring_cycles * x);
    return mix(colouring_base, colouring_accent, w);
}
