// Benchmark entry (fractalview bench objects): the scene's DE alone, DE_COST_EVALUATIONS times per
// fragment at points spread through its bounding sphere, and nothing else: a frame's time over its
// pixels and evaluations is what one evaluation of the DE costs.
layout(location = 0) out vec4 out_colour;

const int DE_COST_EVALUATIONS = 16;

void main() {
    float bound = scene_bound();
    float r = bound > 0.0 ? bound : 4.0;
    vec2 uv = (gl_FragCoord.xy + u_tile_origin) / u_resolution * 2.0 - 1.0;
    float sum = 0.0;
    for (int i = 0; i < DE_COST_EVALUATIONS; i++) {
        float z = (float(i) + 0.5) / float(DE_COST_EVALUATIONS) * 2.0 - 1.0;
        Orbit orbit;
        sum += float(de_with_orbit(vec3r(vec3(uv, z) * r), orbit));
    }
    out_colour = vec4(sum, 0.0, 0.0, 1.0); // written, so that no evaluation is optimised away
}
