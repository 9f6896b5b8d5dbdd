// Per-pixel entry point. It names no effect: each stage is a hook, STAGE_<STAGE>(...), declared with its
// default in core/stages/<stage>.glsl, which combines the scene's effects of that stage as the shader
// builder names them (the default when none has that stage), so an effect the scene does not ask for is
// not in the program at all. See shaders/CONTRACT.md, "An effect file". Alone, with no scene file before
// it, this file is the plain renderer of core/distance.glsl's default scene.
#include "core/prelude.glsl"
#include "core/library.glsl"
#include "core/stages/surface_colour.glsl"
#include "core/stages/visibility.glsl"
#include "core/stages/occlusion.glsl"
#include "core/stages/after_shade.glsl"
#include "core/stages/after_hit.glsl"
#include "core/stages/after_frame.glsl"
layout(location = 0) out vec4 out_colour; // sRGB colour
layout(location = 1) out vec4 out_aux;    // ray length (-1 on a miss), steps, DE evaluations, iterations
layout(location = 2) out vec4 out_normal; // surface normal (0 on a miss)
layout(location = 3) out vec4 out_stages; // DE evaluations by stage: march, normal, shadows, occlusion
layout(location = 4) out vec4 out_linear; // linear colour before encoding, unclamped (EXR output)
layout(location = 5) out vec4 out_passes; // occlusion (1: none), object id (-1 on a miss)
#ifndef SCENE_OBJECT_ID
#define SCENE_OBJECT_ID 0.0 // one fractal: object 0 (a scene of objects defines it: core/scene_tree.glsl)
#endif

void main() {
#ifdef SAMPLE_MASK
    if (sample_masked_out()) discard;
#endif
    vec2 pixel = gl_FragCoord.xy + u_tile_origin + u_jitter;
    vec3r ro;
    vec3 rd = camera_ray(pixel, ro); // core/lens.glsl: from the eye, or from a point of the lens
    Hit h = march(ro, rd);
    vec4 stages = vec4(float(g_de_evals), 0.0, 0.0, 0.0);
    vec3 colour;
    vec3 n = vec3(0.0);
    vec4 passes = vec4(1.0, -1.0, 0.0, 0.0); // what a miss gets
    if (h.hit) {
        n = surface_normal(h.p, h.t, rd);
        stages.y = float(g_de_evals) - stages.x;
        g_material = material_at(vec3(h.p));
        passes.y = SCENE_OBJECT_ID; // before any later stage's DE calls move it
        vec3 albedo = STAGE_SURFACE_COLOUR(g_material.base, h, n);
        vec3 l = sun_direction();
        // The sun lights only what faces it (shade(): visibility scales diffuse and specular, both 0
        // there), so the visibility stage (shadow rays) runs only where it can change the pixel.
        float visibility = dot(n, l) > 0.0 ? STAGE_VISIBILITY(h.p, n, l, h.t) : 1.0;
#ifdef LIGHTS
        vec3 lights = lights_shade(h, n, -rd, albedo, g_material.specular); // core/lights.glsl: its shadow rays count as shadows
#endif
        stages.z = float(g_de_evals) - stages.x - stages.y;
        float occlusion = STAGE_OCCLUSION(h, n);
        passes.x = occlusion;
        stages.w = float(g_de_evals) - stages.x - stages.y - stages.z;
        colour = shade(albedo, g_material.specular, n, -rd, visibility, occlusion);
#ifdef LIGHTS
        colour += lights;
#endif
        colour = STAGE_AFTER_SHADE(colour, h, n, rd);
        colour = STAGE_AFTER_HIT(colour, h);
    } else {
        colour = sky(rd);
    }
    colour = STAGE_AFTER_FRAME(colour, h);
    out_linear = vec4(colour, 1.0); // scene-referred: before any exposure, tone mapping or clamping
    out_colour = vec4(encode_srgb(image_transform(colour)), 1.0); // core/image.glsl: exposure, tone map, gamma
    out_aux = vec4(h.hit ? float(h.t) : -1.0, float(h.steps), float(g_de_evals), float(g_fractal_iterations));
    out_normal = vec4(n, 0.0);
    out_stages = stages;
    out_passes = passes;
}
