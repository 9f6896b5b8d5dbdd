// @section colouring "Surface colour: a base colour, and a palette that colouring effects index"
uniform vec3 colouring_base;   // @param min=0 max=1 default=0.85,0.55,0.3 "Surface colour when no colouring effect is on"
uniform vec3 colouring_accent; // @param min=0 max=1 default=0.2,0.45,0.8 "Second colour of the palette"
uniform float colouring_cycles; // @param min=0 max=16 default=1 "How often the palette repeats over the colouring value"
uniform float colouring_reflectivity; // @param min=0 max=1 default=0 "How much of a mirror the surface is, times a Fresnel term, where one-bounce reflection is on (0: none)"

// A surface's colours. One-fractal scenes use [colouring] (and the lighting's specular); in a scene of
// objects each object has its own, blended where a smooth operator joins two (lighting.glsl: material_at).
// reflectivity is read by the one-bounce reflection effect alone (its share of the mirror image, times Fresnel).
struct Material {
    vec3 base;
    vec3 accent;
    float specular;
    float reflectivity;
};

Material g_material; // the material at this pixel's hit, set by main() before any colouring runs

Material mix_material(Material a, Material b, float t) {
    return Material(mix(a.base, b.base, t), mix(a.accent, b.accent, t), mix(a.specular, b.specular, t),
                    mix(a.reflectivity, b.reflectivity, t));
}

#include "core/palette.glsl"

// Palette lookup for a colouring value x (any real), repeating `cycles` times per unit: the scene's
// gradient palette, or (none: u_palette_size 0) a cosine ramp base -> accent -> base.
vec3 palette(float x) {
    if (u_palette_size > 0) return palette_gradient(fract(colouring_cycles * x));
    float w = 0.5 - 0.5 * cos(6.2831853 * colouring_cycles * x);
    return mix(g_material.base, g_material.accent, w);
}
