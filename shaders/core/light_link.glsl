// One light of a scene's [[lights]], spliced as lk (every light_link_ below becomes lk_) right after the
// light's kind file, `lights/KIND.glsl as lk`: the light's share of a hit's colour added to the lights'
// before it, each light calling the one before it through a name the shader builder
// (src/fractalview/compose/light_build.py) defines, at the top of the program:
//   lk_AFTER        light k - 1's lk_shade (none for light 0)
//   lk_SHADOWS      light k casts shadows: its shadow rays are the light_visibility stage (the scene's
//                   shadow effect), so without a shadow effect no light casts shadows
// Each light is Blinn-Phong, as the sun is, on the surface's albedo and specular; a light only sees what
// faces it, so shadow rays go only there. core/lights.glsl calls the last light's, LIGHTS_SHADE.
#include "core/stages/light_visibility.glsl"

vec3 light_link_shade(Hit h, vec3 n, vec3 view, vec3 albedo, float specular_strength) {
#ifdef light_link_AFTER
    vec3 sum = light_link_AFTER(h, n, view, albedo, specular_strength);
#else
    vec3 sum = vec3(0.0);
#endif
    vec3 p = vec3(h.p), l;
    float reach;
    vec3 radiance = light_link_light(p, l, reach);
#ifdef light_link_SHADOWS
    if (dot(n, l) > 0.0) radiance *= STAGE_LIGHT_VISIBILITY(h.p, n, l, h.t, real(reach));
#endif
    vec2 lit = blinn_phong(n, l, view);
    return sum + radiance * (albedo * lit.x + specular_strength * lit.y);
}
