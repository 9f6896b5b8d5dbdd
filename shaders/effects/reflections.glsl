// @effect stage=after_shade marches=true "One-bounce mirror reflections of the surfaces with a reflectivity, by it and a Fresnel term (Schlick)"
// Mirrors belong to materials: an object's material.reflectivity ([colouring] reflectivity for a one-fractal
// scene and for objects without a material), default 0, blended where a smooth operator joins two. The mix
// is strength x reflectivity x F, Schlick's F = f0 + (1 - f0)(1 - cos)^5: reflectivity x f0 head-on and
// reflectivity at grazing angles. Where that is 0 (every surface of a scene that gives no reflectivity)
// the pixel is left as it was and no ray is marched.
// From the hit, the mirrored ray is marched once with the core's march(). What it meets gets the scene's
// surface colour (its material, and a surface_colour effect's colouring), the sun without shadows, the
// sky's ambient light without occlusion and the scene's [[lights]] as the camera's hits get them (their
// shadow rays where they cast shadows): no further bounce, no AO there. A ray that meets nothing shows
// the sky. marches=true: the cone pre-pass, whose start distances hold for the camera's rays only, is
// left out where this is on.
uniform float reflections_strength; // @param min=0 max=1 default=1 "The share of each surface's reflectivity mirrored (1: as the materials say)"
uniform float reflections_f0;       // @param min=0 max=1 default=0.25 "Reflectance head-on as a share of the grazing one (Schlick's F0; 1: a plain mirror, no Fresnel)"

// The surface colour stage's hook (its effect's file may come later than this one), and the lights'
// shading, which comes after the effects.
#include "core/stages/surface_colour.glsl"
#ifdef LIGHTS
vec3 lights_shade(Hit h, vec3 n, vec3 view, vec3 albedo, float specular_strength);
#endif

vec3 reflections_after_shade(vec3 colour, Hit h, vec3 n, vec3 rd) {
    float facing = clamp(dot(n, -rd), 0.0, 1.0);
    float m = 1.0 - facing, m2 = m * m;
    float fresnel = reflections_f0 + (1.0 - reflections_f0) * (m2 * m2 * m);
    float amount = reflections_strength * g_material.reflectivity * fresnel;
    if (amount <= 0.0) return colour;
    // Leave the surface as shadow rays do, by twice the hit epsilon along the normal (the hit is within
    // one of it, on either side), and never into it: a normal that misses the view a little at a grazing
    // hit would mirror the ray below the surface.
    vec3 r = reflect(rd, n);
    r = safe_normalize(r + n * max(0.0, 1e-3 - dot(r, n)), n);
    real eps = max(real(quality_epsilon * footprint_angle()) * h.t, float_resolution(h.p));
    Hit bounce = march(h.p + vec3r(n) * (2.0 * eps), r);
    vec3 seen;
    if (bounce.hit) {
        // normal taps and colouring spaced for the whole path's footprint, as the camera sees it
        vec3 bn = surface_normal(bounce.p, h.t + bounce.t, r);
        Material kept = g_material;
        g_material = material_at(vec3(bounce.p));
        vec3 albedo = STAGE_SURFACE_COLOUR(g_material.base, bounce, bn);
        seen = shade(albedo, g_material.specular, bn, -r, 1.0, 1.0);
#ifdef LIGHTS
        Hit along = bounce;
        along.t = h.t + bounce.t; // shadow rays sized for the whole path's footprint, as the normal is
        seen += lights_shade(along, bn, -r, albedo, g_material.specular);
#endif
        g_material = kept;
    } else {
        seen = sky(r);
    }
    return mix(colour, seen, amount);
}
